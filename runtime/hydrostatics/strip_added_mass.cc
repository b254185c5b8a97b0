#include "runtime/hydrostatics/strip_added_mass.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "runtime/hydrostatics/hydrostatics.h"
#include "runtime/hydrostatics/lewis.h"
#include "runtime/hydrostatics/section.h"

namespace vsl::hydro {

namespace {

// Below this a chord or an area is rounding, not water (the hydrostatics engine's scale).
constexpr double kTiny_m = 1e-12;

// The sectional integrands at one station, already moved to the reference point.
struct Strip {
  double a22 = 0, a33 = 0, a24 = 0, a44 = 0;
};

double WidestHalfBreadth(const Section& s) {
  double b = 0;
  for (int i = 0; i < s.num_vertices(); ++i) b = std::max(b, std::abs(s.y(i)));
  return b;
}

}  // namespace

bool StripAddedMassOptions::IsValid(std::string* error) const {
  if (!(water_density_kg_m3 > 0) || !std::isfinite(water_density_kg_m3)) {
    *error = "the water density must be a positive number of kg/m^3";
    return false;
  }
  return true;
}

double LambK1(double l_over_d) {
  const double ld = std::max(l_over_d, 1.01);
  const double e = std::sqrt(1 - 1 / (ld * ld));
  const double alpha0 = 2 * (1 - e * e) / (e * e * e) * (0.5 * std::log((1 + e) / (1 - e)) - e);
  return alpha0 / (2 - alpha0);
}

void EvaluateStripAddedMass(const Hull& hull, double dz_m, double trim_rad, const StripAddedMassOptions& options,
                            StripAddedMass* out) {
  *out = StripAddedMass{};
  const double rho = options.water_density_kg_m3;
  const Eigen::Vector3d o = hull.reference_point();
  const double cos_t = std::cos(trim_rad), sin_t = std::sin(trim_rad);
  SectionCut cut;
  // Trapezoidal rule: each station's weight is half the spacing to each neighbour.
  const std::vector<double>& xs = hull.station_x();
  const int n = hull.num_stations();
  for (int i = 0; i < n; ++i) {
    const double w = 0.5 * ((i + 1 < n ? xs[i + 1] : xs[i]) - (i > 0 ? xs[i - 1] : xs[i]));
    const Section& section = hull.section(i);
    const double x = xs[i] - o.x();
    // Upright, the waterline's trace in the station's plane is level at the height
    // z_wl = T_ref + d_G (pose.h: n = (-sin theta, 0, cos theta), d = n . o + dz), and d_G
    // is how far the reference point lies below it.
    const double d_g = (dz_m + sin_t * x) / cos_t;
    section.Cut(0.0, 1.0, o.z() + d_g, &cut);
    // Wet when any point is below the waterline: a needle (no beam, no area) is still a plate.
    if (cut.depth_m <= kTiny_m) continue;
    ++out->wet_stations;
    const double half_beam = cut.p1 > kTiny_m ? 0.5 * (cut.s_max - cut.s_min) : WidestHalfBreadth(section);
    const LewisForm form = LewisFromSection(half_beam, cut.depth_m, cut.area_m2);
    if (form.clamped) ++out->clamped_stations;
    const SectionAddedMass o_values = LewisAddedMass(form, rho);
    Strip s;
    s.a22 = o_values.a22_kg_m;
    s.a33 = o_values.a33_kg_m;
    s.a24 = o_values.a24_kg - d_g * o_values.a22_kg_m;
    s.a44 = o_values.a44_kg_m - 2 * d_g * o_values.a24_kg + d_g * d_g * o_values.a22_kg_m;
    out->m22_kg += w * s.a22;
    out->m26_kg_m += w * x * s.a22;
    out->m66_kg_m2 += w * x * x * s.a22;
    out->m24_kg_m += w * s.a24;
    out->m46_kg_m2 += w * x * s.a24;
    out->m44_kg_m2 += w * s.a44;
    out->m33_kg += w * s.a33;
    out->m35_kg_m -= w * x * s.a33;
    out->m55_kg_m2 += w * x * x * s.a33;
  }
  // Surge from the double body's spheroid: the engine's volume and waterline length at the
  // same state (geometry only, so rho = g = 1 there).
  HydrostaticsOptions geometry;
  geometry.water_density_kg_m3 = 1.0;
  geometry.gravity_m_s2 = 1.0;
  Hydrostatics h;
  EvaluateHydrostatics(hull, FloatingState{dz_m, 0.0, trim_rad}, geometry, &h);
  if (h.volume_m3 > 0 && h.lwl_m > 0) {
    const double diameter = std::sqrt(12 * h.volume_m3 / (std::numbers::pi * h.lwl_m));
    out->spheroid_length_m = h.lwl_m;
    out->k1 = LambK1(h.lwl_m / diameter);
    out->m11_kg = out->k1 * rho * h.volume_m3;
  }
}

Result<StripAddedMass> ComputeStripAddedMass(const Hull& hull, double dz_m, double trim_rad,
                                             const StripAddedMassOptions& options) {
  std::string error;
  if (!options.IsValid(&error)) return Status::Error(error);
  if (!std::isfinite(dz_m) || !std::isfinite(trim_rad) || std::abs(trim_rad) >= std::numbers::pi / 2)
    return Status::Error("the sinkage must be finite and the trim within (-90, 90) degrees");
  StripAddedMass out;
  EvaluateStripAddedMass(hull, dz_m, trim_rad, options, &out);
  return out;
}

}  // namespace vsl::hydro
