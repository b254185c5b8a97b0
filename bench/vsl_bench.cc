// vsl_bench: what the compiler costs and what its code is worth, measured in one run.
//   1. ns per force evaluation of bench/foil.vsl: JIT, interpreter, and the same module
//      written by hand in C++ at -O2 (bench/hand_written.cc), as ratios to the hand-written.
//   2. source to callable function for the ten-module vessel of bench/ten_modules.vsl; the
//      YD-41 built optimised and unoptimised (VesselOptions::optimize), and its code's speed.
//   3. solver and integrator overhead on compiled models against their force evaluations.
//   4. a Mariner turning circle against the same model and RK4 written by hand.
//   5. whole-process time of `vsl check` and `vsl eval` on the bundled box, and of issue 16's
//      jobs (Mariner turn, YD-41 polar) cold and warm against a hand-written process.
//   6. a yacht's tack (models/dyna10.vsl, study tack): the approach solve, the integration, and
//      the same run's force evaluations alone; and the whole process.
//   7. a native force module (models/native/drogue.c, with its partials) against the same law
//      compiled from .vsl (models/native/drogue_vsl.vsl), and a module without partials
//      (Clarke's hull in Fortran) whose Jacobian is central differences, against stdlib's.
//   8. the live link (docs/live-link.md): round trips per second of a link module to the fake
//      balance of tests/link in another process, over ipc:// and tcp://127.0.0.1, against an
//      in-process call of the same law (compiled from .vsl, and the C drogue's native module).
// `vsl_bench mariner` (or any of evaluation, compile, runtime, mariner, process, tack, native,
// link) runs one.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>
#include <string>
#include <vector>

#include "bench/hand_written.h"
#include "bench/hand_written_mariner.h"
#include "study/approach.h"
#include "study/instationary_run.h"
#include "study/study_loader.h"
#include "study/stationary_run.h"
#include "study/study_plan.h"
#include "study/vessel_setup.h"
#include "compiler/compiler.h"
#include "compiler/jit.h"
#include "compiler/vessel_graph.h"
#include "runtime/core/integrator.h"
#include "fmt/core.h"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

std::unique_ptr<vsl::Compilation> Make() {
  vsl::CompileOptions o = vsl::CompileOptions::WithStdlib(std::string(VSL_SOURCE_DIR) + "/stdlib");
  return std::make_unique<vsl::Compilation>(o, [](const vsl::Diagnostic& d) { std::cerr << vsl::Render(d); });
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Nanoseconds per call, median of several batches; the inputs change every call so that
// nothing can be hoisted out of the loop.
template <typename F>
double NsPerCall(F&& f, std::vector<double> in, int n) {
  std::vector<double> samples;
  double sink = 0;
  for (int batch = 0; batch < 7; ++batch) {
    auto t0 = Clock::now();
    double out[6] = {};
    for (int i = 0; i < n; ++i) {
      in[0] = 5.0 + 1e-9 * i;
      f(in.data(), out);
      sink += out[1];
    }
    samples.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count() / n);
  }
  if (sink == 42.0) std::cout << "";
  return Median(samples);
}

// A whole process's wall-clock time and, from the kernel's accounts of the children, the
// processor time it used (user + system, all its threads, with those of the `sh -c` that
// starts it, a few ms) and its page faults: medians of
// `runs`. On a machine shared with other work the wall clock waits for the processor, the
// processor time much less so, and the page faults not at all.
struct ProcessCost {
  double wall_ms = NAN, cpu_ms = NAN, faults = NAN;
};

ProcessCost ProcessCosts(const std::string& command, int runs = 10) {
  std::vector<double> t, cpu, faults;
  auto ms = [](const timeval& v) { return 1e3 * v.tv_sec + 1e-3 * v.tv_usec; };
  for (int i = 0; i < runs; ++i) {
    rusage before{}, after{};
    getrusage(RUSAGE_CHILDREN, &before);
    auto t0 = Clock::now();
    int st = std::system((command + " > /dev/null 2>&1").c_str());
    t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    getrusage(RUSAGE_CHILDREN, &after);
    cpu.push_back(ms(after.ru_utime) + ms(after.ru_stime) - ms(before.ru_utime) - ms(before.ru_stime));
    faults.push_back(static_cast<double>(after.ru_minflt + after.ru_majflt - before.ru_minflt - before.ru_majflt));
    if (st != 0) {
      std::cerr << "vsl_bench: '" << command << "' failed\n";
      return {};
    }
  }
  return {Median(t), Median(cpu), Median(faults)};
}

double ProcessMs(const std::string& command, int runs = 10) { return ProcessCosts(command, runs).wall_ms; }

}  // namespace

