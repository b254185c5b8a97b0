// Lewis sections: a ship section's two-dimensional added masses from its half-beam, draught and
// area, by the conformal map of the unit circle onto the Lewis form (Lewis 1929), with the
// coefficients' inversion of Journee & Massie (2001, the chapter on potential coefficients),
// and the sway-roll coupling and roll inertia derived from the same map (the roll on a free
// surface as Korotkin 2009, section 2.4 and ch. 5, takes it). strip_added_mass.h integrates
// them along a hull.
//
// Mapping. In the section's plane, y horizontal and d depth below the waterline (down),
//   y + i d = M (zeta + a1 / zeta + a3 / zeta^3),  zeta = e^{i theta} on the unit circle,
// so half-beam b = M (1 + a1 + a3), draught T = M (1 - a1 + a3), area coefficient
// sigma = A / (2 b T) = (pi/4)(1 - a1^2 - 3 a3^2) / ((1 + a3)^2 - a1^2).
//
// Free surface. Sway, and the sway-roll coupling, take the rigid lid (omega -> 0, the
// manoeuvring limit: the image above the waterline mirrors the flow); heave and roll take
// phi = 0 on the waterline (omega -> infinity: the section and its image move as one closed
// body; in 2-D the omega -> 0 heave is logarithmically infinite, and Korotkin gives roll on a
// free surface as half the duplicated contour's rotation in unbounded fluid).
//
// Per unit length, about O (the waterline's centre), in the yacht's frame (x forward, y to
// PORT, z UP; roll p about +x, starboard down):
//   a22 = (rho pi / 2) M^2 [(1 - a1)^2 + 3 a3^2]          = (rho pi T^2 / 2) C22
//   a33 = (rho pi / 2) M^2 [(1 + a1)^2 + 3 a3^2]          = (rho pi B^2 / 8) C33
//   a24 = -rho M^3 [(1 - a1)(8 A / 3 + 32 a3 / 15) + (8/5) A a3 - (32/7) a3^2],  A = a1 (1 + a3)
//   a44 = rho pi M^4 [a1^2 (1 + a3)^2 + 2 a3^2]
// Sign of a24. A sway acceleration vdot (to port) meets the force -a22 vdot as if at a depth
// l24 below O; its roll moment about O is M_x = y F_z - z F_y = -(-l24)(-a22 vdot) =
// -l24 a22 vdot, so A_42 = -dM_x/dvdot = +l24 a22. With l24 = a24 / a22 (positive below O)
// the yacht-frame A_24 is the formula's a24 as written, positive for a deep, slender section
// (the vertical plate: a24 = (2/3) rho T^3, l24 = 4T/(3 pi)) and negative for a wide flat one
// (the bottom's pressure dominates). In a z-down, y-starboard frame (Fossen's) it changes sign.
// Written in M rather than through C22 and C33 so that the plate limits (T = 0 or b = 0) are
// not 0/0.
#pragma once

namespace vsl::hydro {

// The map's coefficients. `clamped` when the section's area coefficient lay outside the range
// a Lewis form can take at its beam/draught ratio (see LewisFromSection).
struct LewisForm {
  double a1 = 0.0;
  double a3 = 0.0;
  double scale_m = 0.0;  // M
  bool clamped = false;
};

// Added masses per unit length (kg/m, kg, kg m) about O, signs as in the header.
struct SectionAddedMass {
  double a22_kg_m = 0.0;   // sway, rigid lid
  double a33_kg_m = 0.0;   // heave, phi = 0
  double a24_kg = 0.0;     // sway-roll, rigid lid
  double a44_kg_m = 0.0;   // roll, phi = 0
};

// The Lewis form of a section of half-beam b, draught T and immersed area A (all >= 0).
// Degenerate sections are the map's limits: b = 0 a vertical plate of depth T (a1 = -1),
// T = 0 a horizontal plate of half-width b (a1 = +1), both zero an empty form (M = 0).
// Valid range. The map is conformal outside the unit circle, so that the contour neither
// loops nor crosses itself nor rises above the waterline, when the roots s of s^2 - a1 s - 3 a3
// lie in the unit disc (Schur-Cohn: |a3| <= 1/3, |a1| <= 1 - 3 a3), with b, T > 0 (|a1| <
// 1 + a3). Along the line a1 = (1 + a3) r of fixed r = (b - T)/(b + T) that means
// -1/3 <= a3 <= (1 - |r|)/(3 + |r|), and sigma falls monotonically with a3 between the two
// ends: Journee & Massie's limits sigma_max = sigma(a3 = -1/3) (at H0 = 1, 3 pi/8) and
// sigma_min = sigma(a3 = a3_max) (3 pi/32 (2 - H0) for H0 <= 1). A sigma outside them (a
// hollow V, a bulb, a section narrower at the waterline than below it) is clamped to the
// nearer limit: beam and draught, which govern a22 and a33, stay exact; only the fullness is
// changed, to the nearest Lewis form.
LewisForm LewisFromSection(double half_beam_m, double draught_m, double area_m2);

// sigma of the Lewis form with coefficients a1 = (1 + a3) r, a3 (|r| < 1).
double LewisAreaCoefficient(double a3, double r);

SectionAddedMass LewisAddedMass(const LewisForm& form, double water_density_kg_m3);

}  // namespace vsl::hydro
