// The standard pictures of a manoeuvre, built on plot::SvgPlot (runtime/plot/svg_plot.h): the
// track in earth coordinates, the yaw rate against time (Hochkirch & Brandt, Figs 7-9), and the
// zig-zag's heading change and rudder angle against time, and a tack's angles and speed.
//
// The track is drawn seen from above, x_E to the right and y_E (to port) up, so a turn to port
// runs counter-clockwise on the page as at sea (sign_convention.h). Angles are drawn in degrees.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "runtime/manoeuvre/time_series.h"
#include "runtime/plot/svg_plot.h"

namespace vsl::rt::manoeuvre {

struct NamedRun {
  std::string name;  // legend entry, e.g. "35 deg to starboard"
  std::span<const Sample> samples;
};

// y_unit_to_x_unit: 1 for equal axes (turning circles); 2.5 for Hochkirch & Brandt's Fig. 9.
plot::SvgPlot TrackPlot(const std::vector<NamedRun>& runs, const std::string& title,
                        double y_unit_to_x_unit = 1.0);
plot::SvgPlot YawRatePlot(const std::vector<NamedRun>& runs, const std::string& title);
// Heading change from the first sample's heading, and the rudder angle, both in deg.
plot::SvgPlot ZigZagPlot(const NamedRun& run, const std::string& title);
// A yacht's tack against time, as Hochkirch & Brandt's Figs 12-13 show it: the heading change
// from the first sample's heading, the heel and the rudder angle (deg) ...
plot::SvgPlot TackAnglesPlot(const NamedRun& run, const std::string& title);
// ... and the speed through the water (kn).
plot::SvgPlot SpeedPlot(const std::vector<NamedRun>& runs, const std::string& title);

}  // namespace vsl::rt::manoeuvre
