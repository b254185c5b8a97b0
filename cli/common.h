// What every `vsl` command shares: finding the standard library, loading files with the
// prelude, and printing diagnostics and errors to stderr.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "study/study_loader.h"

namespace vsl::cli {

// The folder of the bundled .vsl modules: $VSL_STDLIB, else the one this build was made from.
std::string StdlibDir();

// A compilation whose diagnostics go to stderr, with the prelude and the search path set,
// and the compiled-code cache of ObjectCodeCache::DefaultFolder() unless UseCodeCache(false)
// (the command line's --no-cache) turned it off.
std::unique_ptr<Compilation> MakeCompilation();
void UseCodeCache(bool use);

void PrintError(const std::string& message);

// study::LoadStudy into `c`, with an error that is no diagnostic printed as well.
bool LoadStudyOrSay(Compilation& c, const std::string& file, const std::string& study,
                    const std::vector<std::string>& sets, const std::vector<std::string>& sweeps, bool interpret,
                    study::LoadedStudy* out);

// After a run: a native module's failure reported with its location (true when one failed),
// and the native modules' end-of-run reports printed to stderr ("vsl: report: chain.x = 1") and
// kept in *reports when given.
bool NativeAfterRun(const study::LoadedVessel& v, Diagnostics& d,
                    std::vector<std::pair<std::string, std::string>>* reports = nullptr);

// Keeps a command's compilation and loaded study (its JIT, AST and graph among them) to the end
// of the process instead of taking them apart when the command returns: declared after them,
// its destructor moves them into storage that is never freed. Nobody reads them again and the
// process ends soon after (EndProcess). A study with native or link modules is destroyed as
// usual, so that their libraries' destroy functions run and their links close. Sanitizer builds
// destroy everything, so that their leak check sees the program's own.
class KeepUntilExit {
 public:
  KeepUntilExit(std::unique_ptr<Compilation>* c, study::LoadedStudy* loaded) : c_(c), loaded_(loaded) {}
  ~KeepUntilExit();
  KeepUntilExit(const KeepUntilExit&) = delete;
  KeepUntilExit& operator=(const KeepUntilExit&) = delete;

 private:
  std::unique_ptr<Compilation>* c_;
  study::LoadedStudy* loaded_;
};

// For a command whose points are solved on worker threads at once (a stationary sweep, the
// beat and run searches): each new thread gets a malloc arena of its own, as glibc's default
// is, instead of the one arena every thread of vsl shares (cli/vsl_main.cc). The workers
// allocate at every solve (SUNDIALS' solver memory, the results' vectors), and on one arena's
// lock they waited for each other: the YD-41 jib polar took 183 ms instead of 140 ms, with 1900
// context switches instead of 35. Must be called before the command starts its first thread
// (glibc fixes the number of arenas when a second thread first allocates); it costs the fresh
// arenas' page faults (about 1000 for the polar, 10 ms of processor time).
void UseArenaPerThread();

// Ends the process with `status` once every output is written, flushed and checked (main's
// last step): stdio's buffers are flushed, and the static destructors and exit handlers of the
// linked libraries (LLVM's command-line options, ANTLR's grammar) are skipped. Returns (to
// return the status from main) in sanitizer builds and when stdio cannot be flushed.
int EndProcess(int status);

}  // namespace vsl::cli
