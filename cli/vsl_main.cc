// The `vsl` command line: one subcommand per job, messages on stderr, results on stdout or
// in the named files, exit 0 on success and non-zero (below 128) on any failure.
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <new>
#include <stdexcept>

#include "CLI/CLI.hpp"
#include "cli/commands.h"
#include "cli/common.h"
#include "cli/interruption.h"

namespace {

// The heap's next 24 MiB in transparent huge pages. A first touch of a 4 KiB page costs a page
// fault, about 16 us on the virtual machines VSL is measured on: a warm Mariner turn touched
// some 500 heap pages, the YD-41 polar 2500, for 5 and 25 ms of kernel time. A 2 MiB huge page
// is one fault and about 0.1 ms. The kernel gives one only where the whole aligned 2 MiB lies in
// a region marked MADV_HUGEPAGE (the `madvise` setting of
// /sys/kernel/mm/transparent_hugepage/enabled, Debian's default) and holds no small page yet, so
// the heap's free top is moved to the next 2 MiB boundary first (the skipped addresses stay
// untouched and cost nothing), the heap is grown past the region, and the region advised. Each
// huge page touched adds up to 2 MiB of resident memory. Where the kernel has no huge pages
// madvise fails (EINVAL) and the heap keeps small pages: only speed is lost.
void PrepareHeapPages() {
  constexpr size_t kHuge = size_t{2} << 20, kRegion = size_t{24} << 20;  // below M_MMAP_THRESHOLD
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return;  // a sanitizer's allocator is not glibc's
#endif
  // The main arena's free top chunk ends at the program break (mallinfo2's keepcost is its size).
  const size_t top_size = mallinfo2().keepcost;
  if (top_size == 0) return;
  char* const top = static_cast<char*>(sbrk(0)) - top_size;
  char* aligned = reinterpret_cast<char*>((reinterpret_cast<uintptr_t>(top) + kHuge - 1) & ~(kHuge - 1));
  // Too close to the boundary for a block before it: the headers of the blocks below would be
  // written into the region's first page, which would then keep small pages.
  if (aligned - top <= 64) aligned += kHuge;
  // A block that ends where the 2 MiB region begins, never freed (a chunk is its request plus
  // 16 bytes of header, here 16-byte aligned), then one that grows the heap past the region.
  // volatile: the compiler may drop a malloc whose block is not used, and a malloc-free pair.
  if (aligned - top > 64) {
    void* volatile skipped = std::malloc(static_cast<size_t>(aligned - top) - 32);
    (void)skipped;
  }
  void* volatile grown = std::malloc(kRegion);
  std::free(grown);
  madvise(aligned, kRegion, MADV_HUGEPAGE);  // an error only costs speed
}

// The heap of a short process, set before the static initialisers of the libraries linked in
// (LLVM's options, ANTLR's grammar: half a megabyte of heap) run: a constructor of priority 101
// runs before every constructor of default priority in the executable.
__attribute__((constructor(101))) void SetUpHeap() {
  // The heap of a short process: blocks up to 32 MiB come from the heap rather than from
  // mappings of their own (glibc maps 128 KiB and more afresh and unmaps it when freed, so
  // every such vector of a run faults its pages in again), freed memory is not handed back to
  // the system (a run ends in seconds), and the heap grows in steps of 4 MiB. One arena for
  // every thread: glibc gives each new thread (the parser's large stack, the JIT's and the
  // sweeps' workers) an arena of its own, a fresh mapping whose pages all fault in again; the
  // threads' own caches (tcache) keep most allocations off the shared arena's lock. A command
  // whose workers solve at once takes arenas per thread again (UseArenaPerThread).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 4 << 20);
  mallopt(M_ARENA_MAX, 1);
  PrepareHeapPages();
}

}  // namespace

int main(int argc, char** argv) {
  vsl::cli::InstallSignalHandlers();
  CLI::App app{"VSL: force models of ships and yachts, compiled and solved"};
  app.require_subcommand(1);
  // Accepted before or after the subcommand (fallthrough). It is read from argv before the
  // commands run, since they run inside parse().
  bool no_cache = false;  // (the value is read from argv below)
  app.add_flag("--no-cache", no_cache, "compile every vessel afresh: neither read nor fill the compiled-code cache");
  app.fallthrough();
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--no-cache") == 0) vsl::cli::UseCodeCache(false);
  int status = 0;
  vsl::cli::AddCheckCommand(app, &status);
  vsl::cli::AddCompileCommand(app, &status);
  vsl::cli::AddEvalCommand(app, &status);
  vsl::cli::AddSolveCommand(app, &status);
  vsl::cli::AddSimulateCommand(app, &status);
  vsl::cli::AddHydrostaticsCommand(app, &status);
  vsl::cli::AddCacheCommand(app, &status);
  // The commands run inside parse(). Whatever a library throws past them ends here as a
  // sentence and exit 1, never as an abort.
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return vsl::cli::EndProcess(app.exit(e));
  } catch (const std::bad_alloc&) {
    vsl::cli::PrintError("out of memory: the run asked for more memory than the machine gives it");
    return 1;
  } catch (const std::exception& e) {
    vsl::cli::PrintError(std::string("internal error: ") + e.what());
    return 1;
  } catch (...) {
    vsl::cli::PrintError("internal error: an unknown exception");
    return 1;
  }
  // What the commands printed with std::cout (eval, compile) is checked as the files are: a
  // full disk or a closed pipe is an error, not a silent loss.
  errno = 0;
  std::cout.flush();
  if (!std::cout) {
    vsl::cli::PrintError(std::string("cannot write the standard output") + (errno ? ": " + std::string(std::strerror(errno)) : ""));
    return 1;
  }
  return vsl::cli::EndProcess(status);
}
