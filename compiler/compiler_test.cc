// The JIT against the interpreter, and the symbolic Jacobian against central differences,
// for the vessels of tests/jit/ (every operation of the language); tests/all_vessels_test.cc
// does the same for every vessel of stdlib/ and models/ with the runtime's functions bound.
#include "compiler/compiler.h"
#include "compiler/oracle_check.h"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::unique_ptr<vsl::Compilation> Make() { return vsl::testing::MakeCompilation(); }

std::vector<std::string> AllVslFiles() { return vsl::testing::VslFilesUnder({"tests/jit"}); }

// fn(compilation, vessel) for every vessel each file declares itself (not those of its imports).
void ForEachVesselOf(const std::vector<std::string>& files,
                     const std::function<void(vsl::Compilation&, const vsl::VesselDesc&)>& fn) {
  for (const auto& file : files) {
    auto c = Make();
    INFO(file);
    REQUIRE(c->Load({file}));
    for (const auto& vd : c->program().vessels) {
      if (fs::path(vd.directory) != fs::path(file).parent_path()) continue;
      INFO("vessel " << vd.name);
      fn(*c, vd);
    }
  }
}

// Writes a source file into a fresh folder under the system's temporary directory.
fs::path WriteSource(const std::string& folder, const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / folder;
  fs::create_directories(dir);
  const fs::path file = dir / name;
  std::ofstream(file) << text;
  return file;
}

// area_of(a, b) = a^2 b with its partials (2ab, a^2), provided by a test as the runtime would;
// area_calls counts its calls, area_calls_with_partials those that asked for the partials (d
// is null where the caller reads none: the total).
int area_calls = 0, area_calls_with_partials = 0;
vsl::ExternBinding AreaOf() {
  vsl::ExternBinding b;
  b.fn = [](void*, const double* x, double* d) {
    ++area_calls;
    if (d) {
      ++area_calls_with_partials;
      d[0] = 2 * x[0] * x[1];
      d[1] = x[0] * x[0];
    }
    return x[0] * x[0] * x[1];
  };
  return b;
}

}  // namespace

TEST_CASE("JIT equals interpreter and the Jacobian equals central differences", "[jit]") {
  auto files = AllVslFiles();
  REQUIRE(!files.empty());
  int vessels = 0;
  vsl::testing::OracleCounts counts;
  ForEachVesselOf(files, [&](vsl::Compilation& c, const vsl::VesselDesc& vd) {
    vsl::VesselOptions jit_options, interp_options;
    jit_options.jacobian_params = interp_options.jacobian_params = {"*"};
    interp_options.interpret = true;
    auto jit = vsl::CompiledVessel::Build(c, vd.name, jit_options);
    auto interp = vsl::CompiledVessel::Build(c, vd.name, interp_options);
    REQUIRE(jit);
    REQUIRE(interp);
    ++vessels;
    vsl::testing::CheckAgainstOracle(*jit, *interp, 20, &counts);
  });
  CHECK(vessels > 0);
  // Tables and conditionals have kinks: a few entries fall on one.
  CHECK(counts.skipped <= counts.entries / 200);
}

TEST_CASE("a runtime function is called with its partials", "[jit]") {
  // f(a, b) = a^2 b with partials (2ab, a^2), provided by the test as the runtime would.
  auto c = Make();
  const fs::path file = WriteSource("vsl_extern_test", "extern.vsl",
                                    "extern area_of(a: m, b: m): m^3;\n"
                                    "module M { state z: m; state phi: rad; param k: N/m^3 = 2 N/m^3;\n"
                                    "  force in A = [0 N, 0 N, k * area_of(z, phi * 1 m)]; }\n"
                                    "vessel V { use M; }\n");
  REQUIRE(c->Load({file.string()}));
  const vsl::ExternBinding b = AreaOf();
  area_calls = 0;
  for (bool interpret : {false, true}) {
    vsl::VesselOptions o;
    o.externs["area_of"] = b;
    o.interpret = interpret;
    auto v = vsl::CompiledVessel::Build(*c, "V", o);
    REQUIRE(v);
    const auto& f = v->functions();
    std::vector<double> in(f.inputs.size(), 0.0), out(6), jac(6 * f.jacobian_cols());
    in[f.FindInput("z")] = 3;
    in[f.FindInput("phi")] = 0.5;
    area_calls_with_partials = 0;
    v->Total(in.data(), f.param_values.data(), out.data());
    CHECK(out[2] == Approx(2 * 9 * 0.5));
    CHECK(area_calls_with_partials == 0);  // the total reads no partial, and asks for none
    v->Jacobian(in.data(), f.param_values.data(), jac.data());
    CHECK(area_calls_with_partials > 0);
    int cols = f.jacobian_cols();
    CHECK(jac[2 * cols + f.FindInput("z")] == Approx(2 * 2 * 3 * 0.5));
    CHECK(jac[2 * cols + f.FindInput("phi")] == Approx(2 * 9));
  }
  CHECK(area_calls > 0);
  vsl::VesselOptions missing;
  CHECK_FALSE(vsl::CompiledVessel::Build(*c, "V", missing));
}

