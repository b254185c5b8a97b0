// RudderOrder: the interface of every rudder order law (fixed rudder, turning circle, zig-zag,
// pull-out, autopilot, tack) that the time integrator samples through Steering.
//
// An order is a sampled controller with state (a zig-zag remembers which side it is on, the
// autopilot its integral). Command() advances that state, so it expects nondecreasing times:
// once per accepted step with the result held over the step (Steering::Sample, which vsl
// simulate uses, or Steering::Update), or at every stage through Steering::Evaluate, which
// keeps copies (Clone) and rolls the order back when the integrator returns to an earlier
// time, so that a decision taken in a rejected step does not stand. Called directly at an earlier time than before, an order integrates nothing.
#pragma once

#include <limits>
#include <memory>
#include <string>

namespace vsl::rt::manoeuvre {

class RudderOrder {
 public:
  virtual ~RudderOrder() = default;

  // The rudder order in rad (positive = starboard rudder, sign_convention.h) at time t_s for
  // the measured heading psi_rad (continuous or wrapped; only its changes are used) and yaw
  // rate r_rad_s.
  virtual double Command(double t_s, double psi_rad, double r_rad_s) = 0;

  // True once the scripted part of the manoeuvre is complete (a zig-zag has made its heading
  // checks, a tack has handed over to the autopilot). The order keeps returning a sensible
  // rudder afterwards; how long to run on is the study's choice.
  virtual bool done() const = 0;

  // One line for a log: what the order is doing and why, e.g.
  // "zig-zag 20/20: 2 heading checks passed, rudder 20 deg to port".
  virtual std::string status() const = 0;

  // When the last Command() changed the order because a condition was met somewhere since the
  // call before (a heading check passed between two samples), the time it was met, estimated
  // by interpolation between the two calls; NaN otherwise. Steering::Sample dates the servo's
  // response from there, so that a reversal is not late by up to a step.
  virtual double switch_time_s() const { return std::numeric_limits<double>::quiet_NaN(); }

  // A copy with the same state, and the way back to it, for rolling back after a rejected step.
  // Restore() is given only copies made by this object's Clone().
  virtual std::unique_ptr<RudderOrder> Clone() const = 0;
  virtual void Restore(const RudderOrder& copy) = 0;
};

}  // namespace vsl::rt::manoeuvre
