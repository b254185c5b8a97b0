#include "runtime/hydrostatics/lewis.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vsl::hydro {

namespace {

constexpr double kPi = std::numbers::pi;

// |r| this close to 1 is a plate: the map's a3 is 0 for any sigma there, and sigma's formula
// divides by 1 - r^2.
constexpr double kPlateLimit = 1e-9;

}  // namespace

double LewisAreaCoefficient(double a3, double r) {
  const double p = (1 + a3) * (1 + a3);
  return kPi / 4 * (1 - p * r * r - 3 * a3 * a3) / (p * (1 - r * r));
}

LewisForm LewisFromSection(double half_beam_m, double draught_m, double area_m2) {
  LewisForm f;
  const double b = std::max(half_beam_m, 0.0), t = std::max(draught_m, 0.0);
  if (b + t <= 0) return f;
  // (H0 - 1)/(H0 + 1) with H0 = b/T, written so that it stays finite when T = 0.
  const double r = (b - t) / (b + t);
  if (std::abs(r) >= 1 - kPlateLimit) {
    f.a1 = r > 0 ? 1.0 : -1.0;
    f.a3 = 0.0;
  } else {
    // The valid a3 along a1 = (1 + a3) r, and sigma at its ends (lewis.h): clamp sigma first,
    // since beyond sigma_max the inversion's square root has no real value.
    const double a3_max = (1 - std::abs(r)) / (3 + std::abs(r));
    const double sigma_min = LewisAreaCoefficient(a3_max, r);
    const double sigma_max = LewisAreaCoefficient(-1.0 / 3.0, r);
    double sigma = area_m2 / (2 * b * t);  // A / (B T)
    if (sigma < sigma_min || sigma > sigma_max) f.clamped = true;
    sigma = std::clamp(sigma, sigma_min, sigma_max);
    // Journee & Massie's inversion: a quadratic in a3 for the given H0 and sigma.
    const double k = 4 * sigma / kPi;
    const double c1 = (3 + k) + (1 - k) * r * r;
    f.a3 = std::clamp((-c1 + 3 + std::sqrt(std::max(0.0, 9 - 2 * c1))) / c1, -1.0 / 3.0, a3_max);
    f.a1 = (1 + f.a3) * r;
  }
  // M from the larger of beam and draught: near the plate limits the other's factor vanishes.
  f.scale_m = t >= b ? t / (1 - f.a1 + f.a3) : b / (1 + f.a1 + f.a3);
  return f;
}

SectionAddedMass LewisAddedMass(const LewisForm& f, double rho) {
  const double a1 = f.a1, a3 = f.a3, m = f.scale_m;
  const double m2 = m * m, a = a1 * (1 + a3);
  SectionAddedMass s;
  s.a22_kg_m = rho * kPi / 2 * m2 * ((1 - a1) * (1 - a1) + 3 * a3 * a3);
  s.a33_kg_m = rho * kPi / 2 * m2 * ((1 + a1) * (1 + a1) + 3 * a3 * a3);
  s.a24_kg = -rho * m2 * m * ((1 - a1) * (8 * a / 3 + 32 * a3 / 15) + 1.6 * a * a3 - 32.0 / 7.0 * a3 * a3);
  s.a44_kg_m = rho * kPi * m2 * m2 * (a * a + 2 * a3 * a3);
  return s;
}

}  // namespace vsl::hydro