TEST_CASE("hypot keeps libm's range: no overflow, no underflow, infinities win over NaN", "[jit]") {
  // The JIT takes sqrt(u^2 + v^2) in the ordinary range and calls libm outside it.
  auto c = Make();
  const fs::path file = WriteSource("vsl_hypot_test", "hypot.vsl",
                                    "module H { state u: m/s; state v: m/s;\n"
                                    "  force in A = [hypot(u, v) * 1 N*s/m, 0 N, 0 N]; }\n"
                                    "vessel V { use H; }\n");
  REQUIRE(c->Load({file.string()}));
  vsl::VesselOptions o;
  auto v = vsl::CompiledVessel::Build(*c, "V", o);
  REQUIRE(v);
  const auto& f = v->functions();
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  const std::pair<double, double> cases[] = {{3, -4},      {1e200, 1e200}, {1e-200, -1e-200},
                                             {0, 0},       {-0.0, 1e-310}, {inf, nan},
                                             {1e308, 1e308}, {7.7, 0.01}};
  for (auto [a, b] : cases) {
    std::vector<double> in(f.inputs.size(), 0.0), out(6);
    in[f.FindInput("u")] = a;
    in[f.FindInput("v")] = b;
    v->Total(in.data(), f.param_values.data(), out.data());
    INFO("hypot(" << a << ", " << b << ")");
    const double expected = std::hypot(a, b);
    if (std::isinf(expected)) {
      CHECK(std::isinf(out[0]));
    } else {
      CHECK(out[0] == Approx(expected).epsilon(4e-16));
    }
  }
}

TEST_CASE("a grid table equals the clamped segments it replaced, in value and slope", "[jit]") {
  // The stdlib's uniform grids (`from x0 step dx: y0, ...`) were written as sums of clamped
  // segments y0 + sum_i (y_{i+1} - y_i) clamp((x - x0) / dx - i, 0, 1). Each table of the
  // DSYHS files the YD-41 reads is written out again in that form here, from its own text,
  // and both must give the same double and the same derivative everywhere, nodes and ends included.
  std::string text;
  for (const char* name : {"/stdlib/yacht/dsyhs.vsl", "/stdlib/yacht/appendages.vsl"}) {
    std::ifstream in(std::string(VSL_SOURCE_DIR) + name);
    text += std::string(std::istreambuf_iterator<char>(in), {});
  }
  const std::regex grid(R"(table (\w+)\((\w+): 1\): 1 \{ from ([^ ]+(?: deg)?) step ([^:]+): ([^}]*) \})");
  std::string src = "import \"" + std::string(VSL_SOURCE_DIR) + "/stdlib/yacht/dsyhs.vsl\";\nimport \"" +
                    std::string(VSL_SOURCE_DIR) + "/stdlib/yacht/appendages.vsl\";\n";
  std::vector<std::string> tables;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), grid); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1], x0 = (*it)[3], dx = (*it)[4];
    std::vector<std::string> ys;
    std::stringstream values((*it)[5]);
    for (std::string y; std::getline(values, y, ',');) ys.push_back(y);
    std::string sum = "(" + ys[0] + ")";
    for (size_t i = 0; i + 1 < ys.size(); ++i)
      sum += " + ((" + ys[i + 1] + ") - (" + ys[i] + ")) * clamp((x - " + x0 + ") / " + dx + " - " +
             std::to_string(i) + ", 0, 1)";
    src += "function " + name + "_segments(x: 1): 1 = " + sum + ";\n";
    src += "module M_" + name + " { state u: m/s; let x = u * (1 s/m);\n  force in A = [" + name + "(x) * 1 N, " +
           name + "_segments(x) * 1 N, 0 N]; }\nvessel V_" + name + " { use M_" + name + "; }\n";
    tables.push_back(name);
  }
  REQUIRE(tables.size() >= 40);
  auto c = Make();
  REQUIRE(c->Load({WriteSource("vsl_grid_test", "grids.vsl", src).string()}));
  int points = 0;
  for (const auto& name : tables) {
    INFO(name);
    auto v = vsl::CompiledVessel::Build(*c, "V_" + name, vsl::VesselOptions());
    REQUIRE(v);
    const auto& f = v->functions();
    const int cols = f.jacobian_cols(), u = f.FindInput("u");
    // Every node (x0 + i dx as the segments compute it), a quarter of a step either side, and the ends.
    for (int k = -8; k <= 4 * 16; ++k) {
      for (double x : {-0.05 + 0.0125 * k, 0.0 + 0.025 * k / 4.0, 0.125 + 0.025 * k / 4.0, 0.15 + 0.05 * k / 4.0,
                       0.1 + 0.05 * k / 4.0, 0.2 + 0.05 * k / 4.0, 0.475 + 0.025 * k / 4.0,
                       (5 * 3.14159265358979323846 / 180) * k / 4.0, (10 * 3.14159265358979323846 / 180) * k / 4.0}) {
        std::vector<double> in(f.inputs.size(), 0.0), out(6), jac(6 * cols);
        in[u] = x;
        v->Total(in.data(), f.param_values.data(), out.data());
        v->Jacobian(in.data(), f.param_values.data(), jac.data());
        INFO("x = " << x);
        CHECK(out[0] == out[1]);
        CHECK(jac[0 * cols + u] == jac[1 * cols + u]);
        ++points;
      }
    }
  }
  CHECK(points > 0);
}

