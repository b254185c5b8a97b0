// `vsl` as a user runs it, for what reaches the disk: a full disk, an unwritable place found
// before the run, Ctrl-C and SIGTERM in the middle of a simulation and of a sweep (the old file
// untouched, or a whole file marked partial, and exit 2), a run too long to hold, and the
// columns of `simulate --forces`.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include "nlohmann/json.hpp"
#include "tests/scratch_folder.h"

namespace fs = std::filesystem;

namespace {

struct Run {
  int status = -1;  // the exit code, or 128 + the signal that ended it
  std::string out, err;
  double seconds = 0;
};

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh folder per test.
struct Scratch : vsl::testing::ScratchFolder {
  Scratch() : ScratchFolder("vsl_outputs_test") {}
  size_t Count() const { return std::distance(fs::directory_iterator(dir), fs::directory_iterator()); }
};

// CPU seconds the process has used (user and system), from /proc/PID/stat; -1 once it is gone.
double CpuSeconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat;
  if (!std::getline(in, stat)) return -1;
  // The fields after the command name (in parentheses, which may hold spaces): 14 and 15 are
  // utime and stime.
  std::istringstream fields(stat.substr(stat.rfind(')') + 2));
  std::string f;
  double ticks = 0;
  for (int k = 3; k <= 15 && fields >> f; ++k)
    if (k >= 14) ticks += std::stod(f);
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

// When to send a signal: after `wall` seconds, or once the process has used `cpu` seconds of
// CPU, which on a loaded machine says better than the clock that it is in the middle of its run.
struct Signal {
  int number = 0;
  double wall = 0, cpu = 0;
};

// Runs `vsl args...` in the source folder, sending `signal` if one is given; its standard
// output goes to `stdout_to` if one is named.
Run Vsl(const std::vector<std::string>& args, Signal signal = {}, const std::string& stdout_to = "") {
  Scratch io;
  const std::string out = stdout_to.empty() ? io / "out" : stdout_to, err = io / "err";
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(VSL_SOURCE_DIR) != 0) _exit(126);
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | (stdout_to.empty() ? O_TRUNC : 0), 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(o, 1);
    dup2(e, 2);
    std::vector<char*> argv = {const_cast<char*>(VSL_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(VSL_EXE, argv.data());
    _exit(127);
  }
  int st = 0;
  bool done = false;
  if (signal.number != 0) {
    for (;;) {
      if (waitpid(pid, &st, WNOHANG) == pid) {
        done = true;
        break;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if ((signal.wall > 0 && wall >= signal.wall) || (signal.cpu > 0 && CpuSeconds(pid) >= signal.cpu)) {
        kill(pid, signal.number);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  if (!done) waitpid(pid, &st, 0);
  Run r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  if (stdout_to.empty()) r.out = Read(out);
  r.err = Read(err);
  return r;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string c; std::getline(in, c, ',');) cells.push_back(c);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

// A CSV that is whole: it ends with a newline and every row has a cell per column.
void CheckWholeCsv(const std::string& text) {
  REQUIRE(!text.empty());
  CHECK(text.back() == '\n');
  const auto lines = Lines(text);
  REQUIRE(lines.size() >= 2);
  const size_t columns = Cells(lines[0]).size();
  for (size_t i = 1; i < lines.size(); ++i) {
    INFO("row " << i << ": " << lines[i]);
    REQUIRE(Cells(lines[i]).size() == columns);
  }
}

int ColumnIndex(const std::string& header, const std::string& name) {
  const auto c = Cells(header);
  for (size_t i = 0; i < c.size(); ++i)
    if (c[i] == name) return static_cast<int>(i);
  return -1;
}

// The box of models/examples/box.vsl in heave, made long: about 10^8 RK4 steps, far more than
// a test waits for.
const std::vector<std::string> kLongSimulation = {"simulate", "models/examples/box.vsl", "--study", "heave",
                                                  "--set", "duration=50000s", "--set", "step=0.0005s",
                                                  "--set", "sample=0.1s"};

}  // namespace

TEST_CASE("a full disk is an error naming the file, in every command") {
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"solve", "models/examples/box.vsl", "--study", "float", "-o", "/dev/full"},
           {"solve", "models/examples/box.vsl", "--study", "float", "--json", "/dev/full"},
           {"hydrostatics", "tests/models/box_barge_offsets.csv", "--draft", "1m", "-o", "/dev/full"},
           {"hydrostatics", "tests/models/box_barge_offsets.csv", "--draft", "1m", "--plot", "/dev/full"},
           {"simulate", "models/examples/box.vsl", "--study", "heave", "-o", "/dev/full"},
       }) {
    const Run r = Vsl(args);
    INFO(args[0] << " " << args[args.size() - 2] << "\n" << r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains("cannot write '/dev/full': No space left on device"));
    CHECK_THAT(r.err, !Catch::Contains("wrote /dev/full"));
  }
  const Run r = Vsl({"solve", "models/examples/box.vsl", "--study", "float", "-o", "/dev/null"});
  CHECK(r.status == 0);
  // The standard output is checked too: it said nothing and exited 0.
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"solve", "models/examples/box.vsl", "--study", "float"},
           {"simulate", "models/examples/box.vsl", "--study", "heave"},
           {"hydrostatics", "tests/models/box_barge_offsets.csv", "--draft", "1m"},
           {"eval", "models/examples/box.vsl", "--vessel", "Box", "--state", "z=0.3m"},
           {"eval", "models/examples/box.vsl", "--vessel", "Box", "--state", "z=0.3m", "--json"},
       }) {
    const Run full = Vsl(args, {}, "/dev/full");
    INFO(args[0] << "\n" << full.err);
    CHECK(full.status == 1);
    CHECK_THAT(full.err, Catch::Contains("cannot write the standard output: No space left on device"));
  }
}

