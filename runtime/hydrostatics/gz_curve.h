// GZ curve (statical stability curve): the righting arm against heel at constant displacement,
// free to sink and trim, from FindFloatingPosition at each heel (warm-started from the
// previous one). The angle of maximum GZ, the angle of vanishing stability and the angle of
// deck-edge immersion are refined by solving again between samples (golden-section search,
// false position, bisection), not read off the sampled curve.
#pragma once

#include <string>
#include <vector>

#include "runtime/hydrostatics/floating.h"
#include "runtime/hydrostatics/hull.h"
#include "runtime/hydrostatics/status.h"
#include "runtime/hydrostatics/table.h"

namespace vsl::hydro {

struct GzCurveOptions {
  FloatingOptions floating;
  std::vector<double> heels_deg;  // increasing; empty means 0, 5, ..., 180
  bool refine = true;             // refine the characteristic angles by extra solutions
  double angle_tolerance_deg = 1e-3;

  bool IsValid(std::string* error) const;
};

struct GzPoint {
  double heel_deg = 0.0;
  double gz_m = 0.0;
  double kn_m = 0.0;  // cross-curve lever from the baseline: GZ + KG sin(heel)
  Equilibrium equilibrium;
};

struct GzCurve {
  std::vector<GzPoint> points;
  double gm_t_m = 0.0;  // upright metacentric height, KM_T - KG at the first point's equilibrium
  double max_gz_m = 0.0;
  double angle_of_max_gz_deg = 0.0;
  // Where GZ falls back through zero after its maximum; absent if it stays positive.
  bool has_vanishing_angle = false;
  double angle_of_vanishing_stability_deg = 0.0;
  // First heel where a sheer point goes under water; absent if never in the range.
  bool has_deck_immersion = false;
  double deck_immersion_angle_deg = 0.0;

  // heel_deg, gz_m, kn_m, draft_m, dz_m, trim_deg, displacement_t, volume_m3, lcb_m, tcb_m,
  // kb_m, awp_m2, bmt_m, deck_immersed.
  Table ToTable() const;
};

Result<GzCurve> ComputeGzCurve(const Hull& hull, const MassProperties& mass,
                               const GzCurveOptions& options = {});

// GZ against heel with the GM tangent and the characteristic angles marked, as an SVG
// document; fails only when the curve has no finite point.
Result<std::string> GzCurveSvg(const GzCurve& curve, const std::string& title = "Righting arm GZ");

}  // namespace vsl::hydro