namespace {
// Vessel V of a test source whose only input is u, for the JIT or the interpreter: At(x) is the
// total (six components) at u = x, and the whole Jacobian in *jac when jac is given.
struct OneInputVessel {
  std::unique_ptr<vsl::CompiledVessel> v;
  int cols = 0, u = -1;
  OneInputVessel(vsl::Compilation& c, bool interpret) {
    vsl::VesselOptions o;
    o.interpret = interpret;
    v = vsl::CompiledVessel::Build(c, "V", o);
    if (!v) return;
    cols = v->functions().jacobian_cols();
    u = v->functions().FindInput("u");
  }
  std::vector<double> At(double x, std::vector<double>* jac) const {
    const auto& f = v->functions();
    std::vector<double> in(f.inputs.size(), 0.0), out(6);
    in[u] = x;
    v->Total(in.data(), f.param_values.data(), out.data());
    if (jac) {
      jac->assign(6 * cols, 0.0);
      v->Jacobian(in.data(), f.param_values.data(), jac->data());
    }
    return out;
  }
};

// Loads the source (written under the temporary folder) and runs body on vessel V built for the
// JIT, then for the interpreter.
void ForJitAndInterpreter(const std::string& folder, const char* source,
                          const std::function<void(const OneInputVessel&)>& body) {
  auto c = Make();
  REQUIRE(c->Load({WriteSource(folder, folder + ".vsl", source).string()}));
  for (bool interpret : {false, true}) {
    INFO((interpret ? "interpreter" : "JIT"));
    OneInputVessel one(*c, interpret);
    REQUIRE(one.v);
    body(one);
  }
}
}  // namespace

TEST_CASE("pchip passes through its values, keeps their shape and is C1 at the nodes", "[jit]") {
  // pchip (Fritsch & Carlson 1980, the slopes of Fritsch & Butland 1984) on uniform grids, in the
  // JIT and the interpreter, against values worked by hand:
  //  - the YD-41's GZ 0, 0.40, 0.73, 0.96, 1.10, 1.24, 1.38 m at 0..60 deg (as a 0..60 grid): the
  //    slopes at 10 and 20 are 2 d0 d1 / (d0 + d1) = 0.0361644 and 0.0271071 per unit, so
  //    GZ(15) = (0.40 + 0.73) / 2 + 10 (0.0361644 - 0.0271071) / 8 = 0.5763216;
  //  - 0, 1, 1, 0 at 0..3: the secants 1, 0, -1 differ in sign, so the slopes at 1 and 2 are 0,
  //    the middle interval stays 1 exactly and nothing exceeds 1 (linear interpolation's bound);
  //    the end slope (3 d0 - d1) / 2 = 1.5, so the value at 0.5 is 1/2 + 1.5 / 8 = 0.6875;
  //  - two values are a line; outside the grid the end values hold, as grid()'s do.
  const char* source = R"(
module P { state u: m/s; let x = u * (1 s/m);
  force in A = [pchip(x, 0, 10, 0, 0.40, 0.73, 0.96, 1.10, 1.24, 1.38) * 1 N,
                pchip(x, 0, 1, 0, 1, 1, 0) * 1 N, pchip(x, 0, 1, 2, 5) * 1 N]; }
vessel V { use P; }
)";
  ForJitAndInterpreter("vsl_pchip_test", source, [](const OneInputVessel& one) {
    const int cols = one.cols, u = one.u;
    auto at = [&](double x, std::vector<double>* jac = nullptr) { return one.At(x, jac); };
    const double gz[] = {0, 0.40, 0.73, 0.96, 1.10, 1.24, 1.38};
    for (int k = 0; k <= 6; ++k) CHECK(at(10.0 * k)[0] == Approx(gz[k]).epsilon(1e-15).margin(1e-15));
    CHECK(at(15)[0] == Approx(0.565 + 10 * (2 * 0.040 * 0.033 / 0.073 - 2 * 0.033 * 0.023 / 0.056) / 8).epsilon(1e-14));
    CHECK(at(-5)[0] == 0.0);
    CHECK(at(75)[0] == Approx(1.38).epsilon(1e-15));
    // C1: the slope just left and just right of a node is the node's slope.
    const double slope[] = {2 * 0.040 * 0.033 / 0.073, 2 * 0.033 * 0.023 / 0.056};
    for (int k : {1, 2}) {
      for (double dx : {-1e-7, 0.0, 1e-7}) {
        std::vector<double> jac;
        at(10.0 * k + dx, &jac);
        INFO("node " << 10 * k << " + " << dx);
        CHECK(jac[0 * cols + u] == Approx(slope[k - 1]).epsilon(1e-6));
      }
    }
    CHECK(at(0.5)[1] == Approx(0.6875).epsilon(1e-15));
    for (int k = 0; k <= 300; ++k) {
      const double x = 1.0 + k / 300.0;  // the flat interval
      CHECK(at(x)[1] == Approx(1.0).epsilon(1e-15));
    }
    for (int k = 0; k <= 300; ++k) CHECK(at(3.0 * k / 300.0)[1] <= 1.0 + 1e-15);
    std::vector<double> jac;
    CHECK(at(0.3, &jac)[2] == Approx(2.9).epsilon(1e-15));
    CHECK(jac[2 * cols + u] == Approx(3.0).epsilon(1e-15));
    CHECK(at(-1)[2] == 2.0);
    CHECK(at(2)[2] == 5.0);
  });
}

