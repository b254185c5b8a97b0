#include "compiler/compiler.h"

#include <pthread.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <system_error>
#include <thread>

#include "compiler/interpreter.h"
#include "compiler/jit.h"
#include "compiler/object_cache.h"
#include "compiler/parser.h"
#include "compiler/sema.h"
#include "compiler/vessel_graph.h"
#include "llvm/IR/LLVMContext.h"
#include "llvm/IR/Module.h"

namespace vsl {

namespace fs = std::filesystem;

CompileOptions CompileOptions::WithStdlib(const std::string& stdlib_dir) {
  fs::path stdlib(stdlib_dir);
  CompileOptions o;
  o.search_dirs = {stdlib.parent_path().string(), stdlib.string()};
  o.prelude = {(stdlib / "prelude.vsl").string()};
  o.stdlib_dir = stdlib.string();
  return o;
}

Compilation::Compilation(CompileOptions options, Diagnostics::Callback callback)
    : options_(std::move(options)), diags_(std::move(callback), options_.max_errors) {}

std::string Compilation::Resolve(const std::string& import, const std::string& from_dir) const {
  std::vector<std::string> names = {import};
  if (fs::path(import).extension() != ".vsl") names.push_back(import + ".vsl");
  std::vector<std::string> dirs = {from_dir};
  dirs.insert(dirs.end(), options_.search_dirs.begin(), options_.search_dirs.end());
  for (const auto& d : dirs) {
    for (const auto& n : names) {
      fs::path p = fs::path(d) / n;
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
    }
  }
  return "";
}

bool Compilation::LoadFile(const std::string& path, const SourceRange& from) {
  std::error_code ec;
  std::string canon = fs::weakly_canonical(path, ec).string();
  for (const auto& l : loaded_)
    if (l == canon) return true;  // imported twice, or a cycle: once is enough
  loaded_.push_back(canon);
  std::string error;
  const SourceFile* f = sources_.Load(path, &error);
  if (!f) {
    diags_.Error(from, error);
    return false;
  }
  auto file = ParseFile(*f, diags_);
  if (!file) return false;
  std::string dir = fs::path(path).parent_path().string();
  bool ok = true;
  for (const auto& imp : file->imports) {
    std::string resolved = Resolve(imp.path, dir);
    if (resolved.empty()) {
      std::string where = dir.empty() ? "." : dir;
      for (const auto& d : options_.search_dirs) where += ", " + d;
      diags_.Error(imp.range, "cannot find the import \"" + imp.path + "\" (looked in " + where + ")");
      ok = false;
      continue;
    }
    ok = LoadFile(resolved, imp.range) && ok;
  }
  program_.files.push_back(std::move(file));
  return ok;
}

bool Compilation::LoadAll(const std::vector<std::string>& paths) {
  bool ok = true;
  for (const auto& p : options_.prelude) ok = LoadFile(p, SourceRange{}) && ok;
  for (const auto& p : paths) ok = LoadFile(p, SourceRange{}) && ok;
  if (diags_.has_errors()) return false;
  Analyze(program_, diags_, [this](const std::string& name) { return WhereDeclared(name); });
  if (!diags_.has_errors()) CheckLaws();
  return ok;
}

bool Compilation::Load(const std::vector<std::string>& paths) {
  bool ok = true;
  RunWithLargeStack([&] {
    // The boundary of the library: whatever the ANTLR runtime (or an allocation) throws
    // becomes a diagnostic, never an abort.
    try {
      ok = LoadAll(paths);
    } catch (const std::bad_alloc&) {
      diags_.Error(SourceRange{}, "out of memory while reading the model");
      ok = false;
    } catch (const std::exception& e) {
      diags_.Error(SourceRange{}, std::string("internal error while reading the model: ") + e.what());
      ok = false;
    } catch (...) {
      diags_.Error(SourceRange{}, "internal error while reading the model");
      ok = false;
    }
  });
  return ok && !diags_.has_errors();
}

// The stdlib file that declares a module, function or frame of this name, as an import path
// ("stdlib/gravity.vsl"); read only when a name is unknown, so that a correct model pays nothing.
std::string Compilation::WhereDeclared(const std::string& name) const {
  if (options_.stdlib_dir.empty()) return "";
  std::error_code ec;
  fs::path root = fs::path(options_.stdlib_dir).lexically_normal();
  if (root.filename().empty()) root = root.parent_path();
  const std::regex decl("(^|\\n)\\s*(module|function|frame)\\s+" + name + "\\b");
  std::vector<fs::path> files;
  for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && it->path().extension() == ".vsl") files.push_back(it->path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (std::regex_search(text.str(), decl))
      return (fs::path(root.filename()) / f.lexically_relative(root)).generic_string();
  }
  return "";
}

