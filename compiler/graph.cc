#include "compiler/graph.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace vsl {

const char* OpName(Op op) {
  switch (op) {
    case Op::kConst: return "const";
    case Op::kInput: return "input";
    case Op::kParam: return "param";
    case Op::kAdd: return "add";
    case Op::kSub: return "sub";
    case Op::kMul: return "mul";
    case Op::kDiv: return "div";
    case Op::kNeg: return "neg";
    case Op::kPow: return "pow";
    case Op::kSqrt: return "sqrt";
    case Op::kExp: return "exp";
    case Op::kLog: return "log";
    case Op::kSin: return "sin";
    case Op::kCos: return "cos";
    case Op::kTan: return "tan";
    case Op::kAsin: return "asin";
    case Op::kAcos: return "acos";
    case Op::kAtan: return "atan";
    case Op::kAtan2: return "atan2";
    case Op::kHypot: return "hypot";
    case Op::kAbs: return "abs";
    case Op::kSign: return "sign";
    case Op::kMin: return "min";
    case Op::kMax: return "max";
    case Op::kLt: return "lt";
    case Op::kLe: return "le";
    case Op::kGt: return "gt";
    case Op::kGe: return "ge";
    case Op::kEq: return "eq";
    case Op::kNe: return "ne";
    case Op::kAnd: return "and";
    case Op::kOr: return "or";
    case Op::kNot: return "not";
    case Op::kSelect: return "select";
    case Op::kTable1: return "table1";
    case Op::kTable1Slope: return "table1_slope";
    case Op::kTable2: return "table2";
    case Op::kTable2Dx: return "table2_dx";
    case Op::kTable2Dy: return "table2_dy";
    case Op::kExtern: return "extern";
    case Op::kExternPartial: return "extern_partial";
  }
  return "?";
}

double EvalOp(Op op, double a, double b, double c) {
  switch (op) {
    case Op::kAdd: return a + b;
    case Op::kSub: return a - b;
    case Op::kMul: return a * b;
    case Op::kDiv: return a / b;
    case Op::kNeg: return -a;
    case Op::kPow: return std::pow(a, b);
    case Op::kSqrt: return std::sqrt(a);
    case Op::kExp: return std::exp(a);
    case Op::kLog: return std::log(a);
    case Op::kSin: return std::sin(a);
    case Op::kCos: return std::cos(a);
    case Op::kTan: return std::tan(a);
    case Op::kAsin: return std::asin(a);
    case Op::kAcos: return std::acos(a);
    case Op::kAtan: return std::atan(a);
    case Op::kAtan2: return std::atan2(a, b);
    case Op::kHypot: return std::hypot(a, b);
    case Op::kAbs: return std::fabs(a);
    case Op::kSign: return a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
    case Op::kMin: return std::fmin(a, b);
    case Op::kMax: return std::fmax(a, b);
    case Op::kLt: return a < b ? 1.0 : 0.0;
    case Op::kLe: return a <= b ? 1.0 : 0.0;
    case Op::kGt: return a > b ? 1.0 : 0.0;
    case Op::kGe: return a >= b ? 1.0 : 0.0;
    case Op::kEq: return a == b ? 1.0 : 0.0;
    case Op::kNe: return a != b ? 1.0 : 0.0;
    case Op::kAnd: return (a != 0 && b != 0) ? 1.0 : 0.0;
    case Op::kOr: return (a != 0 || b != 0) ? 1.0 : 0.0;
    case Op::kNot: return a == 0 ? 1.0 : 0.0;
    case Op::kSelect: return a != 0 ? b : c;
    default: return std::nan("");
  }
}