int Evaluation() {
  // 1. Evaluation.
  auto c = Make();
  if (!c->Load({std::string(VSL_SOURCE_DIR) + "/bench/foil.vsl"})) return 1;
  vsl::VesselOptions jit_o, interp_o;
  interp_o.interpret = true;
  auto jit = vsl::CompiledVessel::Build(*c, "OneFoil", jit_o);
  auto interp = vsl::CompiledVessel::Build(*c, "OneFoil", interp_o);
  if (!jit || !interp) return 1;
  const auto& f = jit->functions();
  const char* expected_inputs[] = {"u", "v", "phi", "theta", "rudder"};
  for (int i = 0; i < 5; ++i) {
    if (f.inputs.size() != 5 || f.inputs[i].name != expected_inputs[i]) {
      std::cerr << "vsl_bench: the Foil's input slots are not u, v, phi, theta, rudder\n";
      return 1;
    }
  }
  std::vector<double> in = {5.0, 0.3, 0.35, 0.02, 0.05};
  const std::vector<double>& p = f.param_values;
  double a[6], b[6];
  jit->Total(in.data(), p.data(), a);
  vsl::bench::HandWrittenFoil(in.data(), p.data(), b);
  for (int k = 0; k < 6; ++k) {
    if (std::fabs(a[k] - b[k]) > 1e-12 * (std::fabs(b[k]) + 1)) {
      std::cerr << "vsl_bench: the JIT and the hand-written foil disagree in component " << k << ": " << a[k]
                << " against " << b[k] << "\n";
      return 1;
    }
  }
  const int n = 2'000'000;
  double hand = NsPerCall([&](const double* x, double* o) { vsl::bench::HandWrittenFoil(x, p.data(), o); }, in, n);
  double jit_ns = NsPerCall([&](const double* x, double* o) { jit->Total(x, p.data(), o); }, in, n);
  double interp_ns = NsPerCall([&](const double* x, double* o) { interp->Total(x, p.data(), o); }, in, n / 10);
  std::cout << "force evaluation of bench/foil.vsl (median of 7 batches)\n";
  std::cout << fmt::format("  {:<28} {:>9.1f} ns  {:>6.2f}x\n", "hand-written C++ at -O2", hand, 1.0);
  std::cout << fmt::format("  {:<28} {:>9.1f} ns  {:>6.2f}x   (target: within 1.2x)\n", "JIT", jit_ns,
                           jit_ns / hand);
  std::cout << fmt::format("  {:<28} {:>9.1f} ns  {:>6.2f}x\n", "interpreter", interp_ns, interp_ns / hand);

  return 0;
}