// The DSYHS regressions are given at Froude-number nodes (0.05 apart) and the heel terms, the
// heeled wetted area, the effective draught and the GZ table at heel nodes (5 or 10 deg apart).
// Interpolated linearly, the resistance's slope jumped at every node (3.5 times steeper just
// above Fn 0.35 than just below, for the YD-41) and the righting moment's at 20 deg, and the
// VPP's optimisers parked on those kinks: the beat's speed stayed on Fn 0.35 over TWS 6-9 m/s and
// its heel on 20.0 deg (issue 17). Interpolated by pchip, the YD-41's forces are C1 across the
// nodes: the derivative just below a node equals the one just above.
TEST_CASE("the YD-41's forces are C1 across the DSYHS Froude and heel nodes and the GZ table's", "[jit]") {
  const std::string path = std::string(VSL_SOURCE_DIR) + "/models/yd41.vsl";
  auto c = Make();
  REQUIRE(c->Load({path}));
  auto v = vsl::CompiledVessel::Build(*c, "YD41", vsl::VesselOptions());
  REQUIRE(v);
  const auto& f = v->functions();
  const int cols = f.jacobian_cols(), u = f.FindInput("u"), phi = f.FindInput("phi");
  const double pi = 3.14159265358979323846, sqrt_gl = std::sqrt(9.80665 * 11.90);
  // d(row)/d(col) at the state (u, phi); no wind, no leeway.
  auto slope = [&](double u_ms, double phi_rad, int row, int col) {
    std::vector<double> in(f.inputs.size(), 0.0), jac(6 * cols);
    in[u] = u_ms;
    in[phi] = phi_rad;
    v->Jacobian(in.data(), f.param_values.data(), jac.data());
    return jac[row * cols + col];
  };
  // The module's water speed is sqrt(u^2 + (1 mm/s)^2): u at a node of Fn.
  for (double fn : {0.30, 0.35, 0.40, 0.45}) {
    const double un = std::sqrt(std::pow(fn * sqrt_gl, 2) - 1e-6);
    for (double heel_deg : {0.0, 20.0}) {
      INFO("Fn " << fn << ", heel " << heel_deg << " deg: dF_X/du");
      const double below = slope(un - 1e-7, heel_deg * pi / 180, 0, u), above = slope(un + 1e-7, heel_deg * pi / 180, 0, u);
      CHECK(below < 0);
      CHECK(above == Approx(below).epsilon(1e-4));
    }
  }
  // The interior nodes (Te's data end at 30 deg and are held beyond: a kink there remains).
  for (double node_deg : {10.0, 15.0, 20.0, 25.0}) {
    const double p = node_deg * pi / 180;
    for (int row : {0, 3}) {  // F_X (heeled resistance, wetted area, induced drag via Te) and M_X (GZ)
      INFO("heel node " << node_deg << " deg, row " << row << ": d/dphi at u = 3.7 m/s");
      const double below = slope(3.7, p - 1e-8, row, phi), above = slope(3.7, p + 1e-8, row, phi);
      CHECK(below != 0);
      CHECK(above == Approx(below).epsilon(1e-4));
    }
  }
  const double below = slope(3.7, pi / 6 - 1e-8, 3, phi), above = slope(3.7, pi / 6 + 1e-8, 3, phi);
  CHECK(above == Approx(below).epsilon(1e-4));  // GZ's 30 deg node
}

