// The joystick: js_event records cut from a byte stream however it arrives, the axis mapped
// with its dead band, and a reader on a FIFO that follows the stick and notices the writer
// going away.
#include "runtime/manoeuvre/joystick.h"

#include <linux/joystick.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>

#include <catch2/catch.hpp>

namespace vsl::rt::manoeuvre {
namespace {

js_event Event(std::uint8_t type, std::uint8_t number, std::int16_t value) {
  js_event e{};
  e.time = 1234;
  e.type = type;
  e.number = number;
  e.value = value;
  return e;
}

TEST_CASE("js_event records are cut from a stream that splits them anywhere", "[joystick]") {
  const js_event events[2] = {Event(JS_EVENT_AXIS, 0, -32767), Event(JS_EVENT_BUTTON, 3, 1)};
  char bytes[sizeof events];
  std::memcpy(bytes, events, sizeof events);
  JoystickParser parser;
  JoystickEvent e;
  parser.Feed(bytes, 5);
  CHECK_FALSE(parser.Next(&e));
  parser.Feed(bytes + 5, 6);
  REQUIRE(parser.Next(&e));
  CHECK(e.type == JS_EVENT_AXIS);
  CHECK(e.value == -32767);
  CHECK(e.time_ms == 1234);
  CHECK_FALSE(parser.Next(&e));
  parser.Feed(bytes + 11, sizeof bytes - 11);
  REQUIRE(parser.Next(&e));
  CHECK(e.type == JS_EVENT_BUTTON);
  CHECK(e.number == 3);
  CHECK_FALSE(parser.Next(&e));
}

TEST_CASE("the axis is the rudder's deflection with a dead band and no jump", "[joystick]") {
  JoystickMapping m;
  m.dead_band = 0.1;
  CHECK(AxisDeflection(0, m) == 0.0);
  CHECK(AxisDeflection(3000, m) == 0.0);  // 0.092 of full: inside the band
  CHECK(AxisDeflection(32767, m) == Approx(1.0));
  CHECK(AxisDeflection(-32768, m) == Approx(-1.0));
  CHECK(AxisDeflection(static_cast<std::int16_t>(0.55 * 32767), m) == Approx(0.5).margin(1e-4));
  CHECK(AxisDeflection(static_cast<std::int16_t>(0.1001 * 32767), m) == Approx(0.0).margin(1e-3));
}

TEST_CASE("a reader on a FIFO follows the axis, the buttons and the writer's end", "[joystick]") {
  const std::string path = "/tmp/vsl_joystick_test_" + std::to_string(getpid());
  ::unlink(path.c_str());
  REQUIRE(::mkfifo(path.c_str(), 0600) == 0);
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<double> deflections;
  std::vector<int> buttons;
  std::string lost;
  JoystickHandlers h;
  h.rudder = [&](double d) { std::lock_guard<std::mutex> l(mutex); deflections.push_back(d); };
  h.button = [&](int b) { std::lock_guard<std::mutex> l(mutex); buttons.push_back(b); };
  h.lost = [&](const std::string& m) {
    std::lock_guard<std::mutex> l(mutex);
    lost = m;
    changed.notify_all();
  };
  std::thread writer([&] {
    std::ofstream out(path, std::ios::binary);
    const js_event events[] = {Event(JS_EVENT_AXIS | JS_EVENT_INIT, 0, 20000),  // the state on opening
                               Event(JS_EVENT_AXIS, 0, 32767), Event(JS_EVENT_AXIS, 1, 5000),
                               Event(JS_EVENT_BUTTON, 2, 1), Event(JS_EVENT_BUTTON, 2, 0),
                               Event(JS_EVENT_AXIS, 0, 100)};
    out.write(reinterpret_cast<const char*>(events), sizeof events);
  });
  std::string error;
  auto reader = JoystickReader::Open(path, JoystickMapping{}, h, &error);
  REQUIRE(reader);
  writer.join();
  {
    std::unique_lock<std::mutex> l(mutex);
    REQUIRE(changed.wait_for(l, std::chrono::seconds(10), [&] { return !lost.empty(); }));
  }
  CHECK(reader->lost());
  REQUIRE(deflections.size() == 2);
  CHECK(deflections[0] == Approx(1.0));
  CHECK(deflections[1] == 0.0);
  CHECK(buttons == std::vector<int>{2});
  CHECK(lost == "joystick '" + path + "' lost (end of file): the rudder holds its last order");
  reader.reset();
  ::unlink(path.c_str());
  CHECK_FALSE(JoystickReader::Open(path, JoystickMapping{}, h, &error));
  CHECK(error == "cannot open the joystick '" + path + "': No such file or directory");
}

}  // namespace
}  // namespace vsl::rt::manoeuvre
