// Metrics of a sailing yacht's tack from a simulated run: the times Hochkirch & Brandt (4.3)
// compare with full-scale measurement (head to wind, new course, stable heel, speed regained),
// the extremes a sailor watches (least speed, largest heel and yaw rate), and the distance
// lost to windward against sailing on, the figure racing sailors use.
//
// Definitions (times from the execute, s; every "from then on" time is the last moment the
// quantity was outside its band, interpolated linearly between samples, so that an overshoot
// back out of the band counts):
//   time_to_head_to_wind_s    the bow crosses the true wind: the continuous heading reaches the
//                             direction the wind comes from;
//   time_to_new_course_s      the heading within course_band_rad of the new course from then on;
//   time_to_stable_heel_s     the heel within heel_band_rad of its final value (the mean over
//                             the last tenth of the run) from then on;
//   time_to_speed_regained_s  the speed through the water within speed_band (relative) of the
//                             new tack's steady speed from then on;
//   distance_lost_m           reference_vmg x (t_end - t_execute) minus the distance actually
//                             made to windward over the same time (positions projected on the
//                             direction the wind comes from); positive = lost.
// A time is empty when the run ends before it: a yacht that misses stays never reaches head to
// wind, and then the other times are empty too (notes say why).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "runtime/manoeuvre/sign_convention.h"
#include "runtime/manoeuvre/time_series.h"

namespace vsl::rt::manoeuvre {

struct TackMetricsOptions {
  double t_execute_s = 0.0;
  double new_course_rad = 0.0;   // the heading held on the new tack (any multiple of 2 pi)
  double wind_from_rad = 0.0;    // earth frame, counter-clockwise from x_E: psi + twa at the approach
  double reference_vmg_m_s = 0.0;  // steady VMG before the tack (sailing on); > 0
  // The new tack's steady speed (for instance the VPP's at the mirrored wind angle); NaN: the
  // mean speed over the last tenth of the run.
  double steady_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  double length_m = 0.0;  // waterline length for distance_lost_lengths; 0: not given
  double course_band_rad = DegToRad(2.0);
  double heel_band_rad = DegToRad(1.0);
  double speed_band = 0.02;
  bool IsValid(std::string* error) const;
};

struct TackMetrics {
  std::optional<double> time_to_head_to_wind_s;
  std::optional<double> time_to_new_course_s;
  std::optional<double> time_to_stable_heel_s;
  std::optional<double> time_to_speed_regained_s;
  double min_speed_m_s = 0.0;        // after the execute
  double max_heel_rad = 0.0;         // largest |heel| after the execute
  double max_yaw_rate_rad_s = 0.0;   // largest |r| after the execute
  double distance_lost_m = 0.0;
  std::optional<double> distance_lost_lengths;  // distance_lost_m / length_m
  double final_heel_rad = 0.0;       // the heel the stable-heel time refers to
  double steady_speed_m_s = 0.0;     // the speed the speed-regained time refers to
  double turn_sign = 0.0;            // +1 the bow swung to port (heading increasing), -1 to starboard
  std::vector<std::string> notes;
};

// False, with a sentence, when the options are invalid or the series is unusable (fewer than
// two samples, not increasing in time, not finite, or ending before the execute).
bool ComputeTackMetrics(const std::vector<Sample>& samples, const TackMetricsOptions& options,
                        TackMetrics* metrics, std::string* error);

}  // namespace vsl::rt::manoeuvre
