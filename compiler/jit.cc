#include "compiler/jit.h"

#include "compiler/object_cache.h"

#include <map>
#include <mutex>
#include <algorithm>
#include <atomic>
#include <system_error>
#include <thread>

#include "llvm/Config/llvm-config.h"
#include "llvm/ExecutionEngine/ObjectCache.h"
#include "llvm/ExecutionEngine/Orc/CompileUtils.h"
#include "llvm/ExecutionEngine/Orc/ExecutionUtils.h"
#include "llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h"
#include "llvm/ExecutionEngine/Orc/LLJIT.h"
#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Instructions.h"
#include "llvm/IR/LLVMContext.h"
#include "llvm/IR/Module.h"
#include "llvm/IR/Verifier.h"
#include "llvm/Passes/PassBuilder.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/MemoryBuffer.h"
#include "llvm/Support/TargetSelect.h"
#include "llvm/Support/raw_ostream.h"
#include "llvm/Target/TargetMachine.h"
#include "llvm/Transforms/InstCombine/InstCombine.h"
#include "llvm/Transforms/Scalar/EarlyCSE.h"

namespace vsl {


namespace {

// LLVM's machine-code sinking, at the "less" code generation level, off for the process: on
// the YD-41's total it took 275 M of the 1.47 G instructions of its code generation, and the
// code it left was slower, not faster (callgrind, warm `vpp_jib`: the total's 28 895
// evaluations 481 M instructions with it, 418 M without). A vessel's functions are
// straight-line code whose only branches are the hypot guards; moving arithmetic into those
// blocks gains nothing. LLVM offers no switch but its option; absent (another LLVM), it is
// left alone.
void DisableMachineSinking() {
  auto& options = llvm::cl::getRegisteredOptions();
  auto it = options.find("disable-machine-sink");
  if (it != options.end())
    if (auto* disable = dynamic_cast<llvm::cl::opt<bool>*>(it->second)) disable->setValue(true);
}

void InitializeOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    llvm::InitializeNativeTarget();
    llvm::InitializeNativeTargetAsmPrinter();
    DisableMachineSinking();
  });
}

std::string ErrorText(llvm::Error e) {
  std::string s;
  llvm::raw_string_ostream os(s);
  os << e;
  return os.str();
}

// The IR passes a function gets before code generation, by its use. The graph the code is
// emitted from is already folded and shared (graph.h): what is left for LLVM is to fold the
// emitter's own patterns (a comparison made a double and tested again, x * 1, a chain of
// selects) and the common subexpressions that folding exposes. InstCombine and early CSE do
// that. On the YD-41 (callgrind, `vpp_jib`) the O1 and O2 pipelines made no faster code: the
// warm run's 28 895 totals took 418.2 M instructions after O2 or O1, 418.6 M after these two,
// its 7077 Jacobians 302.8 M after O1, 302.4 M after these two; the Jacobian's passes and code
// generation cost 1.16 G instructions with O2, 0.97 G with O1, 0.53 G with these two, the
// total's 1.24 G, 1.18 G and 0.97 G. Code run once per solved point (FunctionUse::kPerPoint)
// gets no pass: 0.21 G instructions to compile each of the YD-41's breakdowns against 0.54 G
// with O2, for 8 M more in a warm run (0.5 %).
constexpr const char* kPasses = "instcombine,early-cse";

void RunPasses(llvm::Module& m, llvm::TargetMachine* tm, const std::vector<std::string>& names) {
  llvm::LoopAnalysisManager lam;
  llvm::FunctionAnalysisManager fam;
  llvm::CGSCCAnalysisManager cgam;
  llvm::ModuleAnalysisManager mam;
  llvm::PassBuilder pb(tm);
  pb.registerModuleAnalyses(mam);
  pb.registerCGSCCAnalyses(cgam);
  pb.registerFunctionAnalyses(fam);
  pb.registerLoopAnalyses(lam);
  pb.crossRegisterProxies(lam, fam, cgam, mam);
  llvm::FunctionPassManager fpm;
  fpm.addPass(llvm::InstCombinePass());
  fpm.addPass(llvm::EarlyCSEPass());
  for (const auto& name : names)
    if (llvm::Function* f = m.getFunction(name)) fpm.run(*f, fam);
}

