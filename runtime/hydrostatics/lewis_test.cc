// Lewis sections against their closed-form limits (semicircle, flat plate) and the tabulated
// forms: the map's coefficients and C22, C33, a24, a44 of Lewis (1929) and Journee & Massie
// (2001) with the coupling and roll terms derived from the same map, as tabulated with an
// independent two-dimensional panel method (formula and panel agree to 0.1 %).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "runtime/hydrostatics/lewis.h"

namespace vsl::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

TEST_CASE("Lewis: the semicircle is the circle of the map, C = 1 and no coupling") {
  const double radius = 2.0, rho = 1025.0;
  const LewisForm f = LewisFromSection(radius, radius, kPi * radius * radius / 2);
  CHECK(std::abs(f.a1) < 1e-12);
  CHECK(std::abs(f.a3) < 1e-12);
  CHECK(f.scale_m == Approx(radius));
  CHECK_FALSE(f.clamped);
  const SectionAddedMass s = LewisAddedMass(f, rho);
  CHECK(s.a22_kg_m == Approx(rho * kPi * radius * radius / 2));
  CHECK(s.a33_kg_m == Approx(rho * kPi * (2 * radius) * (2 * radius) / 8));
  CHECK(std::abs(s.a24_kg) < 1e-9);
  CHECK(std::abs(s.a44_kg_m) < 1e-9);
}

TEST_CASE("Lewis: the vertical plate, l24 = 4T/(3 pi) below the waterline and a44 = rho pi T^4 / 16") {
  const double t = 1.5, rho = 1.0;
  for (double half_beam : {0.0, 1e-7}) {
    INFO("half-beam " << half_beam);
    const LewisForm f = LewisFromSection(half_beam, t, 0.0);
    CHECK(f.a1 == Approx(-1.0).margin(1e-6));
    CHECK(std::abs(f.a3) < 1e-6);
    const SectionAddedMass s = LewisAddedMass(f, rho);
    CHECK(s.a22_kg_m == Approx(rho * kPi * t * t / 2).epsilon(1e-6));
    CHECK(s.a24_kg == Approx(2.0 / 3.0 * rho * t * t * t).epsilon(1e-6));
    CHECK(s.a24_kg / s.a22_kg_m == Approx(4 * t / (3 * kPi)).epsilon(1e-6));
    CHECK(s.a44_kg_m == Approx(rho * kPi * t * t * t * t / 16).epsilon(1e-6));
    CHECK(s.a33_kg_m == Approx(0.0).margin(1e-6));
  }
}

TEST_CASE("Lewis: a horizontal plate on the surface and an empty section are finite limits") {
  const LewisForm plate = LewisFromSection(1.0, 0.0, 0.0);
  CHECK(plate.a1 == Approx(1.0));
  const SectionAddedMass s = LewisAddedMass(plate, 1.0);
  CHECK(s.a22_kg_m == Approx(0.0).margin(1e-15));
  CHECK(s.a33_kg_m == Approx(kPi * 2 * 2 / 8));  // rho pi B^2 / 8
  const SectionAddedMass none = LewisAddedMass(LewisFromSection(0.0, 0.0, 0.0), 1.0);
  CHECK(none.a22_kg_m == 0.0);
  CHECK(none.a33_kg_m == 0.0);
  CHECK(none.a24_kg == 0.0);
  CHECK(none.a44_kg_m == 0.0);
}

TEST_CASE("Lewis: the tabulated forms, coefficients and added masses to 1e-4") {
  // H0, sigma; a1, a3; C22, C33; a24 / (rho T^3), a44 / (rho T^4) at T = 1 (formula columns).
  struct Row {
    double h0, sigma, a1, a3, c22, c33, a24, a44;
  };
  const Row rows[] = {
      {1.00, kPi / 4, 0.0, 0.0, 1.0000, 1.0000, 0.0, 0.0},
      {1.50, 0.80, 0.1982, -0.0089, 1.0230, 1.0152, -0.8057, 0.30806},
      {0.80, 0.70, -0.1171, 0.0538, 0.9165, 0.8983, 0.1639, 0.03513},
      {2.00, 0.95, 0.3019, -0.0942, 1.4091, 1.1802, -1.3040, 2.18604},
      {3.00, 0.60, 0.5446, 0.0891, 0.7798, 0.9028, -5.2956, 13.13382},
      {1.00, 1.00, 0.0, -0.1404, 1.4332, 1.4332, 0.6131, 0.22668},
      {0.30, 0.60, -0.5839, 0.0843, 0.9091, 0.7766, 0.5400, 0.16837},
      {0.50, 0.75, -0.3400, 0.0200, 0.9714, 0.9445, 0.4750, 0.11118},
  };
  for (const Row& row : rows) {
    INFO("H0 " << row.h0 << " sigma " << row.sigma);
    const double t = 1.0, b = row.h0 * t;
    const LewisForm f = LewisFromSection(b, t, row.sigma * 2 * b * t);
    CHECK_FALSE(f.clamped);
    CHECK(f.a1 == Approx(row.a1).margin(1e-4));
    CHECK(f.a3 == Approx(row.a3).margin(1e-4));
    const SectionAddedMass s = LewisAddedMass(f, 1.0);
    CHECK(s.a22_kg_m / (kPi * t * t / 2) == Approx(row.c22).margin(1e-4));
    CHECK(s.a33_kg_m / (kPi * (2 * b) * (2 * b) / 8) == Approx(row.c33).margin(1e-4));
    CHECK(s.a24_kg == Approx(row.a24).epsilon(1e-4).margin(1e-4));
    CHECK(s.a44_kg_m == Approx(row.a44).epsilon(1e-4).margin(1e-5));
    CHECK(LewisAreaCoefficient(f.a3, (b - t) / (b + t)) == Approx(row.sigma).epsilon(1e-9));
  }
}

TEST_CASE("Lewis: sections outside the Lewis range are clamped to its limits, beam and draught kept") {
  const double t = 1.0;
  for (double h0 : {0.3, 1.0, 2.5}) {
    INFO("H0 " << h0);
    const double b = h0 * t, r = (h0 - 1) / (h0 + 1);
    const double a3_max = (1 - std::abs(r)) / (3 + std::abs(r));
    // A hollow V (far too little area) and a section fuller than any Lewis form.
    const LewisForm thin = LewisFromSection(b, t, 0.05 * 2 * b * t);
    CHECK(thin.clamped);
    CHECK(thin.a3 == Approx(a3_max));
    const LewisForm full = LewisFromSection(b, t, 3.0 * 2 * b * t);
    CHECK(full.clamped);
    CHECK(full.a3 == Approx(-1.0 / 3.0).margin(1e-6));
    for (const LewisForm& f : {thin, full}) {
      // The clamped form keeps the section's beam and draught.
      CHECK(f.scale_m * (1 + f.a1 + f.a3) == Approx(b));
      CHECK(f.scale_m * (1 - f.a1 + f.a3) == Approx(t));
      const SectionAddedMass s = LewisAddedMass(f, 1.0);
      CHECK(std::isfinite(s.a22_kg_m));
      CHECK(s.a22_kg_m > 0);
      CHECK(std::isfinite(s.a44_kg_m));
    }
  }
  // Journee & Massie's limits at H0 = 1: 3 pi / 32 and 3 pi / 8.
  CHECK(LewisAreaCoefficient(1.0 / 3.0, 0.0) == Approx(3 * kPi / 32));
  CHECK(LewisAreaCoefficient(-1.0 / 3.0, 0.0) == Approx(3 * kPi / 8));
}

}  // namespace
}  // namespace vsl::hydro