int SourceToCallable() {
  // 2. Source to callable, ten modules.
  std::vector<double> load_ms, build_ms, total_ms;
  int cols = 0;
  for (int rep = 0; rep < 7; ++rep) {
    auto t0 = Clock::now();
    auto cc = Make();
    if (!cc->Load({std::string(VSL_SOURCE_DIR) + "/bench/ten_modules.vsl"})) return 1;
    auto t1 = Clock::now();
    vsl::VesselOptions o;
    auto v = vsl::CompiledVessel::Build(*cc, "Ten", o);
    if (!v) return 1;
    auto t2 = Clock::now();
    cols = v->functions().jacobian_cols();
    load_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    build_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    total_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t0).count());
  }
  std::cout << "\nsource to callable, bench/ten_modules.vsl (10 instances, Jacobian of " << cols
            << " columns; median of 7)\n";
  std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "parse and check", Median(load_ms));
  std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "lower, differentiate, JIT", Median(build_ms));
  std::cout << fmt::format("  {:<28} {:>9.1f} ms   (target: under 100 ms)\n", "total", Median(total_ms));
  {
    // Where the build time goes: lowering and differentiation, then LLVM per entry point.
    auto cc = Make();
    if (!cc->Load({std::string(VSL_SOURCE_DIR) + "/bench/ten_modules.vsl"})) return 1;
    std::vector<double> lower, jit_total, jit_all;
    for (int rep = 0; rep < 5; ++rep) {
      auto t0 = Clock::now();
      vsl::VesselFunctions vf;
      vsl::VesselGraph vg;
      vsl::BuildVesselFunctions(cc->program(), *cc->program().FindVessel("Ten"), {}, &vf, &vg, cc->diagnostics());
      auto t1 = Clock::now();
      std::string err;
      auto j1 = vsl::Jit::Compile(vg.graph, {{"t", vg.total}, {"j", vg.jacobian}}, {}, &err);
      auto t2 = Clock::now();
      auto j2 = vsl::Jit::Compile(vg.graph, {{"t", vg.total}, {"j", vg.jacobian}, {"p", vg.per_instance}, {"r", vg.report_roots}}, {}, &err);
      auto t3 = Clock::now();
      lower.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      jit_total.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      jit_all.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
      if (rep == 0) std::cout << "  graph: " << vg.graph.size() << " nodes\n";
    }
    std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "  of which lower + derive", Median(lower));
    std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "  JIT of total + Jacobian", Median(jit_total));
    std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "  JIT of all four", Median(jit_all));
  }
  {
    // VesselOptions::optimize = false (no IR pass, "none" everywhere) against the default, on a whole
    // yacht: the build, and the total and the Jacobian per evaluation, as ratios.
    auto cc = Make();
    if (!cc->Load({std::string(VSL_SOURCE_DIR) + "/models/yd41.vsl"})) return 1;
    double build[2], total_ns[2], jacobian_ns[2];
    for (int unopt = 0; unopt < 2; ++unopt) {
      vsl::VesselOptions o;
      o.optimize = unopt == 0;
      std::vector<double> ms;
      std::unique_ptr<vsl::CompiledVessel> v;
      for (int rep = 0; rep < 5; ++rep) {
        auto t0 = Clock::now();
        v = vsl::CompiledVessel::Build(*cc, "YD41", o);
        if (!v) return 1;
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      build[unopt] = Median(ms);
      const auto& f = v->functions();
      std::vector<double> in(f.inputs.size(), 0.1), jac(6 * f.jacobian_cols());
      in[f.FindInput("u")] = 3.0, in[f.FindInput("tws")] = 6.0, in[f.FindInput("twa")] = 0.8;
      const std::vector<double>& p = f.param_values;
      total_ns[unopt] = NsPerCall([&](const double* x, double* out) { v->Total(x, p.data(), out); }, in, 20000);
      jacobian_ns[unopt] = NsPerCall(
          [&](const double* x, double* out) {
            v->Jacobian(x, p.data(), jac.data());
            out[1] = jac[0];
          },
          in, 2000);
    }
    std::cout << "\nunoptimised build (VesselOptions::optimize = false) of models/yd41.vsl, median of 5 / 7\n";
    std::cout << fmt::format("  {:<28} {:>9.1f} ms  {:>9.1f} ms  {:>6.2f}x\n", "build: default, unoptimised", build[0],
                             build[1], build[1] / build[0]);
    std::cout << fmt::format("  {:<28} {:>9.0f} ns  {:>9.0f} ns  {:>6.2f}x\n", "total: default, unoptimised", total_ns[0],
                             total_ns[1], total_ns[1] / total_ns[0]);
    std::cout << fmt::format("  {:<28} {:>9.0f} ns  {:>9.0f} ns  {:>6.2f}x\n", "Jacobian: default, unopt.",
                             jacobian_ns[0], jacobian_ns[1], jacobian_ns[1] / jacobian_ns[0]);
  }

  return 0;
}

