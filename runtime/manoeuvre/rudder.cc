#include "runtime/manoeuvre/rudder.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "runtime/manoeuvre/sign_convention.h"

namespace vsl::rt::manoeuvre {

bool CheckRudderOrder(double order_rad, double limit_rad, std::string* error) {
  if (!std::isfinite(order_rad)) {
    if (error) *error = "the rudder order is not a finite number";
    return false;
  }
  // A relative tolerance so that "35 deg" typed by the user and converted to rad passes a
  // 35 deg limit converted the same way by a different route.
  if (std::abs(order_rad) > limit_rad * (1.0 + 1e-12)) {
    if (error) {
      *error = fmt::format("rudder order {:g} deg exceeds the rudder's limit of {:g} deg",
                           RadToDeg(std::abs(order_rad)), RadToDeg(limit_rad));
    }
    return false;
  }
  return true;
}

bool Rudder::Options::IsValid(std::string* error) const {
  auto fail = [error](std::string message) {
    if (error) *error = std::move(message);
    return false;
  };
  if (!(angle_limit_rad > 0.0) || angle_limit_rad > DegToRad(90.0)) {
    return fail(fmt::format(
        "the rudder's angle limit must be above 0 deg and at most 90 deg; it is {:g} deg",
        RadToDeg(angle_limit_rad)));
  }
  if (!(rate_limit_rad_s > 0.0)) {
    return fail(fmt::format(
        "the rudder's rate limit must be positive (use infinity for none); it is {:g} deg/s",
        RadToDeg(rate_limit_rad_s)));
  }
  if (!(time_constant_s >= 0.0) || !std::isfinite(time_constant_s)) {
    return fail(fmt::format(
        "the rudder servo's time constant must be zero or positive; it is {:g} s",
        time_constant_s));
  }
  return true;
}

Rudder::Options Rudder::MarinerOptions() {
  Options o;
  o.angle_limit_rad = DegToRad(40.0);
  o.rate_limit_rad_s = DegToRad(5.0);
  o.time_constant_s = 1.0;
  return o;
}

double Rudder::Rate(double delta_rad, double command_rad) const {
  const double error = ClampOrder(command_rad) - delta_rad;
  const double rate = options_.rate_limit_rad_s;
  if (options_.time_constant_s > 0.0) {
    return std::clamp(error / options_.time_constant_s, -rate, rate);
  }
  if (error == 0.0) return 0.0;
  return std::isfinite(rate) ? std::copysign(rate, error) : 0.0;
}

double Rudder::Advance(double delta_rad, double command_rad, double dt_s) const {
  if (!(dt_s > 0.0)) return delta_rad;
  const double target = ClampOrder(command_rad);
  const double error = target - delta_rad;
  const double gap = std::abs(error);
  const double rate = options_.rate_limit_rad_s;
  const double tc = options_.time_constant_s;
  if (gap == 0.0) return delta_rad;

  // While the servo's wish gap / T exceeds the rate limit the rudder ramps at the limit; the
  // ramp ends where the gap has shrunk to T * rate (or to zero for an ideal servo).
  const double ramp_end_gap = std::isfinite(rate) ? tc * rate : 0.0;
  double t_ramp = 0.0;
  double remaining_gap = gap;
  if (std::isfinite(rate) && gap > ramp_end_gap) {
    t_ramp = (gap - ramp_end_gap) / rate;
    if (dt_s <= t_ramp) return delta_rad + std::copysign(rate * dt_s, error);
    remaining_gap = ramp_end_gap;
  }
  if (tc == 0.0) return target;  // ideal servo: the ramp reached the order
  const double decay_time = dt_s - t_ramp;
  double decay;
  if (decay_time == cached_dt_s_[0]) {
    decay = cached_decay_[0];
  } else if (decay_time == cached_dt_s_[1]) {
    decay = cached_decay_[1];
  } else {
    decay = std::exp(-decay_time / tc);
    cached_dt_s_[cache_next_] = decay_time;
    cached_decay_[cache_next_] = decay;
    cache_next_ = 1 - cache_next_;
  }
  remaining_gap *= decay;
  const double next = target - std::copysign(remaining_gap, error);
  // A few ulps from the order the approach stalls in rounding (with 0.1 s steps and T = 1 s,
  // 0.9 ulp rounds back to 1 ulp) and the rudder would never arrive. Where no progress is
  // made that close (1e-12 rad, above the stall of any step longer than 1e-4 s), the exact
  // response is as near the order as this value is; further out a step too short to move
  // the rudder just leaves it.
  if (next == delta_rad && gap <= 1e-12) return target;
  return next;
}

}  // namespace vsl::rt::manoeuvre
