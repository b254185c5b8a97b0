// ManualHelm: steering by hand as one more rudder order. It wraps the study's own order and
// follows it until the helm is first touched; from then on the rudder order is the person's
// (nudged by keys, set by a joystick's axis), or the PID autopilot's on the heading it was
// engaged at.
//
// Manual inputs come from another thread (a keyboard, a joystick) into a HelmQueue, or from a
// recorded file (HelmReplay). They take effect at the next accepted step: Steering::Sample
// calls Command() once per accepted step, and Command() takes what has arrived since, dated
// with that step's simulated time. So a run depends on its inputs only through those dates,
// and a recording of (date, input) replayed reproduces it exactly - the wall clock, the time
// scale and pauses never reach the simulation. The helm is for Sample() only: inputs taken in
// a call that Steering::Evaluate rolls back would not be given back.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "runtime/manoeuvre/autopilot.h"
#include "runtime/manoeuvre/rudder_order.h"

namespace vsl::rt::manoeuvre {

// One manual input. Angles are in degrees as the person gives them (1 deg a key press), so
// that the recorded number is exactly the one the helm used.
struct HelmInput {
  enum class Kind {
    kNudge,         // move the manual order by value_deg (positive = towards starboard)
    kOrder,         // set the manual order to value_deg (a joystick's axis)
    kCentre,        // order midships
    kAutopilotOn,   // the PID holds the heading of the moment
    kAutopilotOff,  // back to manual, from the autopilot's last order
    kQuit,          // end the run (at the next output sample)
  };
  Kind kind = Kind::kNudge;
  double value_deg = 0.0;  // kNudge, kOrder
  bool operator==(const HelmInput&) const = default;
};

// The name of a kind in a recording ("nudge_deg", "order_deg", "centre", "autopilot_on",
// "autopilot_off", "quit") and back.
const char* HelmInputName(HelmInput::Kind kind);
std::optional<HelmInput::Kind> HelmInputKind(const std::string& name);

// An input with the simulated time it took effect, s.
struct DatedHelmInput {
  double t_s = 0.0;
  HelmInput input;
};

// Where the helm's inputs come from. Take() is called once per accepted step with its time,
// and appends the inputs that take effect then.
class HelmSource {
 public:
  virtual ~HelmSource() = default;
  virtual void Take(double t_s, std::vector<HelmInput>* inputs) = 0;
};

// Inputs from another thread: Push() from any thread, taken at the next step.
class HelmQueue : public HelmSource {
 public:
  void Push(const HelmInput& input);
  void Take(double t_s, std::vector<HelmInput>* inputs) override;

 private:
  std::mutex mutex_;
  std::vector<HelmInput> pending_;
};

// Inputs of a recording, each taken at the first step at or after its date.
class HelmReplay : public HelmSource {
 public:
  explicit HelmReplay(std::vector<DatedHelmInput> inputs) : inputs_(std::move(inputs)) {}
  void Take(double t_s, std::vector<HelmInput>* inputs) override;
  bool finished() const { return next_ == inputs_.size(); }

 private:
  std::vector<DatedHelmInput> inputs_;
  size_t next_ = 0;
};

class ManualHelm : public RudderOrder {
 public:
  struct Options {
    double rudder_limit_rad = DegToRad(35.0);  // manual orders are clamped to it
    // The autopilot engaged by hand (its course is the heading at engagement; its limit is
    // lowered to the rudder's).
    Autopilot::Options autopilot = DefaultAutopilot();
    static Autopilot::Options DefaultAutopilot();
  };
  enum class Mode { kStudy, kManual, kAutopilot };

  ManualHelm(std::unique_ptr<RudderOrder> study_order, const Options& options,
             std::shared_ptr<HelmSource> source);

  double Command(double t_s, double psi_rad, double r_rad_s) override;
  bool done() const override { return study_->done(); }
  std::string status() const override;
  double switch_time_s() const override {
    return mode_ == Mode::kStudy ? study_->switch_time_s() : RudderOrder::switch_time_s();
  }
  std::unique_ptr<RudderOrder> Clone() const override;
  void Restore(const RudderOrder& copy) override;

  Mode mode() const { return mode_; }
  double manual_order_rad() const { return DegToRad(manual_deg_); }
  bool quit_requested() const { return quit_; }
  // Every input that took effect, with its date: the recording.
  const std::vector<DatedHelmInput>& applied() const { return applied_; }

 private:
  void Apply(const HelmInput& input, double t_s, double psi_rad);

  std::unique_ptr<RudderOrder> study_;
  Options options_;
  std::shared_ptr<HelmSource> source_;
  Autopilot pilot_;
  Mode mode_ = Mode::kStudy;
  double manual_deg_ = 0.0;    // the manual order, deg (kept in the inputs' unit)
  double last_order_rad_ = 0.0;  // the order of the last call, whoever gave it
  bool quit_ = false;
  std::vector<HelmInput> taken_;  // scratch for Take()
  std::vector<DatedHelmInput> applied_;
};

}  // namespace vsl::rt::manoeuvre
