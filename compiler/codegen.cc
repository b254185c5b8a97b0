#include "compiler/codegen.h"

#include <cassert>
#include <map>
#include <set>

#include "llvm/IR/IRBuilder.h"
#include "llvm/IR/Intrinsics.h"
#include "llvm/IR/LLVMContext.h"
#include "llvm/IR/Module.h"
#include "llvm/Support/raw_ostream.h"

namespace vsl {

namespace {

class Emitter {
 public:
  Emitter(llvm::LLVMContext& ctx, llvm::Module& m, const Graph& g, const std::vector<bool>& has_context)
      : ctx_(ctx), m_(m), g_(g), has_context_(has_context), b_(ctx) {
    dbl_ = llvm::Type::getDoubleTy(ctx);
    ptr_ = llvm::PointerType::getUnqual(dbl_);
    for (size_t i = 0; i < g.tables().size(); ++i) {
      std::vector<double> packed = g.tables()[i].Packed();
      auto* arr_ty = llvm::ArrayType::get(dbl_, packed.size());
      std::vector<llvm::Constant*> elems;
      for (double v : packed) elems.push_back(llvm::ConstantFP::get(dbl_, v));
      auto* gv = new llvm::GlobalVariable(m, arr_ty, true, llvm::GlobalValue::PrivateLinkage,
                                          llvm::ConstantArray::get(arr_ty, elems), "table_" + g.tables()[i].name);
      tables_.push_back(gv);
    }
  }