// The passes and the functions they run on, for the cache key.
std::string PassesKey(const std::vector<std::string>& names) {
  std::string key = "passes ";
  key += kPasses;
  key += " on";
  for (const auto& name : names) key.append(" ").append(name);
  return key;
}

// Keeps a function compiled at the "none" level within LLVM's fast instruction selector
// (FastISel), which gives a whole basic block to SelectionDAG from the first instruction it
// cannot select, and the blocks of a vessel's functions are long: InstCombine turns a nested
// test (`if a then (if b then x else 0) else 0`) into `select i1 a, i1 b, i1 false`, a select
// of i1 that FastISel does not take. The YD-41's Jacobian has five of them; with them its
// build took 3.43 G instructions, without them 1.16 G (callgrind, after O2; SelectionDAG's
// list scheduler is quadratic in a block). Each becomes the `and` or `or` it stands for: the
// same bit, since nothing in this code is poison (no fast-math flags, no integer arithmetic
// that could overflow), which is the only case where the select and the `and` differ.
void KeepFastISelFriendly(llvm::Function& f) {
  std::vector<llvm::SelectInst*> selects;
  for (auto& block : f)
    for (auto& inst : block)
      if (auto* sel = llvm::dyn_cast<llvm::SelectInst>(&inst); sel && sel->getType()->isIntegerTy(1))
        selects.push_back(sel);
  for (llvm::SelectInst* sel : selects) {
    llvm::IRBuilder<> b(sel);
    llvm::Value* c = sel->getCondition();
    llvm::Value* t = sel->getTrueValue();
    llvm::Value* e = sel->getFalseValue();
    auto* tc = llvm::dyn_cast<llvm::ConstantInt>(t);
    auto* ec = llvm::dyn_cast<llvm::ConstantInt>(e);
    llvm::Value* r = ec && ec->isZero()  ? b.CreateAnd(c, t)
                     : tc && tc->isOne() ? b.CreateOr(c, e)
                                         : b.CreateOr(b.CreateAnd(c, t), b.CreateAnd(b.CreateNot(c), e));
    sel->replaceAllUsesWith(r);
    sel->eraseFromParent();
  }
}

}  // namespace

namespace {

// One group of functions compiled by its own LLJIT at one code generation level.
struct Group {
  std::vector<FunctionSpec> specs;
  std::vector<std::string> passes;  // the functions that get RunPasses
  llvm::CodeGenOpt::Level level;
  std::string key;                              // in the cache; empty: no cache
  std::unique_ptr<llvm::MemoryBuffer> cached;   // the object code the cache had under key
  std::unique_ptr<llvm::ObjectCache> store;  // declared first: it outlives the JIT's compiler
  std::unique_ptr<llvm::orc::LLJIT> jit;
  std::vector<std::pair<std::string, NativeFn>> functions;
  std::string error, ir;
  bool from_cache = false;
};

// Hands the object code LLVM compiles to the cache, under the module's identifier (its key).
// Lookups go through ObjectCodeCache::Load before the IR is optimised, so getObject has
// nothing to add.
class StoreInCache : public llvm::ObjectCache {
 public:
  explicit StoreInCache(const ObjectCodeCache& cache) : cache_(cache) {}
  void notifyObjectCompiled(const llvm::Module* m, llvm::MemoryBufferRef object) override {
    cache_.Store(m->getModuleIdentifier(), std::string_view(object.getBufferStart(), object.getBufferSize()));
  }
  std::unique_ptr<llvm::MemoryBuffer> getObject(const llvm::Module*) override { return nullptr; }

 private:
  const ObjectCodeCache& cache_;
};

// The compiler of the group's LLJIT, which makes its target machine when it is first given a
// module: a group loaded from the cache is given none, and making a target machine (LLVM's
// tables for this CPU) was a cost of every warm run.
class LazyCompiler : public llvm::orc::IRCompileLayer::IRCompiler {
 public:
  LazyCompiler(llvm::orc::JITTargetMachineBuilder jtmb, llvm::ObjectCache* store)
      : IRCompiler(llvm::orc::irManglingOptionsFromTargetOptions(jtmb.getOptions())),
        jtmb_(std::move(jtmb)), store_(store) {}
  llvm::Expected<std::unique_ptr<llvm::MemoryBuffer>> operator()(llvm::Module& m) override {
    if (!compiler_) {
      auto machine = jtmb_.createTargetMachine();
      if (!machine) return machine.takeError();
      compiler_ = std::make_unique<llvm::orc::TMOwningSimpleCompiler>(std::move(*machine), store_);
    }
    return (*compiler_)(m);
  }

