#include "runtime/base/table.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <random>
#include <sstream>

#include <catch2/catch.hpp>
#include <fmt/format.h>

namespace vsl::base {
namespace {

TEST_CASE("CSV header names units; angles are written in degrees", "[table]") {
  Table t;
  for (const char* n : {"t", "z", "phi", "u", "p", "udot", "rdot", "rudder"})
    t.columns.push_back(ColumnFor(n));
  t.rows.push_back({0.5, -0.25, std::numbers::pi / 6, 3.0, 0.01, 0.2, 1.0, 0.1});
  t.rows.push_back({1.0, NAN, 0.0, 3.5, 0.0, 0.0, 0.0, 0.0});
  std::ostringstream out;
  std::string error;
  REQUIRE(WriteCsv(t, out, &error));
  std::istringstream in(out.str());
  std::string header, row1, row2;
  std::getline(in, header);
  std::getline(in, row1);
  std::getline(in, row2);
  CHECK(header == "t_s,z_m,phi_deg,u_m_s,p_deg_s,udot_m_s2,rdot_deg_s2,rudder_SI");
  // 30 degrees, 0.573 deg/s, 57.3 deg/s^2.
  std::istringstream cells(row1);
  std::vector<double> v;
  for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
  REQUIRE(v.size() == 8);
  CHECK(v[2] == Approx(30.0).epsilon(1e-14));
  CHECK(v[4] == Approx(0.5729577951308232));
  CHECK(v[6] == Approx(57.29577951308232));
  CHECK(v[1] == -0.25);
  CHECK(row2.substr(0, 8) == "1,nan,0,");
}

TEST_CASE("JSON table round-trips and writes NaN as null", "[table]") {
  Table t;
  t.columns = {ColumnFor("t"), ColumnFor("psi"), {"M_X", "N*m", 1.0}};
  t.rows = {{0.0, std::numbers::pi, 12.5}, {0.1, NAN, -1.0}};
  const nlohmann::json j = nlohmann::json::parse(TableToJson(t).dump());
  CHECK(j["columns"][1]["header"] == "psi_deg");
  CHECK(j["columns"][2]["header"] == "M_X_Nm");
  CHECK(j["columns"][2]["unit"] == "N*m");
  CHECK(j["rows"][0][1].get<double>() == Approx(180.0));
  CHECK(j["rows"][1][1].is_null());
  CHECK(j["rows"][1][2].get<double>() == -1.0);
}

TEST_CASE("A malformed table is refused", "[table]") {
  Table t;
  t.columns = {ColumnFor("t"), ColumnFor("t")};
  std::string error;
  CHECK_FALSE(t.IsValid(&error));
  CHECK_THAT(error, Catch::Contains("two columns named 't_s'"));
  t.columns = {ColumnFor("t")};
  t.rows = {{1.0, 2.0}};
  std::ostringstream out;
  CHECK_FALSE(WriteCsv(t, out, &error));
  CHECK_THAT(error, Catch::Contains("Row 0 has 2 values"));
  CHECK_FALSE(WriteCsvFile(Table{}, "/nonexistent-dir/x.csv", &error));
  CHECK(error == "cannot write '/nonexistent-dir/x.csv': the folder '/nonexistent-dir' does not exist");
  t.rows = {{0.0}};
  CHECK(WriteCsvFile(t, "/dev/null", &error));
  CHECK_FALSE(WriteCsvFile(t, "/dev/full", &error));
  CHECK(error == "cannot write '/dev/full': No space left on device");
}

TEST_CASE("No negative zero is written", "[table]") {
  Table t;
  t.columns = {ColumnFor("t"), ColumnFor("psi")};
  t.rows = {{0.0, -0.0}};
  std::ostringstream out;
  std::string error;
  REQUIRE(WriteCsv(t, out, &error));
  CHECK(out.str() == "t_s,psi_deg\n0,0\n");
  CHECK(TableToJson(t)["rows"].dump() == "[[0.0,0.0]]");
}

// The series writer lays out the shortest digits itself (table.cc says why); every bundled
// series was written by fmt's "{}" before, and must stay byte for byte what it was.
TEST_CASE("The shortest CSV number is spelt as fmt's {} spells it", "[table]") {
  long differing = 0;
  std::string first;
  auto check = [&](double v) {
    if (!std::isfinite(v)) return;
    const std::string ours = FormatCsvNumber(v, kSeriesCsv), theirs = fmt::format("{}", v == 0 ? 0.0 : v);
    if (ours != theirs && differing++ == 0) first = theirs + " written as " + ours;
  };
  std::mt19937_64 rng(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 200000; ++i) {
    const uint64_t bits = rng();
    double any;
    std::memcpy(&any, &bits, sizeof any);
    check(any);                                                          // every exponent
    check(std::ldexp(unit(rng), static_cast<int>(rng() % 128) - 64));  // the range of results
    check(std::round(unit(rng) * 1e6) / std::pow(10.0, static_cast<int>(rng() % 24)));  // short decimals
    check(std::round(unit(rng) * 1e4) * std::pow(10.0, static_cast<int>(rng() % 20)));  // integers
  }
  // Where the notation changes (1e-5 | 1e-4, 1e15 | 1e16), the extremes, and their neighbours.
  for (int k = -324; k <= 308; ++k)
    for (double m : {1.0, 1.5, 2.5, 9.999999999999998}) {
      const double x = m * std::pow(10.0, k);
      for (double y : {x, -x, std::nextafter(x, 0.0), std::nextafter(x, INFINITY)}) check(y);
    }
  for (double y : {5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, 123456789012345678.0, 0.1, 100.0})
    check(y);
  INFO(first);
  CHECK(differing == 0);
  CHECK(FormatCsvNumber(-1.526455037728378e-05, kSeriesCsv) == "-1.526455037728378e-05");
  CHECK(FormatCsvNumber(1e16, kSeriesCsv) == "1e+16");
  CHECK(FormatCsvNumber(1e15, kSeriesCsv) == "1000000000000000");
  CHECK(FormatCsvNumber(1e-300, kSeriesCsv) == "1e-300");
  CHECK(FormatCsvNumber(0.0001, kSeriesCsv) == "0.0001");
  CHECK(FormatCsvNumber(7.7175, kSeriesCsv) == "7.7175");
}

TEST_CASE("Each CSV format keeps its own spelling of numbers and NaN", "[table]") {
  const CsvFormat hydrostatics = {CsvFormat::Digits::kSignificant10, CsvFormat::NonFinite::kEmpty};
  CHECK(FormatCsvNumber(1.0 / 3.0, kSeriesCsv) == "0.3333333333333333");
  CHECK(FormatCsvNumber(1.0 / 3.0, kStudyCsv) == "0.3333333333");
  CHECK(FormatCsvNumber(-0.0, kSeriesCsv) == "0");
  CHECK(FormatCsvNumber(-0.0, kStudyCsv) == "0");
  CHECK(FormatCsvNumber(NAN, kSeriesCsv) == "nan");
  CHECK(FormatCsvNumber(-INFINITY, kSeriesCsv) == "-inf");
  CHECK(FormatCsvNumber(INFINITY, kStudyCsv) == "nan");
  CHECK(FormatCsvNumber(NAN, hydrostatics) == "");
  Table t;
  t.columns = {"a_m", {"phi", "deg", 2.0}};
  t.rows = {{1.5, 0.25}};
  CHECK(t.ColumnIndex("phi_deg") == 1);
  CHECK(t.At(0, "phi_deg") == 0.25);  // stored, not scaled
  CHECK(TableToCsv(t, hydrostatics) == "a_m,phi_deg\n1.5,0.5\n");
}

}  // namespace
}  // namespace vsl::base
