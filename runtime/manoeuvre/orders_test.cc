#include "runtime/manoeuvre/orders.h"

#include <cmath>

#include <catch2/catch.hpp>

#include "runtime/manoeuvre/nomoto_test_model.h"
#include "runtime/manoeuvre/steering.h"

namespace vsl::rt::manoeuvre {
namespace {

const double kLimit = DegToRad(40.0);

TEST_CASE("fixed orders beyond the rudder's limit are refused with the numbers", "[orders]") {
  std::string error;
  FixedRudder::Options f;
  f.angle_rad = DegToRad(45.0);
  CHECK_FALSE(FixedRudder::Create(f, kLimit, &error));
  CHECK(error == "fixed rudder: rudder order 45 deg exceeds the rudder's limit of 40 deg");

  TurningCircle::Options tc;
  tc.rudder_angle_rad = DegToRad(45.0);
  CHECK_FALSE(TurningCircle::Create(tc, kLimit, &error));
  CHECK_THAT(error, Catch::Contains("rudder order 45 deg exceeds the rudder's limit of 40 deg"));

  ZigZag::Options zz;
  zz.rudder_angle_rad = DegToRad(45.0);
  CHECK_FALSE(ZigZag::Create(zz, kLimit, &error));
  CHECK_THAT(error, Catch::Contains("rudder order 45 deg exceeds the rudder's limit of 40 deg"));
  zz.rudder_angle_rad = DegToRad(20.0);
  zz.heading_check_rad = 0.0;
  CHECK_FALSE(ZigZag::Create(zz, kLimit, &error));
  CHECK_THAT(error, Catch::Contains("heading check must be above 0"));

  Tack::Options tack;
  tack.rudder_angle_rad = DegToRad(41.0);
  CHECK_FALSE(Tack::Create(tack, kLimit, &error));
  CHECK_THAT(error, Catch::Contains("rudder order 41 deg exceeds the rudder's limit of 40 deg"));
}

TEST_CASE("a fixed rudder waits for its execute time", "[orders]") {
  std::string error;
  auto f = FixedRudder::Create({.angle_rad = DegToRad(-10.0), .t_execute_s = 5.0,
                                .approach_rudder_rad = DegToRad(1.1)},
                               kLimit, &error);
  REQUIRE(f);
  CHECK(RadToDeg(f->Command(0.0, 0.0, 0.0)) == Approx(1.1));
  CHECK_FALSE(f->done());
  CHECK(RadToDeg(f->Command(5.0, 0.0, 0.0)) == Approx(-10.0));
  CHECK(f->done());
  CHECK_THAT(f->status(), Catch::Contains("10.0 deg to port"));
}

TEST_CASE("a turning circle puts the rudder over to its side", "[orders]") {
  std::string error;
  for (Side side : {Side::kStarboard, Side::kPort}) {
    TurningCircle::Options o;
    o.side = side;
    o.t_execute_s = 10.0;
    o.complete_after_rad = DegToRad(360.0);
    auto tc = TurningCircle::Create(o, kLimit, &error);
    REQUIRE(tc);
    CHECK(tc->Command(0.0, 0.3, 0.0) == 0.0);
    const double order = tc->Command(10.0, 0.3, 0.0);
    CHECK(RadToDeg(order) == Approx(side == Side::kStarboard ? 35.0 : -35.0));
    // Feed a heading that turns the conventional way, through the +-180 deg wrap.
    double psi = 0.3;
    for (int i = 0; i < 370; ++i) {
      if (i < 360) CHECK_FALSE(tc->done());
      psi = WrapToPi(psi + TurnSign(side) * DegToRad(1.0));
      tc->Command(11.0 + i, psi, 0.0);
    }
    CHECK(tc->done());
    CHECK(std::abs(RadToDeg(tc->heading_change())) == Approx(370.0));
  }
}

TEST_CASE("a zig-zag reverses its rudder at each heading check", "[orders]") {
  std::string error;
  ZigZag::Options o;
  o.rudder_angle_rad = DegToRad(20.0);
  o.heading_check_rad = DegToRad(20.0);
  o.first_side = Side::kPort;
  o.checks_to_complete = 3;
  auto zz = ZigZag::Create(o, kLimit, &error);
  REQUIRE(zz);
  const double psi0 = DegToRad(170.0);
  // Port rudder first: the heading goes up (to port), through 180 deg.
  CHECK(RadToDeg(zz->Command(0.0, psi0, 0.0)) == Approx(-20.0));
  CHECK(RadToDeg(zz->Command(1.0, WrapToPi(psi0 + DegToRad(19.9)), 0.0)) == Approx(-20.0));
  CHECK(RadToDeg(zz->Command(2.0, WrapToPi(psi0 + DegToRad(20.1)), 0.0)) == Approx(20.0));
  REQUIRE(zz->check_times_s().size() == 1);
  CHECK(zz->check_times_s()[0] == 2.0);
  // Past the check on the same side nothing changes; the next check is 20 deg to starboard.
  CHECK(RadToDeg(zz->Command(3.0, WrapToPi(psi0 + DegToRad(28.0)), 0.0)) == Approx(20.0));
  CHECK(RadToDeg(zz->Command(4.0, WrapToPi(psi0 - DegToRad(19.0)), 0.0)) == Approx(20.0));
  CHECK(RadToDeg(zz->Command(5.0, WrapToPi(psi0 - DegToRad(21.0)), 0.0)) == Approx(-20.0));
  CHECK_FALSE(zz->done());
  CHECK(RadToDeg(zz->Command(6.0, WrapToPi(psi0 + DegToRad(21.0)), 0.0)) == Approx(20.0));
  CHECK(zz->done());
  CHECK_THAT(zz->status(), Catch::Contains("zig-zag 20/20: 3 heading checks passed"));
}

TEST_CASE("a pull-out returns the rudder to zero once the turn is steady", "[orders]") {
  std::string error;
  PullOut::Options o;
  o.rudder_angle_rad = DegToRad(20.0);
  o.steady_window_s = 30.0;
  o.steady_tolerance = 0.002;
  o.observe_after_pullout_s = 200.0;
  Rudder::Options rudder;
  rudder.angle_limit_rad = kLimit;
  rudder.rate_limit_rad_s = DegToRad(2.3);
  auto steering = Steering::Create(PullOut::Create(o, kLimit, &error), rudder, &error);
  REQUIRE(steering);
  testing::NomotoShip ship;  // T = 20 s: steady to 0.2 % after about 6 T
  const auto samples = ship.Run(*steering, 500.0, 0.1);
  const auto& pull = static_cast<const PullOut&>(steering->order());
  REQUIRE(pull.pullout_time_s());
  CHECK(*pull.pullout_time_s() > 100.0);
  CHECK(*pull.pullout_time_s() < 200.0);
  CHECK(pull.yaw_rate_at_pullout() == Approx(ship.K_1_s * DegToRad(20.0)).epsilon(0.01));
  CHECK(pull.done());
  CHECK(samples.back().rudder_rad == 0.0);
  // A stable Nomoto ship loses its yaw rate after the pull-out.
  CHECK(std::abs(samples.back().r_rad_s) < 1e-4 * std::abs(pull.yaw_rate_at_pullout()) + 1e-9);

  PullOut::Options timed = o;
  timed.pullout_time_s = 50.0;
  auto fixed = PullOut::Create(timed, kLimit, &error);
  REQUIRE(fixed);
  CHECK(RadToDeg(fixed->Command(49.9, 0.0, 0.01)) == Approx(20.0));
  CHECK(fixed->Command(50.0, 0.0, 0.01) == 0.0);
}

TEST_CASE("a tack holds the rudder over to the target course, then the autopilot holds it",
          "[orders]") {
  std::string error;
  Tack::Options o;
  o.target_course_rad = DegToRad(100.0);
  o.turn_to = Side::kPort;
  o.rudder_angle_rad = DegToRad(25.0);
  o.t_execute_s = 10.0;
  o.approach_course_rad = DegToRad(10.0);
  o.autopilot.kp = 1.0;
  o.autopilot.ki = 0.05;
  o.autopilot.kd = 2.0;
  Rudder::Options rudder;
  rudder.angle_limit_rad = kLimit;
  rudder.rate_limit_rad_s = DegToRad(10.0);
  auto steering = Steering::Create(Tack::Create(o, kLimit, &error), rudder, &error);
  REQUIRE(steering);
  testing::NomotoShip boat{.T_s = 3.0, .K_1_s = -0.5, .speed_m_s = 3.0};
  const auto samples = boat.Run(*steering, 200.0, 0.05, DegToRad(10.0));
  const auto& tack = static_cast<const Tack&>(steering->order());
  REQUIRE(tack.done());
  REQUIRE(tack.handover_time_s());
  // During the turn the rudder is at 25 deg to port (negative), nothing else.
  for (const Sample& s : samples) {
    if (s.t_s > 10.0 + 2.5 + 0.1 && s.t_s < *tack.handover_time_s()) {
      CHECK(RadToDeg(s.rudder_rad) == Approx(-25.0));
    }
  }
  const double final_heading = RadToDeg(WrapToPi(samples.back().psi_rad));
  CHECK(final_heading == Approx(100.0).margin(0.01));
  CHECK_THAT(tack.status(), Catch::Contains("reached the new course"));

  // Turning to starboard to a course on the port side goes the long way round, 270 deg.
  Tack::Options longway = o;
  longway.turn_to = Side::kStarboard;
  auto steering2 = Steering::Create(Tack::Create(longway, kLimit, &error), rudder, &error);
  REQUIRE(steering2);
  const auto samples2 = boat.Run(*steering2, 300.0, 0.05, DegToRad(10.0));
  double lowest = 0.0, change = 0.0;
  for (std::size_t i = 1; i < samples2.size(); ++i) {
    change += WrapToPi(samples2[i].psi_rad - samples2[i - 1].psi_rad);
    lowest = std::min(lowest, change);
  }
  CHECK(RadToDeg(lowest) < -269.0);
  CHECK(RadToDeg(WrapToPi(samples2.back().psi_rad)) == Approx(100.0).margin(0.01));
}

TEST_CASE("a tack's autopilot may take over short of the target course", "[orders]") {
  std::string error;
  Tack::Options o;
  o.target_course_rad = DegToRad(74.0);
  o.turn_to = Side::kPort;
  o.rudder_angle_rad = DegToRad(25.0);
  o.handover_before_rad = DegToRad(20.0);
  auto tack = Tack::Create(o, kLimit, &error);
  REQUIRE(tack);
  tack->Command(0.0, 0.0, 0.0);
  CHECK(RadToDeg(tack->Command(1.0, DegToRad(53.9), 0.3)) == Approx(-25.0));  // still turning
  CHECK(tack->phase() == Tack::Phase::kTurning);
  tack->Command(2.0, DegToRad(54.1), 0.3);  // 20 deg short: the autopilot holds 74 deg
  CHECK(tack->phase() == Tack::Phase::kHolding);
  CHECK(*tack->handover_time_s() == 2.0);
  o.handover_before_rad = -1.0;
  CHECK_FALSE(Tack::Create(o, kLimit, &error));
  CHECK_THAT(error, Catch::Contains("handover"));
}

TEST_CASE("steering called at any time reads the rudder off its order history", "[orders]") {
  std::string error;
  Rudder::Options rudder;
  rudder.angle_limit_rad = DegToRad(35.0);
  rudder.rate_limit_rad_s = DegToRad(2.0);
  TurningCircle::Options o;
  o.t_execute_s = 10.0;
  auto steering = Steering::Create(TurningCircle::Create(o, kLimit, &error), rudder, &error);
  REQUIRE(steering);
  auto at = [&](double t) { return RadToDeg(steering->Evaluate(t, 0.0, 0.0).rudder_rad); };
  CHECK(at(0.0) == 0.0);
  CHECK(at(5.0) == 0.0);
  CHECK(at(10.0) == 0.0);
  CHECK(at(12.0) == Approx(4.0));
  CHECK(at(15.0) == Approx(10.0));
  CHECK(at(11.0) == Approx(2.0));  // back in time, as after a rejected step
  CHECK(at(14.0) == Approx(8.0));
  CHECK(at(30.0) == Approx(35.0));
  CHECK(RadToDeg(steering->Evaluate(31.0, 0.0, 0.0).rate_rad_s) == 0.0);
}

TEST_CASE("a sampled zig-zag dates its reversal to the interpolated heading check", "[orders]") {
  std::string error;
  Rudder::Options rudder;
  rudder.angle_limit_rad = DegToRad(35.0);
  rudder.rate_limit_rad_s = DegToRad(2.0);
  rudder.time_constant_s = 0.0;  // an ideal servo at the rate limit: angles by hand
  ZigZag::Options o;
  o.rudder_angle_rad = DegToRad(20.0);
  o.heading_check_rad = DegToRad(10.0);
  auto steering = Steering::Create(ZigZag::Create(o, kLimit, &error), rudder, &error);
  REQUIRE(steering);
  // Starboard rudder turns the bow to starboard (psi decreasing). The check at -10 deg is
  // crossed half-way between the samples at 1 s (-9 deg) and 2 s (-11 deg).
  steering->Sample(0.0, 0.0, 0.0);
  steering->Sample(1.0, DegToRad(-9.0), 0.0);
  CHECK(RadToDeg(steering->Held(1.0)) == Approx(2.0));
  steering->Sample(2.0, DegToRad(-11.0), 0.0);
  // 3 deg at 1.5 s, then 0.5 s back towards port: 2 deg (not the 4 deg of a reversal at 2 s).
  CHECK(RadToDeg(steering->Held(2.0)) == Approx(2.0));
  CHECK(RadToDeg(steering->Held(3.0)) == Approx(0.0).margin(1e-12));
  CHECK(RadToDeg(steering->Held(1.5)) == Approx(3.0));  // the step already taken stands
  CHECK(steering->order().switch_time_s() == Approx(1.5));
}

TEST_CASE("a zig-zag steered at every stage matches one steered once per step", "[orders]") {
  std::string error;
  const Rudder::Options rudder = testing::LargeShipGear();
  ZigZag::Options o = testing::ZigZag20();
  const testing::NomotoShip ship;
  auto once = Steering::Create(ZigZag::Create(o, kLimit, &error), rudder, &error);
  auto staged = Steering::Create(ZigZag::Create(o, kLimit, &error), rudder, &error);
  REQUIRE(once);
  REQUIRE(staged);
  // Taken before the run: rolling back restores the order in place, the reference stays good.
  const auto& za = static_cast<const ZigZag&>(once->order());
  const auto& zb = static_cast<const ZigZag&>(staged->order());
  const double dt = 0.1;
  const auto a = ship.Run(*once, 400.0, dt);
  const auto b = ship.RunStaged(*staged, 400.0, dt, /*reject_every=*/7);
  REQUIRE(za.check_times_s().size() == zb.check_times_s().size());
  for (std::size_t k = 0; k < za.check_times_s().size(); ++k) {
    // Decided at a stage, a reversal may come up to one step earlier; never from a step that
    // was thrown away.
    CHECK(za.check_times_s()[k] - zb.check_times_s()[k] >= -1e-9);
    CHECK(za.check_times_s()[k] - zb.check_times_s()[k] <= dt + 1e-9);
  }
  REQUIRE(a.size() == b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, std::abs(RadToDeg(a[i].psi_rad - b[i].psi_rad)));
  }
  CHECK(worst < 0.1);
}

TEST_CASE("steering clamps the order and reports the servo rate", "[orders]") {
  std::string error;
  Rudder::Options rudder;
  rudder.angle_limit_rad = DegToRad(30.0);
  rudder.rate_limit_rad_s = DegToRad(5.0);
  rudder.time_constant_s = 1.0;
  Autopilot::Options ap;
  ap.kp = 5.0;
  ap.output_limit_rad = DegToRad(60.0);
  auto steering = Steering::Create(Autopilot::Create(ap, DegToRad(60.0), &error), rudder, &error);
  REQUIRE(steering);
  RudderLaw law = steering->AsRudderLaw();
  const RudderResponse response = law(0.0, DegToRad(-20.0), 0.0, 0.0);
  CHECK(RadToDeg(response.order_rad) == Approx(-30.0));
  CHECK(RadToDeg(response.rate_rad_s) == Approx(-5.0));
  CHECK_FALSE(Steering::Create(nullptr, rudder, &error));
  CHECK_THAT(error, Catch::Contains("no rudder order"));
}

}  // namespace
}  // namespace vsl::rt::manoeuvre