struct Compilation::StudyLaws {
  Graph graph;                    // over the vessel's inputs, then t: input slot inputs.size()
  std::vector<int> roots;         // by law_index
  std::vector<CompiledLaw> laws;  // by law_index
  std::vector<std::string> inputs;  // the vessel's inputs the graph's slots stand for
};

Compilation::~Compilation() = default;

std::string Compilation::AstText(const std::string& path) const {
  std::string text;
  for (const auto& f : program_.files)
    if (f->source->path == path) text += ast::Dump(*f);
  return text;
}

// A study's control laws read its vessel's inputs and the time: lowered here against them,
// once, so that `vsl check` reports their mistakes like any other and every vessel that
// compiles them (CompiledVessel::Build with VesselOptions::law_studies) takes the same graph.
void Compilation::CheckLaws() {
  for (const auto& st : program_.studies) {
    const VesselDesc* v = program_.FindVessel(st.vessel);
    if (!v) continue;
    std::vector<const ast::Expr*> exprs;
    for (const auto& it : st.items)
      if (it.law) exprs.push_back(it.law);
    if (exprs.empty()) continue;
    VesselFunctions f;
    VesselGraph g;
    if (!BuildVesselGraph(program_, *v, {}, &f, &g, diags_)) continue;  // the inputs, no Jacobian
    auto laws = std::make_unique<StudyLaws>();
    std::vector<std::pair<std::string, Dimension>> names;
    for (const auto& in : f.inputs) {
      names.emplace_back(in.name, in.dim);
      laws->inputs.push_back(in.name);
    }
    names.emplace_back("t", Dimension::Time());
    std::vector<Dimension> dims;
    if (!LowerExpressions(program_, exprs, names, &laws->graph, &laws->roots, &dims, diags_)) continue;
    for (const auto& it : st.items)
      if (it.law) laws->laws.push_back({st.name, it.law_index, it.target, dims[laws->laws.size()], it.law->range});
    laws_[st.name] = std::move(laws);
  }
}

