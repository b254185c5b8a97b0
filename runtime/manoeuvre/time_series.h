// Sample and Track: the sampled time series a manoeuvre simulation leaves behind, and the
// reading of it that every metric needs - positions of the midship point, the heading made
// continuous, linear interpolation at a time and at a heading crossing, distance along track.
//
// MSC/Circ.1053 measures advance, transfer and the rest at the midship point, from the rudder
// order. The state's (x, y) is the origin of frame A, which need not be midships, so the
// midship point is placed midship_x_m forward of it along the heading.
// Crossings are interpolated linearly between samples: the time is exact when the heading
// changes linearly over the interval (a steady turn), and the position then lies on the chord,
// off the arc by at most the sagitta U^2 dt^2 / (8 R).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vsl::rt::manoeuvre {

// One sample of the run; frames and signs as in sign_convention.h.
struct Sample {
  double t_s = 0.0;
  double x_m = 0.0;      // earth frame, along the original course
  double y_m = 0.0;      // earth frame, to port of it
  double psi_rad = 0.0;  // heading, counter-clockwise positive; wrapped or continuous
  double r_rad_s = 0.0;  // yaw rate = dpsi/dt
  double u_m_s = 0.0;    // surge, frame A
  double v_m_s = 0.0;    // sway, frame A (positive to port)
  double rudder_rad = 0.0;  // actual rudder angle, positive = starboard rudder
  double heel_rad = 0.0;    // phi, positive = starboard down (a yacht's tack measures it)
};

class Track {
 public:
  struct Point {
    double t_s = 0.0;
    double x_m = 0.0;  // midship point
    double y_m = 0.0;
    double heading_rad = 0.0;  // continuous
  };

  // Checks the samples (at least two, finite, strictly increasing times) and builds the view.
  static std::optional<Track> Create(const std::vector<Sample>& samples, double midship_x_m,
                                     std::string* error);

  std::size_t size() const { return t_.size(); }
  double t(std::size_t i) const { return t_[i]; }
  double x(std::size_t i) const { return x_[i]; }
  double y(std::size_t i) const { return y_[i]; }
  double heading(std::size_t i) const { return heading_[i]; }  // continuous, rad
  double r(std::size_t i) const { return r_[i]; }
  double speed(std::size_t i) const { return speed_[i]; }  // sqrt(u^2 + v^2), m/s
  double t_begin() const { return t_.front(); }
  double t_end() const { return t_.back(); }

  // Index of the last sample at or before t_s (0 if t_s is before the first).
  std::size_t IndexAtOrBefore(double t_s) const;
  // Linear interpolation at t_s, clamped to the run.
  Point At(double t_s) const;

  // First time at or after t_from_s when sign * (heading - reference) reaches level (rad),
  // interpolated linearly in the interval where it does.
  std::optional<Point> FirstCrossing(double t_from_s, double reference_rad, double sign,
                                     double level_rad) const;

  // Distance along the midship track between two times, m.
  double PathLength(double t_from_s, double t_to_s) const;

  // Largest sign * (heading - reference) from t_from_s to the end, rad.
  double LargestChange(double t_from_s, double reference_rad, double sign) const;

 private:
  std::vector<double> t_, x_, y_, heading_, r_, speed_;
};

}  // namespace vsl::rt::manoeuvre
