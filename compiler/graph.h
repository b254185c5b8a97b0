// A hash-consed graph of scalar expressions, the compiler's intermediate form.
//
// Every vector and matrix of the language is lowered to scalar nodes. Nodes are created
// children-first, so a node's id is larger than its children's ids: the id order is a
// topological order, and every pass (evaluation, differentiation, code generation) is a
// loop over ids, never a recursion whose depth the input controls. Creating a node that
// already exists returns the existing id (common subexpressions are shared), and a node
// whose operands are all constants is folded to a constant.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace vsl {

enum class Op : uint8_t {
  kConst, kInput, kParam,
  kAdd, kSub, kMul, kDiv, kNeg, kPow,
  kSqrt, kExp, kLog, kSin, kCos, kTan, kAsin, kAcos, kAtan, kAtan2, kHypot,
  kAbs, kSign, kMin, kMax,
  kLt, kLe, kGt, kGe, kEq, kNe, kAnd, kOr, kNot, kSelect,
  kTable1, kTable1Slope, kTable2, kTable2Dx, kTable2Dy,
  kExtern, kExternPartial,
};
const char* OpName(Op op);

struct Node {
  Op op = Op::kConst;
  int a = -1, b = -1, c = -1;  // operands (Select: c ? a : b is stored as a=cond, b=then, c=else)
  double value = 0;            // kConst
  int index = -1;              // kInput/kParam slot, table id, extern id
  int partial = -1;            // kExternPartial: which argument
  int args_begin = 0, args_count = 0;  // kExtern/kExternPartial: operands in Graph::args
};

// Breakpoints of a 1-D or 2-D table, linear between them.
struct TableData {
  std::string name;
  std::vector<double> x, y;  // 1-D: y(x). 2-D: x = rows (arg 1), y = cols (arg 2)
  std::vector<double> z;     // 2-D: z[i * y.size() + j]
  bool two_d = false;
  bool extrapolate = false;  // false: hold the end values outside the table
  bool pchip = false;        // 1-D: the monotone cubic through the points (PchipSlopes), not linear
  // Flat layout handed to the evaluation helpers: [nx, ny, flags, x..., y..., z...], flags =
  // extrapolate + 2 pchip; a pchip table's z are its node slopes.
  std::vector<double> Packed() const;
};

// A function the runtime provides (its binding is an ExternBinding of compiler/native.h).
struct ExternInfo {
  std::string name;
  int arity = 0;
};

class Graph {
 public:
  int Const(double v);
  int Input(int slot);
  int Param(int slot);
  int Unary(Op op, int a);
  int Binary(Op op, int a, int b);
  int Select(int cond, int then_value, int else_value);
  int Table(int table_id, int x, int y = -1, Op op = Op::kTable1);
  int Extern(int extern_id, const std::vector<int>& args);
  int ExternPartial(int extern_id, int k, const std::vector<int>& args);

  int Add(int a, int b) { return Binary(Op::kAdd, a, b); }
  int Sub(int a, int b) { return Binary(Op::kSub, a, b); }
  int Mul(int a, int b) { return Binary(Op::kMul, a, b); }
  int Div(int a, int b) { return Binary(Op::kDiv, a, b); }
  int Neg(int a) { return Unary(Op::kNeg, a); }

  const Node& node(int id) const { return nodes_[id]; }
  int size() const { return static_cast<int>(nodes_.size()); }
  bool IsConst(int id, double* v = nullptr) const;
  std::vector<int> ExternArgs(const Node& n) const;

  int AddTable(TableData t);
  const std::vector<TableData>& tables() const { return tables_; }
  int AddExtern(ExternInfo e);
  const std::vector<ExternInfo>& externs() const { return externs_; }

  // Copies the nodes reachable from `roots` of another graph into this one, with inputs and
  // parameters renumbered; returns the new ids of the roots. Tables and externs are merged,
  // externs by name, each renamed first when `extern_names` maps its name to another (the
  // runtime functions of a native module, which are the instance's own).
  std::vector<int> Import(const Graph& other, const std::vector<int>& roots,
                          const std::vector<int>& input_map, const std::vector<int>& param_map,
                          const std::map<std::string, std::string>& extern_names = {});

  // Forward-mode symbolic derivative of every root with respect to `var` (a kInput or kParam
  // node id); returns a node id per root (a zero constant where the root does not depend on it).
  std::vector<int> Derivative(const std::vector<int>& roots, int var);

  // The ids reachable from roots, ascending: the nodes a function of these roots evaluates.
  std::vector<int> Cone(const std::vector<int>& roots) const;

  std::string Dump(const std::vector<int>& roots, const std::vector<std::string>& root_names) const;

 private:
  int Intern(const Node& n);
  int Fold(const Node& n);
  std::vector<Node> nodes_;
  std::vector<int> args_;
  std::vector<TableData> tables_;
  std::vector<ExternInfo> externs_;
  // The nodes by a hash of their fields (Intern): equal nodes are one node. An open-addressing
  // table of node ids (-1: empty; a power of two long, linear probing), each node's hash kept
  // beside it; a hash collision is resolved by comparing the nodes. std::unordered_multimap
  // took a node allocation per insert and was a fifth of lowering a model's expressions.
  std::vector<int> slots_;
  std::vector<uint64_t> hashes_;  // by node id
};

// Table look-ups shared by the interpreter and the JIT (which calls them by address).
extern "C" double vsl_table1(const double* packed, double x);
extern "C" double vsl_table1_slope(const double* packed, double x);
extern "C" double vsl_table2(const double* packed, double x, double y);
extern "C" double vsl_table2_dx(const double* packed, double x, double y);
extern "C" double vsl_table2_dy(const double* packed, double x, double y);

// The value of an elementary operation on already-evaluated operands (not tables or externs).
double EvalOp(Op op, double a, double b, double c);

}  // namespace vsl