int RuntimeOverhead() {
  // 3. The runtime on compiled models: solver and integrator overhead against the force
  //    evaluations they make, measured in the same run.
  std::cout << "\nruntime on compiled models (median of 7)\n";
  for (auto [file, study] : {std::pair{"models/examples/box.vsl", "float"}, std::pair{"tests/models/heel_and_drive.vsl", "balance"},
                             std::pair{"models/dyna10.vsl", "rest"}}) {
    auto cc = Make();
    if (!cc->Load({std::string(VSL_SOURCE_DIR) + "/" + file})) return 1;
    const vsl::StudyDesc* sd = cc->program().FindStudy(study);
    auto lv = vsl::study::LoadVessel(*cc, sd->vessel, {});
    vsl::study::StationaryPlan plan;
    if (!lv || !vsl::study::PlanStationary(*sd, *lv, {}, &plan, cc->diagnostics())) return 1;
    std::vector<double> solve_us;
    vsl::rt::EquilibriumResult last;
    for (int rep = 0; rep < 7; ++rep) {
      auto t0 = Clock::now();
      const int n_solves = 200;
      for (int i = 0; i < n_solves; ++i) last = vsl::study::RunStationary(plan, *lv, {1, false}).points[0].equilibrium;
      solve_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / n_solves);
    }
    const auto& fv = lv->compiled->functions();
    std::vector<double> in = last.inputs, p = last.params, out(6), jac(6 * fv.jacobian_cols());
    double total_ns = NsPerCall([&](const double* x, double* o) { lv->compiled->Total(x, p.data(), o); }, in, 200000);
    // Newton asks for the Jacobian at a state whose total it has just evaluated (the hull
    // functions then answer from their cache): timed at one state.
    double jac_ns = NsPerCall([&](const double*, double* o) { lv->compiled->Jacobian(in.data(), p.data(), jac.data()); (void)o; }, in, 20000);
    double force_us = (last.function_evaluations * total_ns + last.jacobian_evaluations * jac_ns) / 1000;
    std::cout << fmt::format("  {:<20} solve {:7.2f} us ({:.0f}/s): {} force + {} Jacobian evaluations = {:.2f} us; "
                             "solver overhead {:.2f}x the force evaluations\n",
                             std::string(file).substr(std::string(file).rfind('/') + 1) + ":" + study, Median(solve_us),
                             1e6 / Median(solve_us), last.function_evaluations, last.jacobian_evaluations, force_us,
                             (Median(solve_us) - force_us) / force_us);
  }
  {
    auto cc = Make();
    if (!cc->Load({std::string(VSL_SOURCE_DIR) + "/models/examples/box.vsl"})) return 1;
    const vsl::StudyDesc* sd = cc->program().FindStudy("heave");
    auto lv = vsl::study::LoadVessel(*cc, sd->vessel, {});
    vsl::study::InstationaryPlan plan;
    if (!lv || !vsl::study::PlanInstationary(*sd, *lv, {}, &plan, cc->diagnostics())) return 1;
    vsl::rt::MotionProblem mp;
    mp.model = lv->model.get();
    mp.mass = lv->mass;
    mp.inputs.assign(lv->model->Info().input_names.size(), 0.0);
    mp.params = lv->model->Info().param_defaults;
    mp.initial_state = plan.initial;
    mp.free_dofs = plan.moving;
    std::vector<double> us;
    vsl::rt::SimulationResult r;
    for (int rep = 0; rep < 7; ++rep) {
      auto t0 = Clock::now();
      r = vsl::rt::Simulate(mp, plan.simulation);
      us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
    }
    const auto& fv = lv->compiled->functions();
    std::vector<double> in(fv.inputs.size(), 0.0), jac(6 * fv.jacobian_cols());
    double total_ns = NsPerCall([&](const double* x, double* o) { lv->compiled->Total(x, fv.param_values.data(), o); }, in, 200000);
    double jac_ns = NsPerCall([&](const double* x, double* o) { lv->compiled->Jacobian(x, fv.param_values.data(), jac.data()); (void)o; }, in, 200000);
    // Each right-hand side evaluates the total and the Jacobian (for the added mass).
    double force_us = r.rhs_evaluations * (total_ns + jac_ns) / 1000;
    double per_step = Median(us) / r.steps;
    std::cout << fmt::format("  {:<20} RK4 {} steps in {:.0f} us: {:.0f} steps/s; force evaluations {:.0f} us, "
                             "integrator overhead {:.2f}x\n",
                             "box.vsl:heave", r.steps, Median(us), 1e6 / per_step, force_us, (Median(us) - force_us) / force_us);
  }

  return 0;
}

int MarinerTurn() {
  // 4. A 1000 s Mariner turning circle, RK4 at 0.1 s: VSL (compiled model, the runtime's
  //    equations of motion, steering and fixed-step Runge-Kutta loop) against the same model
  //    and RK4 written by hand in C++; and VSL with ARKODE taking the fixed steps.
  {
    auto cc = Make();
    if (!cc->Load({std::string(VSL_SOURCE_DIR) + "/models/mariner.vsl"})) return 1;
    const vsl::StudyDesc* sd = cc->program().FindStudy("turn20_starboard");
    auto lv = vsl::study::LoadVessel(*cc, sd->vessel, {});
    vsl::study::InstationaryPlan plan;
    if (!lv || !vsl::study::PlanInstationary(*sd, *lv, {}, &plan, cc->diagnostics())) return 1;
    plan.simulation.step_s = 0.1;
    plan.approach.clear();  // both start straight at U0 with the rudder amidships
    vsl::study::InstationaryPlan arkode_plan = plan;
    arkode_plan.simulation.fixed_step_engine = vsl::rt::FixedStepEngine::kArkode;
    std::vector<double> vsl_ms, arkode_ms, hand_ms;
    vsl::study::InstationaryRun run, arkode_run;
    vsl::bench::MarinerRun hand;
    for (int rep = 0; rep < 21; ++rep) {
      auto t0 = Clock::now();
      run = vsl::study::RunInstationary(plan, *lv, cc->program(), cc->diagnostics());
      auto t1 = Clock::now();
      hand = vsl::bench::HandWrittenMarinerTurn(-20 * M_PI / 180, 0.1, 1000);  // MSS sign: -delta
      auto t2 = Clock::now();
      arkode_run = vsl::study::RunInstationary(arkode_plan, *lv, cc->program(), cc->diagnostics());
      auto t3 = Clock::now();
      vsl_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      hand_ms.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
      arkode_ms.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
    }
    if (!run.ok || !run.result.ok() || !arkode_run.ok || !arkode_run.result.ok()) return 1;
    const auto& last = run.samples.back();
    std::cout << "\nMariner 20 deg turning circle, 1000 s, RK4 0.1 s (median of 21)\n";
    std::cout << fmt::format("  {:<34} {:>9.2f} ms  {:>6.2f}x\n", "hand-written C++ + RK4", Median(hand_ms), 1.0);
    std::cout << fmt::format("  {:<34} {:>9.2f} ms  {:>6.2f}x   (target: within 1.5x)\n",
                             "VSL (JIT + runtime RK4 loop)", Median(vsl_ms), Median(vsl_ms) / Median(hand_ms));
    std::cout << fmt::format("  {:<34} {:>9.2f} ms  {:>6.2f}x\n", "VSL (JIT + ARKODE ERKStep)",
                             Median(arkode_ms), Median(arkode_ms) / Median(hand_ms));
    std::cout << fmt::format("  same answer: final position ({:.1f}, {:.1f}) m against ({:.1f}, {:.1f}) m by hand\n",
                             last.x_m, last.y_m, hand.x_m, -hand.y_m);
    double vsl_process = ProcessMs(std::string(VSL_BINARY) + " simulate " + VSL_SOURCE_DIR +
                                   "/models/mariner.vsl --study turn20_starboard --set step=0.1s -o /dev/null");
    std::cout << fmt::format("  {:<34} {:>9.1f} ms\n", "whole process vsl simulate", vsl_process);
  }

  return 0;
}

