#include "study/approach.h"

#include "runtime/base/state.h"
#include "study/stationary_run.h"

namespace vsl::study {

bool SolveApproach(const InstationaryPlan& plan, const LoadedVessel& v, const Program& program, Diagnostics& d,
                   std::vector<double>* inputs, std::vector<double>* params, std::array<double, 12>* initial,
                   std::string* note, std::string* error, std::vector<TrimVariable>* trims) {
  const StudyDesc* ad = program.FindStudy(plan.approach);
  if (!ad || StudyMode(*ad) != "stationary") {
    *error = "approach '" + plan.approach + "' is not a stationary study of this file";
    return false;
  }
  StationaryPlan sp;
  if (!PlanStationary(*ad, v, {}, &sp, d)) {
    *error = "the approach study '" + plan.approach + "' is not valid";
    return false;
  }
  sp.sweeps.clear();
  if (trims) *trims = sp.trims;
  // The approach is solved at this study's speed and settings.
  for (const auto& s : plan.sets) sp.sets.push_back(s);
  const auto& names = base::StateInputNames();
  for (int k = 0; k < base::kPositionsAndVelocities; ++k)
    if (plan.initial[k] != 0) {
      bool free = false;
      for (const auto& fv : sp.free) free = free || fv.name == names[k];
      if (!free) sp.sets.emplace_back(names[k], plan.initial[k]);
    }
  const auto points = RunStationary(sp, v, RunOptions{1, false}).points;
  if (points.empty() || !points[0].converged) {
    *error = "the approach study '" + plan.approach + "' did not converge: " +
             (points.empty() ? "" : points[0].equilibrium.message + points[0].optimizer_message);
    return false;
  }
  *inputs = points[0].equilibrium.inputs;
  *params = points[0].equilibrium.params;
  const VesselFunctions& f = v.compiled->functions();
  for (int k = 0; k < base::kPositionsAndVelocities; ++k)
    if (int s = f.FindInput(names[k]); s >= 0 && (*initial)[k] == 0) (*initial)[k] = (*inputs)[s];
  *note = "approach '" + plan.approach + "' converged in " + std::to_string(points[0].equilibrium.iterations) +
          " iterations";
  return true;
}

}  // namespace vsl::study