std::unique_ptr<CompiledVessel> CompiledVessel::Build(Compilation& c, const std::string& name,
                                                      const VesselOptions& options) {
  Diagnostics& diags = c.diagnostics();
  const VesselDesc* desc = c.program().FindVessel(name);
  if (!desc) {
    std::string known;
    for (const auto& v : c.program().vessels) known += (known.empty() ? "" : ", ") + v.name;
    diags.Error(SourceRange{}, "there is no vessel '" + name + "'" +
                                   (known.empty() ? " in these files" : "; the vessels are " + known));
    return nullptr;
  }
  auto cv = std::unique_ptr<CompiledVessel>(new CompiledVessel());
  cv->desc_ = desc;
  cv->g_ = std::make_unique<VesselGraph>();
  // The Jacobian's columns are not made here: a run whose code comes from the cache never
  // reads them (MakeJacobian).
  if (!BuildVesselGraph(c.program(), *desc, options.jacobian_params, &cv->f_, cv->g_.get(), diags)) return nullptr;
  const Graph& g = cv->g_->graph;
  for (const auto& e : g.externs()) {
    auto it = options.externs.find(e.name);
    if (it == options.externs.end() || it->second.fn == nullptr) {
      diags.Error(desc->range, "vessel '" + name + "' calls the runtime function '" + e.name +
                                   "', which this runtime does not provide");
      return nullptr;
    }
    cv->externs_.push_back(it->second);
  }
  const VesselFunctions& f = cv->f_;
  // The input columns of the Jacobian entry point (the others hold NaN) and of the partials.
  cv->in_jacobian_.assign(f.inputs.size(), !options.jacobian_inputs);
  if (options.jacobian_inputs)
    for (size_t slot = 0; slot < f.inputs.size(); ++slot)
      cv->in_jacobian_[slot] = std::find(options.jacobian_inputs->begin(), options.jacobian_inputs->end(),
                                         f.inputs[slot].name) != options.jacobian_inputs->end();
  for (const auto& input : options.partial_inputs) cv->partial_slots_.push_back(f.FindInput(input));
  cv->partial_columns_ = static_cast<int>(options.partial_inputs.size());
  for (size_t slot = 0; slot < f.inputs.size(); ++slot)
    if (cv->in_jacobian_[slot] || std::find(cv->partial_slots_.begin(), cv->partial_slots_.end(),
                                            static_cast<int>(slot)) != cv->partial_slots_.end())
      cv->derivative_slots_.push_back(static_cast<int>(slot));
  const bool use_cache = !options.interpret && !options.keep_optimized_ir && !c.options().code_cache.empty();
  if (use_cache) {
    // What the two entry points made of derivatives are keyed on in the cache: the graph
    // before differentiation, the columns, and which of them each entry point returns.
    const std::string derivatives = cv->g_->DerivativeKeyText(f, cv->derivative_slots_);
    auto put = [](std::string* text, int v) { text->append(reinterpret_cast<const char*>(&v), sizeof v); };
    cv->jacobian_key_ = derivatives + " jacobian";
    for (bool in : cv->in_jacobian_) put(&cv->jacobian_key_, in);
    // No partials: no derivative in the hot group, whose key is then its cones alone.
    if (!cv->partial_slots_.empty()) {
      cv->partials_key_ = derivatives + " partials";
      for (int slot : cv->partial_slots_) put(&cv->partials_key_, slot);
    }
  } else {
    cv->MakeJacobian();
  }
  std::vector<FunctionSpec> specs = cv->Specs();
  if (!cv->ImportLaws(c, options)) return nullptr;
  if (options.interpret) {
    for (const auto& s : specs) cv->interpreters_.push_back(std::make_unique<Interpreter>(g, s.roots, cv->externs_));
    for (const auto& s : cv->LawSpecs())
      cv->law_interpreters_.push_back(std::make_unique<Interpreter>(*cv->law_graph_, s.roots, cv->law_externs_));
    return cv;
  }
  std::string error, law_error;
  // The total is hot (every Newton iteration and Runge-Kutta stage), and so are the partials
  // (the added mass of every Runge-Kutta stage); the Jacobian is evaluated once per Newton
  // iteration, the breakdowns once per solved point.
  std::unique_ptr<ObjectCodeCache> cache;
  if (!c.options().code_cache.empty())
    cache = std::make_unique<ObjectCodeCache>(c.options().code_cache, [&diags](const std::string& notice) {
      diags.Warning(SourceRange{}, notice);
    });
  // The laws, if any, compile beside the vessel on a thread of their own: their module is
  // small beside the vessel's three groups, which the calling thread and one thread for each
  // other core share.
  std::thread laws;
  auto compile_laws = [&cv, &law_error, &cache, &options] {
    cv->law_jit_ = Jit::Compile(*cv->law_graph_, cv->LawSpecs(), cv->law_externs_, &law_error, nullptr, {}, cache.get(),
                                options.optimize);
  };
  if (!cv->laws_.empty()) {
    try {
      laws = std::thread(compile_laws);
    } catch (const std::system_error&) {
      compile_laws();  // no thread to be had: here, before the vessel
    }
  }
  const std::vector<FunctionUse> uses = {FunctionUse::kInnerLoop, FunctionUse::kPerPoint, FunctionUse::kPerPoint,
                                         FunctionUse::kPerIteration, FunctionUse::kInnerLoop};
  // First from the cache alone, keyed without the Jacobian's columns; only if some code is not
  // there are the columns made (the vessel's own graph: the laws' thread does not read it).
  if (use_cache)
    cv->jit_ = Jit::Compile(g, specs, cv->externs_, &error, nullptr, uses, cache.get(), options.optimize, true);
  if (!cv->jit_ && error.empty()) {
    cv->MakeJacobian();
    specs = cv->Specs();
    cv->jit_ = Jit::Compile(g, specs, cv->externs_, &error, options.keep_optimized_ir ? &cv->ir_ : nullptr, uses,
                            cache.get(), options.optimize);
  }
  if (laws.joinable()) laws.join();
  if (!cv->jit_ || (!cv->laws_.empty() && !cv->law_jit_)) {
    diags.Error(desc->range, cv->jit_ ? law_error : error);
    return nullptr;
  }
  for (int i = 0; i < kEntryPoints; ++i) cv->native_[i] = cv->jit_->Lookup(specs[i].name);
  for (size_t k = 0; k < cv->laws_.size(); ++k) cv->law_native_[k] = cv->law_jit_->Lookup(LawSymbol(k));
  return cv;
}