int YachtTack() {
  // 6. DYNA10's tack at Cash-Karp: where the time goes after compilation. The force
  //    evaluations alone are timed at the run's own samples (the hull functions' cost depends
  //    on the state), each a total and, when the added mass depends on the state, a Jacobian.
  auto cc = Make();
  const std::string file = std::string(VSL_SOURCE_DIR) + "/models/dyna10.vsl";
  // Loaded as `vsl simulate` loads it (the approach's trim columns, the acceleration columns).
  vsl::study::LoadedStudy ls;
  std::string load_error;
  if (!vsl::study::LoadStudy(*cc, file, "tack", {}, {}, false, &ls, &load_error)) {
    std::cerr << "vsl_bench: cannot load models/dyna10.vsl's study 'tack': " << load_error << "\n";
    return 1;
  }
  const vsl::StudyDesc* sd = ls.desc;
  auto& lv = ls.vessel;
  vsl::study::InstationaryPlan plan;
  if (!vsl::study::PlanInstationary(*sd, *lv, {}, &plan, cc->diagnostics())) return 1;
  plan.simulation.duration_s = 150.0;  // issue 13's benchmark: a 150 s tack
  std::vector<double> run_ms, approach_ms;
  vsl::study::InstationaryRun run;
  for (int rep = 0; rep < 3; ++rep) {
    auto t0 = Clock::now();
    run = vsl::study::RunInstationary(plan, *lv, cc->program(), cc->diagnostics());
    run_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    std::vector<double> inputs(lv->compiled->functions().inputs.size(), 0.0), params = lv->compiled->functions().param_values;
    std::array<double, 12> initial = plan.initial;
    std::string note, error;
    auto t1 = Clock::now();
    if (!vsl::study::SolveApproach(plan, *lv, cc->program(), cc->diagnostics(), &inputs, &params, &initial, &note, &error))
      return 1;
    approach_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t1).count());
  }
  if (!run.ok || !run.result.ok()) {
    std::cerr << "vsl_bench: the tack did not complete: " << run.message << run.result.message << "\n";
    return 1;
  }
  const bool every_evaluation = !vsl::study::AddedMassIsConstant(*lv->compiled);
  std::vector<double> jac(36), out(6);
  double sink = 0;
  auto t0 = Clock::now();
  for (const auto& s : run.result.samples) {
    lv->compiled->Total(s.inputs.data(), run.params.data(), out.data());
    if (every_evaluation) lv->model->AccelerationJacobian(s.inputs.data(), run.params.data(), jac.data());
    sink += out[0];
  }
  const double per_evaluation_us =
      std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / run.result.samples.size();
  const double force_ms = run.result.rhs_evaluations * per_evaluation_us / 1000;
  const double integration_ms = Median(run_ms) - Median(approach_ms);
  if (sink == 42.0) std::cout << "";  // the evaluations' results are used, as in NsPerCall
  std::cout << fmt::format("\nDYNA10 tack, {:.0f} s, {} (median of 3)\n", run.result.end_time_s,
                           plan.simulation.adaptive ? "adaptive" : "fixed step");
  std::cout << fmt::format("  {:<34} {:>9.1f} ms\n", "run after compilation", Median(run_ms));
  std::cout << fmt::format("  {:<34} {:>9.1f} ms\n", "  of which the approach solve", Median(approach_ms));
  std::cout << fmt::format("  {:<34} {:>9.1f} ms   {} steps, {} evaluations, {} rejected\n",
                           "  the integration", integration_ms, run.result.steps, run.result.rhs_evaluations,
                           run.result.error_test_failures);
  std::cout << fmt::format("  {:<34} {:>9.1f} ms   {:.1f} us each ({}); integrator and control {:.2f}x of it\n",
                           "  its force evaluations alone", force_ms, per_evaluation_us,
                           every_evaluation ? "total + the acceleration columns: the added mass follows the state" : "total",
                           (integration_ms - force_ms) / force_ms);
  double process = ProcessMs(std::string(VSL_BINARY) + " simulate " + file + " --study tack --set duration=150s -o /dev/null", 1);
  std::cout << fmt::format("  {:<34} {:>9.1f} ms   (one run)\n", "whole process vsl simulate", process);
  return 0;
}