 private:
  llvm::orc::JITTargetMachineBuilder jtmb_;
  llvm::ObjectCache* store_;
  std::unique_ptr<llvm::orc::TMOwningSimpleCompiler> compiler_;
};

// The machine this process runs on, at a code generation level.
llvm::Expected<llvm::orc::JITTargetMachineBuilder> HostMachine(llvm::CodeGenOpt::Level level) {
  auto jtmb = llvm::orc::JITTargetMachineBuilder::detectHost();
  if (!jtmb) return jtmb.takeError();
  jtmb->setCodeGenOptLevel(level);
  // Position-independent code reaches the runtime functions' context symbols through a
  // global offset table, wherever in the address space the runtime put them.
  jtmb->setRelocationModel(llvm::Reloc::PIC_);
  return jtmb;
}

// The data layout of a machine, made once per process for each (triple, CPU, features): a
// group loaded from the cache needs it and no target machine otherwise.
llvm::Expected<llvm::DataLayout> LayoutOf(const llvm::orc::JITTargetMachineBuilder& jtmb) {
  static std::mutex mutex;
  static std::map<std::string, std::string> layouts;
  const std::string id = jtmb.getTargetTriple().str() + " " + jtmb.getCPU() + " " + jtmb.getFeatures().getString();
  std::lock_guard<std::mutex> lock(mutex);
  auto it = layouts.find(id);
  if (it == layouts.end()) {
    auto dl = llvm::orc::JITTargetMachineBuilder(jtmb).getDefaultDataLayoutForTarget();
    if (!dl) return dl.takeError();
    it = layouts.emplace(id, dl->getStringRepresentation()).first;
  }
  return llvm::DataLayout(it->second);
}

std::string GroupKey(const ObjectCodeCache& cache, const llvm::orc::JITTargetMachineBuilder& jtmb, const Group& g,
                     const Graph& graph, const std::vector<bool>& has_context) {
  // The target machine's triple is the builder's.
  return ObjectCodeCache::Key({"vsl object code", cache.salt(), LLVM_VERSION_STRING, jtmb.getTargetTriple().str(),
                               jtmb.getCPU(), jtmb.getFeatures().getString(),
                               std::to_string(static_cast<int>(g.level)), PassesKey(g.passes),
                               ModuleKeyText(graph, g.specs, has_context)});
}

// g->key and g->cached, when there is a cache: before any IR is made, so that a hit skips the
// IR, O2 and code generation. (The optimised IR of `vsl compile --emit=llvm` needs the
// optimiser, so it bypasses the cache.)
void AskCache(const Graph& graph, const std::vector<bool>& has_context, const ObjectCodeCache& cache, Group* g) {
  auto jtmb = HostMachine(g->level);
  if (!jtmb) {
    g->error = "LLVM cannot describe this machine: " + ErrorText(jtmb.takeError());
    return;
  }
  g->key = GroupKey(cache, *jtmb, *g, graph, has_context);
  if (auto object = cache.Load(g->key)) g->cached = llvm::MemoryBuffer::getMemBufferCopy(*object, g->key);
}

void CompileGroup(const Graph& graph, const std::vector<ExternBinding>& externs, bool keep_ir,
                  const ObjectCodeCache* cache, Group* g) {
  auto jtmb = HostMachine(g->level);
  if (!jtmb) {
    g->error = "LLVM cannot describe this machine: " + ErrorText(jtmb.takeError());
    return;
  }
  const std::vector<bool> has_context = HasContext(externs);
  std::unique_ptr<StoreInCache> store;
  if (cache && !keep_ir && g->key.empty()) {
    AskCache(graph, has_context, *cache, g);
    if (!g->error.empty()) return;
  }
  const bool cached = g->cached != nullptr;
  if (!cached && !g->key.empty()) store = std::make_unique<StoreInCache>(*cache);
  auto ctx = std::make_unique<llvm::LLVMContext>();
  std::unique_ptr<llvm::Module> m;
  std::unique_ptr<llvm::TargetMachine> tm;
  if (!cached) {
    auto made = jtmb->createTargetMachine();
    if (!made) {
      g->error = "LLVM has no code generator for this machine: " + ErrorText(made.takeError());
      return;
    }
    tm = std::move(*made);
    m = EmitModule(*ctx, graph, g->specs, has_context);
    m->setTargetTriple(tm->getTargetTriple().str());
    m->setDataLayout(tm->createDataLayout());
    if (!g->key.empty()) m->setModuleIdentifier(g->key);
    std::string verify;
    llvm::raw_string_ostream vos(verify);
    if (llvm::verifyModule(*m, &vos)) {
      g->error = "internal error: the generated LLVM IR does not verify: " + vos.str();
      return;
    }
  }
  auto layout = tm ? llvm::Expected<llvm::DataLayout>(tm->createDataLayout()) : LayoutOf(*jtmb);
  if (!layout) {
    g->error = "LLVM has no code generator for this machine: " + ErrorText(layout.takeError());
    return;
  }
  // One compiler whether or not there is a cache, so that the code is the same either way.
  llvm::orc::LLJITBuilder builder;
  builder.setJITTargetMachineBuilder(*jtmb);
  builder.setDataLayout(*layout);
  builder.setCompileFunctionCreator(
        [cache_store = store.get()](llvm::orc::JITTargetMachineBuilder jtmb)
            -> llvm::Expected<std::unique_ptr<llvm::orc::IRCompileLayer::IRCompiler>> {
          return std::make_unique<LazyCompiler>(std::move(jtmb), cache_store);
        });
  auto lljit = builder.create();
  if (!lljit) {
    g->error = "creating the LLJIT failed: " + ErrorText(lljit.takeError());
    return;
  }
  if (!cached) {
    RunPasses(*m, tm.get(), g->passes);
    if (g->level == llvm::CodeGenOpt::None)
      for (auto& f : *m) KeepFastISelFriendly(f);
    if (keep_ir) g->ir = ModuleText(*m);
  }

  llvm::orc::JITDylib& jd = (*lljit)->getMainJITDylib();
  // libm (sin, atan2, ...) from this process; the table helpers by their addresses, so that
  // the executable need not export its symbols (-rdynamic).
  auto gen = llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess((*lljit)->getDataLayout().getGlobalPrefix());
  if (!gen) {
    g->error = "cannot search this process for libm: " + ErrorText(gen.takeError());
    return;
  }
  jd.addGenerator(std::move(*gen));
  llvm::orc::MangleAndInterner mangle((*lljit)->getExecutionSession(), (*lljit)->getDataLayout());
  llvm::orc::SymbolMap helpers;
  auto add = [&](const char* name, void* address) {
    helpers[mangle(name)] = llvm::JITEvaluatedSymbol(llvm::pointerToJITTargetAddress(address),
                                                     llvm::JITSymbolFlags::Exported);
  };
  add("vsl_table1", reinterpret_cast<void*>(&vsl_table1));
  add("vsl_table1_slope", reinterpret_cast<void*>(&vsl_table1_slope));
  add("vsl_table2", reinterpret_cast<void*>(&vsl_table2));
  add("vsl_table2_dx", reinterpret_cast<void*>(&vsl_table2_dx));
  add("vsl_table2_dy", reinterpret_cast<void*>(&vsl_table2_dy));
  for (size_t i = 0; i < externs.size(); ++i) {
    add(ExternFunctionSymbol(static_cast<int>(i)).c_str(), reinterpret_cast<void*>(externs[i].fn));
    if (externs[i].ctx) add(ExternContextSymbol(static_cast<int>(i)).c_str(), externs[i].ctx);
  }
  if (auto err = jd.define(llvm::orc::absoluteSymbols(helpers))) {
    g->error = "registering the table helpers failed: " + ErrorText(std::move(err));
    return;
  }
  if (cached) {
    g->from_cache = true;
    if (auto err = (*lljit)->addObjectFile(std::move(g->cached))) {
      g->error = "adding the cached object code to the JIT failed: " + ErrorText(std::move(err));
      return;
    }
  } else if (auto err = (*lljit)->addIRModule(llvm::orc::ThreadSafeModule(std::move(m), std::move(ctx)))) {
    g->error = "adding the module to the JIT failed: " + ErrorText(std::move(err));
    return;
  }
  for (const auto& f : g->specs) {
    auto sym = (*lljit)->lookup(f.name);
    if (!sym) {
      g->error = "the JIT cannot find the compiled function '" + f.name + "': " + ErrorText(sym.takeError());
      return;
    }
    g->functions.emplace_back(f.name, sym->toPtr<NativeFn>());
  }
  g->jit = std::move(*lljit);
  g->store = std::move(store);
}

}  // namespace

