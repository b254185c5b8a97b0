#include "runtime/manoeuvre/manoeuvre_plots.h"

#include <cmath>

#include "runtime/base/units.h"
#include "runtime/manoeuvre/sign_convention.h"

namespace vsl::rt::manoeuvre {

using plot::SvgPlot;

namespace {

SvgPlot TimePlot(const std::string& title, const std::string& y_label) {
  SvgPlot::Options options;
  options.title = title;
  options.x_label = "time (s)";
  options.y_label = y_label;
  return SvgPlot(options);
}

// The heading change from the first sample, made continuous, in deg.
SvgPlot::Series HeadingChange(const NamedRun& run) {
  SvgPlot::Series heading;
  heading.name = "heading change, positive to port";
  double change = 0.0;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    if (i > 0) change += WrapToPi(run.samples[i].psi_rad - run.samples[i - 1].psi_rad);
    heading.x.push_back(run.samples[i].t_s);
    heading.y.push_back(RadToDeg(change));
  }
  return heading;
}

template <class Value>
SvgPlot::Series AgainstTime(const NamedRun& run, std::string name, bool dashed, Value value) {
  SvgPlot::Series s;
  s.name = std::move(name);
  s.dashed = dashed;
  for (const Sample& sample : run.samples) {
    s.x.push_back(sample.t_s);
    s.y.push_back(value(sample));
  }
  return s;
}

double RudderDeg(const Sample& s) { return RadToDeg(s.rudder_rad); }

}  // namespace

SvgPlot TrackPlot(const std::vector<NamedRun>& runs, const std::string& title,
                  double y_unit_to_x_unit) {
  SvgPlot::Options options;
  options.title = title;
  options.x_label = "x_E, along the original course (m)";
  options.y_label = "y_E, to port (m)";
  options.y_unit_to_x_unit = y_unit_to_x_unit;
  SvgPlot plot(options);
  for (const NamedRun& run : runs) {
    SvgPlot::Series s;
    s.name = run.name;
    for (const Sample& sample : run.samples) {
      s.x.push_back(sample.x_m);
      s.y.push_back(sample.y_m);
    }
    plot.AddSeries(std::move(s));
  }
  return plot;
}

SvgPlot YawRatePlot(const std::vector<NamedRun>& runs, const std::string& title) {
  SvgPlot plot = TimePlot(title, "yaw rate r, positive to port (deg/s)");
  for (const NamedRun& run : runs)
    plot.AddSeries(AgainstTime(run, run.name, false, [](const Sample& s) { return RadToDeg(s.r_rad_s); }));
  return plot;
}

SvgPlot ZigZagPlot(const NamedRun& run, const std::string& title) {
  SvgPlot plot = TimePlot(title, "angle (deg)");
  plot.AddSeries(HeadingChange(run));
  plot.AddSeries(AgainstTime(run, "rudder, positive to starboard", true, RudderDeg));
  return plot;
}

SvgPlot TackAnglesPlot(const NamedRun& run, const std::string& title) {
  SvgPlot plot = TimePlot(title, "angle (deg)");
  plot.AddSeries(HeadingChange(run));
  plot.AddSeries(AgainstTime(run, "heel, positive to starboard", false,
                              [](const Sample& s) { return RadToDeg(s.heel_rad); }));
  plot.AddSeries(AgainstTime(run, "rudder, positive to starboard", true, RudderDeg));
  return plot;
}

SvgPlot SpeedPlot(const std::vector<NamedRun>& runs, const std::string& title) {
  SvgPlot plot = TimePlot(title, "speed through the water (kn)");
  for (const NamedRun& run : runs)
    plot.AddSeries(AgainstTime(run, run.name, false, [](const Sample& s) {
      return std::hypot(s.u_m_s, s.v_m_s) / base::kKnot_m_s;
    }));
  return plot;
}

}  // namespace vsl::rt::manoeuvre
