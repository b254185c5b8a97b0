#include "runtime/manoeuvre/tack_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

namespace vsl::rt::manoeuvre {
namespace {

bool Fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

// The time after which deviation(i) stays within band to the end of the run, or empty when the
// last sample is outside it. Between the last sample outside and the next one the deviation is
// taken as linear, so the time is where it crosses the band's edge.
template <class Deviation>
std::optional<double> WithinFromThenOn(const Track& track, std::size_t first, double band,
                                       Deviation deviation) {
  const std::size_t n = track.size();
  if (std::abs(deviation(n - 1)) > band) return std::nullopt;
  std::size_t last_outside = n;
  for (std::size_t i = n - 1; i-- > first;)
    if (std::abs(deviation(i)) > band) {
      last_outside = i;
      break;
    }
  if (last_outside == n) return track.t(first);
  const double d0 = deviation(last_outside), d1 = deviation(last_outside + 1);
  const double edge = std::copysign(band, d0);
  const double s = (d0 - edge) / (d0 - d1);
  return track.t(last_outside) + s * (track.t(last_outside + 1) - track.t(last_outside));
}

}  // namespace

bool TackMetricsOptions::IsValid(std::string* error) const {
  for (double v : {t_execute_s, new_course_rad, wind_from_rad, reference_vmg_m_s, length_m})
    if (!std::isfinite(v)) return Fail(error, "tack metrics: an option is not a finite number");
  if (!(reference_vmg_m_s > 0.0))
    return Fail(error, fmt::format("tack metrics: the reference VMG must be positive (a tack starts "
                                   "close-hauled, making way to windward); it is {:g} m/s",
                                   reference_vmg_m_s));
  if (!std::isnan(steady_speed_m_s) && !(steady_speed_m_s > 0.0 && std::isfinite(steady_speed_m_s)))
    return Fail(error, fmt::format("tack metrics: the steady speed must be positive; it is {:g} m/s",
                                   steady_speed_m_s));
  if (length_m < 0.0) return Fail(error, "tack metrics: the length must not be negative");
  if (!(course_band_rad > 0.0 && heel_band_rad > 0.0 && speed_band > 0.0))
    return Fail(error, "tack metrics: the course, heel and speed bands must be positive");
  return true;
}

bool ComputeTackMetrics(const std::vector<Sample>& samples, const TackMetricsOptions& options,
                        TackMetrics* metrics, std::string* error) {
  if (!options.IsValid(error)) return false;
  auto track = Track::Create(samples, 0.0, error);
  if (!track) return false;
  for (const Sample& s : samples)
    if (!std::isfinite(s.heel_rad)) return Fail(error, fmt::format("tack metrics: the heel at t = {:g} s is not finite", s.t_s));
  const double t0 = options.t_execute_s;
  if (t0 >= track->t_end())
    return Fail(error, fmt::format("tack metrics: the run ends at {:g} s, before the execute at {:g} s",
                                   track->t_end(), t0));
  TackMetrics m;
  const std::size_t first = track->IndexAtOrBefore(t0);
  const Track::Point start = track->At(t0);
  const double psi0 = start.heading_rad;

  // The bow swings towards the wind: that side is the turn's direction.
  const double to_wind = WrapToPi(options.wind_from_rad - psi0);
  m.turn_sign = to_wind >= 0.0 ? 1.0 : -1.0;
  double change = WrapToPi(options.new_course_rad - psi0);
  if (m.turn_sign * change < 0.0) change += m.turn_sign * 2.0 * std::numbers::pi;
  const double new_course = psi0 + change;

  // The final phase: the last tenth of the time after the execute.
  const double t_end = track->t_end();
  const double t_final = t_end - 0.1 * (t_end - t0);
  double heel_sum = 0.0, speed_sum = 0.0;
  int count = 0;
  m.min_speed_m_s = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i < track->size(); ++i) {
    if (track->t(i) >= t0) {
      m.min_speed_m_s = std::min(m.min_speed_m_s, track->speed(i));
      m.max_heel_rad = std::max(m.max_heel_rad, std::abs(samples[i].heel_rad));
      m.max_yaw_rate_rad_s = std::max(m.max_yaw_rate_rad_s, std::abs(track->r(i)));
    }
    if (track->t(i) >= t_final) {
      heel_sum += samples[i].heel_rad;
      speed_sum += track->speed(i);
      ++count;
    }
  }
  // count >= 1: the last sample lies in the final phase.
  m.final_heel_rad = heel_sum / count;
  m.steady_speed_m_s = std::isnan(options.steady_speed_m_s) ? speed_sum / count : options.steady_speed_m_s;

  if (auto hw = track->FirstCrossing(t0, psi0, m.turn_sign, std::abs(to_wind))) {
    m.time_to_head_to_wind_s = hw->t_s - t0;
    const std::size_t after = track->IndexAtOrBefore(hw->t_s);
    auto since = [&](std::optional<double> t) -> std::optional<double> {
      if (!t) return std::nullopt;
      return std::max(*t, t0) - t0;
    };
    m.time_to_new_course_s = since(WithinFromThenOn(*track, after, options.course_band_rad,
                                                    [&](std::size_t i) { return track->heading(i) - new_course; }));
    m.time_to_stable_heel_s = since(WithinFromThenOn(*track, after, options.heel_band_rad,
                                                     [&](std::size_t i) { return samples[i].heel_rad - m.final_heel_rad; }));
    m.time_to_speed_regained_s =
        since(WithinFromThenOn(*track, after, options.speed_band * m.steady_speed_m_s,
                               [&](std::size_t i) { return track->speed(i) - m.steady_speed_m_s; }));
    if (!m.time_to_new_course_s) m.notes.push_back("the heading is not within the course band at the end of the run");
    if (!m.time_to_stable_heel_s) m.notes.push_back("the heel is not within its band of the final heel at the end of the run");
    if (!m.time_to_speed_regained_s)
      m.notes.push_back(fmt::format("the speed is not within {:g} % of the steady {:.4g} m/s at the end of the run",
                                    100.0 * options.speed_band, m.steady_speed_m_s));
  } else {
    m.notes.push_back("the bow never crossed the true wind: the yacht missed stays (no tack times)");
  }

  const Track::Point end = track->At(t_end);
  const double made_to_windward =
      (end.x_m - start.x_m) * std::cos(options.wind_from_rad) + (end.y_m - start.y_m) * std::sin(options.wind_from_rad);
  m.distance_lost_m = options.reference_vmg_m_s * (t_end - t0) - made_to_windward;
  if (options.length_m > 0.0) m.distance_lost_lengths = m.distance_lost_m / options.length_m;
  *metrics = std::move(m);
  return true;
}

}  // namespace vsl::rt::manoeuvre
