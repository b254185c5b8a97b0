// The canoe body generated from particulars (particulars_hull.h) has them: LWL, BWL, Tc, C_P and
// C_M by the hydrostatics engine at its design waterline, for the YD-41's and DYNA10's numbers.
#include <catch2/catch.hpp>

#include "runtime/hydrostatics/hydrostatics.h"
#include "runtime/hydrostatics/particulars_hull.h"
#include "runtime/hydrostatics/strip_added_mass.h"

namespace vsl::hydro {
namespace {

TEST_CASE("Particulars hull: the generated canoe body has its particulars") {
  CHECK(ParticularsLengthExponent(1 - 2.0 / 3.0 + 1.0 / 5.0) == Approx(2.0));
  struct Case {
    const char* name;
    double lwl, bwl, tc, cp, cm;
  };
  for (const Case& c : {Case{"YD-41", 11.90, 3.18, 0.40, 0.4837, 0.8263}, Case{"DYNA10", 8.60, 2.75, 0.42, 0.5371, 0.7365}}) {
    INFO(c.name);
    CanoeBodyParticulars p;
    p.lwl_m = c.lwl;
    p.bwl_m = c.bwl;
    p.tc_m = c.tc;
    p.cp = c.cp;
    p.cm = c.cm;
    Result<Offsets> offsets = ParticularsOffsets(p);
    REQUIRE(offsets.ok());
    HullOptions options;
    options.reference_x_m = 0.0;
    options.reference_draft_m = c.tc;
    Result<Hull> hull = Hull::Create(*offsets, options);
    REQUIRE(hull.ok());
    Result<Hydrostatics> h = ComputeHydrostatics(*hull, FloatingState{});
    REQUIRE(h.ok());
    CHECK(h->lwl_m == Approx(c.lwl).epsilon(1e-3));
    CHECK(h->bwl_m == Approx(c.bwl).epsilon(1e-9));
    CHECK(h->canoe_draft_m == Approx(c.tc).epsilon(1e-9));
    CHECK(h->cm == Approx(c.cm).epsilon(2e-3));
    CHECK(h->cp == Approx(c.cp).epsilon(3e-3));
    CHECK(h->volume_m3 == Approx(c.cp * c.cm * c.lwl * c.bwl * c.tc).epsilon(3e-3));
    CHECK(std::abs(h->lcb_m) < 1e-9 * c.lwl);
  }
  CanoeBodyParticulars bad;
  bad.cp = 1.2;
  CHECK_FALSE(ParticularsOffsets(bad).ok());
}

TEST_CASE("Particulars hull: the YD-41's strip-theory added masses that models/yd41.vsl types in") {
  // YD-41 (LWL 11.90, BWL 3.18, Tc 0.40 m, C_P 0.4837, C_M 0.8263), 41 stations, rho 1025 kg/m^3,
  // upright at its design waterline, about mid-LWL on it. Symmetric: no m26, m35, m46.
  CanoeBodyParticulars p;
  p.lwl_m = 11.90;
  p.bwl_m = 3.18;
  p.tc_m = 0.40;
  p.cp = 0.4837;
  p.cm = 0.8263;
  HullOptions options;
  options.reference_x_m = 0.0;
  options.reference_draft_m = p.tc_m;
  Result<Hull> hull = Hull::Create(*ParticularsOffsets(p), options);
  REQUIRE(hull.ok());
  Result<StripAddedMass> m = ComputeStripAddedMass(*hull, 0.0, 0.0);
  REQUIRE(m.ok());
  CHECK(m->m11_kg == Approx(163.75).epsilon(1e-4));
  CHECK(m->m22_kg == Approx(1618.89).epsilon(1e-4));
  CHECK(m->m33_kg == Approx(23939.0).epsilon(1e-4));
  CHECK(m->m44_kg_m2 == Approx(4729.75).epsilon(1e-4));
  CHECK(m->m55_kg_m2 == Approx(111018).epsilon(1e-4));
  CHECK(m->m66_kg_m2 == Approx(7507.6).epsilon(1e-4));
  CHECK(m->m24_kg_m == Approx(-3081.20).epsilon(1e-4));
  CHECK(m->clamped_stations == 0);
}

}  // namespace
}  // namespace vsl::hydro
