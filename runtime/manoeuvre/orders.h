// The scripted rudder orders of the standard manoeuvres (IMO MSC.137(76) and MSC/Circ.1053,
// and the yacht's tack of Hochkirch & Brandt, section 4.3, each a RudderOrder.
//
// Common to all: before t_execute_s the rudder is at approach_rudder_rad (0 by default; a ship
// with propeller asymmetry such as the Mariner (Y'0, N'0) needs its neutral angle to run
// straight). The heading at the first call at or after t_execute_s is the original heading the
// manoeuvre refers to. Fixed angles are magnitudes and are checked against the rudder's limit
// in Create(): a study that orders 45 deg of a 40 deg rudder is wrong, not to be clamped.
// The autopilot (autopilot.h) is the one order that is a control law rather than a script.
#pragma once

#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/manoeuvre/autopilot.h"
#include "runtime/manoeuvre/heading_change.h"
#include "runtime/manoeuvre/rudder_order.h"
#include "runtime/manoeuvre/sign_convention.h"

namespace vsl::rt::manoeuvre {

// FixedRudder: a constant rudder angle from t_execute_s on, e.g. the 10 deg rudder of the
// initial-turning test (MSC.137(76) 5.3.2) or a study that sets the rudder by hand.
class FixedRudder : public RudderOrder {
 public:
  struct Options {
    double angle_rad = 0.0;  // signed: positive = starboard rudder
    double t_execute_s = 0.0;
    double approach_rudder_rad = 0.0;
    bool IsValid(double rudder_limit_rad, std::string* error) const;
  };
  static std::unique_ptr<FixedRudder> Create(const Options& options, double rudder_limit_rad,
                                             std::string* error);
  explicit FixedRudder(const Options& options) : options_(options) {}

  double Command(double t_s, double psi_rad, double r_rad_s) override;
  bool done() const override { return executed_; }
  std::string status() const override;
  std::unique_ptr<RudderOrder> Clone() const override {
    return std::make_unique<FixedRudder>(*this);
  }
  void Restore(const RudderOrder& copy) override {
    *this = static_cast<const FixedRudder&>(copy);
  }

 private:
  Options options_;
  bool executed_ = false;
};

// TurningCircle: the turning-circle manoeuvre of MSC/Circ.1053 - rudder hard over to one side
// (35 deg, or the largest permissible at the test speed) after a steady straight approach.
class TurningCircle : public RudderOrder {
 public:
  struct Options {
    Side side = Side::kStarboard;  // the rudder's side; a conventional ship turns that way
    double rudder_angle_rad = DegToRad(35.0);  // magnitude
    double t_execute_s = 0.0;
    double approach_rudder_rad = 0.0;
    // done() once the heading has changed this much: 540 deg leaves a full steady circle after
    // the 180 deg of the tactical diameter for the steady radius fit.
    double complete_after_rad = DegToRad(540.0);
    bool IsValid(double rudder_limit_rad, std::string* error) const;
  };
  static std::unique_ptr<TurningCircle> Create(const Options& options, double rudder_limit_rad,
                                               std::string* error);
  explicit TurningCircle(const Options& options) : options_(options) {}

  double Command(double t_s, double psi_rad, double r_rad_s) override;
  bool done() const override;
  std::string status() const override;
  std::unique_ptr<RudderOrder> Clone() const override {
    return std::make_unique<TurningCircle>(*this);
  }
  void Restore(const RudderOrder& copy) override {
    *this = static_cast<const TurningCircle&>(copy);
  }
  double heading_change() const { return heading_.change(); }

 private:
  Options options_;
  bool executed_ = false;
  HeadingChange heading_;
};

// ZigZag: the delta/psi zig-zag of MSC/Circ.1053 (10/10, 20/20 or any angles, either side
// first): rudder delta to one side; when the heading has changed psi from the original heading
// towards that side, rudder delta to the other side; when it has changed psi the other side of
// the original heading, reverse again; and so on. Each reversal is a "heading check".
class ZigZag : public RudderOrder {
 public:
  struct Options {
    double rudder_angle_rad = DegToRad(10.0);   // delta, magnitude
    double heading_check_rad = DegToRad(10.0);  // psi, magnitude
    Side first_side = Side::kStarboard;         // the rudder's side at execute
    double t_execute_s = 0.0;
    double approach_rudder_rad = 0.0;
    // done() after this many checks; 4 lets the swing after the third check, which carries the
    // third overshoot, peak before the run may stop.
    int checks_to_complete = 4;
    bool IsValid(double rudder_limit_rad, std::string* error) const;
  };
  static std::unique_ptr<ZigZag> Create(const Options& options, double rudder_limit_rad,
                                        std::string* error);
  explicit ZigZag(const Options& options) : options_(options), side_(options.first_side) {}

  double Command(double t_s, double psi_rad, double r_rad_s) override;
  bool done() const override;
  std::string status() const override;
  std::unique_ptr<RudderOrder> Clone() const override {
    return std::make_unique<ZigZag>(*this);
  }
  void Restore(const RudderOrder& copy) override {
    *this = static_cast<const ZigZag&>(copy);
  }