// A table of points declared `pchip` is read by pchip through its points, which need not be
// uniform (the slopes of Fritsch & Butland 1984 for unequal intervals, as MATLAB's pchip), in the
// JIT and the interpreter; worked by hand for 0, 1, 1.5 at 0, 1, 3 (h 1, 2; secants 1, 0.25):
//   m1 = (w1 + w2) / (w1 / d0 + w2 / d1), w1 = 2 h1 + h0 = 5, w2 = h1 + 2 h0 = 4: 9/21;
//   m0 = ((2 h0 + h1) d0 - h0 d1) / (h0 + h1) = 1.25; m2 = (5 (0.25) - 2) / 3 < 0, so 0;
//   y(2) = 1 + 0.5 (0.5) + 2 (m1 / 8) = 1.25 + 9/84; y(0.5) = 0.5 + (m0 - m1) / 8.
// `extrapolated` continues the end slopes (y(-1) = -1.25); a grid `from ... step` declared
// `pchip` is pchip()'s.
TEST_CASE("a pchip table of points is pchip through them, continuous in slope at the nodes", "[jit]") {
  const char* source = R"(
table nonuniform(x: 1): 1 pchip { 0: 0, 1: 1, 3: 1.5 }
module P { state u: m/s; let x = u * (1 s/m);
  table outside(x: 1): 1 pchip extrapolated { 0: 0, 1: 1, 3: 1.5 }
  table on_grid(x: 1): 1 pchip { from 0 step 10: 0, 0.40, 0.73, 0.96 }
  force in A = [nonuniform(x) * 1 N, outside(x) * 1 N, (on_grid(x) - pchip(x, 0, 10, 0, 0.40, 0.73, 0.96)) * 1 N]; }
vessel V { use P; }
)";
  ForJitAndInterpreter("vsl_pchip_table_test", source, [](const OneInputVessel& one) {
    const int cols = one.cols, u = one.u;
    auto at = [&](double x, std::vector<double>* jac = nullptr) { return one.At(x, jac); };
    const double m1 = 9.0 / 21.0;
    CHECK(at(0)[0] == 0.0);
    CHECK(at(1)[0] == Approx(1.0).epsilon(1e-15));
    CHECK(at(3)[0] == Approx(1.5).epsilon(1e-15));
    CHECK(at(2)[0] == Approx(1.25 + 9.0 / 84.0).epsilon(1e-14));
    CHECK(at(0.5)[0] == Approx(0.5 + (1.25 - m1) / 8).epsilon(1e-14));
    CHECK(at(-1)[0] == 0.0);
    CHECK(at(4)[0] == Approx(1.5).epsilon(1e-15));
    for (double dx : {-1e-7, 0.0, 1e-7}) {
      std::vector<double> jac;
      at(1 + dx, &jac);
      INFO("node 1 + " << dx);
      CHECK(jac[0 * cols + u] == Approx(m1).epsilon(1e-6));
      CHECK(jac[1 * cols + u] == Approx(m1).epsilon(1e-6));
    }
    std::vector<double> jac;
    CHECK(at(-1, &jac)[1] == Approx(-1.25).epsilon(1e-14));
    CHECK(jac[1 * cols + u] == Approx(1.25).epsilon(1e-14));
    CHECK(at(0, &jac)[1] == 0.0);
    CHECK(jac[1 * cols + u] == Approx(1.25).epsilon(1e-14));
    CHECK(at(3.5)[1] == Approx(1.5).epsilon(1e-15));  // the end slope is 0 here
    for (double x : {-3.0, 2.5, 7.0, 15.0, 22.0, 30.0, 41.0}) CHECK(at(x)[2] == Approx(0.0).margin(1e-15));
  });
}

// The ORC-style sail coefficients (Cl, Cd against AWA, KHEFF) and FCDMULT(flat) are tables of
// points. Read linearly, the sail force's slope jumped at every node, and the VPP's optimisers
// parked there: flat on FCDMULT's 0.95 node at 25 of the YD-41's 180 vpp_jib points, the kite's
// run on the same apparent wind angle at 7 and 8 m/s (issue 17). Read by pchip through the same
// values, the force is C1 across the nodes: the slope just below a node is the one just above.
TEST_CASE("the YD-41's sail force is C1 across the AWA nodes of its coefficients and FCDMULT's", "[jit]") {
  const std::string path = std::string(VSL_SOURCE_DIR) + "/models/yd41.vsl";
  auto c = Make();
  REQUIRE(c->Load({path}));
  vsl::VesselOptions o;
  o.jacobian_params = {"rig.flat"};
  auto v = vsl::CompiledVessel::Build(*c, "YD41", o);
  REQUIRE(v);
  const auto& f = v->functions();
  const int cols = f.jacobian_cols(), twa = f.FindInput("twa"), tws = f.FindInput("tws");
  const int flat_col = static_cast<int>(f.inputs.size());
  const double pi = 3.14159265358979323846;
  // The boat at rest, upright, no leeway: the apparent wind angle is the true one. row 0: F_X.
  auto slope = [&](const std::vector<double>& params, double twa_deg, int col) {
    std::vector<double> in(f.inputs.size(), 0.0), jac(6 * cols);
    in[tws] = 6.0;
    in[twa] = twa_deg * pi / 180;
    v->Jacobian(in.data(), params.data(), jac.data());
    return jac[0 * cols + col];
  };
  const vsl::VesselDesc& desc = *c->program().FindVessel("YD41");
  const double flat_nodes[] = {0.6, 0.8, 0.95};
  for (double node : flat_nodes) {
    const auto below = vsl::ParamValues(desc, {{"rig.flat", node - 1e-7}});
    const auto above = vsl::ParamValues(desc, {{"rig.flat", node + 1e-7}});
    INFO("flat node " << node << ": dF_X/dflat at AWA 40 deg");
    const double b = slope(below, 40, flat_col), a = slope(above, 40, flat_col);
    CHECK(b != 0);
    CHECK(a == Approx(b).epsilon(1e-4));
  }
  // Main and jib (the jib set) and the kite (spinnaker = 1, the PV kite set).
  const std::vector<double> jib_nodes = {27, 28, 50, 60, 90, 100, 120, 150};
  const std::vector<double> kite_nodes = {41, 50, 60, 67, 75, 100, 115, 130, 150, 170};
  for (double spinnaker : {0.0, 1.0}) {
    const auto params = vsl::ParamValues(desc, {{"rig.spinnaker", spinnaker}});
    for (double node : spinnaker == 0 ? jib_nodes : kite_nodes) {
      INFO("spinnaker " << spinnaker << ", AWA node " << node << " deg: dF_X/dtwa");
      const double b = slope(params, node - 1e-6, twa), a = slope(params, node + 1e-6, twa);
      CHECK(b != 0);
      CHECK(a == Approx(b).epsilon(1e-4));
    }
  }
}

