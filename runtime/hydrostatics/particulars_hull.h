// A canoe body generated from its particulars (LWL, BWL, Tc, C_P, C_M), for a yacht whose lines
// are not at hand: the same strip theory (strip_added_mass.h) then gives it an added-mass matrix
// of the right proportions. The body is the simplest one that meets the five numbers exactly:
//
//   waterline half-beam b(x) = (BWL/2) f(xi), draught t(x) = Tc f(xi), f = 1 - |xi|^m, xi = 2x/LWL;
//   every section y(d) = b (1 - (d/t)^k) for depth d below the waterline, 0 <= d <= t, wall-sided
//   above it up to the sheer (a freeboard);
//
// so each section's area coefficient is k/(k + 1) = C_M (k = C_M/(1 - C_M)), the sectional-area
// curve is A_X f^2, and C_P = int_0^1 (1 - xi^m)^2 dxi = 1 - 2/(m + 1) + 1/(2m + 1) fixes m
// (solved by bisection). The volume follows: V = C_P C_M LWL BWL Tc. The body is symmetric fore
// and aft (LCB and LCF at mid-LWL), its ends needles at the waterline: a yacht's real LCB a few
// per cent aft and its overhangs are not modelled, so the sway-yaw couplings of the real hull are
// not reproduced. x origin: mid-LWL; z up from the baseline (the keel at midship), so the design
// waterline is z = Tc.
#pragma once

#include <string>

#include "runtime/hydrostatics/offsets.h"
#include "runtime/hydrostatics/status.h"

namespace vsl::hydro {

struct CanoeBodyParticulars {
  double lwl_m = 10.0;
  double bwl_m = 3.0;
  double tc_m = 0.5;
  double cp = 0.54;  // prismatic coefficient, 0 < C_P < 1
  double cm = 0.72;  // midship-section coefficient, 0 < C_M < 1
  double freeboard_m = 1.0;
  int stations = 41;
  int points = 61;  // per station from the keel to the waterline (the sheer point comes on top)

  bool IsValid(std::string* error) const;
};

// The exponent m of f = 1 - |xi|^m for a prismatic coefficient cp.
double ParticularsLengthExponent(double cp);

Result<Offsets> ParticularsOffsets(const CanoeBodyParticulars& particulars);

}  // namespace vsl::hydro
