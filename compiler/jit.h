// The ORC LLJIT wrapper: verifies an IR module, runs the IR passes each function's use calls
// for, and compiles it to native code in this process, or loads the object code a previous
// process compiled for the same IR from an ObjectCodeCache (object_cache.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/codegen.h"
#include "compiler/native.h"

namespace vsl {

class ObjectCodeCache;

// How often a compiled function runs, which decides how it is compiled (jit.cc says why):
// kInnerLoop (the total, the partials, the laws: every Newton iteration and Runge-Kutta stage)
// gets InstCombine and early CSE and the "less" code generation level; kPerIteration (the
// Jacobian: once per Newton iteration, and the largest) the same passes and "none";
// kPerPoint (the breakdowns and reports, once per solved point) no pass and "none".
enum class FunctionUse { kInnerLoop, kPerIteration, kPerPoint };

class Jit {
 public:
  ~Jit();
  // Compiles every function of `functions`; on failure returns null and says why.
  // uses[i]: how often functions[i] runs (empty: all kInnerLoop).
  // optimize false: no IR pass and the "none" code generation level for every function,
  // whatever its use (VesselOptions::optimize): the same numbers, built faster, run slower;
  // optimized_ir is then the IR as emitted.
  // only_from_cache: every function's code from the cache or nothing (null with *error empty,
  // and no code generated): a function with a FunctionSpec::key_text may then have no roots
  // yet, the caller making them only when it has to compile.
  static std::unique_ptr<Jit> Compile(const Graph& graph, const std::vector<FunctionSpec>& functions,
                                      const std::vector<ExternBinding>& externs, std::string* error,
                                      std::string* optimized_ir = nullptr, const std::vector<FunctionUse>& uses = {},
                                      const ObjectCodeCache* cache = nullptr, bool optimize = true,
                                      bool only_from_cache = false);
  NativeFn Lookup(const std::string& name) const;
  // Every function's object code came from the cache (nothing was compiled).
  bool from_cache() const { return from_cache_; }

 private:
  struct Groups;
  std::unique_ptr<Groups> groups_;
  std::vector<std::pair<std::string, NativeFn>> functions_;
  bool from_cache_ = true;
};

}  // namespace vsl