  void Function(const FunctionSpec& spec) {
    auto* fty = llvm::FunctionType::get(llvm::Type::getVoidTy(ctx_), {ptr_, ptr_, ptr_}, false);
    auto* f = llvm::Function::Create(fty, llvm::Function::ExternalLinkage, spec.name, m_);
    f->addFnAttr(llvm::Attribute::NoUnwind);
    for (int i = 0; i < 3; ++i) f->addParamAttr(i, llvm::Attribute::NoAlias);
    llvm::Argument* in = f->getArg(0);
    llvm::Argument* par = f->getArg(1);
    llvm::Argument* out = f->getArg(2);
    in->setName("inputs");
    par->setName("params");
    out->setName("out");
    auto* entry = llvm::BasicBlock::Create(ctx_, "entry", f);
    b_.SetInsertPoint(entry);
    std::vector<llvm::Value*> v(g_.size(), nullptr);
    std::map<std::pair<int, std::vector<int>>, std::pair<llvm::Value*, llvm::Value*>> calls;
    // The calls whose partials this function reads; the others pass a null partials pointer,
    // so that a runtime function skips them (a native module without partials would take
    // them by differences at every evaluation of the total).
    const std::vector<int> cone = g_.Cone(spec.roots);
    std::set<std::pair<int, std::vector<int>>> wants_partials;
    for (int id : cone)
      if (g_.node(id).op == Op::kExternPartial) wants_partials.emplace(g_.node(id).index, g_.ExternArgs(g_.node(id)));
    // Inputs and parameters are loaded where they are first used, not all at the top: a
    // model has dozens of parameters, and loads at the top stay live across the whole function
    // (and across the blocks of a hypot), so the register allocator spills them. Loaded late,
    // most fold into the arithmetic as memory operands (Mariner total: 331 -> 206 x86
    // instructions).
    auto A = [&](int k) {
      if (!v[k]) {
        const Node& leaf = g_.node(k);
        // Only leaves are left for later; every other node precedes its users in the cone.
        assert(leaf.op == Op::kInput || leaf.op == Op::kParam);
        v[k] = Load(leaf.op == Op::kInput ? in : par, leaf.index);
      }
      return v[k];
    };
    for (int id : cone) {
      const Node& n = g_.node(id);
      llvm::Value* r = nullptr;
      switch (n.op) {
        case Op::kConst: r = llvm::ConstantFP::get(dbl_, n.value); break;
        case Op::kInput: case Op::kParam: continue;  // loaded by A at the first use
        case Op::kAdd: r = b_.CreateFAdd(A(n.a), A(n.b)); break;
        case Op::kSub: r = b_.CreateFSub(A(n.a), A(n.b)); break;
        case Op::kMul: r = b_.CreateFMul(A(n.a), A(n.b)); break;
        case Op::kDiv: r = b_.CreateFDiv(A(n.a), A(n.b)); break;
        case Op::kNeg: r = b_.CreateFNeg(A(n.a)); break;
        case Op::kPow: r = Intrinsic(llvm::Intrinsic::pow, {A(n.a), A(n.b)}); break;
        case Op::kSqrt: r = Intrinsic(llvm::Intrinsic::sqrt, {A(n.a)}); break;
        case Op::kExp: r = Intrinsic(llvm::Intrinsic::exp, {A(n.a)}); break;
        case Op::kLog: r = Intrinsic(llvm::Intrinsic::log, {A(n.a)}); break;
        case Op::kSin: r = Intrinsic(llvm::Intrinsic::sin, {A(n.a)}); break;
        case Op::kCos: r = Intrinsic(llvm::Intrinsic::cos, {A(n.a)}); break;
        case Op::kAbs: r = Intrinsic(llvm::Intrinsic::fabs, {A(n.a)}); break;
        case Op::kMin: r = Intrinsic(llvm::Intrinsic::minnum, {A(n.a), A(n.b)}); break;
        case Op::kMax: r = Intrinsic(llvm::Intrinsic::maxnum, {A(n.a), A(n.b)}); break;
        case Op::kTan: r = Libm("tan", {A(n.a)}); break;
        case Op::kAsin: r = Libm("asin", {A(n.a)}); break;
        case Op::kAcos: r = Libm("acos", {A(n.a)}); break;
        case Op::kAtan: r = Libm("atan", {A(n.a)}); break;
        case Op::kAtan2: r = Libm("atan2", {A(n.a), A(n.b)}); break;
        case Op::kHypot: r = Hypot(A(n.a), A(n.b)); break;
        case Op::kSign: {
          auto* zero = llvm::ConstantFP::get(dbl_, 0.0);
          auto* neg = b_.CreateSelect(b_.CreateFCmpOLT(A(n.a), zero), llvm::ConstantFP::get(dbl_, -1.0), zero);
          r = b_.CreateSelect(b_.CreateFCmpOGT(A(n.a), zero), llvm::ConstantFP::get(dbl_, 1.0), neg);
          break;
        }
        case Op::kLt: r = Bool(b_.CreateFCmpOLT(A(n.a), A(n.b))); break;
        case Op::kLe: r = Bool(b_.CreateFCmpOLE(A(n.a), A(n.b))); break;
        case Op::kGt: r = Bool(b_.CreateFCmpOGT(A(n.a), A(n.b))); break;
        case Op::kGe: r = Bool(b_.CreateFCmpOGE(A(n.a), A(n.b))); break;
        case Op::kEq: r = Bool(b_.CreateFCmpOEQ(A(n.a), A(n.b))); break;
        case Op::kNe: r = Bool(b_.CreateFCmpUNE(A(n.a), A(n.b))); break;
        case Op::kAnd: r = Bool(b_.CreateAnd(Truth(A(n.a)), Truth(A(n.b)))); break;
        case Op::kOr: r = Bool(b_.CreateOr(Truth(A(n.a)), Truth(A(n.b)))); break;
        case Op::kNot: r = Bool(b_.CreateFCmpOEQ(A(n.a), llvm::ConstantFP::get(dbl_, 0.0))); break;
        case Op::kSelect: r = b_.CreateSelect(Truth(A(n.a)), A(n.b), A(n.c)); break;
        case Op::kTable1: r = Helper("vsl_table1", n.index, {A(n.a)}); break;
        case Op::kTable1Slope: r = Helper("vsl_table1_slope", n.index, {A(n.a)}); break;
        case Op::kTable2: r = Helper("vsl_table2", n.index, {A(n.a), A(n.b)}); break;
        case Op::kTable2Dx: r = Helper("vsl_table2_dx", n.index, {A(n.a), A(n.b)}); break;
        case Op::kTable2Dy: r = Helper("vsl_table2_dy", n.index, {A(n.a), A(n.b)}); break;
        case Op::kExtern: case Op::kExternPartial: {
          // One call per distinct argument list gives the value and every partial.
          std::vector<int> args = g_.ExternArgs(n);
          for (int k : args) A(k);
          auto key = std::make_pair(n.index, args);
          auto it = calls.find(key);
          if (it == calls.end())
            it = calls.emplace(key, CallExtern(n.index, args, v, wants_partials.count(key) > 0)).first;
          auto [value, partials] = it->second;
          r = n.op == Op::kExtern ? value
                                  : b_.CreateLoad(dbl_, b_.CreateConstGEP1_32(dbl_, partials, n.partial));
          break;
        }
      }
      v[id] = r;
    }
    for (size_t k = 0; k < spec.roots.size(); ++k)
      b_.CreateStore(A(spec.roots[k]), b_.CreateConstGEP1_32(dbl_, out, static_cast<unsigned>(k)));
    b_.CreateRetVoid();
  }

