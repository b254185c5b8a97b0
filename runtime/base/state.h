// The state vector of Hochkirch & Brandt, eq. (1), by index and by name, and the names of the
// generalized-force components: the vocabulary that the force models, the solvers, the studies
// and the output tables share, defined once so that no list of names is typed twice.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace vsl::base {

// Index of each state variable in StateInputNames(): positions 0..5, velocities 6..11,
// accelerations 12..17.
enum StateIndex : int {
  kX = 0, kY, kZ, kPhi, kTheta, kPsi,
  kU, kV, kW, kP, kQ, kR,
  kUdot, kVdot, kWdot, kPdot, kQdot, kRdot,
  kStateSize
};

// Positions and velocities: what a study can start from (`initial`) and an equilibrium holds.
inline constexpr int kPositionsAndVelocities = kUdot;

// Names of the state variables, in StateIndex order.
// Positions: x, y (earth-fixed track), z (heave, up), phi (heel), theta (pitch), psi (yaw).
// Velocities in frame A: u, v, w (surge, sway, heave), p, q, r (rates of phi, theta, psi).
// Accelerations: udot, vdot, wdot, pdot, qdot, rdot. Time: t. All SI (m, rad, s).
// Inputs with other names are controls or environment values (rudder, tws, ...) that a
// study sets, sweeps or drives by a control law.
inline const std::vector<std::string>& StateInputNames() {
  static const std::vector<std::string> names = {
      "x", "y", "z", "phi", "theta", "psi",
      "u", "v", "w", "p", "q", "r",
      "udot", "vdot", "wdot", "pdot", "qdot", "rdot"};
  return names;
}

// The names of the accelerations udot ... rdot alone: the inputs an added-mass force reads.
inline std::vector<std::string> AccelerationInputNames() {
  const auto& names = StateInputNames();
  return {names.begin() + kUdot, names.begin() + kUdot + 6};
}

// The StateIndex of a state variable's name, or -1 for any other name.
inline int StateIndexOf(std::string_view name) {
  const auto& names = StateInputNames();
  for (int k = 0; k < kStateSize; ++k)
    if (names[k] == name) return k;
  return -1;
}

// Names of the generalized-force components (Hochkirch & Brandt, Table I, section 3.3).
inline const std::array<std::string, 6>& ForceComponentNames() {
  static const std::array<std::string, 6> names = {"F_X", "F_Y", "F_Z", "M_X", "M_Y", "M_Z"};
  return names;
}

// "N" for the forces 0..2, "N*m" for the moments 3..5.
inline const char* ForceComponentUnit(int component) { return component < 3 ? "N" : "N*m"; }

}  // namespace vsl::base
