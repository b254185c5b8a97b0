// The compiled-code cache (object_cache.h) must never give stale or wrong code: a changed
// literal, a changed import and another build of the compiler each compile again; a damaged
// entry is found and replaced; writers racing for one entry both succeed; an unusable folder
// costs only time; and the code loaded from the cache computes exactly what compiled code does.
#include "compiler/object_cache.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "compiler/compiler.h"
#include "compiler/jit.h"
#include "compiler/vessel_graph.h"

namespace fs = std::filesystem;

namespace {

struct Folder {
  fs::path path;
  explicit Folder(const std::string& name) : path(fs::temp_directory_path() / ("vsl_cache_test_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() { fs::remove_all(path); }
};

const char* kModule = R"(
module Spring {
  param k: N/m = 1200 N/m;
  state z: m;
  state w: m/s;
  force in A = [0 N, 0 N, -k * z - 40 N*s/m * w * abs(w) / (1 m/s) + 3 N * sin(z / (1 m))];
}
)";

std::string Vessel(double mass_t) {
  return "import \"spring.vsl\";\nvessel Box {\n  mass = " + std::to_string(mass_t) +
         " t;\n  use Spring as spring;\n}\n";
}

struct Built {
  std::unique_ptr<vsl::Compilation> c;
  std::unique_ptr<vsl::CompiledVessel> v;
  std::vector<std::string> notices;
};

Built Build(const fs::path& file, const std::string& cache, const vsl::VesselOptions& options) {
  Built b;
  vsl::CompileOptions o = vsl::CompileOptions::WithStdlib(std::string(VSL_SOURCE_DIR) + "/stdlib");
  o.code_cache = cache;
  b.c = std::make_unique<vsl::Compilation>(o, [&b](const vsl::Diagnostic& d) { b.notices.push_back(d.message); });
  REQUIRE(b.c->Load({file.string()}));
  b.v = vsl::CompiledVessel::Build(*b.c, "Box", options);
  REQUIRE(b.v);
  return b;
}

Built Build(const fs::path& file, const std::string& cache, const std::vector<std::string>& law_studies = {}) {
  vsl::VesselOptions options;
  options.law_studies = law_studies;
  return Build(file, cache, options);
}

// Every output of every entry point at a few states.
std::vector<double> Outputs(const vsl::CompiledVessel& v) {
  const auto& f = v.functions();
  std::vector<double> all;
  for (double z : {-0.3, 0.0, 0.7})
    for (double w : {-1.1, 0.4}) {
      std::vector<double> in(f.inputs.size(), 0.0);
      if (int s = f.FindInput("z"); s >= 0) in[s] = z;
      if (int s = f.FindInput("w"); s >= 0) in[s] = w;
      std::vector<double> total(6), jacobian(6 * f.jacobian_cols());
      v.Total(in.data(), f.param_values.data(), total.data());
      v.Jacobian(in.data(), f.param_values.data(), jacobian.data());
      all.insert(all.end(), total.begin(), total.end());
      all.insert(all.end(), jacobian.begin(), jacobian.end());
    }
  return all;
}

// Outputs and the partials, bit for bit (a column not asked for is NaN, and NaN != NaN).
std::vector<uint64_t> Bits(const vsl::CompiledVessel& v) {
  std::vector<double> all = Outputs(v);
  const auto& f = v.functions();
  std::vector<double> in(f.inputs.size(), 0.5), partials(6 * v.partial_columns());
  v.Partials(in.data(), f.param_values.data(), partials.data());
  all.insert(all.end(), partials.begin(), partials.end());
  std::vector<uint64_t> bits(all.size());
  std::memcpy(bits.data(), all.data(), all.size() * sizeof(double));
  return bits;
}

int Entries(const fs::path& folder) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".o") ++n;
  return n;
}

}  // namespace

