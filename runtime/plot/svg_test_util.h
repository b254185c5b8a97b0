// Reading back what SvgPlot writes, for tests only: the plot library's own tests and those of
// the pictures built on it (manoeuvre_plots_test.cc) check the same structure, so they share
// one reader instead of each keeping a copy. Not a general SVG or XML parser.
#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <utility>
#include <vector>

namespace vsl::plot::testing {

// A small XML well-formedness check: every tag closes in order, attributes are quoted, no raw
// '<' or '&' in text. Enough for what SvgPlot writes.
inline bool WellFormed(const std::string& xml, std::string* why) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  if (xml.rfind("<?xml", 0) == 0) i = xml.find("?>") + 2;
  while (i < xml.size()) {
    if (xml[i] == '<') {
      const std::size_t end = xml.find('>', i);
      if (end == std::string::npos) return (*why = "unterminated tag", false);
      std::string tag = xml.substr(i + 1, end - i - 1);
      // Quotes must pair up inside a tag.
      if (std::count(tag.begin(), tag.end(), '"') % 2 != 0) {
        return (*why = "unbalanced quotes in <" + tag + ">", false);
      }
      if (tag.empty()) return (*why = "empty tag", false);
      if (tag[0] == '/') {
        const std::string name = tag.substr(1);
        if (stack.empty() || stack.back() != name) {
          return (*why = "closing </" + name + "> does not match", false);
        }
        stack.pop_back();
      } else if (tag.back() != '/') {
        stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
      }
      i = end + 1;
    } else {
      if (xml[i] == '&') {
        const std::size_t semi = xml.find(';', i);
        const std::string entity = xml.substr(i, semi - i + 1);
        if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" &&
            entity != "&apos;") {
          return (*why = "bad entity " + entity, false);
        }
      }
      ++i;
    }
  }
  if (!stack.empty()) return (*why = "<" + stack.back() + "> never closed", false);
  return true;
}

// Number of x,y pairs in the polylines of each series, by series name; *lines counts the
// polylines, i.e. the pieces a series is broken into.
inline std::map<std::string, std::size_t> PointsPerSeries(const std::string& svg,
                                                          std::map<std::string, int>* lines) {
  std::map<std::string, std::size_t> counts;
  const std::regex group(R"re(<g class="series" data-name="([^"]*)"[^>]*>([\s\S]*?)</g>)re");
  const std::regex polyline(R"re(<polyline points="([^"]*)"/>)re");
  const std::regex pair(R"((-?[0-9.]+),(-?[0-9.]+))");
  for (std::sregex_iterator g(svg.begin(), svg.end(), group), e; g != e; ++g) {
    const std::string name = (*g)[1], body = (*g)[2];
    counts[name] = 0;
    for (std::sregex_iterator p(body.begin(), body.end(), polyline); p != e; ++p) {
      const std::string points = (*p)[1];
      (*lines)[name] += 1;
      counts[name] += std::distance(std::sregex_iterator(points.begin(), points.end(), pair), e);
    }
  }
  return counts;
}

// The px coordinates of a series' points, in order.
inline std::vector<std::pair<double, double>> Points(const std::string& svg,
                                                     const std::string& name) {
  const std::regex group("<g class=\"series\" data-name=\"" + name +
                         R"re("[^>]*>([\s\S]*?)</g>)re");
  std::smatch m;
  std::vector<std::pair<double, double>> out;
  if (!std::regex_search(svg, m, group)) return out;
  const std::string body = m[1];
  const std::regex pair(R"((-?[0-9.]+),(-?[0-9.]+))");
  for (std::sregex_iterator p(body.begin(), body.end(), pair), e; p != e; ++p) {
    out.emplace_back(std::stod((*p)[1]), std::stod((*p)[2]));
  }
  return out;
}

}  // namespace vsl::plot::testing
