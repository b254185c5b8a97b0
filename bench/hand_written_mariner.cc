#include "bench/hand_written_mariner.h"

#include <algorithm>
#include <cmath>

namespace vsl::bench {

namespace {

const double L = 160.93, U0 = 7.7175;
const double kDeg = M_PI / 180;

// Chislett & Strøm-Tejsen (1965) via MSS mariner.m, all x 1e-5.
const double m = 798e-5, Iz = 39.2e-5, xG = -0.023;
const double Xudot = -42e-5, Xu = -184e-5, Xuu = -110e-5, Xuuu = -215e-5, Xvv = -899e-5, Xrr = 18e-5,
             Xdd = -95e-5, Xudd = -190e-5, Xrv = 798e-5, Xvd = 93e-5, Xuvd = 93e-5;
const double Yvdot = -748e-5, Yrdot = -9.354e-5, Yv = -1160e-5, Yr = -499e-5, Yvvv = -8078e-5, Yvvr = 15356e-5,
             Yvu = -1160e-5, Yru = -499e-5, Yd = 278e-5, Yddd = -90e-5, Yud = 556e-5, Yuud = 278e-5,
             Yvdd = -4e-5, Yvvd = 1190e-5, Y0 = -4e-5, Y0u = -8e-5, Y0uu = -4e-5;
const double Nvdot = 4.646e-5, Nrdot = -43.8e-5, Nv = -264e-5, Nr = -166e-5, Nvvv = 1636e-5, Nvvr = -5483e-5,
             Nvu = -264e-5, Nru = -166e-5, Nd = -139e-5, Nddd = 45e-5, Nud = -278e-5, Nuud = -139e-5,
             Nvdd = 13e-5, Nvvd = -489e-5, N0 = 3e-5, N0u = 6e-5, N0uu = 3e-5;

// State: du, v, r, x, y, psi, delta. The rudder follows its order through a unit time constant,
// with the 40 deg and 5 deg/s limits (MSS mariner.m).
void Derivatives(const double* s, double order, double* d) {
  const double du = s[0], v = s[1], r = s[2], psi = s[5];
  const double delta = s[6];
  const double U = std::sqrt((U0 + du) * (U0 + du) + v * v);
  const double up = du / U, vp = v / U, rp = r * L / U;
  const double X = Xu * up + Xuu * up * up + Xuuu * up * up * up + Xvv * vp * vp + Xrr * rp * rp + Xrv * rp * vp +
                   Xdd * delta * delta + Xudd * up * delta * delta + Xvd * vp * delta + Xuvd * up * vp * delta;
  const double Y = Yv * vp + Yr * rp + Yvvv * vp * vp * vp + Yvvr * vp * vp * rp + Yvu * vp * up + Yru * rp * up +
                   Yd * delta + Yddd * delta * delta * delta + Yud * up * delta + Yuud * up * up * delta +
                   Yvdd * vp * delta * delta + Yvvd * vp * vp * delta + (Y0 + Y0u * up + Y0uu * up * up);
  const double N = Nv * vp + Nr * rp + Nvvv * vp * vp * vp + Nvvr * vp * vp * rp + Nvu * vp * up + Nru * rp * up +
                   Nd * delta + Nddd * delta * delta * delta + Nud * up * delta + Nuud * up * up * delta +
                   Nvdd * vp * delta * delta + Nvvd * vp * vp * delta + (N0 + N0u * up + N0uu * up * up);
  const double m11 = m - Xudot, m22 = m - Yvdot, m23 = m * xG - Yrdot, m32 = m * xG - Nvdot, m33 = Iz - Nrdot;
  const double det = m22 * m33 - m23 * m32;
  d[0] = X * (U * U / L) / m11;
  d[1] = (m33 * Y - m23 * N) * (U * U / L) / det;
  d[2] = (m22 * N - m32 * Y) * (U * U / (L * L)) / det;
  d[3] = (U0 + du) * std::cos(psi) - v * std::sin(psi);
  d[4] = (U0 + du) * std::sin(psi) + v * std::cos(psi);
  d[5] = r;
  double c = std::clamp(order, -40 * kDeg, 40 * kDeg);
  d[6] = std::clamp(c - delta, -5 * kDeg, 5 * kDeg);
}

}  // namespace

MarinerRun HandWrittenMarinerTurn(double rudder_mss_rad, double h, double duration,
                                  std::vector<MarinerSample>* samples, long sample_every) {
  double s[7] = {0, 0, 0, 0, 0, 0, 0}, k1[7], k2[7], k3[7], k4[7], t[7];
  MarinerRun out;
  bool passed_180 = false;
  const long steps = std::lround(duration / h);
  if (samples) samples->push_back({0.0, s[3], s[4], s[5], s[2], s[6]});
  for (long i = 0; i < steps; ++i) {
    Derivatives(s, rudder_mss_rad, k1);
    for (int j = 0; j < 7; ++j) t[j] = s[j] + 0.5 * h * k1[j];
    Derivatives(t, rudder_mss_rad, k2);
    for (int j = 0; j < 7; ++j) t[j] = s[j] + 0.5 * h * k2[j];
    Derivatives(t, rudder_mss_rad, k3);
    for (int j = 0; j < 7; ++j) t[j] = s[j] + h * k3[j];
    Derivatives(t, rudder_mss_rad, k4);
    for (int j = 0; j < 7; ++j) s[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    if (samples && (i + 1) % sample_every == 0) samples->push_back({(i + 1) * h, s[3], s[4], s[5], s[2], s[6]});
    if (!passed_180 && std::fabs(s[5]) >= M_PI) {
      passed_180 = true;
      out.min_y_at_180 = s[4];
    }
  }
  out.x_m = s[3];
  out.y_m = s[4];
  out.psi_rad = s[5];
  out.r_rad_s = s[2];
  return out;
}

}  // namespace vsl::bench
