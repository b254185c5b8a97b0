// Hand-written force models with analytic solutions, for core_tests and core_bench only.
// Not part of the library API.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "runtime/core/force_model.h"

namespace vsl::rt::testing {

// The frame of the small one-instance models of the tests: inputs by name, one active instance
// whose force is the total.
class OneInstanceModel : public ForceModel {
 public:
  OneInstanceModel(std::vector<std::string> input_names, std::string instance) {
    info_.input_names = std::move(input_names);
    info_.instance_names = {std::move(instance)};
    info_.instance_active = {true};
  }
  const ForceModelInfo& Info() const override { return info_; }
  void PerInstance(const double* in, const double* p, double* out) const override {
    Total(in, p, out);
  }

 private:
  ForceModelInfo info_;
};

// A rectangular box of length L, beam B floating at draught T = T0 - z in heave (z up, from
// the design waterline), with linear heave damping c and heave added mass a33:
//   F_Z = rho g L B (T0 - z) - m g - c w - a33 wdot.
// Equilibrium z_eq = T0 - m / (rho L B); heave period 2 pi sqrt((m + a33) / (rho g L B)).
// When nan_after is finite, the hydrostatic F_Z is NaN for t >= nan_after (a model leaving
// its range).
class BoxHeaveModel : public ForceModel {
 public:
  double rho = 1025.0, g = 9.81, L = 10.0, B = 4.0, T0 = 1.2;
  double mass = 41000.0;  // kg: floats at 1.0 m draught
  double a33 = 20500.0;   // kg
  double c = 0.0;         // N s/m
  double nan_after = std::numeric_limits<double>::infinity();

  BoxHeaveModel() {
    info_.input_names = {"t", "z", "w", "wdot"};
    info_.instance_names = {"hydrostatics", "weight", "radiation"};
    info_.instance_active = {true, true, true};
  }
  const ForceModelInfo& Info() const override { return info_; }
  double Stiffness() const { return rho * g * L * B; }
  double EquilibriumZ() const { return T0 - mass / (rho * L * B); }

  void PerInstance(const double* in, const double*, double* out) const override {
    for (int i = 0; i < 18; ++i) out[i] = 0.0;
    const bool bad = in[0] >= nan_after;
    out[2] = Stiffness() * (T0 - in[1]);
    out[6 + 2] = -mass * g;
    out[12 + 2] = -c * in[2] - a33 * in[3];
    if (bad) out[2] = std::numeric_limits<double>::quiet_NaN();
  }
  void Total(const double* in, const double* p, double* out) const override {
    double per[18];
    PerInstance(in, p, per);
    for (int k = 0; k < 6; ++k) out[k] = per[k] + per[6 + k] + per[12 + k];
  }
  void Jacobian(const double*, const double*, double* out) const override {
    for (int i = 0; i < 24; ++i) out[i] = 0.0;
    out[2 * 4 + 1] = -Stiffness();
    out[2 * 4 + 2] = -c;
    out[2 * 4 + 3] = -a33;
  }

 private:
  ForceModelInfo info_;
};

// A yacht reduced to three balances, each with a closed-form solution:
//   F_X = D0 cos^2(phi) - kd u |u|          drive falling with heel, against resistance
//   F_Y = S0 cos^2(phi) - cy u v            side force, against hydrodynamic lift
//   M_X = Kh cos^2(phi) - GM*Delta sin(phi) heeling against righting moment
// Parameters: sail.d0, sail.s0, sail.kh, hull.kd, hull.cy, hull.gm_delta; the Jacobian has a
// column for hull.kd so that it can be a free variable.
class YachtModel : public ForceModel {
 public:
  enum Param { kD0, kS0, kKh, kKd, kCy, kGmDelta };
  YachtModel() {
    info_.input_names = {"phi", "u", "v"};
    info_.param_names = {"sail.d0", "sail.s0", "sail.kh", "hull.kd", "hull.cy", "hull.gm_delta"};
    info_.param_defaults = {2000.0, 6000.0, 30000.0, 40.0, 300.0, 58860.0};
    info_.instance_names = {"sail", "hull"};
    info_.instance_active = {true, true};
    info_.jacobian_param_slots = {kKd};
  }
  const ForceModelInfo& Info() const override { return info_; }

  void PerInstance(const double* in, const double* p, double* out) const override {
    const double c = std::cos(in[0]), s = std::sin(in[0]), u = in[1], v = in[2];
    for (int i = 0; i < 12; ++i) out[i] = 0.0;
    out[0] = p[kD0] * c * c;
    out[1] = p[kS0] * c * c;
    out[3] = p[kKh] * c * c;
    out[6 + 0] = -p[kKd] * u * std::abs(u);
    out[6 + 1] = -p[kCy] * u * v;
    out[6 + 3] = -p[kGmDelta] * s;
  }
  void Total(const double* in, const double* p, double* out) const override {
    double per[12];
    PerInstance(in, p, per);
    for (int k = 0; k < 6; ++k) out[k] = per[k] + per[6 + k];
  }
  void Jacobian(const double* in, const double* p, double* out) const override {
    const double c = std::cos(in[0]), s = std::sin(in[0]), u = in[1], v = in[2];
    constexpr int n = 4;  // phi, u, v, hull.kd
    for (int i = 0; i < 6 * n; ++i) out[i] = 0.0;
    out[0 * n + 0] = -2.0 * p[kD0] * c * s;
    out[0 * n + 1] = -2.0 * p[kKd] * std::abs(u);
    out[0 * n + 3] = -u * std::abs(u);
    out[1 * n + 0] = -2.0 * p[kS0] * c * s;
    out[1 * n + 1] = -p[kCy] * v;
    out[1 * n + 2] = -p[kCy] * u;
    out[3 * n + 0] = -2.0 * p[kKh] * c * s - p[kGmDelta] * c;
  }

  // Closed-form equilibrium of M_X: sin(phi) solves Kh s^2 + GMD s - Kh = 0.
  static double HeelAngle(const std::vector<double>& p) {
    const double kh = p[kKh], gmd = p[kGmDelta];
    return std::asin((-gmd + std::sqrt(gmd * gmd + 4.0 * kh * kh)) / (2.0 * kh));
  }
  // u from F_X = 0 at heel phi, v from F_Y = 0.
  static double SurgeSpeed(const std::vector<double>& p, double phi) {
    return std::cos(phi) * std::sqrt(p[kD0] / p[kKd]);
  }
  static double SwaySpeed(const std::vector<double>& p, double phi, double u) {
    return p[kS0] * std::cos(phi) * std::cos(phi) / (p[kCy] * u);
  }

 private:
  ForceModelInfo info_;
};

// F_X = -c (u^2 + 1): no speed balances it (x^2 + 1 = 0 in disguise).
class NoEquilibriumModel : public OneInstanceModel {
 public:
  NoEquilibriumModel() : OneInstanceModel({"u"}, "thing") {}
  void Total(const double* in, const double*, double* out) const override {
    for (int k = 0; k < 6; ++k) out[k] = 0.0;
    out[0] = -100.0 * (in[0] * in[0] + 1.0);
  }
  void Jacobian(const double* in, const double*, double* out) const override {
    for (int k = 0; k < 6; ++k) out[k] = 0.0;
    out[0] = -200.0 * in[0];
  }
};

}  // namespace vsl::rt::testing
