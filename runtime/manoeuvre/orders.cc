#include "runtime/manoeuvre/orders.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "runtime/manoeuvre/rudder.h"

namespace vsl::rt::manoeuvre {
namespace {

bool Fail(std::string* error, std::string message) {
  if (error) *error = std::move(message);
  return false;
}

// A fixed angle of the study: finite and within the rudder's limit. `what` names the order so
// that a study with several manoeuvres points at the right one.
bool CheckAngle(const char* what, double angle_rad, double rudder_limit_rad, std::string* error) {
  std::string why;
  if (!CheckRudderOrder(angle_rad, rudder_limit_rad, &why)) {
    return Fail(error, fmt::format("{}: {}", what, why));
  }
  return true;
}

bool CheckExecuteTime(const char* what, double t_execute_s, std::string* error) {
  if (!std::isfinite(t_execute_s)) {
    return Fail(error, fmt::format("{}: the execute time is not a finite number", what));
  }
  return true;
}

std::string Deg(double rad) { return fmt::format("{:.1f} deg", RadToDeg(rad)); }

std::string RudderText(double rad) {
  if (rad == 0.0) return "rudder midships";
  return fmt::format("rudder {:.1f} deg to {}", RadToDeg(std::abs(rad)),
                     rad > 0.0 ? "starboard" : "port");
}

template <typename T>
std::unique_ptr<T> CreateChecked(const typename T::Options& options, double rudder_limit_rad,
                                 std::string* error) {
  if (!options.IsValid(rudder_limit_rad, error)) return nullptr;
  return std::make_unique<T>(options);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// FixedRudder

bool FixedRudder::Options::IsValid(double rudder_limit_rad, std::string* error) const {
  return CheckExecuteTime("fixed rudder", t_execute_s, error) &&
         CheckAngle("fixed rudder", angle_rad, rudder_limit_rad, error) &&
         CheckAngle("fixed rudder (approach)", approach_rudder_rad, rudder_limit_rad, error);
}

std::unique_ptr<FixedRudder> FixedRudder::Create(const Options& options, double rudder_limit_rad,
                                                 std::string* error) {
  return CreateChecked<FixedRudder>(options, rudder_limit_rad, error);
}

double FixedRudder::Command(double t_s, double, double) {
  if (t_s >= options_.t_execute_s) executed_ = true;
  return executed_ ? options_.angle_rad : options_.approach_rudder_rad;
}

std::string FixedRudder::status() const {
  return fmt::format("fixed rudder: {}{}", RudderText(executed_ ? options_.angle_rad
                                                                : options_.approach_rudder_rad),
                     executed_ ? "" : fmt::format(" until {:g} s", options_.t_execute_s));
}

// ---------------------------------------------------------------------------------------------
// TurningCircle

bool TurningCircle::Options::IsValid(double rudder_limit_rad, std::string* error) const {
  if (!CheckExecuteTime("turning circle", t_execute_s, error)) return false;
  if (!(rudder_angle_rad > 0.0)) {
    return Fail(error, fmt::format("turning circle: the rudder angle must be positive (the "
                                   "side is chosen separately); it is {:g} deg",
                                   RadToDeg(rudder_angle_rad)));
  }
  if (!(complete_after_rad > 0.0)) {
    return Fail(error, "turning circle: the heading change that completes it must be positive");
  }
  return CheckAngle("turning circle", rudder_angle_rad, rudder_limit_rad, error) &&
         CheckAngle("turning circle (approach)", approach_rudder_rad, rudder_limit_rad, error);
}

std::unique_ptr<TurningCircle> TurningCircle::Create(const Options& options,
                                                     double rudder_limit_rad, std::string* error) {
  return CreateChecked<TurningCircle>(options, rudder_limit_rad, error);
}

double TurningCircle::Command(double t_s, double psi_rad, double) {
  if (!executed_) {
    if (t_s < options_.t_execute_s) return options_.approach_rudder_rad;
    executed_ = true;
    heading_.Start(psi_rad);
  }
  heading_.Update(psi_rad);
  return RudderSign(options_.side) * options_.rudder_angle_rad;
}

bool TurningCircle::done() const {
  return executed_ && std::abs(heading_.change()) >= options_.complete_after_rad;
}

std::string TurningCircle::status() const {
  if (!executed_) {
    return fmt::format("turning circle to {}: approach, {} until {:g} s", SideName(options_.side),
                       RudderText(options_.approach_rudder_rad), options_.t_execute_s);
  }
  return fmt::format("turning circle to {}: {}, heading change {}{}", SideName(options_.side),
                     RudderText(RudderSign(options_.side) * options_.rudder_angle_rad),
                     Deg(heading_.change()), done() ? " (complete)" : "");
}

// ---------------------------------------------------------------------------------------------
// ZigZag

bool ZigZag::Options::IsValid(double rudder_limit_rad, std::string* error) const {
  if (!CheckExecuteTime("zig-zag", t_execute_s, error)) return false;
  if (!(rudder_angle_rad > 0.0)) {
    return Fail(error, fmt::format("zig-zag: the rudder angle must be positive (the first side "
                                   "is chosen separately); it is {:g} deg",
                                   RadToDeg(rudder_angle_rad)));
  }
  if (!(heading_check_rad > 0.0) || heading_check_rad >= std::numbers::pi) {
    return Fail(error, fmt::format("zig-zag: the heading check must be above 0 and below "
                                   "180 deg; it is {:g} deg",
                                   RadToDeg(heading_check_rad)));
  }
  if (checks_to_complete < 1) {
    return Fail(error, fmt::format("zig-zag: it must complete at least 1 heading check; "
                                   "checks_to_complete is {}",
                                   checks_to_complete));
  }
  return CheckAngle("zig-zag", rudder_angle_rad, rudder_limit_rad, error) &&
         CheckAngle("zig-zag (approach)", approach_rudder_rad, rudder_limit_rad, error);
}

std::unique_ptr<ZigZag> ZigZag::Create(const Options& options, double rudder_limit_rad,
                                       std::string* error) {
  return CreateChecked<ZigZag>(options, rudder_limit_rad, error);
}

double ZigZag::Command(double t_s, double psi_rad, double) {
  switch_time_s_ = std::numeric_limits<double>::quiet_NaN();
  if (!executed_) {
    if (t_s < options_.t_execute_s) return options_.approach_rudder_rad;
    executed_ = true;
    heading_.Start(psi_rad);
    previous_t_s_ = t_s;
    previous_change_rad_ = 0.0;
  }
  const double change = heading_.Update(psi_rad);
  // The check is passed when the heading has gone psi towards the side the rudder turns the
  // ship. Seen at this call, it was passed in between: the crossing of the check angle by the
  // heading, interpolated linearly, dates the reversal (switch_time_s).
  const double sign = TurnSign(side_);
  if (sign * change >= options_.heading_check_rad) {
    check_times_s_.push_back(t_s);
    const double before = sign * previous_change_rad_, now = sign * change;
    double crossing = t_s;
    if (t_s > previous_t_s_ && now > before && before < options_.heading_check_rad)
      crossing = previous_t_s_ +
                 (t_s - previous_t_s_) * (options_.heading_check_rad - before) / (now - before);
    switch_time_s_ = crossing;
    side_ = Opposite(side_);
  }
  previous_t_s_ = t_s;
  previous_change_rad_ = change;
  return RudderSign(side_) * options_.rudder_angle_rad;
}

bool ZigZag::done() const {
  return static_cast<int>(check_times_s_.size()) >= options_.checks_to_complete;
}

std::string ZigZag::status() const {
  const std::string name = fmt::format("zig-zag {:g}/{:g}", RadToDeg(options_.rudder_angle_rad),
                                       RadToDeg(options_.heading_check_rad));
  if (!executed_) {
    return fmt::format("{}: approach, {} until {:g} s", name,
                       RudderText(options_.approach_rudder_rad), options_.t_execute_s);
  }
  return fmt::format("{}: {} heading check{} passed, {}, heading change {}{}", name,
                     check_times_s_.size(), check_times_s_.size() == 1 ? "" : "s",
                     RudderText(RudderSign(side_) * options_.rudder_angle_rad),
                     Deg(heading_.change()), done() ? " (complete)" : "");
}

// ---------------------------------------------------------------------------------------------
// PullOut

bool PullOut::Options::IsValid(double rudder_limit_rad, std::string* error) const {
  if (!CheckExecuteTime("pull-out", t_execute_s, error)) return false;
  if (!(rudder_angle_rad > 0.0)) {
    return Fail(error, fmt::format("pull-out: the rudder angle must be positive (the side is "
                                   "chosen separately); it is {:g} deg",
                                   RadToDeg(rudder_angle_rad)));
  }
  if (pullout_time_s && !(*pullout_time_s >= t_execute_s)) {
    return Fail(error, fmt::format("pull-out: the pull-out time {:g} s is before the execute "
                                   "time {:g} s",
                                   *pullout_time_s, t_execute_s));
  }
  if (!pullout_time_s && (!(steady_window_s > 0.0) || !(steady_tolerance > 0.0))) {
    return Fail(error, "pull-out: to detect the steady turn, the steady window and the "
                       "tolerance must be positive");
  }
  if (!(observe_after_pullout_s >= 0.0)) {
    return Fail(error, "pull-out: the observation time after the pull-out cannot be negative");
  }
  return CheckAngle("pull-out", rudder_angle_rad, rudder_limit_rad, error) &&
         CheckAngle("pull-out (approach)", approach_rudder_rad, rudder_limit_rad, error);
}

std::unique_ptr<PullOut> PullOut::Create(const Options& options, double rudder_limit_rad,
                                         std::string* error) {
  return CreateChecked<PullOut>(options, rudder_limit_rad, error);
}

bool PullOut::Steady(double t_s, double r_rad_s) {
  if (!r_history_.empty() && t_s <= r_history_.back().first) return false;
  r_history_.emplace_back(t_s, r_rad_s);
  const double window_start = t_s - options_.steady_window_s;
  // Keep one sample at or before the window's start so that coverage can be told.
  while (r_history_.size() > 1 && r_history_[1].first <= window_start) {
    r_history_.pop_front();
  }
  if (r_history_.front().first > window_start || r_rad_s == 0.0) return false;
  const double band = options_.steady_tolerance * std::abs(r_rad_s);
  return std::all_of(r_history_.begin(), r_history_.end(),
                     [&](const auto& s) { return std::abs(s.second - r_rad_s) <= band; });
}

double PullOut::Command(double t_s, double, double r_rad_s) {
  last_r_ = r_rad_s;
  if (!executed_) {
    if (t_s < options_.t_execute_s) return options_.approach_rudder_rad;
    executed_ = true;
  }
  if (!pulled_at_s_) {
    const bool now = options_.pullout_time_s ? t_s >= *options_.pullout_time_s
                                             : Steady(t_s, r_rad_s);
    if (now) {
      pulled_at_s_ = t_s;
      r_at_pullout_ = r_rad_s;
    }
  }
  if (pulled_at_s_) {
    done_ = done_ || t_s >= *pulled_at_s_ + options_.observe_after_pullout_s;
    return 0.0;
  }
  return RudderSign(options_.side) * options_.rudder_angle_rad;
}

std::string PullOut::status() const {
  if (!executed_) {
    return fmt::format("pull-out: approach, {} until {:g} s",
                       RudderText(options_.approach_rudder_rad), options_.t_execute_s);
  }
  if (!pulled_at_s_) {
    return fmt::format("pull-out: turning on {}, yaw rate {:.3f} deg/s, waiting for {}",
                       RudderText(RudderSign(options_.side) * options_.rudder_angle_rad),
                       RadToDeg(last_r_),
                       options_.pullout_time_s
                           ? fmt::format("{:g} s", *options_.pullout_time_s)
                           : std::string("a steady turn"));
  }
  return fmt::format("pull-out: rudder midships since {:g} s (yaw rate then {:.3f} deg/s, "
                     "now {:.3f} deg/s){}",
                     *pulled_at_s_, RadToDeg(r_at_pullout_), RadToDeg(last_r_),
                     done_ ? " (complete)" : "");
}

// ---------------------------------------------------------------------------------------------
// Tack

bool Tack::Options::IsValid(double rudder_limit_rad, std::string* error) const {
  if (!CheckExecuteTime("tack", t_execute_s, error)) return false;
  if (!std::isfinite(target_course_rad)) {
    return Fail(error, "tack: the target course is not a finite number");
  }
  if (approach_course_rad && !std::isfinite(*approach_course_rad)) {
    return Fail(error, "tack: the approach course is not a finite number");
  }
  if (!(handover_before_rad >= 0.0) || !std::isfinite(handover_before_rad)) {
    return Fail(error, "tack: the handover before the target course must be a finite angle, at least 0");
  }
  if (!(rudder_angle_rad > 0.0)) {
    return Fail(error, fmt::format("tack: the rudder angle must be positive (the direction is "
                                   "set by turn_to); it is {:g} deg",
                                   RadToDeg(rudder_angle_rad)));
  }
  if (!CheckAngle("tack", rudder_angle_rad, rudder_limit_rad, error) ||
      !CheckAngle("tack (approach)", approach_rudder_rad, rudder_limit_rad, error)) {
    return false;
  }
  Autopilot::Options pilot = autopilot;
  pilot.output_limit_rad = std::min(pilot.output_limit_rad, rudder_limit_rad);
  std::string why;
  if (!pilot.IsValid(&why)) return Fail(error, "tack: " + why);
  return true;
}

std::unique_ptr<Tack> Tack::Create(const Options& options, double rudder_limit_rad,
                                   std::string* error) {
  if (!options.IsValid(rudder_limit_rad, error)) return nullptr;
  return std::make_unique<Tack>(options, rudder_limit_rad);
}

namespace {
Autopilot::Options Limited(Autopilot::Options o, double rudder_limit_rad, double course_rad) {
  if (rudder_limit_rad > 0.0) o.output_limit_rad = std::min(o.output_limit_rad, rudder_limit_rad);
  o.course_rad = course_rad;
  return o;
}
}  // namespace

Tack::Tack(const Options& options, double rudder_limit_rad)
    : options_(options),
      approach_pilot_(Limited(options.autopilot, rudder_limit_rad,
                              options.approach_course_rad.value_or(0.0))),
      pilot_(Limited(options.autopilot, rudder_limit_rad, options.target_course_rad)) {}

double Tack::Command(double t_s, double psi_rad, double r_rad_s) {
  if (phase_ == Phase::kApproach) {
    if (t_s < options_.t_execute_s) {
      last_order_ = options_.approach_course_rad ? approach_pilot_.Command(t_s, psi_rad, r_rad_s)
                                                 : options_.approach_rudder_rad;
      return last_order_;
    }
    phase_ = Phase::kTurning;
    heading_.Start(psi_rad);
    // The signed change the bow must swing through, in the study's direction, (0, 360] deg.
    const double shorter = WrapToPi(options_.target_course_rad - psi_rad);
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    if (options_.turn_to == Side::kPort) {
      required_change_rad_ = shorter > 0.0 ? shorter : shorter + kTwoPi;
    } else {
      required_change_rad_ = shorter < 0.0 ? shorter : shorter - kTwoPi;
    }
  }
  if (phase_ == Phase::kTurning) {
    const double change = heading_.Update(psi_rad);
    if (TurnSign(options_.turn_to) * change >= std::abs(required_change_rad_) - options_.handover_before_rad) {
      phase_ = Phase::kHolding;
      handover_s_ = t_s;
      pilot_.Reset();  // a fresh integral: the held rudder says nothing about the new course
    } else {
      // The rudder that swings the bow towards turn_to, whatever the model's rudder sign.
      last_order_ = options_.autopilot.yaw_response_sign * TurnSign(options_.turn_to) *
                    options_.rudder_angle_rad;
      return last_order_;
    }
  }
  last_order_ = pilot_.Command(t_s, psi_rad, r_rad_s);
  return last_order_;
}

std::string Tack::status() const {
  switch (phase_) {
    case Phase::kApproach:
      return options_.approach_course_rad
                 ? fmt::format("tack: approach on autopilot, {}", approach_pilot_.status())
                 : fmt::format("tack: approach, {}", RudderText(last_order_));
    case Phase::kTurning:
      return fmt::format("tack: turning to {} on {}, heading change {} of {}",
                         SideName(options_.turn_to), RudderText(last_order_),
                         Deg(heading_.change()), Deg(required_change_rad_));
    case Phase::kHolding:
      return fmt::format("tack: reached the new course at {:g} s; {}", *handover_s_,
                         pilot_.status());
  }
  return "tack";
}

}  // namespace vsl::rt::manoeuvre
