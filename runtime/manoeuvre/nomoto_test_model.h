// NomotoShip: a first-order Nomoto yaw model, T r' + r = K delta, on a track at constant speed,
// for the tests of this folder only. It stands in for the time integrator: once per step it
// asks the steering for the order, then integrates the hull with RK4 while the rudder follows
// the servo exactly (Rudder::Advance at each stage time).
// K < 0 because a positive (starboard) rudder turns a conventional ship to starboard, r < 0.
#pragma once

#include <cmath>
#include <vector>

#include "runtime/manoeuvre/orders.h"
#include "runtime/manoeuvre/sign_convention.h"
#include "runtime/manoeuvre/steering.h"
#include "runtime/manoeuvre/time_series.h"

namespace vsl::rt::manoeuvre::testing {

// The steering gear of the tests: 35 deg, and 2.3 deg/s (IMO's 65 deg in 28 s), ideal servo.
inline Rudder::Options LargeShipGear() {
  Rudder::Options rudder;
  rudder.angle_limit_rad = DegToRad(35.0);
  rudder.rate_limit_rad_s = DegToRad(2.3);
  return rudder;
}

// The 20/20 zig-zag, first to starboard from t = 0.
inline ZigZag::Options ZigZag20() {
  ZigZag::Options o;
  o.rudder_angle_rad = DegToRad(20.0);
  o.heading_check_rad = DegToRad(20.0);
  return o;
}

struct NomotoShip {
  double T_s = 20.0;        // yaw time constant
  double K_1_s = -0.06;     // yaw rate per rad of rudder, 1/s
  double speed_m_s = 8.0;
  double rudder_bias_rad = 0.0;  // a constant yaw disturbance, as a rudder angle

  // Runs from psi0 for duration_s at step dt_s; returns one sample per step, the last at the end.
  std::vector<Sample> Run(Steering& steering, double duration_s, double dt_s,
                          double psi0_rad = 0.0) const {
    double t = 0.0, psi = psi0_rad, r = 0.0, x = 0.0, y = 0.0, delta = 0.0;
    std::vector<Sample> samples;
    auto record = [&]() {
      samples.push_back({t, x, y, psi, r, speed_m_s, 0.0, delta});
    };
    const int steps = static_cast<int>(std::lround(duration_s / dt_s));
    for (int i = 0; i < steps; ++i) {
      steering.Update(t, psi, r, delta);
      record();
      auto rhs = [&](double tau, const double s[4], double d[4]) {
        const double del = steering.Advance(delta, tau);
        d[0] = s[1];                                                    // psi
        d[1] = (K_1_s * (del + rudder_bias_rad) - s[1]) / T_s;          // r
        d[2] = speed_m_s * std::cos(s[0]);                              // x
        d[3] = speed_m_s * std::sin(s[0]);                              // y
      };
      double s0[4] = {psi, r, x, y}, k1[4], k2[4], k3[4], k4[4], tmp[4];
      rhs(0.0, s0, k1);
      for (int j = 0; j < 4; ++j) tmp[j] = s0[j] + 0.5 * dt_s * k1[j];
      rhs(0.5 * dt_s, tmp, k2);
      for (int j = 0; j < 4; ++j) tmp[j] = s0[j] + 0.5 * dt_s * k2[j];
      rhs(0.5 * dt_s, tmp, k3);
      for (int j = 0; j < 4; ++j) tmp[j] = s0[j] + dt_s * k3[j];
      rhs(dt_s, tmp, k4);
      for (int j = 0; j < 4; ++j) s0[j] += dt_s / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
      psi = s0[0];
      r = s0[1];
      x = s0[2];
      y = s0[3];
      delta = steering.Advance(delta, dt_s);
      t = (i + 1) * dt_s;
    }
    steering.Update(t, psi, r, delta);
    record();
    return samples;
  }

  // The same run with the steering called at every RK4 stage (Steering::Evaluate), as
  // runtime/core's control law is; every `reject_every`-th step is first tried with twice the
  // step and thrown away, to go back in time as an adaptive integrator does.
  std::vector<Sample> RunStaged(Steering& steering, double duration_s, double dt_s,
                                int reject_every = 0) const {
    double t = 0.0, psi = 0.0, r = 0.0, x = 0.0, y = 0.0;
    std::vector<Sample> samples;
    auto rhs = [&](double time, const double s[4], double d[4]) {
      const double del = steering.Evaluate(time, s[0], s[1]).rudder_rad;
      d[0] = s[1];
      d[1] = (K_1_s * (del + rudder_bias_rad) - s[1]) / T_s;
      d[2] = speed_m_s * std::cos(s[0]);
      d[3] = speed_m_s * std::sin(s[0]);
    };
    auto step = [&](double h, double s0[4]) {
      double k1[4], k2[4], k3[4], k4[4], tmp[4];
      rhs(t, s0, k1);
      for (int j = 0; j < 4; ++j) tmp[j] = s0[j] + 0.5 * h * k1[j];
      rhs(t + 0.5 * h, tmp, k2);
      for (int j = 0; j < 4; ++j) tmp[j] = s0[j] + 0.5 * h * k2[j];
      rhs(t + 0.5 * h, tmp, k3);
      for (int j = 0; j < 4; ++j) tmp[j] = s0[j] + h * k3[j];
      rhs(t + h, tmp, k4);
      for (int j = 0; j < 4; ++j) s0[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    };
    const int steps = static_cast<int>(std::lround(duration_s / dt_s));
    for (int i = 0; i <= steps; ++i) {
      const RudderResponse now = steering.Evaluate(t, psi, r);
      samples.push_back({t, x, y, psi, r, speed_m_s, 0.0, now.rudder_rad});
      if (i == steps) break;
      if (reject_every > 0 && i % reject_every == 0) {
        double trial[4] = {psi, r, x, y};
        step(2.0 * dt_s, trial);  // rejected: its result is dropped
      }
      double s0[4] = {psi, r, x, y};
      step(dt_s, s0);
      psi = s0[0];
      r = s0[1];
      x = s0[2];
      y = s0[3];
      t = (i + 1) * dt_s;
    }
    return samples;
  }
};

}  // namespace vsl::rt::manoeuvre::testing