// The node slopes of pchip through (x, y), x increasing: Fritsch & Butland (1984) for unequal
// intervals h, as MATLAB's pchip computes them. Interior: the weighted harmonic mean
//   m_i = (w1 + w2) / (w1 / d_{i-1} + w2 / d_i),  w1 = 2 h_i + h_{i-1},  w2 = h_i + 2 h_{i-1},
// of the secants d, 0 where they differ in sign or one is 0 (an extremum of the data stays one);
// ends: the three-point estimate ((2 h0 + h1) d0 - h0 d1) / (h0 + h1), 0 where its sign differs
// from d0's, 3 d0 where the secants differ in sign and it exceeds 3 |d0|; two points: the line.
// On a uniform grid these are the slopes of pchip() (sema_expressions.cc, LowerPchipGrid).
std::vector<double> PchipSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const size_t n = x.size();
  std::vector<double> m(n, 0.0);
  if (n < 2) return m;
  std::vector<double> h(n - 1), d(n - 1);
  for (size_t i = 0; i + 1 < n; ++i) {
    h[i] = x[i + 1] - x[i];
    d[i] = (y[i + 1] - y[i]) / h[i];
  }
  if (n == 2) return {d[0], d[0]};
  for (size_t i = 1; i + 1 < n; ++i) {
    const double w1 = 2 * h[i] + h[i - 1], w2 = h[i] + 2 * h[i - 1];
    m[i] = d[i - 1] * d[i] > 0 ? (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]) : 0.0;
  }
  auto end = [](double h0, double h1, double d0, double d1) {
    const double est = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
    if (est * d0 <= 0) return 0.0;
    if ((d0 > 0) != (d1 > 0) && std::abs(est) > 3 * std::abs(d0)) return 3 * d0;
    return est;
  };
  m[0] = end(h[0], h[1], d[0], d[1]);
  m[n - 1] = end(h[n - 2], h[n - 3], d[n - 2], d[n - 3]);
  return m;
}

std::vector<double> TableData::Packed() const {
  std::vector<double> p;
  p.push_back(static_cast<double>(x.size()));
  p.push_back(two_d ? static_cast<double>(y.size()) : 0.0);
  p.push_back((extrapolate ? 1.0 : 0.0) + (pchip && !two_d ? 2.0 : 0.0));
  p.insert(p.end(), x.begin(), x.end());
  p.insert(p.end(), y.begin(), y.end());
  if (pchip && !two_d) {
    std::vector<double> m = PchipSlopes(x, y);
    p.insert(p.end(), m.begin(), m.end());
  } else {
    p.insert(p.end(), z.begin(), z.end());
  }
  return p;
}

namespace {

// The interval [x[i], x[i+1]] that holds v (or the end interval), and whether v is outside.
struct Bracket {
  int i;
  double t;      // fraction within the interval, clamped to [0, 1] unless extrapolating
  bool outside;  // v lies outside [x[0], x[n-1]]
};

Bracket Find(const double* x, int n, double v, bool extrapolate) {
  if (n < 2) return {0, 0.0, false};
  int lo = 0, hi = n - 1;
  if (v <= x[0]) {
    hi = 1;
  } else if (v >= x[n - 1]) {
    lo = n - 2;
  } else {
    while (hi - lo > 1) {
      int mid = (lo + hi) / 2;
      if (x[mid] <= v) lo = mid; else hi = mid;
    }
  }
  double t = (v - x[lo]) / (x[lo + 1] - x[lo]);
  bool outside = v < x[0] || v > x[n - 1];
  if (!extrapolate) t = std::clamp(t, 0.0, 1.0);
  return {lo, t, outside};
}

}  // namespace

namespace {
bool Extrapolated(const double* p) { return (static_cast<int>(p[2]) & 1) != 0; }
bool Pchip(const double* p) { return (static_cast<int>(p[2]) & 2) != 0; }

// A pchip table (Fritsch & Carlson 1980): in [x_i, x_i+1] the cubic Hermite increment
//   y_i + (y_i+1 - y_i) h01(t) + h (m_i h10(t) + m_i+1 h11(t)),  h = x_i+1 - x_i,
// value (slope = false) or its derivative; outside, the end value held (slope 0) or, extrapolated,
// the line of the end slope.
double PchipAt(const double* p, double v, bool slope) {
  const int n = static_cast<int>(p[0]);
  const double* x = p + 3;
  const double* y = x + n;
  const double* m = y + n;
  const bool ex = Extrapolated(p);
  if (v < x[0] || v > x[n - 1]) {
    const int e = v < x[0] ? 0 : n - 1;
    if (!ex) return slope ? 0.0 : y[e];
    return slope ? m[e] : y[e] + m[e] * (v - x[e]);
  }
  Bracket b = Find(x, n, v, false);
  const int i = b.i;
  const double h = x[i + 1] - x[i], t = b.t, dy = y[i + 1] - y[i];
  if (slope) {
    const double d01 = 6 * t - 6 * t * t, d10 = 3 * t * t - 4 * t + 1, d11 = 3 * t * t - 2 * t;
    return (dy * d01) / h + m[i] * d10 + m[i + 1] * d11;
  }
  const double t2 = t * t, t3 = t2 * t;
  return y[i] + dy * (3 * t2 - 2 * t3) + h * (m[i] * (t3 - 2 * t2 + t) + m[i + 1] * (t3 - t2));
}
}  // namespace