TEST_CASE("the second build of a vessel is loaded from the cache and computes the same numbers", "[cache]") {
  Folder sources("sources_same"), cache("same");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  const std::vector<double> uncached = Outputs(*Build(sources.path / "box.vsl", "").v);
  Built cold = Build(sources.path / "box.vsl", cache.path.string());
  CHECK_FALSE(cold.v->from_cache());
  CHECK(Entries(cache.path) == 3);  // the inner-loop, the per-point and the Jacobian's group
  Built warm = Build(sources.path / "box.vsl", cache.path.string());
  CHECK(warm.v->from_cache());
  CHECK(warm.notices.empty());
  // Bit for bit: the same object code.
  CHECK(Outputs(*cold.v) == uncached);
  CHECK(Outputs(*warm.v) == uncached);
}

TEST_CASE("a changed literal in an import compiles again; a changed parameter does not need to", "[cache]") {
  Folder sources("sources_changed"), cache("changed");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  Build(sources.path / "box.vsl", cache.path.string());
  // The mass is not in the force code: the same object code, rightly shared.
  std::ofstream(sources.path / "box.vsl") << Vessel(42);
  CHECK(Build(sources.path / "box.vsl", cache.path.string()).v->from_cache());
  // A parameter's default is passed at each call, not compiled in: the same code again, with
  // the new value.
  std::string changed = kModule;
  changed.replace(changed.find("1200"), 4, "1201");
  std::ofstream(sources.path / "spring.vsl") << changed;
  Built b = Build(sources.path / "box.vsl", cache.path.string());
  CHECK(b.v->from_cache());
  const auto& f = b.v->functions();
  std::vector<double> in(f.inputs.size(), 0.0), out(6);
  in[f.FindInput("z")] = 1.0;
  in[f.FindInput("w")] = 1.0;
  b.v->Total(in.data(), f.param_values.data(), out.data());
  CHECK(out[2] == Approx(-1201.0 - 40.0 + 3.0 * std::sin(1.0)));
  // A literal of an expression in the imported module changes the code.
  changed.replace(changed.find("40 N*s/m"), 2, "41");
  std::ofstream(sources.path / "spring.vsl") << changed;
  Built c = Build(sources.path / "box.vsl", cache.path.string());
  CHECK_FALSE(c.v->from_cache());
  c.v->Total(in.data(), c.v->functions().param_values.data(), out.data());
  CHECK(out[2] == Approx(-1201.0 - 41.0 + 3.0 * std::sin(1.0)));
}

// A warm run loads the Jacobian's code without differentiating (its key is the graph before
// differentiation and the columns asked for): a change of the columns alone, which leaves the
// total's code as it was, must still compile the Jacobian again.
TEST_CASE("other Jacobian columns compile again; the same ones are loaded", "[cache]") {
  Folder sources("sources_columns"), cache("columns");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  const fs::path file = sources.path / "box.vsl";
  vsl::VesselOptions z_only, w_only, every, partials, with_param;
  z_only.jacobian_inputs = std::vector<std::string>{"z"};
  w_only.jacobian_inputs = std::vector<std::string>{"w"};
  partials.jacobian_inputs = std::vector<std::string>{"z"};
  partials.partial_inputs = {"w"};
  with_param.jacobian_inputs = std::vector<std::string>{"z"};
  with_param.jacobian_params = {"spring.k"};
  int entries = 0, run = 0;
  for (const vsl::VesselOptions* o : {&z_only, &w_only, &every, &partials, &with_param}) {
    INFO("options " << run++);
    const std::vector<uint64_t> uncached = Bits(*Build(file, "", *o).v);
    Built cold = Build(file, cache.path.string(), *o);
    CHECK_FALSE(cold.v->from_cache());
    Built warm = Build(file, cache.path.string(), *o);
    CHECK(warm.v->from_cache());
    CHECK(Bits(*cold.v) == uncached);
    CHECK(Bits(*warm.v) == uncached);
    // The per-point group is always shared, the total's while the partials are the same
    // (none, or w's); the Jacobian's group is new each time.
    const int now = Entries(cache.path);
    CHECK(now == entries + (o == &z_only ? 3 : o == &partials ? 2 : 1));
    entries = now;
  }
  // The columns themselves, loaded from the cache: d F_Z / d z = -k - 3 N/m cos(z), and
  // d F_Z / d k = -z; a column not asked for is NaN.
  const auto& f = Build(file, cache.path.string(), with_param).v->functions();
  Built b = Build(file, cache.path.string(), with_param);
  REQUIRE(b.v->from_cache());
  std::vector<double> in(f.inputs.size(), 0.0), jacobian(6 * f.jacobian_cols());
  in[f.FindInput("z")] = 0.25;
  in[f.FindInput("w")] = 0.5;
  b.v->Jacobian(in.data(), f.param_values.data(), jacobian.data());
  const int cols = f.jacobian_cols();
  CHECK(jacobian[2 * cols + f.FindInput("z")] == Approx(-1200.0 + 3.0 * std::cos(0.25)));
  CHECK(std::isnan(jacobian[2 * cols + f.FindInput("w")]));
  CHECK(jacobian[2 * cols + static_cast<int>(f.inputs.size())] == Approx(-0.25));
  Built p = Build(file, cache.path.string(), partials);
  REQUIRE(p.v->from_cache());
  std::vector<double> partial(6);
  p.v->Partials(in.data(), f.param_values.data(), partial.data());
  CHECK(partial[2] == Approx(-40.0 * 2 * 0.5));
}