// A run that reads a few of the Jacobian's input columns (VesselOptions::jacobian_inputs) gets
// exactly those, bit for bit as in the whole Jacobian, NaN in the others (never a plausible
// number), and the parameter columns whole; the interpreter the same.
TEST_CASE("a Jacobian restricted to some input columns computes those alone", "[jit]") {
  const std::string path = std::string(VSL_SOURCE_DIR) + "/models/yd41.vsl";
  auto c = Make();
  REQUIRE(c->Load({path}));
  for (bool interpret : {false, true}) {
    INFO((interpret ? "interpreter" : "JIT"));
    vsl::VesselOptions all, some;
    all.jacobian_params = some.jacobian_params = {"rig.flat", "crew.y"};
    all.interpret = some.interpret = interpret;
    some.jacobian_inputs = std::vector<std::string>{"u", "phi", "no_such_input"};
    auto whole = vsl::CompiledVessel::Build(*c, "YD41", all);
    auto part = vsl::CompiledVessel::Build(*c, "YD41", some);
    REQUIRE(whole);
    REQUIRE(part);
    const auto& f = whole->functions();
    const int cols = f.jacobian_cols();
    REQUIRE(part->functions().jacobian_cols() == cols);
    std::vector<double> in(f.inputs.size(), 0.0);
    in[f.FindInput("u")] = 3.1;
    in[f.FindInput("v")] = -0.2;
    in[f.FindInput("phi")] = 0.3;
    in[f.FindInput("tws")] = 6.0;
    in[f.FindInput("twa")] = 0.8;
    std::vector<double> a(6 * cols), b(6 * cols);
    whole->Jacobian(in.data(), f.param_values.data(), a.data());
    part->Jacobian(in.data(), f.param_values.data(), b.data());
    int kept = 0, nan = 0;
    for (int row = 0; row < 6; ++row)
      for (int col = 0; col < cols; ++col) {
        const size_t k = static_cast<size_t>(row * cols + col);
        const bool asked = col >= static_cast<int>(f.inputs.size()) || f.inputs[col].name == "u" ||
                           f.inputs[col].name == "phi";
        INFO("row " << row << ", column " << col);
        if (asked) {
          CHECK(b[k] == a[k]);
          ++kept;
        } else {
          CHECK(std::isnan(b[k]));
          ++nan;
        }
      }
    CHECK(kept == 6 * (2 + 2));
    CHECK(nan == 6 * (static_cast<int>(f.inputs.size()) - 2));
    // Something in the columns kept is not zero: the comparison above compares numbers.
    CHECK(a[0 * cols + f.FindInput("u")] != 0.0);
  }
}

// A nested test's derivative is a select of a select, which InstCombine makes a select of i1
// (`select i1 a, i1 b, i1 false`): the fast instruction selector of the "none" level passes on
// it and hands the rest of the block to SelectionDAG, so the JIT rewrites it as the `and` it
// stands for (KeepFastISelFriendly in jit.cc). The Jacobian (compiled at "none") must then
// hold no select of i1 while the total (at "less", where it is left) still does, and give the
// interpreter's numbers bit for bit in every combination of the two tests, NaN included.
TEST_CASE("a select of i1 is rewritten for the fast instruction selector, numbers unchanged", "[jit]") {
  auto c = Make();
  const fs::path file = WriteSource(
      "vsl_nested_test", "nested.vsl",
      "module N { state u: m/s; state v: m/s;\n"
      "  force in A = [(if u > 0 m/s then (if v < 1 m/s then u * v * 1 N*s^2/m^2 else 0 N) else 0 N), 0 N, 0 N]; }\n"
      "vessel V { use N; }\n");
  REQUIRE(c->Load({file.string()}));
  vsl::VesselOptions o, interp;
  o.keep_optimized_ir = true;
  interp.interpret = true;
  auto v = vsl::CompiledVessel::Build(*c, "V", o);
  auto oracle = vsl::CompiledVessel::Build(*c, "V", interp);
  REQUIRE(v);
  REQUIRE(oracle);
  const std::string& ir = v->optimized_ir();
  auto body = [&ir](const std::string& name) {
    const size_t at = ir.find("define void @" + name);
    REQUIRE(at != std::string::npos);
    return ir.substr(at, ir.find("\n}", at) - at);
  };
  const std::regex select_of_i1(R"(select i1 %[^,]+, i1 )");
  CHECK(std::regex_search(body("vsl_total"), select_of_i1));
  CHECK_FALSE(std::regex_search(body("vsl_jacobian"), select_of_i1));
  const auto& f = v->functions();
  const double values[] = {-1.0, -0.0, 0.0, 0.5, 1.0, 2.0, std::nan(""), HUGE_VAL};
  int nonzero = 0;
  for (double u : values)
    for (double w : values) {
      std::vector<double> in(f.inputs.size(), 0.0);
      in[f.FindInput("u")] = u;
      in[f.FindInput("v")] = w;
      const size_t n = 6 * static_cast<size_t>(f.jacobian_cols());
      std::vector<double> a(n, -7.0), b(n, -7.0);
      v->Jacobian(in.data(), f.param_values.data(), a.data());
      oracle->Jacobian(in.data(), f.param_values.data(), b.data());
      for (size_t k = 0; k < n; ++k) {
        INFO("u " << u << ", v " << w << ", entry " << k);
        CHECK((std::isnan(b[k]) ? std::isnan(a[k]) : a[k] == b[k]));
        nonzero += std::isfinite(a[k]) && a[k] != 0.0;
      }
    }
  CHECK(nonzero > 0);
}