extern "C" double vsl_table1(const double* p, double v) {
  int n = static_cast<int>(p[0]);
  const double* x = p + 3;
  const double* y = x + n;
  if (n == 1) return y[0];
  if (Pchip(p)) return PchipAt(p, v, false);
  Bracket b = Find(x, n, v, Extrapolated(p));
  return y[b.i] + b.t * (y[b.i + 1] - y[b.i]);
}

extern "C" double vsl_table1_slope(const double* p, double v) {
  int n = static_cast<int>(p[0]);
  if (n == 1) return 0.0;
  if (Pchip(p)) return PchipAt(p, v, true);
  const double* x = p + 3;
  const double* y = x + n;
  Bracket b = Find(x, n, v, Extrapolated(p));
  if (b.outside && !Extrapolated(p)) return 0.0;
  return (y[b.i + 1] - y[b.i]) / (x[b.i + 1] - x[b.i]);
}

namespace {
struct Cell {
  Bracket bx, by;
  double z00, z01, z10, z11;
  double dx, dy;
};
Cell Locate(const double* p, double u, double v) {
  int nx = static_cast<int>(p[0]), ny = static_cast<int>(p[1]);
  bool ex = Extrapolated(p);
  const double* x = p + 3;
  const double* y = x + nx;
  const double* z = y + ny;
  Cell c;
  c.bx = Find(x, nx, u, ex);
  c.by = Find(y, ny, v, ex);
  int i = c.bx.i, j = c.by.i;
  int i1 = nx > 1 ? i + 1 : i, j1 = ny > 1 ? j + 1 : j;
  c.z00 = z[i * ny + j];
  c.z01 = z[i * ny + j1];
  c.z10 = z[i1 * ny + j];
  c.z11 = z[i1 * ny + j1];
  c.dx = nx > 1 ? x[i + 1] - x[i] : 1.0;
  c.dy = ny > 1 ? y[j + 1] - y[j] : 1.0;
  return c;
}
}  // namespace

extern "C" double vsl_table2(const double* p, double u, double v) {
  Cell c = Locate(p, u, v);
  double s = c.bx.t, t = c.by.t;
  return (1 - s) * (1 - t) * c.z00 + (1 - s) * t * c.z01 + s * (1 - t) * c.z10 + s * t * c.z11;
}

extern "C" double vsl_table2_dx(const double* p, double u, double v) {
  Cell c = Locate(p, u, v);
  if (c.bx.outside && !Extrapolated(p)) return 0.0;
  double t = c.by.t;
  return ((1 - t) * (c.z10 - c.z00) + t * (c.z11 - c.z01)) / c.dx;
}

extern "C" double vsl_table2_dy(const double* p, double u, double v) {
  Cell c = Locate(p, u, v);
  if (c.by.outside && !Extrapolated(p)) return 0.0;
  double s = c.bx.t;
  return ((1 - s) * (c.z01 - c.z00) + s * (c.z11 - c.z10)) / c.dy;
}

