#include "study/instationary_series.h"

#include <cmath>
#include <initializer_list>

#include "compiler/units.h"
#include "runtime/base/units.h"
#include "study/stationary_run.h"

namespace vsl::study {

namespace {

// The report of the first module instance with an output of this name ("rig.awa"), or -1.
int FindReport(const VesselFunctions& f, const std::string& output) {
  for (size_t i = 0; i < f.reports.size(); ++i) {
    const std::string& n = f.reports[i].name;
    if (n.size() > output.size() && n.compare(n.size() - output.size(), output.size(), output) == 0 &&
        n[n.size() - output.size() - 1] == '.')
      return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

void AddSailingColumns(const InstationaryRun& run, const LoadedVessel& v, base::Table* table) {
  using base::kRadToDeg;
  const VesselFunctions& f = v.compiled->functions();
  const int tws = f.FindInput("tws"), twa = f.FindInput("twa"), rudder = f.FindInput("rudder");
  const int awa_report = FindReport(f, "awa"), aws_report = FindReport(f, "aws_ms");
  const bool rig_wind = awa_report >= 0 && aws_report >= 0;
  for (base::Column c : std::initializer_list<base::Column>{{"heading", "deg", kRadToDeg},
                                                            {"heel", "deg", kRadToDeg},
                                                            {"leeway", "deg", kRadToDeg},
                                                            {"vs", "kn", 1.0 / base::kKnot_m_s},
                                                            {"awa", "deg", kRadToDeg},
                                                            {"aws_ms", "", 1.0},
                                                            {"vmg", "kn", 1.0 / base::kKnot_m_s}})
    table->columns.push_back(c);
  // rudder_deg and twa_deg are among the controls already, unless the yacht lacks them.
  if (rudder < 0) table->columns.push_back({"rudder", "deg", kRadToDeg});
  std::vector<double> reports(f.reports.size());
  for (size_t i = 0; i < run.result.samples.size() && i < table->rows.size(); ++i) {
    const rt::SimulationSample& s = run.result.samples[i];
    const double u = s.state[6], vv = s.state[7];
    const double w_speed = s.inputs[tws], angle = s.inputs[twa];
    double awa, aws;
    if (rig_wind) {
      const double* params = s.params.empty() ? run.params.data() : s.params.data();
      v.compiled->Reports(s.inputs.data(), params, reports.data());
      awa = reports[awa_report];
      aws = reports[aws_report];
    } else {
      // No rig reports it: the apparent wind of the true wind at 10 m and the boat's (u, v).
      const double ax = w_speed * std::cos(angle) + u, ay = w_speed * std::sin(angle) + vv;
      awa = std::atan2(ay, ax);
      aws = std::hypot(ax, ay);
    }
    auto& row = table->rows[i];
    row.insert(row.end(), {s.state[5], s.state[3], std::atan2(vv, u), std::hypot(u, vv), awa, aws,
                           u * std::cos(angle) + vv * std::sin(angle)});
    if (rudder < 0) row.push_back(NAN);
  }
}

base::Table SeriesTable(const InstationaryRun& run, const LoadedVessel& v, bool module_forces) {
  using base::kRadToDeg;
  const VesselFunctions& f = v.compiled->functions();
  // State columns come from the runtime; controls are shown in their declared units.
  base::Table table = rt::SimulationTable(run.result);
  for (auto& col : table.columns) {
    int s = f.FindInput(col.name);
    if (s < 0 || col.unit != "SI") continue;
    const std::string& unit = f.inputs[s].unit_text;
    if (f.inputs[s].dim.dimensionless() && unit != "rad" && unit != "deg") {
      col.unit = "";
    } else if (unit == "rad" || unit == "deg") {
      col.unit = "deg";
      col.factor = kRadToDeg;
    } else {
      Unit u;
      std::string why;
      if (!unit.empty() && ParseUnit(unit, &u, &why)) {
        col.unit = unit;
        col.factor = 1.0 / u.factor;
      }
    }
  }
  if (IsSailingYacht(f)) AddSailingColumns(run, v, &table);
  if (module_forces) AddModuleColumns(run, v, &table);
  if (run.result.status == rt::SimulationStatus::kInterrupted) {
    // Every row of a series stopped by a signal says so.
    table.columns.push_back({"partial", "", 1.0});
    for (auto& row : table.rows) row.push_back(1.0);
  }
  return table;
}

}  // namespace vsl::study
