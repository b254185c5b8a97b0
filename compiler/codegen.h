// Code generation: the expression graph to an LLVM IR module.
//
// Each requested function becomes `void name(const double* inputs, const double* params,
// double* out)`, out[k] being the k-th root. All functions of a vessel live in one module so
// that LLVM shares work between them; inside one function every graph node is emitted once,
// which is what fusing the modules of a vessel into one function buys.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/graph.h"
#include "compiler/interpreter.h"

namespace llvm {
class LLVMContext;
class Module;
}  // namespace llvm

namespace vsl {

struct FunctionSpec {
  std::string name;
  std::vector<int> roots;
  // When not empty, stands for the roots and their cone in ModuleKeyText: a text that
  // determines them (VesselGraph::DerivativeKeyText for the Jacobian's), so that the cache can
  // be asked before the roots exist (Jit::Compile's only_from_cache).
  std::string key_text;
};

// Runtime function i of the graph is called as the symbol ExternFunctionSymbol(i), with the
// address of the symbol ExternContextSymbol(i) as its context pointer; the JIT defines both
// from the bindings when it loads the code (a binding without a context gets a null pointer
// instead: has_context[i]). The module holds no address of this process, so its object code
// can be kept and loaded again by another process.
std::unique_ptr<llvm::Module> EmitModule(llvm::LLVMContext& ctx, const Graph& graph,
                                         const std::vector<FunctionSpec>& functions,
                                         const std::vector<bool>& has_context);
std::vector<bool> HasContext(const std::vector<ExternBinding>& externs);
std::string ExternFunctionSymbol(int index);
std::string ExternContextSymbol(int index);

// Everything EmitModule reads, as bytes: the tables, each function's name, roots and the
// nodes of its cone, and has_context. Two calls with equal texts emit the same module, so
// the compiled-code cache keys on this instead of on the module's printed IR (printing a
// vessel's IR cost a tenth of a warm YD-41 polar), and a hit needs no IR at all. Whatever
// EmitModule comes to read must be added here. A function with a key_text is keyed by it
// instead of by its roots' cone.
std::string ModuleKeyText(const Graph& graph, const std::vector<FunctionSpec>& functions,
                          const std::vector<bool>& has_context);

// The module as LLVM assembly text.
std::string ModuleText(const llvm::Module& m);

}  // namespace vsl