namespace {

// The bits of a node's fields, `value` by its bit pattern (0.0 and -0.0, or two NaNs of
// different payloads, are different constants), and of its extern operands.
uint64_t Mix(uint64_t h, uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}

uint64_t Bits(double v) {
  uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

uint64_t NodeHash(const Node& n, const std::vector<int>& args) {
  uint64_t h = static_cast<uint64_t>(n.op);
  for (int f : {n.a, n.b, n.c, n.index, n.partial, n.args_count}) h = Mix(h, static_cast<uint32_t>(f));
  h = Mix(h, Bits(n.value));
  for (int i = 0; i < n.args_count; ++i) h = Mix(h, static_cast<uint32_t>(args[n.args_begin + i]));
  return h ^ (h >> 29);
}

bool SameNode(const Node& x, const Node& y, const std::vector<int>& args) {
  if (x.op != y.op || x.a != y.a || x.b != y.b || x.c != y.c || Bits(x.value) != Bits(y.value) ||
      x.index != y.index || x.partial != y.partial || x.args_count != y.args_count)
    return false;
  for (int i = 0; i < x.args_count; ++i)
    if (args[x.args_begin + i] != args[y.args_begin + i]) return false;
  return true;
}

}  // namespace

namespace {
// A table slot of a hash: its top bits after a multiplication (Fibonacci hashing), since the
// low bits of NodeHash are poorly mixed and a slot by them gave long runs of probes.
size_t Slot(uint64_t h, size_t size) {
  const int bits = __builtin_ctzll(size);
  return static_cast<size_t>((h * 0x9e3779b97f4a7c15ull) >> (64 - bits));
}
}  // namespace

int Graph::Intern(const Node& n) {
  const uint64_t h = NodeHash(n, args_);
  // Kept at most half full, so that a probe ends after a step or two.
  if (2 * (nodes_.size() + 1) > slots_.size()) {
    std::vector<int> grown(std::max<size_t>(64, 2 * slots_.size()), -1);
    const size_t mask = grown.size() - 1;
    for (int id : slots_)
      if (id >= 0) {
        size_t i = Slot(hashes_[id], grown.size());
        while (grown[i] >= 0) i = (i + 1) & mask;
        grown[i] = id;
      }
    slots_.swap(grown);
  }
  const size_t mask = slots_.size() - 1;
  size_t i = Slot(h, slots_.size());
  for (; slots_[i] >= 0; i = (i + 1) & mask) {
    const int id = slots_[i];
    if (hashes_[id] == h && SameNode(nodes_[id], n, args_)) {
      if (n.args_count > 0) args_.resize(n.args_begin);  // drop the duplicate's operands
      return id;
    }
  }
  nodes_.push_back(n);
  hashes_.push_back(h);
  const int id = static_cast<int>(nodes_.size()) - 1;
  slots_[i] = id;
  return id;
}

bool Graph::IsConst(int id, double* v) const {
  if (id < 0 || nodes_[id].op != Op::kConst) return false;
  if (v) *v = nodes_[id].value;
  return true;
}

int Graph::Const(double v) {
  Node n;
  n.op = Op::kConst;
  n.value = v == 0.0 ? 0.0 : v;  // one zero, not two
  return Intern(n);
}

int Graph::Input(int slot) {
  Node n;
  n.op = Op::kInput;
  n.index = slot;
  return Intern(n);
}

int Graph::Param(int slot) {
  Node n;
  n.op = Op::kParam;
  n.index = slot;
  return Intern(n);
}

int Graph::Fold(const Node& n) {
  double a = 0, b = 0, c = 0;
  bool ca = n.a < 0 || IsConst(n.a, &a);
  bool cb = n.b < 0 || IsConst(n.b, &b);
  bool cc = n.c < 0 || IsConst(n.c, &c);
  if (ca && cb && cc) return Const(EvalOp(n.op, a, b, c));
  return -1;
}

int Graph::Unary(Op op, int a) {
  Node n;
  n.op = op;
  n.a = a;
  if (int f = Fold(n); f >= 0) return f;
  if (op == Op::kNeg && nodes_[a].op == Op::kNeg) return nodes_[a].a;
  return Intern(n);
}

int Graph::Binary(Op op, int a, int b) {
  Node n;
  n.op = op;
  n.a = a;
  n.b = b;
  if (int f = Fold(n); f >= 0) return f;
  double va = 0, vb = 0;
  bool ka = IsConst(a, &va), kb = IsConst(b, &vb);
  // Identities that keep symbolic derivatives small. x*0 = 0 is taken even though it is not
  // IEEE-exact for infinite x: the derivative graph is full of such products.
  switch (op) {
    case Op::kAdd:
      if (ka && va == 0) return b;
      if (kb && vb == 0) return a;
      if (a > b) std::swap(n.a, n.b);  // commutative: one node for a+b and b+a
      break;
    case Op::kSub:
      if (kb && vb == 0) return a;
      if (ka && va == 0) return Neg(b);
      if (a == b) return Const(0);
      break;
    case Op::kMul:
      if ((ka && va == 0) || (kb && vb == 0)) return Const(0);
      if (ka && va == 1) return b;
      if (kb && vb == 1) return a;
      if (ka && va == -1) return Neg(b);
      if (kb && vb == -1) return Neg(a);
      if (a > b) std::swap(n.a, n.b);
      break;
    case Op::kDiv:
      if (ka && va == 0) return Const(0);
      if (kb && vb == 1) return a;
      break;
    case Op::kPow:
      if (kb && vb == 1) return a;
      if (kb && vb == 0) return Const(1);
      // Small whole powers (u^2, v^3, ...) are everywhere in regression models, and a call
      // to pow costs about 100 times a multiplication. Squaring gives them to within 2 ulp.
      if (kb && vb == std::trunc(vb) && std::abs(vb) <= 16) {
        int k = static_cast<int>(std::abs(vb));
        int result = -1, square = a;
        while (k > 0) {
          if (k & 1) result = result < 0 ? square : Mul(result, square);
          k >>= 1;
          if (k > 0) square = Mul(square, square);
        }
        return vb > 0 ? result : Div(Const(1), result);
      }
      break;
    default:
      break;
  }
  return Intern(n);
}

int Graph::Select(int cond, int then_value, int else_value) {
  double c;
  if (IsConst(cond, &c)) return c != 0 ? then_value : else_value;
  if (then_value == else_value) return then_value;
  Node n;
  n.op = Op::kSelect;
  n.a = cond;
  n.b = then_value;
  n.c = else_value;
  return Intern(n);
}

int Graph::Table(int table_id, int x, int y, Op op) {
  Node n;
  n.op = op;
  n.index = table_id;
  n.a = x;
  n.b = y;
  double vx, vy = 0;
  if (IsConst(x, &vx) && (y < 0 || IsConst(y, &vy))) {
    std::vector<double> p = tables_[table_id].Packed();
    switch (op) {
      case Op::kTable1: return Const(vsl_table1(p.data(), vx));
      case Op::kTable1Slope: return Const(vsl_table1_slope(p.data(), vx));
      case Op::kTable2: return Const(vsl_table2(p.data(), vx, vy));
      case Op::kTable2Dx: return Const(vsl_table2_dx(p.data(), vx, vy));
      case Op::kTable2Dy: return Const(vsl_table2_dy(p.data(), vx, vy));
      default: break;
    }
  }
  return Intern(n);
}

int Graph::Extern(int extern_id, const std::vector<int>& args) {
  Node n;
  n.op = Op::kExtern;
  n.index = extern_id;
  n.args_begin = static_cast<int>(args_.size());
  n.args_count = static_cast<int>(args.size());
  args_.insert(args_.end(), args.begin(), args.end());
  return Intern(n);
}

int Graph::ExternPartial(int extern_id, int k, const std::vector<int>& args) {
  Node n;
  n.op = Op::kExternPartial;
  n.index = extern_id;
  n.partial = k;
  n.args_begin = static_cast<int>(args_.size());
  n.args_count = static_cast<int>(args.size());
  args_.insert(args_.end(), args.begin(), args.end());
  return Intern(n);
}

std::vector<int> Graph::ExternArgs(const Node& n) const {
  return std::vector<int>(args_.begin() + n.args_begin, args_.begin() + n.args_begin + n.args_count);
}

int Graph::AddTable(TableData t) {
  tables_.push_back(std::move(t));
  return static_cast<int>(tables_.size()) - 1;
}

int Graph::AddExtern(ExternInfo e) {
  for (size_t i = 0; i < externs_.size(); ++i)
    if (externs_[i].name == e.name) return static_cast<int>(i);
  externs_.push_back(std::move(e));
  return static_cast<int>(externs_.size()) - 1;
}

std::vector<int> Graph::Cone(const std::vector<int>& roots) const {
  std::vector<char> mark(nodes_.size(), 0);
  for (int r : roots)
    if (r >= 0) mark[r] = 1;
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    if (!mark[id]) continue;
    const Node& n = nodes_[id];
    for (int k : {n.a, n.b, n.c})
      if (k >= 0) mark[k] = 1;
    for (int i = 0; i < n.args_count; ++i) mark[args_[n.args_begin + i]] = 1;
  }
  std::vector<int> out;
  for (int id = 0; id < static_cast<int>(nodes_.size()); ++id)
    if (mark[id]) out.push_back(id);
  return out;
}