int WholeProcesses() {
  // 5. Whole processes: start-up and the small jobs, then issue 16's two jobs cold (an empty
  //    compiled-code cache before every run) and warm, beside the hand-written Mariner process.
  std::string vsl = VSL_BINARY;
  std::string box = std::string(VSL_SOURCE_DIR) + "/models/examples/box.vsl";
  const std::string cache = std::string(VSL_BENCH_DIR) + "/process-cache";
  const std::string env = "XDG_CACHE_HOME=" + cache + " ";
  const std::string cold = "rm -rf " + cache + " && " + env;
  double check = ProcessMs(vsl + " check " + box);
  double eval = ProcessMs(env + vsl + " eval " + box + " --vessel Box --state z=0.4m");
  double eval_i = ProcessMs(vsl + " eval " + box + " --vessel Box --state z=0.4m --interp");
  const ProcessCost trivial = ProcessCosts(vsl + " --help");
  std::cout << "\nwhole process (median of 10)\n";
  std::cout << fmt::format("  {:<28} {:>9.1f} ms   (processor {:.1f} ms, {:.0f} page faults)\n", "vsl --help (start-up)",
                           trivial.wall_ms, trivial.cpu_ms, trivial.faults);
  std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "vsl check box.vsl", check);
  std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "vsl eval box.vsl (JIT, warm)", eval);
  std::cout << fmt::format("  {:<28} {:>9.1f} ms\n", "vsl eval box.vsl --interp", eval_i);

  const std::string csv = std::string(VSL_BENCH_DIR) + "/process.csv";
  const ProcessCost hand = ProcessCosts(std::string(HAND_WRITTEN_MARINER) + " " + csv);
  const std::string turn = vsl + " simulate " + VSL_SOURCE_DIR + "/models/mariner.vsl --study turn20_starboard -o " + csv;
  const std::string polar = vsl + " solve " + VSL_SOURCE_DIR + "/models/yd41.vsl --study vpp_jib -o " + csv +
                            " --polar " + std::string(VSL_BENCH_DIR) + "/process_polar.csv";
  // The sail inventory's polar: jib and kite sailed at every point, the beat and run optimised.
  const std::string envelope = vsl + " solve " + VSL_SOURCE_DIR + "/models/yd41.vsl --study vpp -o " + csv +
                               " --polar " + std::string(VSL_BENCH_DIR) + "/process_polar.csv";
  // Cold: the cache emptied by the same shell (its `rm` is in the processor time and faults).
  const ProcessCost turn_cold = ProcessCosts(cold + turn), turn_warm = ProcessCosts(env + turn);
  const ProcessCost polar_cold = ProcessCosts(cold + polar), polar_warm = ProcessCosts(env + polar);
  const ProcessCost envelope_warm = ProcessCosts(env + envelope);
  std::cout << "\nissue 16's jobs, whole process with a CSV (median of 10; cold = empty cache;\n"
               "processor time = user + system of all threads; faults = page faults)\n";
  std::cout << fmt::format("  {:<34} {:>9} {:>7}  {:>9} {:>7}\n", "", "wall", "ratio", "processor", "faults");
  auto row = [&](const std::string& what, const ProcessCost& c, const std::string& note) {
    std::cout << fmt::format("  {:<34} {:>6.1f} ms {:>6.2f}x  {:>6.1f} ms {:>7.0f}  {}\n", what, c.wall_ms,
                             c.wall_ms / hand.wall_ms, c.cpu_ms, c.faults, note);
  };
  row("hand-written C++ Mariner turn", hand, "");
  row("Mariner 20 deg turn, warm", turn_warm, "(target 33 ms)");
  row("Mariner 20 deg turn, cold", turn_cold, "(target 66 ms)");
  row("YD-41 polar, warm", polar_warm, "(target 150 ms)");
  row("YD-41 polar, cold", polar_cold, "(target 300 ms)");
  row("YD-41 jib + kite envelope, warm", envelope_warm,
      fmt::format("({:.2f}x the jib's polar)", envelope_warm.wall_ms / polar_warm.wall_ms));
  return 0;
}

