// `vsl check FILE...`: parse and check, and read every study as solve and simulate would
// (study/study_check.h); exit 1 on any error. `vsl compile FILE --emit=...`:
// print a stage of the pipeline.
#include <filesystem>
#include <iostream>
#include <map>

#include "CLI/CLI.hpp"
#include "cli/commands.h"
#include "cli/common.h"
#include "study/names.h"
#include "study/study_check.h"
#include "study/vessel_setup.h"

namespace vsl::cli {

// The application library, which this command calls.
using namespace vsl::study;

void AddCheckCommand(CLI::App& app, int* status) {
  auto* cmd = app.add_subcommand("check", "Check .vsl files: syntax, names, types, units, and every study as solve and simulate read it");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("files", *files, "the .vsl files")->required();
  cmd->callback([files, status] {
    auto c = MakeCompilation();
    bool ok = c->Load(*files);
    // Every study as a run would read it; each vessel is loaded once, for the interpreter,
    // since check computes nothing.
    if (ok) {
      std::map<std::string, std::unique_ptr<LoadedVessel>> vessels;
      for (const auto& s : c->program().studies) {
        auto [it, fresh] = vessels.try_emplace(s.vessel);
        if (fresh) {
          LoadOptions lo;
          lo.interpret = true;
          lo.load_native = false;  // a native module's declaration is checked; its library is not run
          lo.jacobian_params = VesselJacobianParams(c->program(), s.vessel);
          lo.law_studies = VesselStudies(c->program(), s.vessel);
          it->second = LoadVessel(*c, s.vessel, lo);
          if (!it->second) ok = false;
        }
        if (it->second && !CheckStudy(s, *it->second, c->program(), c->diagnostics())) ok = false;
      }
    }
    int errors = c->diagnostics().error_count();
    if (!ok) std::cerr << errors << (errors == 1 ? " error\n" : " errors\n");
    *status = ok ? 0 : 1;
  });
}

void AddCompileCommand(CLI::App& app, int* status) {
  auto* cmd = app.add_subcommand("compile", "Print a stage of compilation: the AST, the expression graph, or LLVM IR");
  struct Args {
    std::string file, emit = "llvm", vessel;
    bool optimized = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("file", a->file, "the .vsl file")->required();
  cmd->add_option("--emit", a->emit, "ast | ir (the expression graph) | llvm (LLVM IR)")
      ->check(CLI::IsMember({"ast", "ir", "llvm"}));
  cmd->add_option("--vessel", a->vessel, "the vessel to compile (default: the first)");
  cmd->add_flag("--optimized", a->optimized, "with --emit=llvm: the IR after the JIT's passes");
  cmd->callback([a, status] {
    auto c = MakeCompilation();
    if (!c->Load({a->file})) {
      *status = 1;
      return;
    }
    if (a->emit == "ast") {
      std::cout << c->AstText(a->file);
      *status = 0;
      return;
    }
    std::string name = a->vessel;
    if (name.empty()) {
      for (const auto& v : c->program().vessels)
        if (v.directory == std::filesystem::path(a->file).parent_path().string()) {
          name = v.name;
          break;
        }
    }
    if (name.empty()) {
      PrintError("'" + a->file + "' declares no vessel; the graph and the IR are made per vessel (use --vessel)");
      *status = 1;
      return;
    }
    LoadOptions lo;
    lo.interpret = a->emit == "ir" || !a->optimized;
    lo.keep_optimized_ir = a->optimized;
    lo.load_native = false;  // the code calls a native module's functions by name
    auto loaded = LoadVessel(*c, name, lo);
    if (!loaded) {
      *status = 1;
      return;
    }
    const CompiledVessel* v = loaded->compiled.get();
    if (a->emit == "ir") std::cout << v->GraphText();
    else if (a->optimized) std::cout << v->optimized_ir();
    else std::cout << v->UnoptimizedIr();
    *status = 0;
  });
}

}  // namespace vsl::cli