std::vector<int> Graph::Import(const Graph& other, const std::vector<int>& roots,
                               const std::vector<int>& input_map, const std::vector<int>& param_map,
                               const std::map<std::string, std::string>& extern_names) {
  std::vector<int> table_map, extern_map;
  for (const auto& t : other.tables_) table_map.push_back(AddTable(t));
  for (ExternInfo e : other.externs_) {
    if (auto it = extern_names.find(e.name); it != extern_names.end()) e.name = it->second;
    extern_map.push_back(AddExtern(e));
  }
  std::vector<int> map(other.nodes_.size(), -1);
  for (int id : other.Cone(roots)) {
    const Node& n = other.nodes_[id];
    auto m = [&map](int k) { return k < 0 ? -1 : map[k]; };
    switch (n.op) {
      case Op::kConst: map[id] = Const(n.value); break;
      case Op::kInput: map[id] = Input(input_map[n.index]); break;
      case Op::kParam: map[id] = Param(param_map[n.index]); break;
      case Op::kSelect: map[id] = Select(m(n.a), m(n.b), m(n.c)); break;
      case Op::kTable1: case Op::kTable1Slope: case Op::kTable2: case Op::kTable2Dx: case Op::kTable2Dy:
        map[id] = Table(table_map[n.index], m(n.a), m(n.b), n.op);
        break;
      case Op::kExtern: case Op::kExternPartial: {
        std::vector<int> args;
        for (int a : other.ExternArgs(n)) args.push_back(map[a]);
        map[id] = n.op == Op::kExtern ? Extern(extern_map[n.index], args)
                                      : ExternPartial(extern_map[n.index], n.partial, args);
        break;
      }
      default:
        map[id] = n.b >= 0 ? Binary(n.op, m(n.a), m(n.b)) : Unary(n.op, m(n.a));
    }
  }
  std::vector<int> out;
  for (int r : roots) out.push_back(map[r]);
  return out;
}