// VesselOptions::optimize = false (no IR pass, the "none" code generation level everywhere) gives
// the numbers of the optimised build: no fast-math either way, so the same IEEE operations in
// the same order. Every operation of the language (tests/jit/) and a whole yacht (the YD-41,
// pchip tables, Hazen's model), all five entry points, the study laws, at random inputs and at
// the edges (zero, huge, infinite, NaN): equal bit for bit, NaN for NaN.
TEST_CASE("an unoptimised build computes the optimised build's numbers", "[jit]") {
  std::vector<std::string> files = AllVslFiles();
  // A whole yacht, and vessels of studies with laws.
  for (const char* more : {"/models/yd41.vsl", "/tests/models/oscillator.vsl", "/tests/models/thruster.vsl"})
    files.push_back(std::string(VSL_SOURCE_DIR) + more);
  long compared = 0, nonzero = 0, laws = 0;
  int vessels = 0;
  ForEachVesselOf(files, [&](vsl::Compilation& c, const vsl::VesselDesc& vd) {
    vsl::VesselOptions fast, slow;
    fast.jacobian_params = slow.jacobian_params = {"*"};
    for (const auto& st : c.program().studies)
      if (st.vessel == vd.name) fast.law_studies.push_back(st.name);
    slow.law_studies = fast.law_studies;
    fast.optimize = false;
    // The partials of the first two inputs (the runtime's are the accelerations): the fifth
    // entry point has code too.
    vsl::VesselOptions probe_options;
    probe_options.interpret = true;
    auto probe = vsl::CompiledVessel::Build(c, vd.name, probe_options);
    REQUIRE(probe);
    for (size_t i = 0; i < std::min<size_t>(2, probe->functions().inputs.size()); ++i) {
      fast.partial_inputs.push_back(probe->functions().inputs[i].name);
      slow.partial_inputs.push_back(probe->functions().inputs[i].name);
    }
    auto opt = vsl::CompiledVessel::Build(c, vd.name, slow);
    auto unopt = vsl::CompiledVessel::Build(c, vd.name, fast);
    REQUIRE(opt);
    REQUIRE(unopt);
    const auto& f = opt->functions();
    REQUIRE(opt->laws().size() == unopt->laws().size());
    laws += static_cast<long>(opt->laws().size());
    ++vessels;
    std::mt19937 rng(11);
    std::vector<std::vector<double>> states;
    for (int k = 0; k < 10; ++k) {
      std::vector<double> in(f.inputs.size() + 1);  // and t, for the laws
      for (size_t i = 0; i < f.inputs.size(); ++i) in[i] = vsl::testing::DrawInput(f.inputs[i], rng);
      in.back() = 2.5 * k;
      states.push_back(in);
    }
    for (double v : {0.0, -1e6, 1e300, HUGE_VAL, std::nan("")}) states.emplace_back(f.inputs.size() + 1, v);
    const std::vector<double>& p = f.param_values;
    for (const auto& in : states) {
      const size_t sizes[5] = {6, 6 * f.instance_names.size(), f.reports.size(), 6 * size_t(f.jacobian_cols()),
                               6 * size_t(opt->partial_columns())};
      for (int which = 0; which < 6; ++which) {
        const size_t n = which < 5 ? sizes[which] : opt->laws().size();
        std::vector<double> a(n, -7.0), b(n, -7.0);
        for (int e = 0; e < 2; ++e) {
          const vsl::CompiledVessel& v = e == 0 ? *opt : *unopt;
          double* out = (e == 0 ? a : b).data();
          if (which == 0) v.Total(in.data(), p.data(), out);
          if (which == 1) v.PerInstance(in.data(), p.data(), out);
          if (which == 2) v.Reports(in.data(), p.data(), out);
          if (which == 3) v.Jacobian(in.data(), p.data(), out);
          if (which == 4) v.Partials(in.data(), p.data(), out);
          if (which == 5)
            for (size_t k = 0; k < n; ++k) v.Law(static_cast<int>(k), in.data(), out + k);
        }
        for (size_t k = 0; k < n; ++k) {
          INFO("entry point " << which << ", output " << k << ", input[0] " << in[0]);
          CHECK((std::isnan(a[k]) ? std::isnan(b[k]) : a[k] == b[k]));
          ++compared;
          nonzero += std::isfinite(a[k]) && a[k] != 0.0;
        }
      }
    }
  });
  {
    // And the switch does switch: the passes shorten the YD-41's code, which the unoptimised build keeps
    // as emitted.
    auto c = Make();
    REQUIRE(c->Load({std::string(VSL_SOURCE_DIR) + "/models/yd41.vsl"}));
    vsl::VesselOptions o;
    o.keep_optimized_ir = true;
    auto opt = vsl::CompiledVessel::Build(*c, "YD41", o);
    o.optimize = false;
    auto unopt = vsl::CompiledVessel::Build(*c, "YD41", o);
    REQUIRE(opt);
    REQUIRE(unopt);
    auto lines = [](const std::string& s) { return std::count(s.begin(), s.end(), '\n'); };
    INFO("IR lines: " << lines(opt->optimized_ir()) << " optimised, " << lines(unopt->optimized_ir()) << " unoptimised");
    CHECK(lines(unopt->optimized_ir()) > lines(opt->optimized_ir()));
  }
  std::printf("unoptimised against optimised: %d vessels, %ld numbers (%ld laws)\n", vessels, compared, laws);
  CHECK(vessels >= 5);
  CHECK(laws > 0);
  // Numbers were compared, not only zeros and NaN.
  CHECK(nonzero > compared / 10);
}

