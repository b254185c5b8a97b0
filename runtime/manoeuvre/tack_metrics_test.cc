// Tack metrics on series whose answers are known in closed form: heading, heel and speed
// relax exponentially, so each "from then on" time is tau ln(initial deviation / band).
#include "runtime/manoeuvre/tack_metrics.h"

#include <cmath>

#include <catch2/catch.hpp>

namespace vsl::rt::manoeuvre {
namespace {

constexpr double kTauHeading = 4.0, kTauHeel = 9.0, kTauSpeed = 15.0;
constexpr double kV0 = 3.0;

// Port tack (wind from 37 deg to port of the bow) to starboard tack, turning to port, heading
// 0 -> 74 deg; heel 20 deg (to starboard) -> -20 deg; speed dips to 0.6 V0 at the execute
// and recovers. The position moves at a constant velocity (a, b): the metrics do not ask that
// it agree with the heading, and the distance lost is then exact.
std::vector<Sample> Series(double mirror, double a, double b, double duration = 200.0) {
  std::vector<Sample> out;
  for (int i = -100; i <= static_cast<int>(duration * 100); ++i) {
    const double t = 0.01 * i;
    const double after = std::max(t, 0.0);
    Sample s;
    s.t_s = t;
    s.psi_rad = mirror * DegToRad(74.0) * (1.0 - std::exp(-after / kTauHeading));
    s.r_rad_s = mirror * DegToRad(74.0) / kTauHeading * (t >= 0 ? std::exp(-after / kTauHeading) : 0.0);
    s.heel_rad = mirror * DegToRad(-20.0 + 40.0 * std::exp(-after / kTauHeel));
    const double speed = t < 0 ? kV0 : kV0 * (1.0 - 0.4 * std::exp(-after / kTauSpeed));
    s.u_m_s = speed;
    s.x_m = a * t;
    s.y_m = mirror * b * t;
    out.push_back(s);
  }
  return out;
}

TackMetricsOptions Options(double mirror) {
  TackMetricsOptions o;
  o.t_execute_s = 0.0;
  o.new_course_rad = mirror * DegToRad(74.0);
  o.wind_from_rad = mirror * DegToRad(37.0);
  o.reference_vmg_m_s = kV0 * std::cos(DegToRad(37.0));
  o.steady_speed_m_s = kV0;
  o.length_m = 8.6;
  return o;
}

TEST_CASE("tack metrics: the times of an exponential recovery are tau ln(deviation / band)", "[tack]") {
  TackMetrics m;
  std::string error;
  REQUIRE(ComputeTackMetrics(Series(1.0, 1.5, 0.5), Options(1.0), &m, &error));
  // Head to wind at half the heading change: tau ln 2. Linear interpolation between 0.01 s
  // samples of a smooth curve: errors of order 1e-5 s.
  REQUIRE(m.time_to_head_to_wind_s);
  CHECK(*m.time_to_head_to_wind_s == Approx(kTauHeading * std::log(2.0)).margin(1e-4));
  REQUIRE(m.time_to_new_course_s);
  CHECK(*m.time_to_new_course_s == Approx(kTauHeading * std::log(74.0 / 2.0)).margin(1e-3));
  // The final heel is the mean of the last tenth: -20 deg to 1e-8.
  CHECK(m.final_heel_rad == Approx(DegToRad(-20.0)).margin(1e-9));
  REQUIRE(m.time_to_stable_heel_s);
  CHECK(*m.time_to_stable_heel_s == Approx(kTauHeel * std::log(40.0 / 1.0)).margin(1e-3));
  REQUIRE(m.time_to_speed_regained_s);
  CHECK(*m.time_to_speed_regained_s == Approx(kTauSpeed * std::log(0.4 / 0.02)).margin(1e-3));
  CHECK(m.min_speed_m_s == Approx(0.6 * kV0));
  CHECK(m.max_heel_rad == Approx(DegToRad(20.0)));
  CHECK(m.max_yaw_rate_rad_s == Approx(DegToRad(74.0) / kTauHeading));
  CHECK(m.turn_sign == 1.0);
  // 200 s at the reference VMG against the velocity (1.5, 0.5) projected on the wind's direction.
  const double w = DegToRad(37.0);
  const double lost = 200.0 * (kV0 * std::cos(w) - (1.5 * std::cos(w) + 0.5 * std::sin(w)));
  CHECK(m.distance_lost_m == Approx(lost).epsilon(1e-12));
  REQUIRE(m.distance_lost_lengths);
  CHECK(*m.distance_lost_lengths == Approx(lost / 8.6).epsilon(1e-12));
  CHECK(m.notes.empty());
}

TEST_CASE("tack metrics: a tack the other way gives the same metrics", "[tack]") {
  TackMetrics port, starboard;
  std::string error;
  REQUIRE(ComputeTackMetrics(Series(1.0, 1.5, 0.5), Options(1.0), &port, &error));
  REQUIRE(ComputeTackMetrics(Series(-1.0, 1.5, 0.5), Options(-1.0), &starboard, &error));
  CHECK(starboard.turn_sign == -1.0);
  CHECK(*starboard.time_to_head_to_wind_s == Approx(*port.time_to_head_to_wind_s).epsilon(1e-12));
  CHECK(*starboard.time_to_new_course_s == Approx(*port.time_to_new_course_s).epsilon(1e-12));
  CHECK(*starboard.time_to_stable_heel_s == Approx(*port.time_to_stable_heel_s).epsilon(1e-12));
  CHECK(*starboard.time_to_speed_regained_s == Approx(*port.time_to_speed_regained_s).epsilon(1e-12));
  CHECK(starboard.distance_lost_m == Approx(port.distance_lost_m).epsilon(1e-12));
}

TEST_CASE("tack metrics: the steady speed defaults to the last tenth's mean", "[tack]") {
  TackMetricsOptions o = Options(1.0);
  o.steady_speed_m_s = std::nan("");
  TackMetrics m;
  std::string error;
  REQUIRE(ComputeTackMetrics(Series(1.0, 1.5, 0.5), o, &m, &error));
  // Mean of V0 (1 - 0.4 e^(-t/15)) over t in [180, 200]: within 4e-6 of V0.
  CHECK(m.steady_speed_m_s == Approx(kV0).epsilon(1e-5));
}

TEST_CASE("tack metrics: a run that ends before the new course is reached leaves that time empty", "[tack]") {
  TackMetrics m;
  std::string error;
  // 10 s: the heading is 74 (1 - e^-2.5) = 67.9 deg, outside the 2 deg band.
  REQUIRE(ComputeTackMetrics(Series(1.0, 1.5, 0.5, 10.0), Options(1.0), &m, &error));
  CHECK(m.time_to_head_to_wind_s);
  CHECK_FALSE(m.time_to_new_course_s);
  CHECK_FALSE(m.notes.empty());
}

TEST_CASE("tack metrics: missing stays and bad options", "[tack]") {
  std::string error;
  TackMetrics m;
  // The wind 90 deg to port: the bow (to 74 deg) never reaches it.
  TackMetricsOptions o = Options(1.0);
  o.wind_from_rad = DegToRad(90.0);
  REQUIRE(ComputeTackMetrics(Series(1.0, 1.5, 0.5), o, &m, &error));
  CHECK_FALSE(m.time_to_head_to_wind_s);
  CHECK_FALSE(m.time_to_speed_regained_s);
  REQUIRE(m.notes.size() == 1);
  CHECK(m.notes[0].find("missed stays") != std::string::npos);

  o = Options(1.0);
  o.reference_vmg_m_s = 0.0;
  CHECK_FALSE(ComputeTackMetrics(Series(1.0, 1.5, 0.5), o, &m, &error));
  CHECK(error.find("reference VMG") != std::string::npos);
  o = Options(1.0);
  o.t_execute_s = 500.0;
  CHECK_FALSE(ComputeTackMetrics(Series(1.0, 1.5, 0.5), o, &m, &error));
  CHECK(error.find("before the execute") != std::string::npos);
}

}  // namespace
}  // namespace vsl::rt::manoeuvre
