// Strip theory: the added-mass matrix of a hull from its offsets, each station's immersed
// section taken as a Lewis form (lewis.h) and the sectional values integrated along the hull
// (Journee & Massie 2001, the chapter on potential coefficients), about the hull's reference
// point o (HullOptions: the vessel's origin, on the design waterline). The surge added mass,
// which strip theory does not give, is that of the equivalent prolate spheroid (Lamb 1932,
// section 373), as Hochkirch & Brandt take it.
//
// Method. At sinkage dz and trim theta each station's section is clipped by the waterline's
// trace in its plane (section.h); its draught T (deepest point below that line), waterline beam
// B and immersed area A give the Lewis form and a22, a33, a24, a44 about the section's
// waterline centre O. Moved to the reference point, which lies d_G below O (negative: above),
//   a24,G = a24,O - d_G a22,     a44,G = a44,O - 2 d_G a24,O + d_G^2 a22,
// and with x the station's distance forward of o, the trapezoidal rule over the stations gives
//   m22 = int a22,  m26 = int x a22,  m66 = int x^2 a22,  m24 = int a24,G,  m46 = int x a24,G,
//   m44 = int a44,G,  m33 = int a33,  m35 = -int x a33,  m55 = int x^2 a33,
// each the (i, j) entry of the matrix A of the forces -A (udot, vdot, wdot, pdot, qdot, rdot)
// in the yacht's frame (x forward, y to port, z up; lewis.h gives the sign of a24; m35 < 0 for a
// hull fuller forward since a pitch rate q > 0, bow down, moves the bow down at -q x).
// Surge: m11 = k1 rho V, k1 Lamb's factor of the spheroid of length LWL and volume 2V (the hull
// and its image in the rigid lid, the double body), half of whose added mass is the hull's.
//
// Scope. Upright only: the strips are cut by a level waterline (heel 0), which the manoeuvring
// models of Hochkirch & Brandt's kind take for the whole manoeuvre; the matrix is in the hull's
// axes, which at a trim theta differ from the runtime's frame A by theta (a second-order change
// for the trims of a sailing yacht). No three-dimensional end correction: strip theory
// overestimates the sway added mass of a short, deep body. The frequency limits are lewis.h's
// (rigid lid for sway and the coupling, phi = 0 for heave and roll).
//
// Degenerate stations: a dry station contributes nothing; a station without beam (a needle
// stem) is the vertical plate of its depth; a fully submerged section (the waterline above its
// deck) takes its widest half-breadth as the beam; a section outside the Lewis range is clamped
// to it (lewis.h) and counted in clamped_stations.
#pragma once

#include "runtime/hydrostatics/hull.h"
#include "runtime/hydrostatics/status.h"

namespace vsl::hydro {

struct StripAddedMassOptions {
  double water_density_kg_m3 = 1025.0;

  bool IsValid(std::string* error) const;
};

// The entries of the 6x6 added-mass matrix that a symmetric, upright hull has (the rest are
// zero: m12, m13, m15, m16, m23, m25, m34, m36, m45, m56; m11 couples with nothing by
// choice). kg, kg m, kg m^2 about the reference point; symmetric, m_ij = m_ji.
struct StripAddedMass {
  double m11_kg = 0.0;
  double m22_kg = 0.0;
  double m33_kg = 0.0;
  double m44_kg_m2 = 0.0;
  double m55_kg_m2 = 0.0;
  double m66_kg_m2 = 0.0;
  double m24_kg_m = 0.0;
  double m26_kg_m = 0.0;
  double m35_kg_m = 0.0;
  double m46_kg_m2 = 0.0;
  int wet_stations = 0;
  int clamped_stations = 0;
  // The equivalent spheroid's length (the LWL) and its Lamb factor, for reports.
  double spheroid_length_m = 0.0;
  double k1 = 0.0;
};

// Lamb's axial factor k1 = alpha0 / (2 - alpha0) of a prolate spheroid of length/diameter
// l_over_d (Lamb 1932, section 373); l_over_d is held at least 1.01 (the formula is 0/0 at the
// sphere, where k1 = 1/2), as stdlib/ships/clarke.vsl does.
double LambK1(double l_over_d);

// The hot path: no checks. sinkage dz_m positive down (as FloatingState), trim_rad bow down.
void EvaluateStripAddedMass(const Hull& hull, double dz_m, double trim_rad, const StripAddedMassOptions& options,
                            StripAddedMass* out);

// Checked entry point: finite state, |trim| < 90 deg, valid options.
Result<StripAddedMass> ComputeStripAddedMass(const Hull& hull, double dz_m, double trim_rad,
                                             const StripAddedMassOptions& options = {});

}  // namespace vsl::hydro
