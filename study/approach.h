// The approach of a manoeuvre: the stationary study an instationary one names (`approach =
// straight;`), solved at the manoeuvre's speed and settings, so that the run starts in
// equilibrium (steady speed, the rudder that holds the course) as the measured manoeuvres of
// IMO MSC.137(76) do.
#pragma once

#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "study/study_plan.h"
#include "study/vessel_setup.h"

namespace vsl::study {

// Solves plan.approach and makes its equilibrium the start: `inputs` and `params` become the
// equilibrium's, and every state the study does not start itself (`initial`) takes the
// equilibrium's value in `initial`. False with the sentence in `*error`; `*note` says how it went.
// `trims`, when given, receives the approach study's trim variables (their bounds and `from`).
bool SolveApproach(const InstationaryPlan& plan, const LoadedVessel& v, const Program& program, Diagnostics& d,
                   std::vector<double>* inputs, std::vector<double>* params, std::array<double, 12>* initial,
                   std::string* note, std::string* error, std::vector<TrimVariable>* trims = nullptr);

}  // namespace vsl::study
