#include "runtime/manoeuvre/manoeuvre_plots.h"

#include <cmath>
#include <map>

#include <catch2/catch.hpp>

#include "runtime/manoeuvre/sign_convention.h"
#include "runtime/plot/svg_test_util.h"

namespace vsl::rt::manoeuvre {
namespace {

using plot::testing::PointsPerSeries;
using plot::testing::WellFormed;

TEST_CASE("the manoeuvre plots draw the track and the yaw rate", "[svg]") {
  std::vector<Sample> run;
  for (int i = 0; i <= 100; ++i) {
    const double a = 0.05 * i;
    run.push_back({.t_s = 1.0 * i, .x_m = 300 * std::sin(a), .y_m = -300 * (1 - std::cos(a)),
                   .psi_rad = WrapToPi(-a), .r_rad_s = -0.05, .u_m_s = 15});
  }
  std::string svg, error, why;
  REQUIRE(TrackPlot({{"35 deg to starboard", run}}, "Turning circle").Render(&svg, &error));
  CHECK(WellFormed(svg, &why));
  std::map<std::string, int> lines;
  CHECK(PointsPerSeries(svg, &lines).at("35 deg to starboard") == 101);
  REQUIRE(YawRatePlot({{"35 deg to starboard", run}}, "Yaw rate").Render(&svg, &error));
  CHECK(WellFormed(svg, &why));
  CHECK_THAT(svg, Catch::Contains("(deg/s)"));
  REQUIRE(ZigZagPlot({"zig-zag", run}, "Zig-zag").Render(&svg, &error));
  CHECK(WellFormed(svg, &why));
  CHECK(PointsPerSeries(svg, &lines).size() == 2);
}

TEST_CASE("the tack plots draw heading, heel and rudder, and the speed in knots", "[svg]") {
  std::vector<Sample> run;
  for (int i = 0; i <= 60; ++i)
    run.push_back({.t_s = 1.0 * i, .psi_rad = DegToRad(74.0) * (1 - std::exp(-i / 4.0)), .u_m_s = 3.0,
                   .heel_rad = DegToRad(20.0 - 40.0 * (1 - std::exp(-i / 9.0)))});
  std::string svg, error, why;
  REQUIRE(TackAnglesPlot({"tack", run}, "Tack").Render(&svg, &error));
  CHECK(WellFormed(svg, &why));
  std::map<std::string, int> lines;
  const auto points = PointsPerSeries(svg, &lines);
  CHECK(points.size() == 3);
  CHECK(points.at("heel, positive to starboard") == 61);
  REQUIRE(SpeedPlot({{"tack", run}}, "Speed").Render(&svg, &error));
  CHECK(WellFormed(svg, &why));
  CHECK_THAT(svg, Catch::Contains("(kn)"));
}

}  // namespace
}  // namespace vsl::rt::manoeuvre