// ns per Total and per Jacobian of two vessels of one file, and their ratios (native / .vsl).
int CompareNative(const std::string& file, const std::string& native, const std::string& reference,
                  const std::string& what) {
  auto c = Make();
  if (!c->Load({file})) return 1;
  vsl::study::LoadOptions o;
  auto a = vsl::study::LoadVessel(*c, native, o);
  auto b = vsl::study::LoadVessel(*c, reference, o);
  if (!a || !b) return 1;
  double ns[2][2];
  const vsl::study::LoadedVessel* v[2] = {a.get(), b.get()};
  for (int k = 0; k < 2; ++k) {
    const vsl::CompiledVessel& cv = *v[k]->compiled;
    const vsl::VesselFunctions& f = cv.functions();
    std::vector<double> in(f.inputs.size(), 0.3);
    // Slot 0 changes every call (NsPerCall): a native module's cache never hits across calls.
    const std::vector<double>& p = f.param_values;
    std::vector<double> jac(6 * f.jacobian_cols());
    ns[k][0] = NsPerCall([&](const double* x, double* out) { cv.Total(x, p.data(), out); }, in, 200000);
    ns[k][1] = NsPerCall(
        [&](const double* x, double* out) {
          cv.Jacobian(x, p.data(), jac.data());
          out[1] = jac[0];
        },
        in, 50000);
  }
  std::cout << fmt::format("  {:<44} total {:>8.1f} ns vs {:>7.1f} ns ({:>5.2f}x); jacobian {:>8.1f} ns vs {:>7.1f} ns ({:>5.2f}x)\n",
                           what, ns[0][0], ns[1][0], ns[0][0] / ns[1][0], ns[0][1], ns[1][1], ns[0][1] / ns[1][1]);
  return 0;
}

int NativeSection() {
  // The examples' libraries as the tests find them, unless the caller points elsewhere.
  setenv("VSL_NATIVE_PATH", VSL_NATIVE_MODULE_DIR, 0);
  std::cout << "7. native force modules against the same laws compiled from .vsl (ns per call, median of 7)\n";
  const std::string dir = std::string(VSL_SOURCE_DIR) + "/models/native/";
  if (int rc = CompareNative(dir + "drogue_vsl.vsl", "Launch", "LaunchVsl", "C drogue (its partials) / .vsl"))
    return rc;
  return CompareNative(dir + "clarke_vsl.vsl", "Mariner", "MarinerVsl", "Fortran Clarke hull (differences) / stdlib");
}

// ns per Total of a vessel, its input `u` changed at every call (a link module's cache, keyed on
// its arguments, never hits), median of 7 batches of n.
double NsPerTotal(const vsl::study::LoadedVessel& v, int n) {
  const vsl::CompiledVessel& cv = *v.compiled;
  const vsl::VesselFunctions& f = cv.functions();
  const int u = f.FindInput("u");
  std::vector<double> in(f.inputs.size(), 0.3);
  const std::vector<double>& p = f.param_values;
  return NsPerCall(
      [&](const double* x, double* out) {
        in[u] = 1.0 + (x[0] - 5.0) * 1e6;  // 1 m/s + 1 mm/s per call
        cv.Total(in.data(), p.data(), out);
      },
      in, n);
}