  // Times of the calls that saw the heading checks (rudder reversals) so far, s.
  const std::vector<double>& check_times_s() const { return check_times_s_; }
  Side current_side() const { return side_; }
  double switch_time_s() const override { return switch_time_s_; }

 private:
  Options options_;
  bool executed_ = false;
  Side side_;
  HeadingChange heading_;
  std::vector<double> check_times_s_;
  // The previous call (time, heading change), for the interpolated time of a check.
  double previous_t_s_ = 0.0, previous_change_rad_ = 0.0;
  double switch_time_s_ = std::numeric_limits<double>::quiet_NaN();
};

// PullOut: the pull-out test (Bech): steady turn on a given rudder, then rudder to zero; the
// yaw rate left after the decay tells whether the ship is straight-line stable. The rudder
// goes to zero at pullout_time_s if given, otherwise once the yaw rate has stayed within
// steady_tolerance (relative) of its current value for steady_window_s.
class PullOut : public RudderOrder {
 public:
  struct Options {
    Side side = Side::kStarboard;
    double rudder_angle_rad = DegToRad(20.0);  // magnitude
    double t_execute_s = 0.0;
    double approach_rudder_rad = 0.0;
    std::optional<double> pullout_time_s;  // absolute time; empty = when steady
    double steady_window_s = 60.0;
    double steady_tolerance = 0.01;  // relative change of r over the window
    double observe_after_pullout_s = 300.0;  // done() this long after the pull-out
    bool IsValid(double rudder_limit_rad, std::string* error) const;
  };
  static std::unique_ptr<PullOut> Create(const Options& options, double rudder_limit_rad,
                                         std::string* error);
  explicit PullOut(const Options& options) : options_(options) {}

  double Command(double t_s, double psi_rad, double r_rad_s) override;
  bool done() const override { return done_; }
  std::string status() const override;
  std::unique_ptr<RudderOrder> Clone() const override {
    return std::make_unique<PullOut>(*this);
  }
  void Restore(const RudderOrder& copy) override {
    *this = static_cast<const PullOut&>(copy);
  }

  // When the rudder went to zero, s; empty before.
  std::optional<double> pullout_time_s() const { return pulled_at_s_; }
  // Yaw rate at the pull-out, rad/s.
  double yaw_rate_at_pullout() const { return r_at_pullout_; }

 private:
  bool Steady(double t_s, double r_rad_s);

  Options options_;
  bool executed_ = false;
  bool done_ = false;
  std::optional<double> pulled_at_s_;
  double r_at_pullout_ = 0.0;
  double last_r_ = 0.0;
  std::deque<std::pair<double, double>> r_history_;  // (t, r) inside the steady window
};

// Tack: the yacht's tack of Hochkirch & Brandt (4.3: "the rudder is linked to a maximum angle until
// a certain course angle on the other tack is reached"), then the autopilot holds the new course.
// Before t_execute_s the autopilot holds approach_course_rad if given (a yacht sails on autopilot),
// otherwise the rudder is at approach_rudder_rad.
class Tack : public RudderOrder {
 public:
  struct Options {
    double target_course_rad = 0.0;
    // The way the bow swings: kPort = heading increasing. A tack goes through the wind, so the
    // direction is the study's, not the shorter way round.
    Side turn_to = Side::kPort;
    double rudder_angle_rad = DegToRad(30.0);  // magnitude held during the turn
    // The autopilot takes over this far short of the target course (0: on reaching it), so that
    // its derivative term can check the swing of a boat turning fast: Hochkirch & Brandt's
    // "certain course angle on the other tack" need not be the course then held.
    double handover_before_rad = 0.0;
    double t_execute_s = 0.0;
    std::optional<double> approach_course_rad;
    double approach_rudder_rad = 0.0;
    // Gains, limit and yaw_response_sign of the autopilot; its course is set to the approach
    // course and then to target_course_rad. yaw_response_sign also sets which rudder turns the
    // bow to turn_to.
    Autopilot::Options autopilot;
    bool IsValid(double rudder_limit_rad, std::string* error) const;
  };
  enum class Phase { kApproach, kTurning, kHolding };

  static std::unique_ptr<Tack> Create(const Options& options, double rudder_limit_rad,
                                      std::string* error);
  Tack(const Options& options, double rudder_limit_rad);

  double Command(double t_s, double psi_rad, double r_rad_s) override;
  bool done() const override { return phase_ == Phase::kHolding; }
  std::string status() const override;
  std::unique_ptr<RudderOrder> Clone() const override {
    return std::make_unique<Tack>(*this);
  }
  void Restore(const RudderOrder& copy) override {
    *this = static_cast<const Tack&>(copy);
  }

  Phase phase() const { return phase_; }
  // Time the heading reached the target course and the autopilot took over, s.
  std::optional<double> handover_time_s() const { return handover_s_; }

 private:
  Options options_;
  Phase phase_ = Phase::kApproach;
  Autopilot approach_pilot_;
  Autopilot pilot_;
  HeadingChange heading_;
  double required_change_rad_ = 0.0;  // signed, from the execute heading to the target
  double last_order_ = 0.0;
  std::optional<double> handover_s_;
};

}  // namespace vsl::rt::manoeuvre
