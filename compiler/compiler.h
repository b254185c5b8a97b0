// The compiler's public interface: .vsl files in, checked program and native functions out.
//
//   vsl::Compilation c(options, callback);
//   if (!c.Load({"models/box.vsl"})) ...           // parse, resolve imports, check
//   auto vessel = vsl::CompiledVessel::Build(c, "Box", vessel_options);
//   vessel->Total(inputs, params, out6);
//
// The compiler knows nothing of ships: a vessel is a set of module instances whose outputs
// are six generalized force components; the runtime decides what the inputs mean.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "compiler/native.h"
#include "compiler/program.h"
#include "compiler/source.h"
#include "compiler/vessel.h"

namespace vsl {

class Graph;
class Interpreter;
class Jit;
struct FunctionSpec;
struct VesselGraph;

struct CompileOptions {
  // Where `import "x"` looks after the importing file's own folder.
  std::vector<std::string> search_dirs;
  // Files loaded before the user's (the frames of stdlib/prelude.vsl).
  std::vector<std::string> prelude;
  int max_errors = 50;
  // The stdlib folder, whose files are named in the advice for an unknown module ("it is
  // declared in stdlib/gravity.vsl"); empty: no advice.
  std::string stdlib_dir;
  // A folder of compiled object code (object_cache.h): a vessel whose code is there is loaded
  // instead of compiled, and one compiled is stored. Empty: no cache (the library's default;
  // the vsl command uses ObjectCodeCache::DefaultFolder() unless given --no-cache).
  std::string code_cache;

  // The options of a program that uses a stdlib/ folder: its prelude loaded first, and
  // `import "stdlib/x.vsl"` and `import "x"` both found from any folder.
  static CompileOptions WithStdlib(const std::string& stdlib_dir);
};

class Compilation {
 public:
  explicit Compilation(CompileOptions options, Diagnostics::Callback callback = nullptr);
  // Parses the files and everything they import, then checks them. False on any error.
  bool Load(const std::vector<std::string>& paths);
  const Program& program() const { return program_; }
  Diagnostics& diagnostics() { return diags_; }
  SourceManager& sources() { return sources_; }
  const CompileOptions& options() const { return options_; }
  // The syntax tree of a loaded file as `vsl compile --emit=ast` prints it (the path as it was
  // loaded); empty when no file of that path was loaded.
  std::string AstText(const std::string& path) const;
  ~Compilation();

 private:
  friend class CompiledVessel;  // compiles the laws lowered here
  // A study's `law`s lowered against its vessel's inputs and t (CheckLaws), once, for every
  // vessel that compiles them (VesselOptions::law_studies).
  struct StudyLaws;
  bool LoadFile(const std::string& path, const SourceRange& from);
  void CheckLaws();
  bool LoadAll(const std::vector<std::string>& paths);
  std::string WhereDeclared(const std::string& name) const;
  std::string Resolve(const std::string& import, const std::string& from_dir) const;

