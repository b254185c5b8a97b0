// Internal to runtime/core: what Simulate asks of a time stepper. Two implement it:
//   ArkodeStepper      SUNDIALS ARKODE's ERKStep: every adaptive run, and fixed steps on request
//   RungeKuttaStepper  a plain fixed-step explicit Runge-Kutta loop over a Butcher table
// Both check the state after every step, so that a runaway is reported at the step where it
// happens.
#pragma once

#include <array>
#include <string>

#include "runtime/core/integrator.h"
#include "runtime/core/motion.h"

namespace vsl::rt::internal {

enum class StepStatus {
  kOk,        // reached tout
  kDiverged,  // a force, an acceleration or a state became unusable; the message says which
  kFailure,   // the stepper itself failed (too much work, allocation, ...)
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  // Advances y (12 states) from the current time to tout. On failure *t_reached is the last
  // time the stepper got to and *message a sentence for the user.
  virtual StepStatus AdvanceTo(double tout, double* y, double* t_reached,
                               std::string* message) = 0;
  // The right-hand side at the point the last AdvanceTo reached (t_reached and y), for the
  // sample taken there. The fixed-step loop keeps it as the first stage of its next step,
  // which is the same evaluation; it is not counted among the stepper's evaluations.
  virtual bool EvaluateAtSample(double t, const double* y, double* ydot,
                                std::string* message) = 0;
  // Internal steps, right-hand-side evaluations and rejected steps so far.
  virtual bool Statistics(long* steps, long* rhs_evaluations, long* error_test_failures,
                          std::string* error) const = 0;
};

// The bound of state k (in the order of StateInputNames) among the limits.
double StateLimit(const StateLimits& limits, int k);

// Empty if the state is acceptable, else a sentence naming time, variable and value.
std::string CheckState(double t, const double* y, const StateLimits& limits);

}  // namespace vsl::rt::internal
