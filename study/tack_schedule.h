// The crew and the sails of a yacht through a tack (Hochkirch & Brandt 4.3 name the crew's
// trimming time as what their simulation lacks): what happens from the moment the bow crosses
// the true wind (head to wind), which the schedule notices at the accepted steps of a run.
//
//   crew   the athwartship position y0 of the approach goes to its mirror -y0 over crew_time,
//          y(t) = y0 (1 - 2 S(tau)), S = 3 tau^2 - 2 tau^3, tau = (t - t_htw) / crew_time in
//          [0, 1]: a smooth step, so that the crew's velocity is continuous and an adaptive
//          step need not resolve a kink.
//   sails  `held`: nothing changes. `trimmed`: at head to wind the sheets are let go, and the
//          trimmed sail parameters (the approach study's trim variables other than the crew)
//          restart from that study's `from` values and return linearly to the approach's
//          optimum over trim_time: p(t) = from + (optimum - from) min((t - t_htw) / trim_time, 1).
//          The approach's optimum is the new tack's for a symmetric yacht.
// Head to wind is the first accepted step at which twa = wrap(wind_from - psi) has left the
// sign it had at the start (while |twa| < 90 deg, so that a bear-away through 180 deg is not
// one); its time is interpolated linearly in twa between that step and the one before.
#pragma once

#include <optional>
#include <vector>

namespace vsl::study {

class TackSchedule {
 public:
  struct Sail {
    int slot = -1;
    double from = 0, optimum = 0;  // SI
  };
  struct Options {
    double wind_from_rad = 0;  // earth frame, counter-clockwise from x_E
    double twa0_rad = 0;       // at the start; its sign is the old tack's
    int crew_slot = -1;        // parameter slot of the crew's y; -1: no crossing
    double crew_y0_m = 0;
    double crew_time_s = 4;
    std::vector<Sail> sails;   // empty: the sails are held
    double trim_time_s = 10;
  };
  explicit TackSchedule(const Options& options) : o_(options) {}

  // At an accepted step (time and heading).
  void Sample(double t_s, double psi_rad);
  // At every evaluation: the crew's and the sails' parameters at t.
  void Apply(double t_s, double* params) const;
  std::optional<double> head_to_wind_s() const { return head_to_wind_s_; }
  bool active() const { return o_.crew_slot >= 0 || !o_.sails.empty(); }

 private:
  Options o_;
  std::optional<double> head_to_wind_s_;
  std::optional<double> last_t_s_;
  double last_twa_rad_ = 0;
};

}  // namespace vsl::study
