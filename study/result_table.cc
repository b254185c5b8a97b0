#include "study/result_table.h"

#include <cmath>
#include <sstream>

#include "fmt/core.h"
#include "runtime/base/table.h"
#include "runtime/base/units.h"
#include "runtime/io/signed_zero.h"

namespace vsl::study {

ColumnUnit UnitFor(const Dimension& dim, const std::string& unit_text) {
  const Dimension L = Dimension::Length(), M = Dimension::Mass(), T = Dimension::Time();
  const Dimension F = M * L / T / T;
  if (unit_text == "rad" || unit_text == "deg") return {"_deg", base::kRadToDeg};
  if (dim.dimensionless()) return {"", 1.0};
  if (dim == L) return {"_m", 1.0};
  if (dim == L / T) return {"_ms", 1.0};
  if (dim == F) return {"_N", 1.0};
  if (dim == F * L) return {"_Nm", 1.0};
  if (dim == T) return {"_s", 1.0};
  if (dim == M) return {"_kg", 1.0};
  if (dim == Dimension() / T) return {unit_text == "rpm" ? "_rpm" : "_rps", unit_text == "rpm" ? 60.0 : 1.0};
  std::string s = "_";
  for (char c : unit_text) {
    if (c == '/') s += '_';
    else if (c == '*' || c == '^' || c == ' ' || c == '(' || c == ')') continue;
    else s += c;
  }
  Unit u;
  std::string error;
  double factor = ParseUnit(unit_text, &u, &error) && u.dim == dim ? 1.0 / u.factor : 1.0;
  return {s == "_" ? "_SI" : s, factor};
}

int ResultTable::Column(const std::string& name) {
  if (auto it = column_index_.find(name); it != column_index_.end()) return it->second;
  column_index_.emplace(name, static_cast<int>(columns_.size()));
  columns_.push_back(name);
  for (auto& r : rows_) r.emplace_back(std::string());
  return static_cast<int>(columns_.size()) - 1;
}

void ResultTable::Set(const std::string& column, Cell value) {
  int c = Column(column);
  rows_.back()[c] = std::move(value);
}

static void AppendCsvCell(const ResultTable::Cell& c, std::string* out) {
  if (const double* d = std::get_if<double>(&c)) return base::AppendCsvNumber(*d, base::kStudyCsv, out);
  if (const bool* b = std::get_if<bool>(&c)) {
    *out += *b ? "true" : "false";
    return;
  }
  const std::string& s = std::get<std::string>(c);
  if (s.find_first_of(",\"\n") == std::string::npos) {
    *out += s;
    return;
  }
  *out += '"';
  for (char ch : s) *out += ch == '"' ? std::string_view("\"\"") : std::string_view(&ch, 1);
  *out += '"';
}

// Appended to one string: a stream and a string per cell cost a fifth of the writing.
std::string ResultTable::Csv() const {
  std::string out;
  for (size_t i = 0; i < columns_.size(); ++i) (out += i ? "," : "") += columns_[i];
  out += '\n';
  for (const auto& r : rows_) {
    for (size_t i = 0; i < r.size(); ++i) {
      if (i) out += ',';
      AppendCsvCell(r[i], &out);
    }
    out += '\n';
  }
  return out;
}

nlohmann::json ResultTable::Json() const {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : rows_) {
    nlohmann::json o = nlohmann::json::object();
    for (size_t i = 0; i < r.size(); ++i) {
      if (const double* d = std::get_if<double>(&r[i]))
        o[columns_[i]] = std::isfinite(*d) ? nlohmann::json(io::PlainZero(*d)) : nlohmann::json();
      else if (const bool* b = std::get_if<bool>(&r[i])) o[columns_[i]] = *b;
      else if (!std::get<std::string>(r[i]).empty()) o[columns_[i]] = std::get<std::string>(r[i]);
    }
    a.push_back(o);
  }
  return a;
}

}  // namespace vsl::study
