#include "runtime/hydrostatics/particulars_hull.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace vsl::hydro {

namespace {

double PrismaticOf(double m) { return 1 - 2 / (m + 1) + 1 / (2 * m + 1); }

}  // namespace

bool CanoeBodyParticulars::IsValid(std::string* error) const {
  for (auto [v, name] : {std::pair{lwl_m, "lwl_m"}, {bwl_m, "bwl_m"}, {tc_m, "tc_m"}})
    if (!(v > 0) || !std::isfinite(v)) {
      *error = fmt::format("{} is {:g}; it must be a positive length in metres.", name, v);
      return false;
    }
  for (auto [v, name] : {std::pair{cp, "cp"}, {cm, "cm"}})
    if (!(v > 0.01 && v < 0.99)) {
      *error = fmt::format("{} is {:g}; a form coefficient lies between 0.01 and 0.99.", name, v);
      return false;
    }
  if (!(freeboard_m > 0) || !std::isfinite(freeboard_m)) {
    *error = fmt::format("freeboard_m is {:g}; the sides need a positive height above the waterline.", freeboard_m);
    return false;
  }
  if (stations < 3 || points < 3) {
    *error = fmt::format("{} stations of {} points; at least 3 of each.", stations, points);
    return false;
  }
  return true;
}

double ParticularsLengthExponent(double cp) {
  // C_P(m) rises monotonically from 0 (m -> 0) to 1 (m -> infinity).
  double lo = 1e-3, hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (PrismaticOf(mid) < cp ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

Result<Offsets> ParticularsOffsets(const CanoeBodyParticulars& p) {
  std::string error;
  if (!p.IsValid(&error)) return Status::Error("canoe body from particulars: " + error);
  const double m = ParticularsLengthExponent(p.cp), k = p.cm / (1 - p.cm);
  // Depths as fractions of the section's draught: even steps in depth and in half-breadth
  // (d/t = u^(1/k)), so that both the flat side and a tight bilge are resolved.
  std::vector<double> depth;
  const int n = p.points - 1;
  for (int j = 0; j <= n; ++j) {
    depth.push_back(static_cast<double>(j) / n);
    depth.push_back(std::pow(static_cast<double>(j) / n, 1 / k));
  }
  std::sort(depth.begin(), depth.end(), std::greater<double>());  // keel first
  depth.erase(std::unique(depth.begin(), depth.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
              depth.end());
  Offsets off;
  off.source = fmt::format("<canoe body {}x{}>", p.stations, p.points);
  off.name = fmt::format("canoe body from particulars LWL {:g} m, BWL {:g} m, Tc {:g} m, Cp {:g}, Cm {:g}", p.lwl_m,
                         p.bwl_m, p.tc_m, p.cp, p.cm);
  off.origin = "mid-LWL";
  for (int i = 0; i < p.stations; ++i) {
    const double xi = -1.0 + 2.0 * i / (p.stations - 1);
    const double f = std::max(0.0, 1 - std::pow(std::abs(xi), m));
    Station s;
    s.x_m = 0.5 * p.lwl_m * xi;
    const double b = 0.5 * p.bwl_m * f, t = p.tc_m * f;
    if (t > 1e-9 * p.tc_m) {
      for (double d : depth) s.points.push_back({b * (1 - std::pow(d, k)), p.tc_m - t * d});
    } else {
      s.points.push_back({0.0, p.tc_m});  // the needle end, at the waterline
    }
    s.points.push_back({b, p.tc_m + p.freeboard_m});
    off.stations.push_back(std::move(s));
  }
  if (Status v = ValidateOffsets(off); !v.ok()) return v;
  return off;
}

}  // namespace vsl::hydro