// The laws of the studies asked for, imported from their lowered graphs into one graph of the
// vessel's own, to be compiled as functions vsl_law_<k> of one module: a module apart from the
// vessel's, so that the vessel's code (and its cache entry) is the same with or without laws,
// and an edited law compiles only its own small module again.
bool CompiledVessel::ImportLaws(Compilation& c, const VesselOptions& options) {
  Diagnostics& diags = c.diagnostics();
  law_graph_ = std::make_unique<Graph>();
  for (const auto& study : options.law_studies) {
    auto it = c.laws_.find(study);
    if (it == c.laws_.end()) continue;  // no laws (or no such study: its reader says so)
    const Compilation::StudyLaws& sl = *it->second;
    const StudyDesc* sd = c.program().FindStudy(study);
    if (!sd || sd->vessel != desc_->name) {
      diags.Error(desc_->range, "the laws of study '" + study + "' belong to vessel '" +
                                    (sd ? sd->vessel : std::string("?")) + "', not to '" + desc_->name + "'");
      return false;
    }
    // The same inputs in the same order (both are the vessel's union of its modules' inputs);
    // mapped by name all the same, t to the slot after the last input.
    std::vector<int> input_map;
    for (const auto& name : sl.inputs) input_map.push_back(f_.FindInput(name));
    input_map.push_back(static_cast<int>(f_.inputs.size()));
    for (int slot : input_map)
      if (slot < 0) {
        diags.Error(sd->range, "internal error: the laws of study '" + study + "' read an input vessel '" +
                                   desc_->name + "' does not have");
        return false;
      }
    std::vector<int> roots = law_graph_->Import(sl.graph, sl.roots, input_map, {});
    law_roots_.insert(law_roots_.end(), roots.begin(), roots.end());
    laws_.insert(laws_.end(), sl.laws.begin(), sl.laws.end());
  }
  law_native_.assign(laws_.size(), nullptr);
  // A law may call a runtime function (a hull function of the state): bound by name, as the
  // vessel's are.
  for (const auto& e : law_graph_->externs()) {
    auto it = options.externs.find(e.name);
    if (it == options.externs.end() || it->second.fn == nullptr) {
      diags.Error(desc_->range, "a law of vessel '" + desc_->name + "' calls the runtime function '" + e.name +
                                    "', which this runtime does not provide");
      return false;
    }
    law_externs_.push_back(it->second);
  }
  return true;
}

std::string CompiledVessel::LawSymbol(size_t k) { return "vsl_law_" + std::to_string(k); }

// Every law runs at every evaluation of a run: all of them hot.
std::vector<FunctionSpec> CompiledVessel::LawSpecs() const {
  std::vector<FunctionSpec> specs;
  for (size_t k = 0; k < laws_.size(); ++k) specs.push_back({LawSymbol(k), {law_roots_[k]}});
  return specs;
}

bool CompiledVessel::JacobianIsConstantIn(const std::vector<std::string>& input_names,
                                          const std::vector<int>& moving_params) const {
  return g_->JacobianIsConstantIn(f_, input_names, moving_params);
}

int CompiledVessel::FindLaw(const std::string& study, int law_index) const {
  for (size_t k = 0; k < laws_.size(); ++k)
    if (laws_[k].study == study && laws_[k].index == law_index) return static_cast<int>(k);
  return -1;
}

