// Internal to runtime/core: a fixed-step explicit Runge-Kutta stepper over one of the Butcher
// tables of butcher_tables.h (Hairer, Norsett & Wanner, Solving ODEs I, section II.1):
//   k_i = f(t + c_i h, y + h sum_{j<i} a_ij k_j),   y <- y + h sum_i b_i k_i.
//
// Why not ARKODE for this: at a fixed step nothing of ARKODE's machinery (error control,
// step adaptation, dense output) is used, yet its bookkeeping costs about 550 ns a step on the
// 12 states of the equations of motion (measured with a trivial right-hand side) - three times
// a whole step of a hand-written manoeuvring model with RK4. This loop costs a few dozen
// nanoseconds. ARKODE runs every adaptive simulation, and fixed steps on request
// (SimulationOptions::fixed_step_engine); the tests check that both give the same answer.
// A planar manoeuvre (MotionEquations::planar) is stepped in its six moving states only.
#pragma once

#include <memory>
#include <string>

#include "runtime/core/stepper.h"

namespace vsl::rt::internal {

// Null, with the reason in *error, if the table cannot be built. The equations must outlive
// the stepper.
std::unique_ptr<Stepper> MakeRungeKuttaStepper(MotionEquations& equations,
                                               const SimulationOptions& options, double t0,
                                               const double* y0, std::string* error);

}  // namespace vsl::rt::internal
