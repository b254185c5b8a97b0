#include "runtime/manoeuvre/steering.h"

#include <limits>

namespace vsl::rt::manoeuvre {

std::unique_ptr<Steering> Steering::Create(std::unique_ptr<RudderOrder> order,
                                           const Rudder::Options& rudder, std::string* error) {
  if (!order) {
    if (error) *error = "the steering has no rudder order to follow";
    return nullptr;
  }
  if (!rudder.IsValid(error)) return nullptr;
  return std::make_unique<Steering>(std::move(order), rudder);
}

void Steering::DecideOrder(double t_s, double psi_rad, double r_rad_s) {
  last_order_rad_ = rudder_.ClampOrder(order_->Command(t_s, psi_rad, r_rad_s));
}

RudderResponse Steering::Update(double t_s, double psi_rad, double r_rad_s, double rudder_rad) {
  DecideOrder(t_s, psi_rad, r_rad_s);
  return {last_order_rad_, rudder_rad, rudder_.Rate(rudder_rad, last_order_rad_)};
}

void Steering::Sample(double t_s, double psi_rad, double r_rad_s) {
  double rudder = Held(t_s);
  // A sample at the time of the last one decides again (the hold it replaces lasted no time).
  if (hold_.valid && t_s > hold_.t_s) previous_ = hold_;
  const Hold last = hold_;
  DecideOrder(t_s, psi_rad, r_rad_s);
  // A decision the order dates between the samples (a zig-zag's heading check) has been in
  // force since then: the servo is where it would be had it followed the new order from that
  // moment, not a whole step late. The motion of the step just taken is not redone.
  const double since = order_->switch_time_s();
  if (last.valid && since > last.t_s && since < t_s) {
    const double at_switch = rudder_.Advance(last.rudder_rad, last.order_rad, since - last.t_s);
    rudder = rudder_.Advance(at_switch, last_order_rad_, t_s - since);
  }
  hold_ = {true, t_s, rudder, last_order_rad_};
  held_t_s_ = std::numeric_limits<double>::quiet_NaN();
}

RudderResponse Steering::Evaluate(double t_s, double psi_rad, double r_rad_s) {
  // Calls after t_s belong to an attempt the integrator threw away, and a call at t_s is
  // replaced: undo them, newest first, so that the order ends as it was before the earliest.
  while (!history_.empty() && history_.back().t_s >= t_s) {
    order_->Restore(*history_.back().before);  // in place: references to order() stay valid
    spare_.push_back(std::move(history_.back().before));
    history_.pop_back();
  }
  double rudder = rudder_.ClampOrder(initial_rudder_rad_);
  if (!history_.empty()) {
    const Segment& last = history_.back();
    rudder = rudder_.Advance(last.rudder_rad, last.order_rad, t_s - last.t_s);
  }
  // Copies of the order law are recycled: one per stage of a Runge-Kutta step would
  // otherwise be a heap allocation per force evaluation.
  std::unique_ptr<RudderOrder> before;
  if (spare_.empty()) {
    before = order_->Clone();
  } else {
    before = std::move(spare_.back());
    spare_.pop_back();
    before->Restore(*order_);
  }
  last_order_rad_ = rudder_.ClampOrder(order_->Command(t_s, psi_rad, r_rad_s));
  history_.push_back({t_s, rudder, last_order_rad_, std::move(before)});
  // An integrator goes back at most to the start of its current step: a short memory is
  // plenty, and the oldest entries are never needed again. Trimmed in bulk, so that the
  // history stays a plain vector that allocates nothing once warm.
  constexpr std::size_t kMemory = 64;
  if (history_.size() >= 2 * kMemory) {
    const auto keep_from = history_.end() - static_cast<std::ptrdiff_t>(kMemory);
    for (auto it = history_.begin(); it != keep_from; ++it) spare_.push_back(std::move(it->before));
    history_.erase(history_.begin(), keep_from);
  }
  return {last_order_rad_, rudder, rudder_.Rate(rudder, last_order_rad_)};
}

}  // namespace vsl::rt::manoeuvre