void CompiledVessel::InterpretLaw(int k, const double* in, double* out) const {
  law_interpreters_[static_cast<size_t>(k)]->Run(in, nullptr, out);
}

CompiledVessel::~CompiledVessel() = default;

bool CompiledVessel::from_cache() const {
  return jit_ && jit_->from_cache() && (!law_jit_ || law_jit_->from_cache());
}

std::vector<FunctionSpec> CompiledVessel::Specs() const {
  return {{"vsl_total", g_->total, ""},
          {"vsl_per_instance", g_->per_instance, ""},
          {"vsl_reports", g_->report_roots, ""},
          {"vsl_jacobian", jacobian_roots_, jacobian_key_},
          {"vsl_partials", partial_roots_, partials_key_}};
}

void CompiledVessel::MakeJacobian() const {
  std::call_once(jacobian_made_, [this] {
    g_->Differentiate(f_, derivative_slots_);
    const size_t cols = static_cast<size_t>(f_.jacobian_cols());
    jacobian_roots_ = g_->jacobian;
    const int nan = g_->graph.Const(std::numeric_limits<double>::quiet_NaN());
    for (size_t slot = 0; slot < f_.inputs.size(); ++slot)
      if (!in_jacobian_[slot])
        for (size_t row = 0; row < 6; ++row) jacobian_roots_[row * cols + slot] = nan;
    // The partials are the Jacobian's own roots for those columns: the same expressions.
    const int zero = g_->graph.Const(0);
    const size_t n = partial_slots_.size();
    partial_roots_.assign(6 * n, zero);
    for (size_t c = 0; c < n; ++c)
      if (int slot = partial_slots_[c]; slot >= 0)
        for (size_t row = 0; row < 6; ++row) partial_roots_[row * n + c] = g_->jacobian[row * cols + slot];
  });
}

void CompiledVessel::Interpret(EntryPoint which, const double* in, const double* p, double* out) const {
  interpreters_[static_cast<int>(which)]->Run(in, p, out);
}

std::string CompiledVessel::UnoptimizedIr() const {
  MakeJacobian();
  llvm::LLVMContext ctx;
  auto m = EmitModule(ctx, g_->graph, Specs(), HasContext(externs_));
  return ModuleText(*m);
}

std::string CompiledVessel::GraphText() const {
  std::vector<int> roots = g_->total;
  std::vector<std::string> names = {"total.F_X", "total.F_Y", "total.F_Z", "total.M_X", "total.M_Y", "total.M_Z"};
  static const char* comp[] = {"F_X", "F_Y", "F_Z", "M_X", "M_Y", "M_Z"};
  for (size_t i = 0; i < f_.instance_names.size(); ++i)
    for (int k = 0; k < 6; ++k) {
      roots.push_back(g_->per_instance[6 * i + k]);
      names.push_back(f_.instance_names[i] + "." + comp[k]);
    }
  for (size_t i = 0; i < f_.reports.size(); ++i) {
    roots.push_back(g_->report_roots[i]);
    names.push_back(f_.reports[i].name);
  }
  std::string s = "# inputs\n";
  for (size_t i = 0; i < f_.inputs.size(); ++i)
    s += "#" + std::to_string(i) + " " + InputKindName(f_.inputs[i].kind) + " " + f_.inputs[i].name + " : " +
         f_.inputs[i].dim.ToString() + "\n";
  s += "# params\n";
  for (size_t i = 0; i < f_.params.size(); ++i)
    s += "#" + std::to_string(i) + " " + f_.params[i].name + " : " + f_.params[i].dim.ToString() + "\n";
  return s + g_->graph.Dump(roots, names);
}

void RunWithLargeStack(const std::function<void()>& fn) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, size_t{1} << 30);  // reserved, not committed
  pthread_t thread;
  auto trampoline = [](void* arg) -> void* {
    (*static_cast<const std::function<void()>*>(arg))();
    return nullptr;
  };
  if (pthread_create(&thread, &attr, trampoline, const_cast<std::function<void()>*>(&fn)) != 0) {
    pthread_attr_destroy(&attr);
    fn();  // no thread to be had: run here
    return;
  }
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

}  // namespace vsl
