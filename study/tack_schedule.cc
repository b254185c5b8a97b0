#include "study/tack_schedule.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "runtime/manoeuvre/sign_convention.h"

namespace vsl::study {

void TackSchedule::Sample(double t_s, double psi_rad) {
  if (head_to_wind_s_) return;
  const double twa = rt::manoeuvre::WrapToPi(o_.wind_from_rad - psi_rad);
  const bool crossed = std::fabs(twa) < 0.5 * std::numbers::pi && (o_.twa0_rad >= 0 ? twa < 0 : twa > 0);
  if (crossed) {
    double t = t_s;
    if (last_t_s_ && last_twa_rad_ != twa) t = *last_t_s_ + (t_s - *last_t_s_) * last_twa_rad_ / (last_twa_rad_ - twa);
    head_to_wind_s_ = t;
  }
  last_t_s_ = t_s;
  last_twa_rad_ = twa;
}

void TackSchedule::Apply(double t_s, double* params) const {
  // A function of t alone, written whole: a stepper that interpolates its samples evaluates at
  // times before the step that noticed head to wind.
  const double since = head_to_wind_s_ ? t_s - *head_to_wind_s_ : -1.0;
  if (since < 0) {
    if (o_.crew_slot >= 0) params[o_.crew_slot] = o_.crew_y0_m;
    for (const Sail& s : o_.sails) params[s.slot] = s.optimum;
    return;
  }
  if (o_.crew_slot >= 0) {
    const double tau = std::min(since / o_.crew_time_s, 1.0);
    const double step = tau * tau * (3 - 2 * tau);
    params[o_.crew_slot] = o_.crew_y0_m * (1 - 2 * step);
  }
  const double back = std::min(since / o_.trim_time_s, 1.0);
  for (const Sail& s : o_.sails) params[s.slot] = s.from + (s.optimum - s.from) * back;
}

}  // namespace vsl::study
