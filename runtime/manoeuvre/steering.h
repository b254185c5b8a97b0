// Steering: a rudder order law and the steering gear together, as the time integrator sees them.
//
// Three ways to drive it, after what the integrator can do:
//  - Update(t, psi, r, rudder): the integrator carries the rudder angle itself. It calls once
//    per accepted step, gets the order (clamped to the angle limit) and delta_dot, and either
//    integrates delta_dot as a state (servo with T > 0) or holds the order over the step and
//    asks Advance() for the rudder at its end (exact for a constant order).
//  - Sample(t, psi, r) / Held(t): the integrator reports its accepted steps; the order is
//    decided once per step and held (zero-order hold), the rudder follows it exactly. This is
//    what vsl simulate uses (runtime/core's sampled control).
//  - Evaluate(t, psi, r): the integrator has no rudder state and calls its control law at every
//    stage, possibly going back in time after a rejected step. The actual rudder is then the
//    servo's exact response to the piecewise-constant history of orders. A call at an earlier
//    time than the latest discards what came after it - those calls belonged to an attempt
//    the integrator threw away: their orders leave the history and the order law is rolled
//    back to its copy from before them. A repeated call at the same time replaces the previous
//    one. So the rudder at t and the order's decisions
//    depend only on calls at times up to t of the attempt that is being kept.
// This folder knows nothing of the integrator, so RudderLaw is a plain std::function.
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "runtime/manoeuvre/rudder.h"
#include "runtime/manoeuvre/rudder_order.h"

namespace vsl::rt::manoeuvre {

struct RudderResponse {
  double order_rad = 0.0;   // the order law's wish, clamped to the rudder's angle limit
  double rudder_rad = 0.0;  // the actual rudder angle at t
  double rate_rad_s = 0.0;  // delta_dot of the servo at that angle (Rudder::Rate)
};

using RudderLaw = std::function<RudderResponse(double t_s, double psi_rad, double r_rad_s,
                                               double rudder_rad)>;

class Steering {
 public:
  // Returns nullptr and explains in *error if the rudder options are invalid or there is no
  // order. The order's own options are checked by its Create().
  static std::unique_ptr<Steering> Create(std::unique_ptr<RudderOrder> order,
                                          const Rudder::Options& rudder, std::string* error);

  // The caller carries the rudder: rudder_rad is its current angle, returned as is.
  RudderResponse Update(double t_s, double psi_rad, double r_rad_s, double rudder_rad);

  // The rudder is carried here, from initial_rudder_rad at the first call's time.
  RudderResponse Evaluate(double t_s, double psi_rad, double r_rad_s);

  // Zero-order hold, for an integrator that reports its accepted steps (runtime/core's
  // sampled control): Sample() at the start and after every accepted step decides the order
  // once, from the state at the end of the step; Held(t) is the rudder at any time since the
  // previous sample - the servo's exact response to the orders held from each sample to the
  // next, from initial_rudder_rad at the first. Nothing in the order law changes between two
  // samples, so the stages and rejected steps of the integrator need no undoing, and a stage
  // costs one closed-form servo response.
  void Sample(double t_s, double psi_rad, double r_rad_s);
  double Held(double t_s) const {
    if (!hold_.valid) return rudder_.ClampOrder(initial_rudder_rad_);
    // Runge-Kutta stages share times (RK4's two midpoints): the last answer is kept until
    // the next Sample.
    if (t_s == held_t_s_) return held_rudder_rad_;
    const Hold& h = t_s >= hold_.t_s || !previous_.valid ? hold_ : previous_;
    held_t_s_ = t_s;
    held_rudder_rad_ = rudder_.Advance(h.rudder_rad, h.order_rad, t_s - h.t_s);
    return held_rudder_rad_;
  }
  void set_initial_rudder(double rudder_rad) { initial_rudder_rad_ = rudder_rad; }

  // The rudder angle after dt_s with the order of the last Update() held.
  double Advance(double rudder_rad, double dt_s) const {
    return rudder_.Advance(rudder_rad, last_order_rad_, dt_s);
  }

  // A callback for an integrator that carries the rudder (Update); it refers to this object,
  // which must outlive it.
  RudderLaw AsRudderLaw() {
    return [this](double t, double psi, double r, double delta) {
      return Update(t, psi, r, delta);
    };
  }

  // Puts `wrap(order)` in the order's place (a ManualHelm around the study's order); the
  // steering's other state is unchanged.
  void WrapOrder(const std::function<std::unique_ptr<RudderOrder>(std::unique_ptr<RudderOrder>)>& wrap) {
    order_ = wrap(std::move(order_));
  }
  // The rudder angle at the last Sample(), rad.
  double sampled_rudder_rad() const { return hold_.rudder_rad; }

  RudderOrder& order() { return *order_; }
  const RudderOrder& order() const { return *order_; }
  const Rudder& rudder() const { return rudder_; }
  double last_order_rad() const { return last_order_rad_; }

  Steering(std::unique_ptr<RudderOrder> order, const Rudder::Options& rudder)
      : order_(std::move(order)), rudder_(rudder) {}

 private:
  // last_order_rad_ from the order law at (t, psi, r), clamped to the angle limit.
  void DecideOrder(double t_s, double psi_rad, double r_rad_s);

  std::unique_ptr<RudderOrder> order_;
  Rudder rudder_;
  double last_order_rad_ = 0.0;

  // Evaluate(): from t_s on, the rudder follows `order` from `rudder_rad`; `before` is the order
  // law as it was before the call at t_s.
  struct Segment {
    double t_s;
    double rudder_rad;
    double order_rad;
    std::unique_ptr<RudderOrder> before;
  };
  std::vector<Segment> history_;
  // Sample() / Held(): the order decided at t_s, and the rudder angle then; and the one before.
  struct Hold {
    bool valid = false;
    double t_s = 0.0, rudder_rad = 0.0, order_rad = 0.0;
  };
  Hold hold_, previous_;
  mutable double held_t_s_ = std::numeric_limits<double>::quiet_NaN(), held_rudder_rad_ = 0.0;
  std::vector<std::unique_ptr<RudderOrder>> spare_;  // copies no longer in the history
  double initial_rudder_rad_ = 0.0;
};

}  // namespace vsl::rt::manoeuvre
