// `vsl cache clear` and `vsl cache path`: the folder of compiled object code that lets a
// second run of the same vessel skip LLVM (compiler/object_cache.h). `--no-cache` on any
// command neither reads nor fills it.
#include <filesystem>
#include <iostream>

#include "CLI/CLI.hpp"
#include "cli/commands.h"
#include "cli/common.h"
#include "compiler/object_cache.h"

namespace vsl::cli {

void AddCacheCommand(CLI::App& app, int* status) {
  auto* cmd = app.add_subcommand("cache", "The compiled-code cache ($XDG_CACHE_HOME/vsl, else ~/.cache/vsl)");
  cmd->require_subcommand(1);
  auto* clear = cmd->add_subcommand("clear", "Remove every compiled vessel from the cache");
  clear->callback([status] {
    const std::string folder = ObjectCodeCache::DefaultFolder();
    if (folder.empty()) {
      PrintError("there is no cache folder: neither XDG_CACHE_HOME nor HOME is set");
      *status = 1;
      return;
    }
    int removed = 0;
    std::string error;
    if (!ObjectCodeCache::Clear(folder, &removed, &error)) {
      PrintError(error);
      *status = 1;
      return;
    }
    std::cout << "removed " << removed << (removed == 1 ? " entry" : " entries") << " from " << folder << "\n";
  });
  auto* path = cmd->add_subcommand("path", "Print the cache folder");
  path->callback([status] {
    const std::string folder = ObjectCodeCache::DefaultFolder();
    if (folder.empty()) {
      PrintError("there is no cache folder: neither XDG_CACHE_HOME nor HOME is set");
      *status = 1;
      return;
    }
    std::cout << folder << "\n";
  });
}

}  // namespace vsl::cli
