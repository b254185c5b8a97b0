// The Linux joystick (linux/joystick.h, /dev/input/jsN) as a helm: its `js_event` records read
// from a device, or from any file that delivers them (a FIFO in the tests), on a thread of its
// own; an axis becomes the manual rudder order, the buttons become commands.
//
// The axis: full deflection (+-32767) is the rudder's limit, positive to starboard, with a dead
// band around the centre (a stick at rest is never exactly at 0) outside which the order grows
// linearly from 0, so that leaving the band does not jump. Events flagged JS_EVENT_INIT (the
// state the driver reports on opening) are not inputs: the helm is touched only by a move.
// A read error or the end of the file (the device unplugged, the FIFO's writer gone) ends the
// reading with a message; the helm then holds the last order it was given.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace vsl::rt::manoeuvre {

// One js_event: time in ms, value, type (JS_EVENT_BUTTON 1, JS_EVENT_AXIS 2, | JS_EVENT_INIT
// 0x80), number of the axis or button.
struct JoystickEvent {
  std::uint32_t time_ms = 0;
  std::int16_t value = 0;
  std::uint8_t type = 0;
  std::uint8_t number = 0;
};

// Cuts a byte stream into js_event records (8 bytes each, the host's byte order); a read may
// end inside a record.
class JoystickParser {
 public:
  void Feed(const char* bytes, std::size_t size);
  bool Next(JoystickEvent* event);

 private:
  std::vector<char> pending_;
  std::size_t offset_ = 0;
};

struct JoystickMapping {
  int rudder_axis = 0;
  double dead_band = 0.05;  // fraction of full deflection
};

// The stick's deflection in [-1, 1] for an axis value, 0 inside the dead band; times the
// rudder's limit it is the rudder order.
double AxisDeflection(std::int16_t value, const JoystickMapping& mapping);

// What the reader reports, on its own thread.
struct JoystickHandlers {
  std::function<void(double deflection)> rudder;
  std::function<void(int button)> button;  // pressed (not released)
  std::function<void(const std::string& message)> lost;
};

class JoystickReader {
 public:
  // Opens `path` (blocking until a FIFO has a writer) and starts reading. nullptr with
  // "cannot open the joystick 'PATH': No such file or directory" and the like.
  static std::unique_ptr<JoystickReader> Open(const std::string& path, const JoystickMapping& mapping,
                                              JoystickHandlers handlers, std::string* error);
  ~JoystickReader();  // stops the thread and closes the file

  bool lost() const { return lost_.load(); }

 private:
  JoystickReader(const std::string& path, int fd, const JoystickMapping& mapping, JoystickHandlers handlers);
  void Loop();

  std::string path_;
  int fd_;
  JoystickMapping mapping_;
  JoystickHandlers handlers_;
  std::atomic<bool> stop_{false}, lost_{false};
  std::thread thread_;
};

}  // namespace vsl::rt::manoeuvre