std::vector<int> Graph::Derivative(const std::vector<int>& roots, int var) {
  std::vector<int> cone = Cone(roots);
  const int zero = Const(0);
  std::vector<int> d(nodes_.size(), zero);
  auto D = [&d, zero](int k) { return k < 0 ? zero : d[k]; };
  for (int id : cone) {
    const Node n = nodes_[id];  // a copy: creating nodes below may move nodes_
    if (id == var) {
      d[id] = Const(1);
      continue;
    }
    int da = D(n.a), db = D(n.b);
    int a = n.a, b = n.b;
    int r = zero;
    switch (n.op) {
      case Op::kConst: case Op::kInput: case Op::kParam: break;
      case Op::kAdd: r = Add(da, db); break;
      case Op::kSub: r = Sub(da, db); break;
      case Op::kMul: r = Add(Mul(da, b), Mul(a, db)); break;
      case Op::kDiv: r = Div(Sub(Mul(da, b), Mul(a, db)), Mul(b, b)); break;
      case Op::kNeg: r = Neg(da); break;
      case Op::kPow:
        if (db == zero) {
          r = Mul(Mul(b, Binary(Op::kPow, a, Sub(b, Const(1)))), da);
        } else {
          r = Mul(id, Add(Mul(db, Unary(Op::kLog, a)), Div(Mul(b, da), a)));
        }
        break;
      case Op::kSqrt: r = Div(da, Mul(Const(2), id)); break;
      case Op::kExp: r = Mul(id, da); break;
      case Op::kLog: r = Div(da, a); break;
      case Op::kSin: r = Mul(Unary(Op::kCos, a), da); break;
      case Op::kCos: r = Neg(Mul(Unary(Op::kSin, a), da)); break;
      case Op::kTan: r = Mul(Add(Const(1), Mul(id, id)), da); break;
      case Op::kAsin: r = Div(da, Unary(Op::kSqrt, Sub(Const(1), Mul(a, a)))); break;
      case Op::kAcos: r = Neg(Div(da, Unary(Op::kSqrt, Sub(Const(1), Mul(a, a))))); break;
      case Op::kAtan: r = Div(da, Add(Const(1), Mul(a, a))); break;
      case Op::kAtan2:  // atan2(y = a, x = b)
        r = Div(Sub(Mul(b, da), Mul(a, db)), Add(Mul(a, a), Mul(b, b)));
        break;
      case Op::kHypot: r = Div(Add(Mul(a, da), Mul(b, db)), id); break;
      case Op::kAbs: r = Mul(Unary(Op::kSign, a), da); break;
      case Op::kMin: r = Select(Binary(Op::kLe, a, b), da, db); break;
      case Op::kMax: r = Select(Binary(Op::kGe, a, b), da, db); break;
      case Op::kSelect: r = Select(a, D(n.b), D(n.c)); break;
      case Op::kTable1: r = Mul(Table(n.index, a, -1, Op::kTable1Slope), da); break;
      case Op::kTable2:
        r = Add(Mul(Table(n.index, a, b, Op::kTable2Dx), da), Mul(Table(n.index, a, b, Op::kTable2Dy), db));
        break;
      case Op::kExtern: {
        std::vector<int> args = ExternArgs(n);
        for (int k = 0; k < static_cast<int>(args.size()); ++k) {
          int dk = d[args[k]];
          if (dk != zero) r = Add(r, Mul(ExternPartial(n.index, k, args), dk));
        }
        break;
      }
      // Piecewise constant or boolean: zero almost everywhere. Slopes of tables and the
      // partials of runtime functions are only ever differentiated once.
      default: break;
    }
    d[id] = r;
  }
  std::vector<int> out;
  for (int rt : roots) out.push_back(rt < 0 ? zero : d[rt]);
  return out;
}