 private:
  llvm::Value* Load(llvm::Value* base, int index) {
    return b_.CreateLoad(dbl_, b_.CreateConstGEP1_32(dbl_, base, static_cast<unsigned>(index)));
  }
  // 1 or 0 as a select of the two constants, not as uitofp: the same two values, but LLVM's fast
  // instruction selector (the "none" code generation level) has no uitofp from i1 and hands
  // the rest of the basic block to SelectionDAG, and the block is the whole straight-line
  // function (measured on a Hazen rig vessel: llc -O0 1.17 s with uitofp, 0.51 s with select).
  llvm::Value* Bool(llvm::Value* i1) {
    return b_.CreateSelect(i1, llvm::ConstantFP::get(dbl_, 1.0), llvm::ConstantFP::get(dbl_, 0.0));
  }
  llvm::Value* Truth(llvm::Value* d) { return b_.CreateFCmpUNE(d, llvm::ConstantFP::get(dbl_, 0.0)); }
  llvm::Value* Intrinsic(llvm::Intrinsic::ID id, std::vector<llvm::Value*> args) {
    llvm::Function* f = llvm::Intrinsic::getDeclaration(&m_, id, {dbl_});
    return b_.CreateCall(f, args);
  }
  llvm::Value* Libm(const char* name, std::vector<llvm::Value*> args) {
    std::vector<llvm::Type*> types(args.size(), dbl_);
    auto callee = m_.getOrInsertFunction(name, llvm::FunctionType::get(dbl_, types, false));
    if (auto* f = llvm::dyn_cast<llvm::Function>(callee.getCallee())) {
      f->setDoesNotThrow();
      f->setOnlyAccessesInaccessibleMemory();
    }
    return b_.CreateCall(callee, args);
  }
  // hypot(a, b) as sqrt(a^2 + b^2) when the larger magnitude is far from overflow and
  // underflow (then the two differ by an ulp at most), and libm's hypot otherwise. The call
  // costs several times the whole square root, and speeds are hypot(u, v) in every model.
  llvm::Value* Hypot(llvm::Value* a, llvm::Value* b) {
    llvm::Value* larger = Intrinsic(llvm::Intrinsic::maxnum, {Intrinsic(llvm::Intrinsic::fabs, {a}),
                                                              Intrinsic(llvm::Intrinsic::fabs, {b})});
    // False for NaN, zero and infinities too, which go to libm.
    llvm::Value* safe = b_.CreateAnd(b_.CreateFCmpOLT(larger, llvm::ConstantFP::get(dbl_, 1e150)),
                                     b_.CreateFCmpOGT(larger, llvm::ConstantFP::get(dbl_, 1e-150)));
    llvm::Function* f = b_.GetInsertBlock()->getParent();
    auto* fast_block = llvm::BasicBlock::Create(ctx_, "hypot_fast", f);
    auto* libm_block = llvm::BasicBlock::Create(ctx_, "hypot_libm", f);
    auto* done_block = llvm::BasicBlock::Create(ctx_, "hypot_done", f);
    b_.CreateCondBr(safe, fast_block, libm_block);
    b_.SetInsertPoint(fast_block);
    llvm::Value* fast = Intrinsic(llvm::Intrinsic::sqrt, {b_.CreateFAdd(b_.CreateFMul(a, a), b_.CreateFMul(b, b))});
    b_.CreateBr(done_block);
    b_.SetInsertPoint(libm_block);
    llvm::Value* slow = Libm("hypot", {a, b});
    b_.CreateBr(done_block);
    b_.SetInsertPoint(done_block);
    llvm::PHINode* phi = b_.CreatePHI(dbl_, 2);
    phi->addIncoming(fast, fast_block);
    phi->addIncoming(slow, libm_block);
    return phi;
  }
  llvm::Value* Helper(const char* name, int table, std::vector<llvm::Value*> args) {
    std::vector<llvm::Type*> types(args.size() + 1, dbl_);
    types[0] = ptr_;
    auto callee = m_.getOrInsertFunction(name, llvm::FunctionType::get(dbl_, types, false));
    if (auto* f = llvm::dyn_cast<llvm::Function>(callee.getCallee())) {
      f->setDoesNotThrow();
      f->setOnlyReadsMemory();
    }
    args.insert(args.begin(), b_.CreateConstGEP2_32(tables_[table]->getValueType(), tables_[table], 0, 0));
    return b_.CreateCall(callee, args);
  }
  std::pair<llvm::Value*, llvm::Value*> CallExtern(int index, const std::vector<int>& args,
                                                   const std::vector<llvm::Value*>& v, bool partials) {
    auto* i64 = llvm::Type::getInt64Ty(ctx_);
    llvm::Function* f = b_.GetInsertBlock()->getParent();
    llvm::IRBuilder<> entry(&f->getEntryBlock(), f->getEntryBlock().begin());
    int n = std::max<int>(1, static_cast<int>(args.size()));
    auto* arg_buf = entry.CreateAlloca(dbl_, llvm::ConstantInt::get(i64, n));
    llvm::Value* partial_buf = partials ? entry.CreateAlloca(dbl_, llvm::ConstantInt::get(i64, n))
                                        : static_cast<llvm::Value*>(llvm::ConstantPointerNull::get(ptr_));
    for (size_t k = 0; k < args.size(); ++k)
      b_.CreateStore(v[args[k]], b_.CreateConstGEP1_32(dbl_, arg_buf, static_cast<unsigned>(k)));
    auto* i8p = llvm::PointerType::getUnqual(llvm::Type::getInt8Ty(ctx_));
    auto* fty = llvm::FunctionType::get(dbl_, {i8p, ptr_, ptr_}, false);
    // The runtime function and its context by name, not by address: the JIT defines the two
    // symbols when it loads the code, so that the same object code serves every process (and
    // can be cached on disk). The context symbol's address is the context pointer itself.
    llvm::FunctionCallee fn = m_.getOrInsertFunction(ExternFunctionSymbol(index), fty);
    // A null context stays a null constant: the address of a symbol is never null.
    llvm::Constant* ctx = index < static_cast<int>(has_context_.size()) && has_context_[index]
                              ? m_.getOrInsertGlobal(ExternContextSymbol(index), llvm::Type::getInt8Ty(ctx_))
                              : llvm::ConstantPointerNull::get(i8p);
    llvm::Value* value = b_.CreateCall(fn, {ctx, arg_buf, partial_buf});
    return {value, partial_buf};
  }

