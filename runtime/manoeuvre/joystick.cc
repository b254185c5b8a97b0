#include "runtime/manoeuvre/joystick.h"

#include <fcntl.h>
#include <linux/joystick.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

namespace vsl::rt::manoeuvre {

static_assert(sizeof(js_event) == 8, "a js_event record is 8 bytes");

void JoystickParser::Feed(const char* bytes, std::size_t size) {
  const std::size_t old = pending_.size();
  pending_.resize(old + size);
  if (size > 0) std::memcpy(pending_.data() + old, bytes, size);
}

bool JoystickParser::Next(JoystickEvent* event) {
  if (pending_.size() - offset_ < sizeof(js_event)) {
    // Keep only the incomplete tail.
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(offset_));
    offset_ = 0;
    return false;
  }
  js_event raw;
  std::memcpy(&raw, pending_.data() + offset_, sizeof raw);
  offset_ += sizeof raw;
  *event = {raw.time, raw.value, raw.type, raw.number};
  return true;
}

double AxisDeflection(std::int16_t value, const JoystickMapping& mapping) {
  const double x = std::clamp(static_cast<double>(value) / 32767.0, -1.0, 1.0);
  const double band = std::clamp(mapping.dead_band, 0.0, 0.99);
  if (std::abs(x) <= band) return 0.0;
  return std::copysign((std::abs(x) - band) / (1.0 - band), x);
}

std::unique_ptr<JoystickReader> JoystickReader::Open(const std::string& path, const JoystickMapping& mapping,
                                                     JoystickHandlers handlers, std::string* error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    *error = fmt::format("cannot open the joystick '{}': {}", path, std::strerror(errno));
    return nullptr;
  }
  return std::unique_ptr<JoystickReader>(new JoystickReader(path, fd, mapping, std::move(handlers)));
}

JoystickReader::JoystickReader(const std::string& path, int fd, const JoystickMapping& mapping,
                               JoystickHandlers handlers)
    : path_(path), fd_(fd), mapping_(mapping), handlers_(std::move(handlers)) {
  thread_ = std::thread([this] { Loop(); });
}

JoystickReader::~JoystickReader() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  ::close(fd_);
}

void JoystickReader::Loop() {
  JoystickParser parser;
  char buffer[256];
  auto lose = [&](const std::string& why) {
    lost_.store(true);
    if (handlers_.lost)
      handlers_.lost(fmt::format("joystick '{}' lost ({}): the rudder holds its last order", path_, why));
  };
  while (!stop_.load()) {
    // A short poll, so that the reader notices the end of the run.
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 100);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return lose(std::strerror(errno));
    if (ready == 0) continue;
    const ssize_t n = ::read(fd_, buffer, sizeof buffer);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n < 0) return lose(std::strerror(errno));
    if (n == 0) return lose("end of file");
    parser.Feed(buffer, static_cast<std::size_t>(n));
    JoystickEvent e;
    while (parser.Next(&e)) {
      if (e.type & JS_EVENT_INIT) continue;
      if ((e.type & JS_EVENT_AXIS) && e.number == mapping_.rudder_axis && handlers_.rudder)
        handlers_.rudder(AxisDeflection(e.value, mapping_));
      if ((e.type & JS_EVENT_BUTTON) && e.value != 0 && handlers_.button) handlers_.button(e.number);
    }
  }
}

}  // namespace vsl::rt::manoeuvre