struct Jit::Groups {
  std::vector<Group> groups;
};

std::unique_ptr<Jit> Jit::Compile(const Graph& graph, const std::vector<FunctionSpec>& functions,
                                  const std::vector<ExternBinding>& externs, std::string* error,
                                  std::string* optimized_ir, const std::vector<FunctionUse>& uses,
                                  const ObjectCodeCache* cache, bool optimize, bool only_from_cache) {
  InitializeOnce();
  // Code run in the solvers' inner loops gets the "less" code generation level, the rest
  // "none" (FastISel and the fast register allocator): instruction selection and register
  // allocation of the long basic blocks of a Jacobian dominate the build, and "less" made the
  // YD-41's Jacobian 27 % faster to run for 4.8x its code generation (2.54 G instructions
  // against 0.53 G, callgrind). Unoptimised, every function skips the passes and takes "none".
  // Three groups, by use (the code run once per solved point apart from the Jacobian's, both
  // at "none"), so that two cores share the build evenly: the YD-41's inner-loop group and its
  // Jacobian take about the same time, and the per-point group goes to whichever is done first.
  auto groups = std::make_unique<Groups>();
  groups->groups.resize(3);
  groups->groups[0].level = optimize ? llvm::CodeGenOpt::Less : llvm::CodeGenOpt::None;
  groups->groups[1].level = llvm::CodeGenOpt::None;
  groups->groups[2].level = llvm::CodeGenOpt::None;
  for (size_t i = 0; i < functions.size(); ++i) {
    const FunctionUse use = uses.empty() ? FunctionUse::kInnerLoop : uses[i];
    Group& g = groups->groups[use == FunctionUse::kInnerLoop ? 0 : use == FunctionUse::kPerPoint ? 1 : 2];
    g.specs.push_back(functions[i]);
    if (optimize && use != FunctionUse::kPerPoint) g.passes.push_back(functions[i].name);
  }
  if (only_from_cache) {
    // Every group from the cache, or nothing: the caller has yet to make the roots of the
    // functions keyed by their key_text.
    if (!cache || optimized_ir) return nullptr;
    const std::vector<bool> has_context = HasContext(externs);
    for (auto& g : groups->groups) {
      if (g.specs.empty()) continue;
      AskCache(graph, has_context, *cache, &g);
      if (!g.error.empty()) {
        *error = g.error;
        return nullptr;
      }
      if (!g.cached) return nullptr;
    }
  }
  // The groups taken in turn, the longest builds first (the Jacobian, the inner loop, the
  // per-point code), by this thread and as many more as there are other cores. This thread
  // takes part: a new thread's heap is a fresh malloc arena whose every page faults in (a
  // yacht's cold build touched 40 MB), while this thread's is warm or, on vsl's main thread,
  // in huge pages.
  std::vector<Group*> todo;
  for (int i : {2, 0, 1})
    if (!groups->groups[i].specs.empty()) todo.push_back(&groups->groups[i]);
  std::atomic<size_t> next{0};
  auto work = [&graph, &externs, optimized_ir, cache, &todo, &next] {
    for (size_t i; (i = next++) < todo.size();) CompileGroup(graph, externs, optimized_ir != nullptr, cache, todo[i]);
  };
  const size_t workers = std::min<size_t>(todo.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> threads;
  for (size_t i = 1; i < workers; ++i) {
    try {
      threads.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no thread to be had: this one takes the rest
    }
  }
  work();
  for (auto& t : threads) t.join();
  auto out = std::unique_ptr<Jit>(new Jit());
  for (auto& g : groups->groups) {
    if (!g.error.empty()) {
      *error = g.error;
      return nullptr;
    }
    out->functions_.insert(out->functions_.end(), g.functions.begin(), g.functions.end());
    if (!g.specs.empty()) out->from_cache_ = out->from_cache_ && g.from_cache;
    if (optimized_ir) *optimized_ir += g.ir;
  }
  out->groups_ = std::move(groups);
  return out;
}

Jit::~Jit() = default;

NativeFn Jit::Lookup(const std::string& name) const {
  for (const auto& [n, f] : functions_)
    if (n == name) return f;
  return nullptr;
}

}  // namespace vsl