  llvm::LLVMContext& ctx_;
  llvm::Module& m_;
  const Graph& g_;
  const std::vector<bool>& has_context_;
  llvm::IRBuilder<> b_;
  llvm::Type* dbl_;
  llvm::PointerType* ptr_;
  std::vector<llvm::GlobalVariable*> tables_;
};

}  // namespace

std::unique_ptr<llvm::Module> EmitModule(llvm::LLVMContext& ctx, const Graph& graph,
                                         const std::vector<FunctionSpec>& functions,
                                         const std::vector<bool>& has_context) {
  auto m = std::make_unique<llvm::Module>("vsl", ctx);
  Emitter e(ctx, *m, graph, has_context);
  for (const auto& f : functions) e.Function(f);
  return m;
}

std::vector<bool> HasContext(const std::vector<ExternBinding>& externs) {
  std::vector<bool> out;
  for (const auto& e : externs) out.push_back(e.ctx != nullptr);
  return out;
}

std::string ExternFunctionSymbol(int index) { return "vsl_extern_fn_" + std::to_string(index); }
std::string ExternContextSymbol(int index) { return "vsl_extern_ctx_" + std::to_string(index); }

std::string ModuleKeyText(const Graph& graph, const std::vector<FunctionSpec>& functions,
                          const std::vector<bool>& has_context) {
  std::string out;
  auto put = [&out](const auto& x) { out.append(reinterpret_cast<const char*>(&x), sizeof x); };
  auto put_text = [&](const std::string& text) {
    put(text.size());
    out += text;
  };
  put(graph.tables().size());
  for (const auto& t : graph.tables()) {
    put_text(t.name);
    std::vector<double> packed = t.Packed();
    put(packed.size());
    for (double v : packed) put(v);
  }
  put(has_context.size());
  for (bool c : has_context) put(c);
  for (const auto& f : functions) {
    put_text(f.name);
    put(!f.key_text.empty());
    if (!f.key_text.empty()) {
      put_text(f.key_text);
      continue;
    }
    put(f.roots.size());
    for (int r : f.roots) put(r);
    std::vector<int> cone = graph.Cone(f.roots);
    put(cone.size());
    for (int id : cone) {
      const Node& n = graph.node(id);
      put(id), put(n.op), put(n.a), put(n.b), put(n.c), put(n.value), put(n.index), put(n.partial);
      if (n.op == Op::kExtern || n.op == Op::kExternPartial) {
        std::vector<int> args = graph.ExternArgs(n);
        put(args.size());
        for (int k : args) put(k);
      }
    }
  }
  return out;
}

std::string ModuleText(const llvm::Module& m) {
  std::string s;
  llvm::raw_string_ostream os(s);
  m.print(os, nullptr);
  return os.str();
}

}  // namespace vsl
