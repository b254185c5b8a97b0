// ManoeuvreReport: the results of one manoeuvre study - turning circle, zig-zag, initial
// turning and the MSC.137(76) compliance table - and their JSON form.
//
// This header is also the entry point to the metrics: it includes the computations
// (turning_metrics.h, zigzag_metrics.h, tack_metrics.h, compliance.h). Definitions: IMO MSC/Circ.1053.
//
// JSON keys carry their units; angles are written in degrees, rates in deg/s. The keys below
// are always present, null (or an empty list) when the study did not compute them:
//   advance_m, transfer_m, tactical_diameter_m, steady_turning_radius_m, steady_yaw_rate_deg_s,
//   steady_speed_m_s, time_to_90_s, time_to_180_s, overshoot_deg, overshoot_time_s, compliance
// and in addition
//   title, steady_radius_from_speed_m, turn_side, check_time_s, heading_check_deg,
//   zigzag_rudder_deg, zigzag_first_side, track_to_first_check_m, initial_turning_m,
//   initial_turning_L, initial_turning_advance_m, length_over_speed_s, notes.
// Compliance rows are {criterion, unit, value, limit, pass}.
// A tack's report (tack_metrics.h) adds, and only it: time_to_head_to_wind_s,
// time_to_new_course_s, time_to_stable_heel_s, time_to_speed_regained_s, min_speed_kn,
// max_heel_deg, max_yaw_rate_deg_s, distance_lost_m, distance_lost_lengths, final_heel_deg,
// steady_speed_kn, tack_turn_side.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/manoeuvre/compliance.h"
#include "runtime/manoeuvre/tack_metrics.h"
#include "runtime/manoeuvre/turning_metrics.h"
#include "runtime/manoeuvre/zigzag_metrics.h"

namespace vsl::rt::manoeuvre {

struct ManoeuvreReport {
  std::string title;
  std::optional<TurningCircleMetrics> turning_circle;
  std::optional<ZigZagMetrics> zigzag;
  std::optional<InitialTurningMetrics> initial_turning;
  std::optional<ComplianceTable> compliance;
  std::optional<TackMetrics> tack;
  std::vector<std::string> notes;  // about the report as a whole, e.g. why no metric applies
};

nlohmann::json ToJson(const ManoeuvreReport& report);

// Writes ToJson(report), indented and without negative zeros, to path through the project's one
// writer (runtime/io). Returns false and explains in *error if the file cannot be written.
bool WriteJson(const ManoeuvreReport& report, const std::string& path, std::string* error);

}  // namespace vsl::rt::manoeuvre
