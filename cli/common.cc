#include "cli/common.h"

#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "compiler/object_cache.h"

namespace vsl::cli {

std::string StdlibDir() {
  if (const char* env = std::getenv("VSL_STDLIB"); env && *env) return env;
  return VSL_STDLIB_DIR;
}

namespace {
bool use_code_cache = true;
}  // namespace

void UseCodeCache(bool use) { use_code_cache = use; }

std::unique_ptr<Compilation> MakeCompilation() {
  CompileOptions o = CompileOptions::WithStdlib(StdlibDir());
  if (use_code_cache) o.code_cache = ObjectCodeCache::DefaultFolder();
  return std::make_unique<Compilation>(o, [](const Diagnostic& d) { std::cerr << Render(d); });
}

void PrintError(const std::string& message) { std::cerr << "vsl: error: " << message << "\n"; }

bool LoadStudyOrSay(Compilation& c, const std::string& file, const std::string& study,
                    const std::vector<std::string>& sets, const std::vector<std::string>& sweeps, bool interpret,
                    study::LoadedStudy* out) {
  std::string error;
  if (study::LoadStudy(c, file, study, sets, sweeps, interpret, out, &error)) return true;
  if (!error.empty()) PrintError(error);
  return false;
}

bool NativeAfterRun(const study::LoadedVessel& v, Diagnostics& d,
                    std::vector<std::pair<std::string, std::string>>* reports) {
  if (!v.native) return false;
  auto lines = v.native->EndOfRunReport();
  for (const auto& [key, value] : lines) std::cerr << "vsl: report: " << key << " = " << value << "\n";
  if (reports) *reports = std::move(lines);
  return v.native->ReportFailure(d);
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

KeepUntilExit::~KeepUntilExit() {
  if (kSanitized) return;
  const study::LoadedVessel* v = loaded_->vessel.get();
  if (v && v->native && !v->native->empty()) return;
  // Never freed: the process's end takes the memory back (measured: 1.7 M instructions of a
  // warm Mariner turn's 106 M went to taking these apart).
  struct Kept {
    std::unique_ptr<Compilation> c;
    study::LoadedStudy loaded;
  };
  [[maybe_unused]] Kept* kept = new Kept{std::move(*c_), std::move(*loaded_)};
}

void UseArenaPerThread() {
  // glibc's own limit on a 64-bit machine, eight arenas a core (mallopt takes no 0 for it).
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  mallopt(M_ARENA_MAX, static_cast<int>(8 * cores));
}

int EndProcess(int status) {
  if (kSanitized || std::fflush(nullptr) != 0) return status;
  std::_Exit(status);
}

}  // namespace vsl::cli