TEST_CASE("a study's laws are cached apart: the vessel's code is the same with them", "[cache][laws]") {
  Folder sources("sources_laws"), cache("laws");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  const std::string study = "study s on Box { mode = instationary; law spring.k = 1000 N/m + 10 N/m^2 * z; }\n";
  std::ofstream(sources.path / "box.vsl") << Vessel(41) + study;
  Build(sources.path / "box.vsl", cache.path.string());
  CHECK(Entries(cache.path) == 3);
  // The laws' module is the one new entry: the vessel's three are found, as without laws.
  Built cold = Build(sources.path / "box.vsl", cache.path.string(), {"s"});
  CHECK_FALSE(cold.v->from_cache());
  CHECK(Entries(cache.path) == 4);
  Built warm = Build(sources.path / "box.vsl", cache.path.string(), {"s"});
  CHECK(warm.v->from_cache());
  std::vector<double> in(warm.v->functions().inputs.size() + 1, 0.0);
  in[warm.v->functions().FindInput("z")] = 0.5;
  double k = 0;
  warm.v->Law(0, in.data(), &k);
  CHECK(k == 1005.0);
  // An edited law compiles its own module again, and only that.
  std::string edited = study;
  edited.replace(edited.find("1000"), 4, "1001");
  std::ofstream(sources.path / "box.vsl") << Vessel(41) + edited;
  Built changed = Build(sources.path / "box.vsl", cache.path.string(), {"s"});
  CHECK_FALSE(changed.v->from_cache());
  CHECK(Entries(cache.path) == 5);
  changed.v->Law(0, in.data(), &k);
  CHECK(k == 1006.0);
}

TEST_CASE("another build of the compiler does not load this one's code", "[cache]") {
  Folder sources("sources_salt"), cache("salt");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  Built b = Build(sources.path / "box.vsl", "");
  vsl::VesselFunctions f;
  vsl::VesselGraph g;
  REQUIRE(vsl::BuildVesselFunctions(b.c->program(), *b.c->program().FindVessel("Box"), {}, &f, &g, b.c->diagnostics()));
  std::vector<vsl::FunctionSpec> specs = {{"vsl_total", g.total}};
  std::string error;
  vsl::ObjectCodeCache this_build(cache.path.string(), nullptr), other_build(cache.path.string(), nullptr, "another compiler");
  REQUIRE(vsl::Jit::Compile(g.graph, specs, {}, &error, nullptr, {}, &this_build));
  auto again = vsl::Jit::Compile(g.graph, specs, {}, &error, nullptr, {}, &this_build);
  REQUIRE(again);
  CHECK(again->from_cache());
  auto other = vsl::Jit::Compile(g.graph, specs, {}, &error, nullptr, {}, &other_build);
  REQUIRE(other);
  CHECK_FALSE(other->from_cache());
}