TEST_CASE("an output that cannot be written is refused before the run") {
  Scratch s;
  fs::create_directories(s.dir / "folder");
  std::ofstream(s / "file") << "x\n";
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::string csv_in_missing = s / "missing/out.csv";
  for (const Case& c : std::vector<Case>{
           {{"solve", "models/examples/box.vsl", "--study", "float", "-o", csv_in_missing},
            "the folder '" + s / "missing" + "' does not exist"},
           {{"solve", "models/examples/box.vsl", "--study", "float", "--json", s / "folder"}, "it is a folder"},
           {{"solve", "models/examples/box.vsl", "--study", "float", "-o", "/sys/out.csv"},
            "cannot create a file in the folder '/sys'"},
           {{"solve", "models/examples/box.vsl", "--study", "float", "-o", s / "a.csv", "--json", s / "a.csv"},
            "two outputs name the same file"},
           {{"hydrostatics", "tests/models/box_barge_offsets.csv", "--draft", "1m", "-o", csv_in_missing},
            "does not exist"},
           {{"simulate", "models/examples/box.vsl", "--study", "heave", "--metrics", s / "folder"}, "it is a folder"},
           // --plots naming a file or an unwritable place threw filesystem_error after the run.
           {{"simulate", "models/examples/box.vsl", "--study", "heave", "--plots", s / "file"},
            "is a file, not a folder"},
           {{"simulate", "models/examples/box.vsl", "--study", "heave", "--plots", s / "file/plots"},
            "is a file, not a folder"},
           {{"simulate", "models/examples/box.vsl", "--study", "heave", "--plots", "/sys/vsl_plots"},
            "cannot create a file in the folder '/sys'"},
       }) {
    const Run r = Vsl(c.args);
    INFO(c.args.back() << "\n" << r.err);
    CHECK(r.status == 1);
    CHECK_THAT(r.err, Catch::Contains(c.message));
    // Nothing was computed: neither the sweep's summary nor the simulation's.
    CHECK_THAT(r.err, !Catch::Contains("converged") && !Catch::Contains("simulated"));
  }
  CHECK_FALSE(fs::exists(s / "missing"));
}

