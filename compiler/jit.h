// The ORC LLJIT wrapper: verifies an IR module, optimises it at O2 with the new pass
// manager, and compiles it to native code in this process, or loads the object code a
// previous process compiled for the same IR from an ObjectCodeCache (object_cache.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/codegen.h"
#include "compiler/native.h"

namespace vsl {

class ObjectCodeCache;

class Jit {
 public:
  ~Jit();
  // Compiles every function of `functions`; on failure returns null and says why.
  // hot[i]: functions[i] runs in an inner loop and gets the faster code (empty: all hot).
  // optimize false: no O2 pipeline and the "none" code generation level for every function,
  // hot or not (VesselOptions::optimize): the same numbers, built several times faster, run
  // slower; optimized_ir is then the IR as emitted.
  // only_from_cache: every function's code from the cache or nothing (null with *error empty,
  // and no code generated): a function with a FunctionSpec::key_text may then have no roots
  // yet, the caller making them only when it has to compile.
  static std::unique_ptr<Jit> Compile(const Graph& graph, const std::vector<FunctionSpec>& functions,
                                      const std::vector<ExternBinding>& externs, std::string* error,
                                      std::string* optimized_ir = nullptr, const std::vector<bool>& hot = {},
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
