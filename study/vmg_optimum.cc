#include "study/vmg_optimum.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "fmt/core.h"
#include "nlopt.hpp"
#include "runtime/base/units.h"
#include "study/polar.h"

namespace vsl::study {

namespace {

using base::kDegToRad;
using base::kRadToDeg;

// How closely the beat's and run's wind angles are searched: BOBYQA stops when its step is
// below this. VMG is flat at its optimum, so an angle off by d loses about |VMG''| d^2 / 2: at
// 0.05 deg a few 1e-6 of the VMG, below the 1e-4 kn the tables print. The target boat speed
// moves to first order, by dvs/dtwa d, about 0.1 kn/deg at a beat (the YD-41's polar): 0.005 kn.
// Both are far below what a target can be sailed to (a masthead vane reads the wind angle to a
// degree or two). The stopping rule is on the step, not a bound on the error: over the bundled
// yachts' polars against a search to 0.001 deg the angle was within 0.025 deg, the VMG within
// 1.2e-4 kn and the boat speed within 0.002 kn; at 0.1 deg a beat beyond DYNA10's sweep edge
// was 0.21 deg off (VMG 1.2e-3 kn, speed 0.017 kn), hence the half.
constexpr double kAngleToleranceDeg = 0.05;

struct Task {
  size_t set = 0;     // index into the sets
  size_t wind = 0;    // index into the wind speeds
  bool upwind = true;
};

struct Objective {
  const std::function<double(double, bool*)>* f;
  double worst = HUGE_VAL;  // the least value evaluated
  bool any = false;
  int evaluations = 0;
  double best_x = 0, best_f = -HUGE_VAL;
  std::vector<std::pair<double, bool>> tried;  // every angle evaluated and whether it could be
};

double Call(unsigned n, const double* x, double* grad, void* data) {
  (void)n, (void)grad;
  auto* o = static_cast<Objective*>(data);
  ++o->evaluations;
  bool ok = false;
  const double v = (*o->f)(x[0], &ok);
  o->tried.emplace_back(x[0], ok && std::isfinite(v));
  if (!ok || !std::isfinite(v)) return o->any ? o->worst - 1.0 : -1e6;  // below everything seen
  o->any = true;
  o->worst = std::min(o->worst, v);
  if (v > o->best_f) {
    o->best_f = v;
    o->best_x = x[0];
  }
  return v;
}

}  // namespace

Maximum1D Maximize1D(const std::function<double(double, bool*)>& f, double lo, double hi, double start,
                     double x_tolerance, double initial_step) {
  Maximum1D out;
  Objective o{&f};
  // BOBYQA interpolates a quadratic through 2n + 1 = 3 points in one variable: a parabola,
  // which a VMG curve is near its maximum, so it converges in few solves.
  nlopt::opt opt(nlopt::LN_BOBYQA, 1);
  opt.set_lower_bounds(std::vector<double>{lo});
  opt.set_upper_bounds(std::vector<double>{hi});
  opt.set_max_objective(Call, &o);
  opt.set_xtol_abs(x_tolerance);
  opt.set_maxeval(60);
  if (!(initial_step > 0)) initial_step = 0.25 * (hi - lo);
  opt.set_initial_step(std::vector<double>{std::max(x_tolerance, std::min(initial_step, 0.5 * (hi - lo)))});
  std::vector<double> x = {std::clamp(start, lo, hi)};
  double fx = 0;
  try {
    opt.optimize(x, fx);
  } catch (const nlopt::roundoff_limited&) {
    // The best point evaluated stands.
  } catch (const std::exception& e) {
    out.message = e.what();
  }
  // A function that still rises where it can no longer be evaluated (a run whose sails find no
  // equilibrium beyond some angle) has its largest value at that edge, where BOBYQA's parabola,
  // told of a drop it did not see, stops short of it (by 0.5 deg on DYNA10's run in 6 m/s).
  // Bisect between the best angle and the failed one beyond it, while no evaluated point
  // between them shows the function falling, to the tolerance.
  while (o.any && out.message.empty() && o.evaluations < 80) {
    const double best = o.best_x;
    double edge = NAN;
    for (const auto& [x, ok] : o.tried)
      if (!ok && (std::isnan(edge) || std::fabs(x - best) < std::fabs(edge - best))) edge = x;
    if (std::isnan(edge) || std::fabs(edge - best) <= x_tolerance) break;
    bool between = false;
    for (const auto& [x, ok] : o.tried) between |= ok && (x - best) * (edge - x) > 0;
    if (between) break;
    double mid = 0.5 * (best + edge);
    Call(1, &mid, nullptr, &o);
  }
  out.evaluations = o.evaluations;
  out.ok = o.any;
  out.x = o.best_x;
  out.f = o.best_f;
  return out;
}

bool CanOptimizeAngles(const StationaryPlan& plan) {
  bool twa = false;
  for (const auto& s : plan.sweeps) {
    if (s.target == "twa") twa = s.values.size() >= 3;
    else if (s.target != "tws") return false;
  }
  return twa;
}

std::vector<WindOptima> OptimizeAngles(const StationaryPlan& plan, const LoadedVessel& v,
                                       const StationaryResult& result, int threads,
                                       std::vector<std::string>* warnings, const std::atomic<bool>* stop) {
  // The sets and their grids: an inventory's each, or the study itself.
  std::vector<const StationaryPlan*> plans;
  std::vector<const StationaryResult*> grids;
  std::vector<std::string> names;
  if (plan.inventory()) {
    for (size_t k = 0; k < plan.sail_sets.size() && k < result.per_set.size(); ++k) {
      plans.push_back(&plan.sail_sets[k].plan);
      grids.push_back(&result.per_set[k]);
      names.push_back(plan.sail_sets[k].name);
    }
  } else {
    plans.push_back(&plan);
    grids.push_back(&result);
    names.push_back("");
  }
  const VesselFunctions& f = v.compiled->functions();
  const bool track = plan.twa_reference == "track";
  std::map<double, size_t> winds;
  for (const auto& q : result.vpp) winds.emplace(std::round(q.tws_ms * 1e9) / 1e9, 0);
  std::vector<double> tws;
  for (auto& [w, i] : winds) {
    i = tws.size();
    tws.push_back(w);
  }
  // The sweep's angles, ascending, and its step.
  std::vector<double> angles;
  for (const auto& s : plan.sweeps)
    if (s.target == "twa") angles = s.values;
  std::sort(angles.begin(), angles.end());
  const double step = angles.size() > 1 ? angles[1] - angles[0] : 5 * kDegToRad;

  std::vector<Task> tasks;
  for (size_t s = 0; s < plans.size(); ++s)
    for (size_t w = 0; w < tws.size(); ++w)
      for (bool up : {true, false}) tasks.push_back(Task{s, w, up});
  std::vector<VmgOptimum> found(tasks.size());
  std::vector<std::string> notes(tasks.size());

  auto run = [&](size_t t) {
    const Task& task = tasks[t];
    const StationaryResult& grid = *grids[task.set];
    // The grid's best on this side of the beam, by the VMG the objective of the side asks.
    int best = -1;
    double best_vmg = -HUGE_VAL;
    for (size_t i = 0; i < grid.points.size() && i < grid.vpp.size(); ++i) {
      const VppPoint& q = grid.vpp[i];
      if (!q.converged || std::fabs(q.tws_ms - tws[task.wind]) > 1e-9) continue;
      if (task.upwind ? !(q.angle_rad < M_PI / 2) : !(q.angle_rad > M_PI / 2)) continue;
      const double vmg = task.upwind ? q.vmg_ms : -q.vmg_ms;
      if (vmg > best_vmg) {
        best_vmg = vmg;
        best = static_cast<int>(i);
      }
    }
    if (best < 0) return;
    const PointResult& g = grid.points[best];
    const double a0 = grid.vpp[best].angle_rad;
    // The bracket: the grid's neighbours, or two steps beyond the sweep's edge.
    auto at = std::lower_bound(angles.begin(), angles.end(), a0 - 1e-9);
    const size_t j = at - angles.begin();
    const bool first = j == 0, last = j + 1 >= angles.size();
    double lo = first ? a0 - 2 * step : angles[j - 1], hi = last ? a0 + 2 * step : angles[j + 1];
    if (task.upwind) {
      lo = std::max(lo, 1 * kDegToRad);
      hi = std::min(hi, M_PI / 2);
    } else {
      lo = std::max(lo, M_PI / 2);
      hi = std::min(hi, M_PI);
    }
    VmgOptimum& o = found[t];
    o.grid_angle_rad = a0;
    // The run's edge at 180 deg is the dead run, not a limit of the sweep.
    o.grid_edge = task.upwind ? first : (last && a0 < M_PI - 1e-9);
    o.searched_to_rad = task.upwind ? lo : hi;
    std::vector<double> start = g.equilibrium.solution, trims = g.trims;
    std::vector<std::pair<std::string, double>> settings = g.settings;
    std::map<double, PointResult> solved;
    // The grid's converged points of this set and wind speed, by angle: an evaluation at one of
    // them (the search's first, at the grid's best, and with a step of the sweep's its
    // neighbours) takes the point already solved.
    std::map<double, const PointResult*> known;
    for (size_t i = 0; i < grid.points.size() && i < grid.vpp.size(); ++i)
      if (grid.vpp[i].converged && std::fabs(grid.vpp[i].tws_ms - tws[task.wind]) <= 1e-9)
        known.emplace(grid.vpp[i].angle_rad, &grid.points[i]);
    auto eval = [&](double a, bool* ok) {
      auto near = known.lower_bound(a - 1e-9);
      if (near != known.end() && std::fabs(near->first - a) <= 1e-9) {
        *ok = true;
        const PointResult& p = *near->second;
        const VppPoint q = VppPointOf(p, f, track);
        solved[a] = p;
        return task.upwind ? q.vmg_ms : -q.vmg_ms;
      }
      for (auto& [name, x] : settings)
        if (name == "twa") x = a;
      PointResult p;
      SolveStationaryPoint(*plans[task.set], v, settings, start, trims, &p);
      *ok = p.converged;
      if (!p.converged) return 0.0;
      const VppPoint q = VppPointOf(p, f, track);
      solved[a] = std::move(p);
      return task.upwind ? q.vmg_ms : -q.vmg_ms;
    };
    // The first step is the sweep's: BOBYQA's first three points are then the grid's best and
    // its neighbours, all known.
    const double tol = kAngleToleranceDeg * kDegToRad;
    Maximum1D m = Maximize1D(eval, lo, hi, a0, tol, step);
    if (!m.ok) return;
    // The grid's own point is a candidate too: the search never ends below it.
    if (m.f < best_vmg) {
      m.x = a0;
      m.f = best_vmg;
      solved[a0] = g;
    }
    o.found = true;
    o.angle_rad = m.x;
    o.point = VppPointOf(solved.at(m.x), f, track);
    o.sails = names[task.set];
    o.evaluations = m.evaluations;
    o.bound = std::fabs(m.x - (task.upwind ? lo : hi)) < 2 * tol &&
              (task.upwind ? lo > 1.5 * kDegToRad : hi < M_PI - 1e-9);
  };
  const unsigned n_threads = std::max(1u, std::min<unsigned>(threads > 0 ? threads : std::thread::hardware_concurrency(),
                                                             static_cast<unsigned>(tasks.size())));
  // The costliest first (longest processing time first), so that the threads end together: a
  // beat searches further than a run (beyond the sweep's edge, where the grid's best is its
  // first angle) and a stronger wind takes more trimming; the YD-41's beats took 1.0-6.3 ms of
  // processor time, its runs 1.6-2.0 ms, and in the order made the last beat ran alone for
  // 1.7 ms. Each task writes only its own slot: the order changes no result.
  std::vector<size_t> order(tasks.size());
  for (size_t t = 0; t < tasks.size(); ++t) order[t] = t;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    if (tasks[a].upwind != tasks[b].upwind) return tasks[a].upwind;
    return tws[tasks[a].wind] > tws[tasks[b].wind];
  });
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t k = next++; k < order.size() && !(stop && *stop); k = next++) run(order[k]);
  };
  // The interpreter keeps its values in the object: one thread only.
  if (v.compiled->interpreted() || n_threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned k = 0; k < n_threads; ++k) pool.emplace_back(worker);
    for (auto& th : pool) th.join();
  }

  std::vector<WindOptima> out(tws.size());
  for (size_t w = 0; w < tws.size(); ++w) out[w].tws_ms = tws[w];
  for (size_t t = 0; t < tasks.size(); ++t) {
    const VmgOptimum& o = found[t];
    if (!o.found) continue;
    VmgOptimum& slot = tasks[t].upwind ? out[tasks[t].wind].beat : out[tasks[t].wind].run;
    const double vmg = tasks[t].upwind ? o.point.vmg_ms : -o.point.vmg_ms;
    const double held = tasks[t].upwind ? slot.point.vmg_ms : -slot.point.vmg_ms;
    if (!slot.found || vmg > held) slot = o;
  }
  for (const auto& w : out)
    for (const VmgOptimum* o : {&w.beat, &w.run}) {
      if (!o->found) continue;
      const char* what = o == &w.beat ? "beat" : "run";
      const std::string set = o->sails.empty() ? "" : " (" + o->sails + ")";
      if (o->grid_edge)
        warnings->push_back(fmt::format(
            "tws {}: the sweep's best {}{} is its edge angle, {:g} deg; the optimum was searched beyond it, to "
            "{:g} deg, and lies at {:.2f} deg",
            WindSpeedLabel(w.tws_ms), what, set, o->grid_angle_rad * kRadToDeg, o->searched_to_rad * kRadToDeg,
            o->angle_rad * kRadToDeg));
      if (o->bound)
        warnings->push_back(fmt::format("tws {}: the optimum {}{} lies on the searched bound, {:.2f} deg: widen the "
                                        "sweep of twa",
                                        WindSpeedLabel(w.tws_ms), what, set, o->angle_rad * kRadToDeg));
    }
  return out;
}

}  // namespace vsl::study