int LinkSection() {
  setenv("VSL_NATIVE_PATH", VSL_NATIVE_MODULE_DIR, 0);
  std::cout << "8. the live link: round trips to a peer process against an in-process call of the same law\n";
  // A folder of its own: the ipc:// socket of tests/link/towed_balance.vsl is relative to it.
  const fs::path dir = fs::temp_directory_path() / ("vsl_bench_link_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path previous = fs::current_path();
  fs::current_path(dir);
  std::vector<pid_t> peers;
  auto spawn = [&](const std::string& address, const std::string& endpoint_file) {
    std::vector<std::string> args = {FAKE_BALANCE_EXE, address, "--endpoint-file", endpoint_file};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid;
    posix_spawn_file_actions_t quiet;  // its "serving at" line would break the table
    posix_spawn_file_actions_init(&quiet);
    posix_spawn_file_actions_addopen(&quiet, 2, "/dev/null", O_WRONLY, 0);
    const int failed = posix_spawn(&pid, FAKE_BALANCE_EXE, &quiet, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&quiet);
    if (failed) return std::string();
    peers.push_back(pid);
    for (int k = 0; k < 500 && !fs::exists(endpoint_file); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::string endpoint;
    std::ifstream(endpoint_file) >> endpoint;
    return endpoint;
  };
  const std::string ipc = spawn("ipc://balance.ipc", "ipc.txt");
  const std::string tcp = spawn("tcp://127.0.0.1:*", "tcp.txt");
  int rc = 1;
  if (!ipc.empty() && !tcp.empty()) {
    // The towed launch of the link tests, and the same vessel linked over TCP.
    std::ofstream(dir / "bench_link.vsl")
        << "import \"" << VSL_SOURCE_DIR << "/tests/link/towed_balance.vsl\";\n"
        << "link module TcpBalance at \"" << tcp << "\" {\n  timeout = 2 s;\n"
        << "  param area: m^2 = 0.5 m^2;\n  param cd: 1 = 1.42;\n  param rho: kg/m^3 = 1025 kg/m^3;\n"
        << "  param tow: vec m = [-6 m, 0 m, 0 m];\n  state u: m/s;\n  state v: m/s;\n  state r: rad/s;\n"
        << "  force in A;\n}\n"
        << "vessel LaunchTcp {\n  mass = 1.5 t;\n  gyradius = [1 m, 2 m, 2 m];\n  use LaunchHull as hull;\n"
        << "  use Outboard as engine;\n  use TcpBalance as drogue;\n}\n";
    auto c = Make();
    if (c->Load({(dir / "bench_link.vsl").string()})) {
      vsl::study::LoadOptions o;
      auto over_ipc = vsl::study::LoadVessel(*c, "LaunchLink", o);
      auto over_tcp = vsl::study::LoadVessel(*c, "LaunchTcp", o);
      auto compiled = vsl::study::LoadVessel(*c, "LaunchVsl", o);
      auto native = vsl::study::LoadVessel(*c, "Launch", o);
      if (over_ipc && over_tcp && compiled && native) {
        const double ns_vsl = NsPerTotal(*compiled, 200000), ns_native = NsPerTotal(*native, 200000);
        std::cout << fmt::format("  {:<40} {:>10.1f} ns per total\n", "in process, compiled .vsl", ns_vsl);
        std::cout << fmt::format("  {:<40} {:>10.1f} ns per total ({:.1f}x .vsl)\n", "in process, C native module",
                                 ns_native, ns_native / ns_vsl);
        for (auto [what, v] : {std::pair{"link over ipc://", over_ipc.get()}, std::pair{"link over tcp://127.0.0.1", over_tcp.get()}}) {
          const double ns = NsPerTotal(*v, 3000);
          std::cout << fmt::format("  {:<40} {:>10.1f} ns per total ({:.0f} round trips/s; {:.0f}x .vsl, {:.0f}x native)\n",
                                   what, ns, 1e9 / ns, ns / ns_vsl, ns / ns_native);
        }
        rc = 0;
      }
    }
  } else {
    std::cerr << "vsl_bench: the fake balance (" << FAKE_BALANCE_EXE << ") did not start\n";
  }
  for (pid_t pid : peers) {
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
  }
  fs::current_path(previous);
  fs::remove_all(dir);
  return rc;
}

// With no arguments every section runs; otherwise the named ones (evaluation, compile,
// runtime, mariner, process, tack), so that one figure can be re-measured in seconds.
int main(int argc, char** argv) {
  const std::vector<std::pair<std::string, int (*)()>> sections = {
      {"evaluation", &Evaluation}, {"compile", &SourceToCallable}, {"runtime", &RuntimeOverhead},
      {"mariner", &MarinerTurn},   {"process", &WholeProcesses}, {"tack", &YachtTack},
      {"native", &NativeSection}, {"link", &LinkSection}};
  std::vector<std::string> wanted(argv + 1, argv + argc);
  for (const std::string& w : wanted) {
    bool known = false;
    for (const auto& s : sections) known = known || s.first == w;
    if (!known) {
      std::cerr << "vsl_bench: no section '" << w
                << "'; choose from evaluation, compile, runtime, mariner, process, tack, native, link\n";
      return 2;
    }
  }
  for (const auto& [name, run] : sections) {
    if (!wanted.empty() && std::find(wanted.begin(), wanted.end(), name) == wanted.end()) continue;
    if (int rc = run(); rc != 0) return rc;
  }
  return 0;
}