TEST_CASE("an output replaces the old file whole, and leaves nothing else behind") {
  Scratch s;
  std::ofstream(s / "box.csv") << "old\n";
  const Run r = Vsl({"solve", "models/examples/box.vsl", "--study", "float", "-o", s / "box.csv", "--json",
                     s / "box.json"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  CheckWholeCsv(Read(s / "box.csv"));
  const auto j = nlohmann::json::parse(Read(s / "box.json"));
  CHECK(j["partial"] == false);
  // z = T0 - m / (rho L B) = 1.5 m - 41000 / (1025 * 40) m = 0.5 m.
  CHECK(j["points"][0]["z_m"].get<double>() == Approx(0.5).epsilon(1e-9));
  CHECK(s.Count() == 2);
}

TEST_CASE("a run too long to hold is refused before memory is taken") {
  // --set duration=1e12s aborted with std::bad_alloc (SIGABRT) reserving 10^13 samples.
  const Run r = Vsl({"simulate", "models/examples/box.vsl", "--study", "heave", "--set", "duration=1e12s"});
  INFO(r.err);
  CHECK(r.status == 1);
  CHECK_THAT(r.err, Catch::Contains("would take 2e+13 output samples") &&
                        Catch::Contains("more than the 1000000 a run may hold"));
  CHECK(r.seconds < 30);
}

TEST_CASE("Ctrl-C in a simulation writes the samples so far, whole and marked partial, and exits 2") {
  Scratch s;
  const std::string csv = s / "heave.csv";
  std::ofstream(csv) << "old\n";
  auto args = kLongSimulation;
  args.insert(args.end(), {"-o", csv, "--metrics", s / "metrics.json"});
  // After 1.5 s of CPU: the box compiles in a fraction of that, and the run needs some 30 s.
  const Run r = Vsl(args, {SIGINT, 0, 1.5});
  INFO(r.err);
  CHECK(r.status == 2);
  const std::string text = Read(csv);
  CheckWholeCsv(text);
  const auto lines = Lines(text);
  CHECK(Cells(lines[0]).back() == "partial");
  for (size_t i = 1; i < lines.size(); ++i) CHECK(Cells(lines[i]).back() == "1");
  // Far into the run and far from its end (500001 samples).
  CHECK(lines.size() > 1000);
  CHECK(lines.size() < 500002);
  CHECK_THAT(r.err, Catch::Contains("interrupted by SIGINT") && Catch::Contains("marked partial"));
  CHECK_FALSE(fs::exists(s / "metrics.json"));
  CHECK(s.Count() == 1);  // no temporary file is left
}

TEST_CASE("SIGTERM in a sweep writes the points so far, whole and marked partial, and exits 2") {
  Scratch s;
  const std::string csv = s / "sweep.csv", json = s / "sweep.json";
  // 975610 draughts of the box, some 30 s of CPU; the signal after 5 s of it, past the setup of
  // the sweep even in the sanitizer build (where 1.5 s came before the first point).
  const Run r = Vsl({"solve", "models/examples/box.vsl", "--study", "float", "--sweep", "buoyancy.T0=1:5:0.0000041m",
                     "--threads", "1", "-o", csv, "--json", json},
                    {SIGTERM, 0, 5.0});
  INFO(r.err);
  CHECK(r.status == 2);
  REQUIRE(fs::exists(csv));
  {
    const std::string text = Read(csv);
    CheckWholeCsv(text);
    const auto lines = Lines(text);
    const int partial = ColumnIndex(lines[0], "partial");
    REQUIRE(partial >= 0);
    for (size_t i = 1; i < lines.size(); ++i) CHECK(Cells(lines[i])[partial] == "true");
    const auto j = nlohmann::json::parse(Read(json));
    CHECK(j["partial"] == true);
    CHECK(j["interrupted_by"] == "SIGTERM");
    CHECK(j["points"].size() == lines.size() - 1);
    CHECK(j["points"].size() < j["points_planned"].get<size_t>());
    // Every point written is a whole, solved point: z = T0 - 1 m.
    for (const auto& p : j["points"])
      CHECK(p["z_m"].get<double>() == Approx(p["buoyancy.T0_m"].get<double>() - 1.0).margin(1e-9));
  }
  CHECK(s.Count() == 2);
}

TEST_CASE("a signal outside a run ends vsl at once with exit 2, leaving the old file") {
  // Curves of form at 400001 draughts, some 6 s of CPU, are no sweep that keeps its points: the
  // signal after 0.5 s of CPU ends the process, and the table is not written.
  Scratch s;
  std::ofstream(s / "curves.csv") << "old\n";
  const Run r = Vsl({"hydrostatics", "tests/models/box_barge_offsets.csv", "--draft", "0.5:0.9:0.000001m", "-o",
                     s / "curves.csv"},
                    {SIGINT, 0, 0.5});
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("vsl: interrupted"));
  CHECK(Read(s / "curves.csv") == "old\n");
  CHECK(s.Count() == 1);
}

TEST_CASE("simulate --forces adds each module's forces and outputs; they sum to m wdot") {
  Scratch s;
  const Run r = Vsl({"simulate", "models/examples/box.vsl", "--study", "heave", "--forces", "-o", s / "heave.csv"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto lines = Lines(Read(s / "heave.csv"));
  REQUIRE(lines.size() == 402);  // header, t = 0 .. 20 s every 0.05 s
  const int wdot = ColumnIndex(lines[0], "wdot_m_s2"), buoyancy = ColumnIndex(lines[0], "buoyancy.F_Z_N"),
            weight = ColumnIndex(lines[0], "weight.F_Z_N"), added = ColumnIndex(lines[0], "added_mass.F_Z_N"),
            draught = ColumnIndex(lines[0], "buoyancy.draught_m"), z = ColumnIndex(lines[0], "z_m");
  REQUIRE(wdot >= 0);
  REQUIRE(buoyancy >= 0);
  REQUIRE(weight >= 0);
  REQUIRE(added >= 0);
  REQUIRE(draught >= 0);
  CHECK(ColumnIndex(lines[0], "buoyancy.M_Y_Nm") >= 0);
  double largest = 0;
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto c = Cells(lines[i]);
    const double a = std::stod(c[wdot]);
    // Heave of a body at rest in roll and pitch: m wdot = Z, with the added mass's -a33 wdot in Z.
    CHECK(std::stod(c[added]) == Approx(-30000.0 * a).margin(1e-6));
    const double z_force = std::stod(c[buoyancy]) + std::stod(c[weight]) + std::stod(c[added]);
    CHECK(z_force == Approx(41000.0 * a).margin(1e-3));
    CHECK(std::stod(c[weight]) == Approx(-41000.0 * 9.80665));
    CHECK(std::stod(c[draught]) == Approx(1.5 - std::stod(c[z])).margin(1e-12));
    largest = std::max(largest, std::abs(a));
  }
  CHECK(largest > 1.0);  // the box does move: released 0.2 m low
}

TEST_CASE("a dimensionless control is a plain column and no output has a negative zero") {
  Scratch s;
  const Run r = Vsl({"simulate", "tests/models/thruster.vsl", "--study", "push", "-o", s / "push.csv"});
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::string text = Read(s / "push.csv");
  const auto lines = Lines(text);
  CHECK(ColumnIndex(lines[0], "thruster") >= 0);
  CHECK(lines[0].find("thruster_") == std::string::npos);
  for (const auto& line : lines)
    for (const auto& cell : Cells(line)) CHECK((cell.rfind("-0", 0) != 0 || std::stod(cell) != 0));
  // The moment of a force on the centreline about x is -0 in IEEE arithmetic.
  const Run e = Vsl({"solve", "tests/models/thruster.vsl", "--study", "balance", "--json", s / "b.json"});
  INFO(e.err);
  REQUIRE(e.status == 0);
  CHECK(e.out.find(",-0,") == std::string::npos);
  CHECK(Read(s / "b.json").find("-0.0") == std::string::npos);
}
