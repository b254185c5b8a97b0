// `vsl solve FILE --study NAME`: every point of a stationary study's cycle range, with every
// free variable, the residuals, the iteration count, the convergence flag and the forces of
// every module instance; for a sailing yacht (inputs tws and twa) also VMG, the optimum beat
// and run per wind speed, an ORC-style polar table and a polar diagram.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <unistd.h>

#include "CLI/CLI.hpp"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/interruption.h"
#include "fmt/core.h"
#include "runtime/io/output_file.h"
#include "runtime/io/signed_zero.h"
#include "study/names.h"
#include "study/polar.h"
#include "study/result_table.h"
#include "study/stationary_run.h"
#include "study/stationary_table.h"
#include "study/vmg_optimum.h"
#include "study/study_check.h"

namespace vsl::cli {

// The application library, which this command calls.
using namespace vsl::study;

namespace {

struct SolveArgs {
  std::string file, study, csv, json, polar, plot, expedition, pol, polar_json, crossover;
  std::vector<std::string> set, sweep;
  int threads = 0;
  bool interp = false;
};

}  // namespace

void AddSolveCommand(CLI::App& app, int* status) {
  auto* cmd = app.add_subcommand("solve", "Solve a stationary study: equilibrium at every point of its cycle range");
  auto a = std::make_shared<SolveArgs>();
  cmd->add_option("file", a->file, "the .vsl file")->required();
  cmd->add_option("--study", a->study, "the study")->required();
  cmd->add_option("--set", a->set, "change a value, e.g. --set tws=12kn or --set rig.reef=0.8");
  cmd->add_option("--sweep", a->sweep, "sweep a value, e.g. --sweep twa=35:180:5deg");
  cmd->add_option("-o,--csv", a->csv, "write the table as CSV here (default: stdout)");
  cmd->add_option("--json", a->json, "write the table and the convergence record as JSON here");
  cmd->add_option("--polar", a->polar, "sailing yachts: write the polar table (TWA rows by TWS columns, kn) here");
  cmd->add_option("--plot", a->plot, "sailing yachts: write the polar diagram (SVG) here");
  cmd->add_option("--expedition", a->expedition, "sailing yachts: write the polar as Expedition's text polar (TWS rows of TWA and speed pairs, kn) here");
  cmd->add_option("--pol", a->pol, "sailing yachts: write the polar as a .pol table (TWA rows by TWS columns, kn, tab separated) here");
  cmd->add_option("--polar-json", a->polar_json, "sailing yachts: write the polar as JSON (docs/studies.md) here");
  cmd->add_option("--crossover", a->crossover, "sail inventories: write the sail-crossover chart (SVG) here");
  cmd->add_option("--threads", a->threads, "threads for the sweep (default: every core)");
  cmd->add_flag("--interp", a->interp, "use the interpreter instead of the JIT (one thread)");
  cmd->callback([a, status] {
    *status = 1;
    std::string error;
    // Before anything is computed: a sweep must not end in an unwritable file.
    if (!io::CheckOutputs({a->csv, a->json, a->polar, a->plot, a->expedition, a->pol, a->polar_json, a->crossover}, &error)) return PrintError(error);
    if (a->threads != 1) UseArenaPerThread();  // before the parser's thread
    std::unique_ptr<Compilation> c = MakeCompilation();
    LoadedStudy loaded;
    KeepUntilExit keep(&c, &loaded);
    if (!LoadStudyOrSay(*c, a->file, a->study, a->set, a->sweep, a->interp, &loaded)) return;
    const StudyDesc* desc = loaded.desc;
    const std::unique_ptr<LoadedVessel>& v = loaded.vessel;
    const StudyOverrides& o = loaded.overrides;
    StationaryPlan plan;
    if (!CheckStationary(*desc, *v, o, &plan, c->diagnostics(), &c->program())) return;
    RunOptions ro;
    ro.threads = a->threads;
    ro.progress = isatty(STDERR_FILENO) != 0;
    // Ctrl-C from here until the files are written stops the sweep and keeps its points.
    InterruptibleRun interruptible;
    ro.stop = StopFlag();
    StationaryResult result = RunStationary(plan, *v, ro);
    // A native module that failed stops the command with its location (the points are written).
    std::vector<std::pair<std::string, std::string>> native_reports;
    const bool native_failed = NativeAfterRun(*v, c->diagnostics(), &native_reports);
    const auto& points = result.points;
    // A signal after the last point leaves a whole sweep.
    const bool partial = result.partial();
    if (partial) {
      if (ro.progress) std::cerr << "\n";
      std::cerr << "vsl: interrupted by " << InterruptName() << " after " << points.size() << " of " << result.planned
                << " points\n";
      if (points.empty()) {
        std::cerr << "vsl: no point was computed; no file was written\n";
        *status = kExitInterrupted;
        return;
      }
    }
    std::set<std::string> warned;
    for (const auto& p : points) {
      warned.insert(p.warnings.begin(), p.warnings.end());
      if (p.converged) continue;
      std::string where;
      for (const auto& [n, x] : p.settings) where += fmt::format("{}{}={:.6g}", where.empty() ? "" : ", ", n, x);
      std::cerr << "vsl: point " << (where.empty() ? "" : "(" + where + ") ") << "did not converge: "
                << p.FailureReason() << "\n";
    }
    const int failures = result.failures();
    ResultTable table = StationaryTable(plan, v->compiled->functions(), result);
    if (a->csv.empty() ? !io::WriteStandardOutput(table.Csv(), &error) : !io::WriteFile(a->csv, table.Csv(), &error))
      return PrintError(error);
    std::vector<std::string> written = {a->csv};
    // The polar of a whole sweep only.
    std::optional<Polar> polar;
    bool optimisation_stopped = false;
    if (result.sailing_yacht && !partial) {
      polar = MakePolar(result);
      // The beat and run from an optimisation over the wind angle where the sweeps allow it.
      if (CanOptimizeAngles(plan)) {
        std::vector<std::string> notes;
        auto optima = OptimizeAngles(plan, *v, result, a->threads, &notes, ro.stop);
        if (ro.stop && *ro.stop) {
          // Stopped in the search: the sweep is whole, its polar is not.
          std::cerr << "vsl: interrupted by " << InterruptName() << " while optimising the beat and run angles\n";
          polar.reset();
          optimisation_stopped = true;
        } else {
          polar->SetOptima(optima);
          for (const auto& n : notes) std::cerr << "vsl: warning: " << n << "\n";
        }
      }
    }
    // The JSON summary only when it is written: for the YD-41 polar it cost 47 M instructions,
    // 3 % of the run.
    nlohmann::json j;
    if (!a->json.empty()) {
      j = StationaryJson(*desc, table, result, polar ? &*polar : nullptr);
      if (partial || optimisation_stopped) j["interrupted_by"] = InterruptName();
      // The native modules' end-of-run reports, as printed (docs/native-modules.md).
      for (const auto& [key, value] : native_reports) j["native_reports"][key] = value;
    }
    const std::string title = desc->vessel + ": " + desc->name;
    const bool polar_asked = !a->polar.empty() || !a->plot.empty() || !a->expedition.empty() || !a->pol.empty() || !a->polar_json.empty() ||
                             !a->crossover.empty();
    if (result.sailing_yacht && (partial || optimisation_stopped)) {
      if (polar_asked)
        std::cerr << "vsl: the polar table and diagram of an interrupted sweep are not written\n";
    } else if (polar) {
      if (!a->polar.empty() && !io::WriteFile(a->polar, polar->ByTrack().TableCsv(), &error)) return PrintError(error);
      if (!a->plot.empty() && !io::WriteFile(a->plot, polar->Svg(title), &error))
        return PrintError(error);
      if (!a->expedition.empty() && !io::WriteFile(a->expedition, polar->ExpeditionText(title), &error))
        return PrintError(error);
      if (!a->pol.empty() && !io::WriteFile(a->pol, polar->PolTable(), &error)) return PrintError(error);
      if (!a->polar_json.empty()) {
        nlohmann::json pj = polar->Json(desc->vessel, desc->name);
        io::PlainZeros(&pj);
        if (!io::WriteFile(a->polar_json, pj.dump(2), &error)) return PrintError(error);
      }
      if (!a->crossover.empty()) {
        if (polar->sail_names.empty()) std::cerr << "vsl: --crossover is for a sail inventory (sails = ...); it is not written\n";
        else if (!io::WriteFile(a->crossover, polar->CrossoverSvg(title + " sail crossover"), &error)) return PrintError(error);
        else written.push_back(a->crossover);
      }
      for (const auto& f : {a->polar, a->plot, a->expedition, a->pol, a->polar_json}) written.push_back(f);
      for (const auto& line : polar->Summary()) std::cerr << line << "\n";
    } else if (polar_asked) {
      std::cerr << "vsl: --polar, --plot and the polar exports are for sailing yachts (inputs tws and twa); they are not written\n";
    }
    if (!a->json.empty()) io::PlainZeros(&j);
    if (!a->json.empty() && !io::WriteFile(a->json, j.dump(2), &error)) return PrintError(error);
    written.push_back(a->json);
    for (const auto& w : warned)
      std::cerr << "vsl: warning: " << w << " is raised at some points (see the warnings column)\n";
    std::cerr << points.size() - failures << " of " << points.size() << " points converged\n";
    for (const auto& out : written)
      if (!out.empty()) std::cerr << "wrote " << out << (partial ? " (partial)" : "") << "\n";
    // Unconverged points are flagged in the table and on stderr; the run fails only if none converged.
    *status = partial || optimisation_stopped ? kExitInterrupted : failures == static_cast<int>(points.size()) || native_failed ? 1 : 0;
  });
}

}  // namespace vsl::cli
