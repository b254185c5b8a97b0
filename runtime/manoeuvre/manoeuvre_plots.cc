#include "runtime/manoeuvre/manoeuvre_plots.h"

#include "runtime/manoeuvre/sign_convention.h"

namespace vsl::rt::manoeuvre {

using plot::SvgPlot;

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
  SvgPlot::Options options;
  options.title = title;
  options.x_label = "time (s)";
  options.y_label = "yaw rate r, positive to port (deg/s)";
  SvgPlot plot(options);
  for (const NamedRun& run : runs) {
    SvgPlot::Series s;
    s.name = run.name;
    for (const Sample& sample : run.samples) {
      s.x.push_back(sample.t_s);
      s.y.push_back(RadToDeg(sample.r_rad_s));
    }
    plot.AddSeries(std::move(s));
  }
  return plot;
}

SvgPlot ZigZagPlot(const NamedRun& run, const std::string& title) {
  SvgPlot::Options options;
  options.title = title;
  options.x_label = "time (s)";
  options.y_label = "angle (deg)";
  SvgPlot plot(options);
  SvgPlot::Series heading;
  heading.name = "heading change, positive to port";
  SvgPlot::Series rudder;
  rudder.name = "rudder, positive to starboard";
  rudder.dashed = true;
  double change = 0.0;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    if (i > 0) change += WrapToPi(run.samples[i].psi_rad - run.samples[i - 1].psi_rad);
    heading.x.push_back(run.samples[i].t_s);
    heading.y.push_back(RadToDeg(change));
    rudder.x.push_back(run.samples[i].t_s);
    rudder.y.push_back(RadToDeg(run.samples[i].rudder_rad));
  }
  plot.AddSeries(std::move(heading));
  plot.AddSeries(std::move(rudder));
  return plot;
}

}  // namespace vsl::rt::manoeuvre
