// Internal to runtime/core: the Stepper on SUNDIALS ARKODE's explicit Runge-Kutta module
// ERKStep, with the Butcher tables of integrator.h. It runs every adaptive simulation, taking
// the samples from ARKODE's dense output, and fixed steps when SimulationOptions asks for it.
#pragma once

#include <memory>
#include <string>

#include "runtime/core/stepper.h"

namespace vsl::rt::internal {

// Null, with the failing call and SUNDIALS' reason in *error, if ARKODE cannot be set up.
// The equations must outlive the stepper; t_end is where an adaptive run stops.
std::unique_ptr<Stepper> MakeArkodeStepper(MotionEquations& equations,
                                           const SimulationOptions& options, double t0,
                                           const double* y0, double t_end, std::string* error);

}  // namespace vsl::rt::internal