TEST_CASE("a study's laws are compiled with its vessel: values, dimensions, runtime functions", "[jit][laws]") {
  // push(t, z, w) = 3 N / 2 + area_of(z, 2 z) * 1 N/m^3 from t = 1 s on, -w * 1 N*s/m before;
  // area_of(a, b) = a^2 b as in the test above; k is a parameter set by a law of its own.
  const char* source = R"(
extern area_of(a: m, b: m): m^3;
const c0 = 3 N;
function half(x: N): N = x / 2;
module M { state z: m; state w: m/s; control push: N; param k: N/m = 10 N/m;
  force in A = [0 N, 0 N, push - k * z]; }
vessel V { mass = 1 t; gyradius = [1 m, 1 m, 1 m]; use M as m; }
vessel W { use M; }
study s on V { mode = instationary;
  law push = if t >= 1 s then half(c0) + area_of(z, 2 * z) * 1 N/m^3 else -w * 1 N*s/m;
  law m.k = 20 N/m + 1 N/m/s * t; }
study quiet on V { mode = instationary; }
study other on W { mode = instationary; law push = 7 N; }
)";
  auto c = Make();
  REQUIRE(c->Load({WriteSource("vsl_laws_test", "laws.vsl", source).string()}));
  const vsl::ExternBinding area = AreaOf();
  for (bool interpret : {false, true}) {
    INFO((interpret ? "interpreted" : "compiled"));
    vsl::VesselOptions o;
    o.externs["area_of"] = area;
    o.interpret = interpret;
    o.law_studies = {"quiet", "s"};
    auto v = vsl::CompiledVessel::Build(*c, "V", o);
    REQUIRE(v);
    REQUIRE(v->laws().size() == 2);
    CHECK(v->FindLaw("s", 0) == 0);
    CHECK(v->FindLaw("s", 1) == 1);
    CHECK(v->FindLaw("s", 2) == -1);
    CHECK(v->FindLaw("other", 0) == -1);
    CHECK(v->laws()[0].target == "push");
    const vsl::Dimension N = vsl::Dimension::Mass() * vsl::Dimension::Length() /
                             (vsl::Dimension::Time() * vsl::Dimension::Time());
    CHECK(v->laws()[0].dim == N);
    CHECK(v->laws()[1].target == "m.k");
    CHECK(v->laws()[1].dim == N / vsl::Dimension::Length());
    const auto& f = v->functions();
    std::vector<double> in(f.inputs.size() + 1, 0.0);
    in[f.FindInput("z")] = 0.5;
    in[f.FindInput("w")] = -0.25;
    double push = 0, k = 0;
    in.back() = 0.5;  // t
    v->Law(0, in.data(), &push);
    v->Law(1, in.data(), &k);
    CHECK(push == 0.25);
    CHECK(k == 20.5);
    in.back() = 1.0;
    v->Law(0, in.data(), &push);
    CHECK(push == 1.5 + 0.25 * 1.0);
  }
  // Laws are compiled only when asked for, and only with the vessel of their study.
  CHECK(vsl::CompiledVessel::Build(*c, "V", [&] {
          vsl::VesselOptions o;
          o.externs["area_of"] = area;
          return o;
        }())->laws().empty());
  vsl::VesselOptions wrong;
  wrong.law_studies = {"other"};
  wrong.externs["area_of"] = area;
  CHECK_FALSE(vsl::CompiledVessel::Build(*c, "V", wrong));
  // A law's runtime function must be bound like the vessel's own.
  vsl::VesselOptions unbound;
  unbound.law_studies = {"s"};
  CHECK_FALSE(vsl::CompiledVessel::Build(*c, "V", unbound));
}