  CompileOptions options_;
  Diagnostics diags_;
  SourceManager sources_;
  Program program_;
  std::vector<std::string> loaded_;
  std::map<std::string, std::unique_ptr<StudyLaws>> laws_;  // by study
};

struct VesselOptions {
  std::vector<std::string> jacobian_params;     // "instance.param", or "*"
  std::map<std::string, ExternBinding> externs;  // runtime functions by name
  bool interpret = false;                        // the interpreter instead of the JIT
  bool keep_optimized_ir = false;                // keep the IR after its passes (--emit=llvm)
  // False: the JIT skips its IR passes and compiles every entry point at the "none" code
  // generation level (Jit::Compile): the same numbers (no fast-math either way, so the same
  // IEEE operations; compiler_tests compares them bit for bit), the YD-41 built in 0.75x the
  // time, its total 1.6x and its Jacobian 1.3x slower (vsl_bench compile). For code evaluated
  // a few times (the fuzz test's thousand mutated vessels, a one-off eval), not for solves.
  // Its compiled code has cache keys of its own.
  bool optimize = true;
  // The inputs of the fifth entry point, Partials: the Jacobian's columns of these inputs
  // alone, in this order (a name the vessel does not read gives a zero column). A caller that
  // needs a few columns at every evaluation (the runtime: the accelerations, for the added
  // mass) gets them without the rest of the Jacobian and its runtime functions' partials.
  std::vector<std::string> partial_inputs;
  // Studies of this vessel whose `law target = expr;` statements are compiled with it, each as
  // an entry point of its own (CompiledVessel::Law), in one module that goes through the same
  // compiled-code cache as the vessel's (a law's value at every evaluation of a run then costs
  // a call, not an interpretation of its graph). A study without laws adds nothing.
  std::vector<std::string> law_studies;
  // The inputs whose Jacobian columns a run reads (the free variables of its solves); unset:
  // every input. The Jacobian of a sailing yacht has 19 input columns, and a VPP reads three of
  // them: the others are code that is compiled and evaluated at every Newton step for nothing.
  // Columns not asked for are not computed and hold NaN, so that a reader of one meets an
  // error, never a wrong number. The parameter columns (jacobian_params) are always computed.
  std::optional<std::vector<std::string>> jacobian_inputs;
};

// A study's `law target = expr;` as compiled with its vessel: an expression of the vessel's
// inputs (the state among them) and the time t.
struct CompiledLaw {
  std::string study;
  int index = 0;       // its place among the study's laws (StudyItem::law_index)
  std::string target;  // what it sets, as the study names it: an input ("push") or a parameter ("crew.y")
  Dimension dim;       // of its value
  SourceRange range;   // its expression
};

// The five native functions of a compiled vessel, in the order Build compiles them.
enum class EntryPoint { kTotal, kPerInstance, kReports, kJacobian, kPartials };
inline constexpr int kEntryPoints = 5;

class CompiledVessel {
 public:
  // Null on failure, with the reasons in the compilation's diagnostics.
  static std::unique_ptr<CompiledVessel> Build(Compilation& c, const std::string& vessel,
                                               const VesselOptions& options);
  ~CompiledVessel();
  const VesselFunctions& functions() const { return f_; }
  // True when the Jacobian columns of these inputs (those of them the vessel has) read no
  // input and call no runtime function: the same at every evaluation of a run. The runtime
  // asks it of the accelerations, to take a constant added-mass matrix once. `moving_params`:
  // parameter slots that change during a run (a study's parameter laws), which count as inputs.
  bool JacobianIsConstantIn(const std::vector<std::string>& input_names,
                            const std::vector<int>& moving_params = {}) const;
  const VesselDesc& desc() const { return *desc_; }
  // out[6]
  void Total(const double* in, const double* p, double* out) const { Call(EntryPoint::kTotal, in, p, out); }
  // out[6 * instances]
  void PerInstance(const double* in, const double* p, double* out) const { Call(EntryPoint::kPerInstance, in, p, out); }
  // out[reports]
  void Reports(const double* in, const double* p, double* out) const { Call(EntryPoint::kReports, in, p, out); }
  // out[6 * jacobian_cols], row-major
  void Jacobian(const double* in, const double* p, double* out) const { Call(EntryPoint::kJacobian, in, p, out); }
  // out[6 * partial_columns()], row-major: the Jacobian's columns of VesselOptions::partial_inputs
  void Partials(const double* in, const double* p, double* out) const { Call(EntryPoint::kPartials, in, p, out); }
  int partial_columns() const { return partial_columns_; }
  // The laws of VesselOptions::law_studies, study by study in the order given, each study's in
  // statement order.
  const std::vector<CompiledLaw>& laws() const { return laws_; }
  // The place in laws() of a study's law_index-th law; -1 when it was not compiled.
  int FindLaw(const std::string& study, int law_index) const;
  // out[0] = the value of laws()[k] at `in`: the vessel's inputs (functions().inputs, in their
  // order), then the time t in s, in[functions().inputs.size()].
  void Law(int k, const double* in, double* out) const {
    if (NativeFn fn = law_native_[static_cast<size_t>(k)]) fn(in, nullptr, out);
    else InterpretLaw(k, in, out);
  }
  bool interpreted() const { return !interpreters_.empty(); }
  // The native code was loaded from the compiled-code cache, not compiled.
  bool from_cache() const;
  // Total as the native function itself, for callers that evaluate it in an inner loop;
  // null when interpreted.
  NativeFn native_total() const { return interpreted() ? nullptr : native_[static_cast<int>(EntryPoint::kTotal)]; }
  // LLVM IR after the JIT's passes (empty when interpreted).
  const std::string& optimized_ir() const { return ir_; }
  // The unoptimised IR and the expression graph, for `vsl compile --emit`.
  std::string UnoptimizedIr() const;
  std::string GraphText() const;

 private:
  CompiledVessel() = default;
  void Call(EntryPoint which, const double* in, const double* p, double* out) const {
    if (NativeFn fn = native_[static_cast<int>(which)]) fn(in, p, out);
    else Interpret(which, in, p, out);
  }
  void Interpret(EntryPoint which, const double* in, const double* p, double* out) const;
  void InterpretLaw(int k, const double* in, double* out) const;
  bool ImportLaws(Compilation& c, const VesselOptions& options);
  std::vector<FunctionSpec> LawSpecs() const;
  static std::string LawSymbol(size_t k);
  std::vector<FunctionSpec> Specs() const;  // the entry points, in EntryPoint order
  VesselFunctions f_;
  std::unique_ptr<VesselGraph> g_;  // compiler/vessel_graph.h
  const VesselDesc* desc_ = nullptr;
  std::vector<ExternBinding> externs_;
  std::vector<std::unique_ptr<Interpreter>> interpreters_;
  std::unique_ptr<Jit> jit_;
  NativeFn native_[kEntryPoints] = {nullptr, nullptr, nullptr, nullptr, nullptr};
  // The Jacobian's columns, made when code must be compiled (or interpreted, or printed), not
  // when it is loaded from the cache; Specs() keys both entry points by what determines them
  // (jacobian_key_, partials_key_), so that the cache is asked before they exist.
  void MakeJacobian() const;
  mutable std::once_flag jacobian_made_;
  std::vector<bool> in_jacobian_;      // by input slot: a column of the Jacobian entry point
  std::vector<int> partial_slots_;     // by partial column: its input slot (-1: the vessel has none)
  std::vector<int> derivative_slots_;  // the input columns differentiated, ascending
  std::string jacobian_key_, partials_key_;
  mutable std::vector<int> jacobian_roots_;  // g_->jacobian, NaN in the input columns not asked for
  mutable std::vector<int> partial_roots_;
  int partial_columns_ = 0;
  std::string ir_;
  // The laws: their own graph over the inputs and t (laws read no parameter), roots, code.
  std::vector<CompiledLaw> laws_;
  std::unique_ptr<Graph> law_graph_;
  std::vector<int> law_roots_;
  std::vector<ExternBinding> law_externs_;
  std::vector<std::unique_ptr<Interpreter>> law_interpreters_;
  std::unique_ptr<Jit> law_jit_;
  std::vector<NativeFn> law_native_;
};

// Runs fn on a thread with a large stack: the parser recurses as deeply as the input nests.
void RunWithLargeStack(const std::function<void()>& fn);

}  // namespace vsl
