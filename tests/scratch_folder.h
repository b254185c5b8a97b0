// A fresh, empty folder under the system's temporary directory for one test, removed with it:
// the tests that run the `vsl` executable write their inputs and outputs there.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace vsl::testing {

class ScratchFolder {
 public:
  // prefix: which test's folder it is, e.g. "vsl_outputs_test"; the process id and a counter
  // keep parallel and successive tests apart.
  explicit ScratchFolder(const std::string& prefix) {
    static int counter = 0;
    dir = std::filesystem::temp_directory_path() /
          (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~ScratchFolder() { std::filesystem::remove_all(dir); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  std::string operator/(const std::string& name) const { return (dir / name).string(); }

  std::filesystem::path dir;
};

}  // namespace vsl::testing
