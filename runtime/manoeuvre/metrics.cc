#include "runtime/manoeuvre/metrics.h"

#include "runtime/base/units.h"
#include "runtime/io/output_file.h"
#include "runtime/io/signed_zero.h"
#include "runtime/manoeuvre/sign_convention.h"

namespace vsl::rt::manoeuvre {
namespace {

nlohmann::json OrNull(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json Degrees(const std::vector<double>& rad) {
  nlohmann::json list = nlohmann::json::array();
  for (double r : rad) list.push_back(RadToDeg(r));
  return list;
}

}  // namespace

nlohmann::json ToJson(const ManoeuvreReport& report) {
  nlohmann::json j;
  j["title"] = report.title;
  nlohmann::json notes = nlohmann::json::array();
  for (const auto& n : report.notes) notes.push_back(n);

  // Turning circle.
  const auto& tc = report.turning_circle;
  j["advance_m"] = tc ? nlohmann::json(tc->advance_m) : nlohmann::json(nullptr);
  j["transfer_m"] = tc ? nlohmann::json(tc->transfer_m) : nlohmann::json(nullptr);
  j["tactical_diameter_m"] = tc ? OrNull(tc->tactical_diameter_m) : nullptr;
  j["steady_turning_radius_m"] = tc ? OrNull(tc->steady_turning_radius_m) : nullptr;
  j["steady_radius_from_speed_m"] =
      tc ? nlohmann::json(tc->steady_radius_from_speed_m) : nlohmann::json(nullptr);
  j["steady_yaw_rate_deg_s"] =
      tc ? nlohmann::json(RadToDeg(tc->steady_yaw_rate_rad_s)) : nlohmann::json(nullptr);
  j["steady_speed_m_s"] = tc ? nlohmann::json(tc->steady_speed_m_s) : nlohmann::json(nullptr);
  j["time_to_90_s"] = tc ? nlohmann::json(tc->time_to_90_s) : nlohmann::json(nullptr);
  j["time_to_180_s"] = tc ? OrNull(tc->time_to_180_s) : nullptr;
  j["turn_side"] = tc ? nlohmann::json(tc->turn_sign > 0 ? "port" : "starboard")
                      : nlohmann::json(nullptr);
  if (tc) {
    for (const auto& n : tc->notes) notes.push_back("turning circle: " + n);
  }

  // Zig-zag.
  const auto& zz = report.zigzag;
  j["overshoot_deg"] = zz ? Degrees(zz->overshoot_rad) : nlohmann::json::array();
  j["overshoot_time_s"] = zz ? nlohmann::json(zz->overshoot_time_s) : nlohmann::json::array();
  j["check_time_s"] = zz ? nlohmann::json(zz->check_time_s) : nlohmann::json::array();
  j["heading_check_deg"] =
      zz ? nlohmann::json(RadToDeg(zz->heading_check_rad)) : nlohmann::json(nullptr);
  j["zigzag_rudder_deg"] =
      zz ? nlohmann::json(RadToDeg(zz->rudder_angle_rad)) : nlohmann::json(nullptr);
  j["zigzag_first_side"] =
      zz ? nlohmann::json(SideName(zz->first_side)) : nlohmann::json(nullptr);
  j["track_to_first_check_m"] =
      zz ? nlohmann::json(zz->track_to_first_check_m) : nlohmann::json(nullptr);
  if (zz) {
    for (const auto& n : zz->notes) notes.push_back("zig-zag: " + n);
  }

  // Initial turning.
  const auto& it = report.initial_turning;
  j["initial_turning_m"] = it ? nlohmann::json(it->track_distance_m) : nlohmann::json(nullptr);
  j["initial_turning_L"] = it ? OrNull(it->track_distance_L) : nullptr;
  j["initial_turning_advance_m"] = it ? nlohmann::json(it->advance_m) : nlohmann::json(nullptr);

  // Compliance.
  nlohmann::json rows = nlohmann::json::array();
  if (report.compliance) {
    for (const ComplianceRow& row : report.compliance->rows) {
      rows.push_back({{"criterion", row.criterion},
                      {"unit", row.unit},
                      {"value", OrNull(row.value)},
                      {"limit", row.limit},
                      {"pass", row.pass ? nlohmann::json(*row.pass) : nlohmann::json(nullptr)}});
    }
    for (const auto& n : report.compliance->notes) notes.push_back("compliance: " + n);
  }
  j["compliance"] = rows;
  j["length_over_speed_s"] = report.compliance
                                 ? nlohmann::json(report.compliance->length_over_speed_s)
                                 : nlohmann::json(nullptr);
  // Tack: its keys only in a tack's report, so that the reports of ships keep their form.
  if (const auto& tk = report.tack) {
    j["time_to_head_to_wind_s"] = OrNull(tk->time_to_head_to_wind_s);
    j["time_to_new_course_s"] = OrNull(tk->time_to_new_course_s);
    j["time_to_stable_heel_s"] = OrNull(tk->time_to_stable_heel_s);
    j["time_to_speed_regained_s"] = OrNull(tk->time_to_speed_regained_s);
    j["min_speed_kn"] = tk->min_speed_m_s / base::kKnot_m_s;
    j["max_heel_deg"] = RadToDeg(tk->max_heel_rad);
    j["max_yaw_rate_deg_s"] = RadToDeg(tk->max_yaw_rate_rad_s);
    j["distance_lost_m"] = tk->distance_lost_m;
    j["distance_lost_lengths"] = OrNull(tk->distance_lost_lengths);
    j["final_heel_deg"] = RadToDeg(tk->final_heel_rad);
    j["steady_speed_kn"] = tk->steady_speed_m_s / base::kKnot_m_s;
    j["tack_turn_side"] = tk->turn_sign > 0 ? "port" : "starboard";
    for (const auto& n : tk->notes) notes.push_back("tack: " + n);
  }
  j["notes"] = notes;
  return j;
}

bool WriteJson(const ManoeuvreReport& report, const std::string& path, std::string* error) {
  nlohmann::json j = ToJson(report);
  io::PlainZeros(&j);
  std::string why;
  const bool ok = io::WriteFile(path, j.dump(2) + '\n', &why);
  if (!ok && error) *error = why;
  return ok;
}

}  // namespace vsl::rt::manoeuvre
