// The Mariner of MSS mariner.m (MSS frame: y to starboard, z down) written by hand in C++ with
// its own RK4 loop and first-order rudder servo: the baseline `vsl_bench` measures a VSL
// turning circle against.
#pragma once

#include <array>
#include <vector>

namespace vsl::bench {

struct MarinerRun {
  double x_m = 0, y_m = 0, psi_rad = 0, r_rad_s = 0;  // at the end, MSS frame
  double min_y_at_180 = 0;  // tactical diameter: the lateral offset when psi reaches 180 deg
};

// The state written at each output sample: t, x, y (MSS frame), psi, r, rudder.
using MarinerSample = std::array<double, 6>;

// A turning circle from U0 on a straight course, rudder ordered to `rudder_mss_rad` at t = 0.
// With `samples`, the state every `sample_every` steps (and at the start) is appended to it.
MarinerRun HandWrittenMarinerTurn(double rudder_mss_rad, double step_s, double duration_s,
                                  std::vector<MarinerSample>* samples = nullptr, long sample_every = 1);

}  // namespace vsl::bench
