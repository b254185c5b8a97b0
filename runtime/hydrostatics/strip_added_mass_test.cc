// Strip added mass of the Wigley hull (B/L = 0.1, T/L = 0.0625, parabolic sections) against
// the values of the same strip integrals by 40-point Gauss-Legendre quadrature of the exact
// sections (Lewis forms with sigma = 2/3, H0(x) = 0.8 (1 - (2x/L)^2)); the convergence with the
// number of stations; the transfer to another reference point; and Lamb's k1.
#include <catch2/catch.hpp>

#include <cmath>

#include "runtime/hydrostatics/hull_generators.h"
#include "runtime/hydrostatics/strip_added_mass.h"

namespace vsl::hydro {
namespace {

constexpr double kL = 100.0, kT = 6.25;

Hull Wigley(int stations, int points, double reference_draft_m = kT) {
  WigleyOptions w;
  w.stations = stations;
  w.points = points;
  HullOptions options;
  options.reference_draft_m = reference_draft_m;  // x_ref: midship, midway between the ends
  Result<Hull> hull = Hull::Create(*WigleyOffsets(w), options);
  REQUIRE(hull.ok());
  return *hull;
}

StripAddedMass PerRho(const Hull& hull, double dz_m = 0.0, double trim_rad = 0.0) {
  StripAddedMassOptions options;
  options.water_density_kg_m3 = 1.0;
  Result<StripAddedMass> m = ComputeStripAddedMass(hull, dz_m, trim_rad, options);
  REQUIRE(m.ok());
  return *m;
}

// The check values per rho at L = 1.
constexpr double kM22 = 5.6223e-3, kM66 = 4.8129e-4, kM24 = 9.0129e-5, kM44 = 1.5922e-6, kM33 = 1.8004e-3;

TEST_CASE("Strip added mass: the Wigley hull's m22, m66, m24, m44, m33 within 2e-4") {
  const StripAddedMass m = PerRho(Wigley(161, 161));
  const double l3 = kL * kL * kL, l4 = l3 * kL, l5 = l4 * kL;
  CHECK(m.m22_kg / l3 == Approx(kM22).epsilon(2e-4));
  CHECK(m.m66_kg_m2 / l5 == Approx(kM66).epsilon(2e-4));
  CHECK(m.m24_kg_m / l4 == Approx(kM24).epsilon(2e-4));
  CHECK(m.m44_kg_m2 / l5 == Approx(kM44).epsilon(2e-4));
  CHECK(m.m33_kg / l3 == Approx(kM33).epsilon(2e-4));
  // Fore-aft symmetry: no yaw or pitch coupling.
  CHECK(std::abs(m.m26_kg_m) < 1e-12 * m.m22_kg * kL);
  CHECK(std::abs(m.m46_kg_m2) < 1e-12 * std::abs(m.m24_kg_m) * kL);
  CHECK(std::abs(m.m35_kg_m) < 1e-12 * m.m33_kg * kL);
  CHECK(m.m55_kg_m2 > 0);
  CHECK(m.clamped_stations == 0);
  CHECK(m.wet_stations == 161);  // the needle ends are plates of the full draught
}

TEST_CASE("Strip added mass: the trapezoidal rule converges as h^2 with the number of stations") {
  // The sections' polygons (161 points) leave a sigma error of about 1e-5; the stations' error
  // h^2 dominates it up to 81 stations.
  double previous = 0.0;
  for (int stations : {11, 21, 41, 81}) {
    const double m22 = PerRho(Wigley(stations, 161)).m22_kg / (kL * kL * kL);
    const double error = std::abs(m22 / kM22 - 1);
    INFO("stations " << stations << " m22 " << m22 << " relative error " << error);
    if (previous > 0) CHECK(error < 0.35 * previous);
    previous = error;
  }
  CHECK(previous < 1e-3);
}

TEST_CASE("Strip added mass: the transfer to a reference point below the waterline") {
  // The same waterline with the reference point 1 m lower: d_G = 1 m, so m24 - m22 d_G and
  // m44 - 2 d_G m24 + d_G^2 m22; the yaw terms about the same x stay.
  const StripAddedMass at_waterline = PerRho(Wigley(41, 61));
  const StripAddedMass below = PerRho(Wigley(41, 61, kT - 1.0), 1.0);
  CHECK(below.m22_kg == Approx(at_waterline.m22_kg));
  CHECK(below.m66_kg_m2 == Approx(at_waterline.m66_kg_m2));
  CHECK(below.m24_kg_m == Approx(at_waterline.m24_kg_m - at_waterline.m22_kg));
  CHECK(below.m44_kg_m2 == Approx(at_waterline.m44_kg_m2 - 2 * at_waterline.m24_kg_m + at_waterline.m22_kg));
  CHECK(below.m11_kg == Approx(at_waterline.m11_kg));
}

TEST_CASE("Strip added mass: sinkage, trim and a dry hull") {
  const Hull hull = Wigley(41, 61);
  const StripAddedMass rest = PerRho(hull);
  // Raised 1 m: shallower sections, less added mass.
  CHECK(PerRho(hull, -1.0).m22_kg < rest.m22_kg);
  CHECK(PerRho(hull, 1.0).m22_kg > rest.m22_kg);
  // Trim by the head puts the added mass forward: m26 > 0, and the mirror trim mirrors it.
  const StripAddedMass bow_down = PerRho(hull, 0.0, 0.02), stern_down = PerRho(hull, 0.0, -0.02);
  CHECK(bow_down.m26_kg_m > 0);
  CHECK(bow_down.m35_kg_m < 0);
  CHECK(stern_down.m26_kg_m == Approx(-bow_down.m26_kg_m));
  CHECK(stern_down.m22_kg == Approx(bow_down.m22_kg));
  // Out of the water: nothing, and no NaN.
  const StripAddedMass dry = PerRho(hull, -kT - 1.0);
  CHECK(dry.wet_stations == 0);
  CHECK(dry.m22_kg == 0.0);
  CHECK(dry.m11_kg == 0.0);
  CHECK(dry.m44_kg_m2 == 0.0);
  CHECK_FALSE(ComputeStripAddedMass(hull, 0.0, 2.0).ok());
}

TEST_CASE("Strip added mass: Lamb's k1 as tabulated, and m11 of the double body's spheroid") {
  CHECK(LambK1(1.5) == Approx(0.3037).margin(1e-4));
  CHECK(LambK1(2.0) == Approx(0.2100).margin(1e-4));
  CHECK(LambK1(5.0) == Approx(0.0591).margin(1e-4));
  CHECK(LambK1(10.0) == Approx(0.0207).margin(1e-4));
  CHECK(LambK1(0.5) == Approx(0.4941).margin(1e-4));  // held at L/D 1.01
  const StripAddedMass m = PerRho(Wigley(41, 61));
  // Wigley: V = (4/9) L B T; the spheroid of length L and volume 2V.
  const double volume = 4.0 / 9.0 * kL * 10.0 * kT;
  const double diameter = std::sqrt(12 * volume / (M_PI * kL));
  CHECK(m.spheroid_length_m == Approx(kL));
  CHECK(m.m11_kg == Approx(LambK1(kL / diameter) * volume).epsilon(2e-3));
}

}  // namespace
}  // namespace vsl::hydro