TEST_CASE("a truncated or altered entry is found, reported and compiled again", "[cache]") {
  Folder sources("sources_damaged"), cache("damaged");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  const std::vector<double> expected = Outputs(*Build(sources.path / "box.vsl", cache.path.string()).v);
  for (const char* damage : {"truncate", "flip"}) {
    INFO(damage);
    for (const auto& e : fs::directory_iterator(cache.path)) {
      const auto size = fs::file_size(e.path());
      if (std::string(damage) == "truncate") {
        fs::resize_file(e.path(), size / 2);
      } else {
        std::fstream file(e.path(), std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(static_cast<std::streamoff>(size - 10));
        file.put('\x5a');
      }
    }
    Built b = Build(sources.path / "box.vsl", cache.path.string());
    CHECK_FALSE(b.v->from_cache());
    REQUIRE_FALSE(b.notices.empty());
    CHECK(b.notices[0].find("damaged") != std::string::npos);
    CHECK(Outputs(*b.v) == expected);
    // Replaced by a good entry.
    CHECK(Build(sources.path / "box.vsl", cache.path.string()).v->from_cache());
  }
}

TEST_CASE("builds racing to fill one entry all succeed", "[cache]") {
  Folder sources("sources_race"), cache("race");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  // Catch's assertions are not for threads: each thread only builds and evaluates.
  std::vector<std::vector<double>> results(4);
  std::vector<int> built(results.size(), 0);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < results.size(); ++i)
    threads.emplace_back([&, i] {
      vsl::CompileOptions o = vsl::CompileOptions::WithStdlib(std::string(VSL_SOURCE_DIR) + "/stdlib");
      o.code_cache = cache.path.string();
      vsl::Compilation c(o);
      if (!c.Load({(sources.path / "box.vsl").string()})) return;
      auto v = vsl::CompiledVessel::Build(c, "Box", {});
      if (!v) return;
      built[i] = 1;
      const auto& f = v->functions();
      std::vector<double> in(f.inputs.size(), 0.25), out(6);
      v->Total(in.data(), f.param_values.data(), out.data());
      results[i] = out;
    });
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < results.size(); ++i) {
    CHECK(built[i] == 1);
    CHECK(results[i] == results[0]);
  }
  CHECK(Entries(cache.path) == 3);
  int temporaries = 0;
  for (const auto& e : fs::directory_iterator(cache.path)) temporaries += e.path().extension() == ".tmp";
  CHECK(temporaries == 0);
}

TEST_CASE("an unusable cache folder costs time, not the run", "[cache]") {
  Folder sources("sources_unusable"), blocker("unusable");
  std::ofstream(sources.path / "spring.vsl") << kModule;
  std::ofstream(sources.path / "box.vsl") << Vessel(41);
  // A folder below a regular file cannot be made, even by root.
  std::ofstream(blocker.path / "file") << "not a folder";
  Built b = Build(sources.path / "box.vsl", (blocker.path / "file" / "vsl").string());
  CHECK_FALSE(b.v->from_cache());
  REQUIRE(b.notices.size() >= 1);
  CHECK(b.notices[0].find("cannot create the compiled-code cache folder") != std::string::npos);
  CHECK(b.c->diagnostics().error_count() == 0);
}

TEST_CASE("the cache keeps under its size cap, dropping the least recently used", "[cache]") {
  Folder cache("cap");
  vsl::ObjectCodeCache small(cache.path.string(), nullptr, "salt", 2500);
  const std::string object(1000, 'x');
  small.Store(std::string(64, 'a'), object);
  small.Store(std::string(64, 'b'), object);
  // Make 'a' the more recently used one.
  fs::last_write_time(cache.path / (std::string(64, 'b') + ".o"), fs::file_time_type::clock::now() - std::chrono::hours(1));
  REQUIRE(small.Load(std::string(64, 'a')));
  small.Store(std::string(64, 'c'), object);
  CHECK(fs::exists(cache.path / (std::string(64, 'a') + ".o")));
  CHECK_FALSE(fs::exists(cache.path / (std::string(64, 'b') + ".o")));
  CHECK(fs::exists(cache.path / (std::string(64, 'c') + ".o")));
  int removed = 0;
  std::string error;
  REQUIRE(vsl::ObjectCodeCache::Clear(cache.path.string(), &removed, &error));
  CHECK(removed == 2);
}
