// The subcommands of `vsl`, each in its own file; each sets *status to the exit code.
#pragma once

namespace CLI {
class App;
}

namespace vsl::cli {
void AddCheckCommand(CLI::App& app, int* status);
void AddCompileCommand(CLI::App& app, int* status);
void AddEvalCommand(CLI::App& app, int* status);
void AddSolveCommand(CLI::App& app, int* status);
void AddSimulateCommand(CLI::App& app, int* status);
void AddHydrostaticsCommand(CLI::App& app, int* status);
void AddCacheCommand(CLI::App& app, int* status);
}  // namespace vsl::cli