std::string Graph::Dump(const std::vector<int>& roots, const std::vector<std::string>& names) const {
  std::ostringstream s;
  auto ref = [](int k) { return "%" + std::to_string(k); };
  for (int id : Cone(roots)) {
    const Node& n = nodes_[id];
    s << ref(id) << " = " << OpName(n.op);
    switch (n.op) {
      case Op::kConst: s << " " << n.value; break;
      case Op::kInput: case Op::kParam: s << " #" << n.index; break;
      case Op::kTable1: case Op::kTable1Slope: case Op::kTable2: case Op::kTable2Dx: case Op::kTable2Dy:
        s << " " << tables_[n.index].name << " " << ref(n.a);
        if (n.b >= 0) s << " " << ref(n.b);
        break;
      case Op::kExtern: case Op::kExternPartial:
        s << " " << externs_[n.index].name;
        if (n.op == Op::kExternPartial) s << " d/darg" << n.partial;
        for (int a : ExternArgs(n)) s << " " << ref(a);
        break;
      default:
        for (int k : {n.a, n.b, n.c})
          if (k >= 0) s << " " << ref(k);
    }
    s << "\n";
  }
  for (size_t i = 0; i < roots.size(); ++i)
    s << (i < names.size() ? names[i] : "out" + std::to_string(i)) << " = " << ref(roots[i]) << "\n";
  return s.str();
}

}  // namespace vsl
