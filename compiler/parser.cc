#include "compiler/parser.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "VslParser.h"
#include "antlr4-runtime.h"
#include "compiler/lexer.h"
#include "compiler/units.h"

namespace vsl {
namespace {

using vslgen::VslParser;

SourceRange TokenRange(const SourceFile& f, antlr4::Token* t) {
  SourceRange r;
  if (!t) return r;
  r.file = &f;
  r.line = static_cast<int>(t->getLine());
  r.col = static_cast<int>(t->getCharPositionInLine()) + 1;
  long len = static_cast<long>(t->getStopIndex()) - static_cast<long>(t->getStartIndex()) + 1;
  if (t->getType() == antlr4::Token::EOF || len < 1) len = 1;
  r.end_line = r.line;
  r.end_col = r.col + static_cast<int>(len) - 1;
  return r;
}

// From the first token to the last (the first alone when the last is missing or before it).
SourceRange Span(const SourceFile& f, antlr4::Token* first, antlr4::Token* last) {
  SourceRange a = TokenRange(f, first);
  SourceRange b = TokenRange(f, last ? last : first);
  if (b.line < a.line || (b.line == a.line && b.end_col < a.col)) b = a;
  a.end_line = b.end_line;
  a.end_col = b.end_col;
  return a;
}

SourceRange CtxRange(const SourceFile& f, antlr4::ParserRuleContext* ctx) {
  return Span(f, ctx->getStart(), ctx->getStop());
}

// An expected set names a tight operator (UNIT_TIMES) as the operator it is, once: the user
// wrote '*' either way.
std::string UnitAsPlain(const std::string& expected) {
  if (expected.find("UNIT_") == std::string::npos) return expected;
  const bool braces = expected.size() > 1 && expected.front() == '{' && expected.back() == '}';
  std::string body = braces ? expected.substr(1, expected.size() - 2) : expected;
  std::vector<std::string> items;
  for (size_t start = 0; start <= body.size();) {
    size_t end = body.find(", ", start);
    if (end == std::string::npos) end = body.size();
    std::string item = body.substr(start, end - start);
    if (item == "UNIT_TIMES") item = "'*'";
    if (item == "UNIT_DIVIDE") item = "'/'";
    if (item == "UNIT_POWER") item = "'^'";
    if (std::find(items.begin(), items.end(), item) == items.end()) items.push_back(item);
    start = end + 2;
  }
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return items.size() > 1 ? "{" + out + "}" : out;
}

// Shortens ANTLR's messages: a long "expecting {...}" set says nothing a user can act on.
std::string Rephrase(const std::string& msg, const std::string& offending) {
  auto pos = msg.find(" expecting ");
  std::string what = offending == "<EOF>" ? "end of file" : "'" + offending + "'";
  if (msg.rfind("token recognition error", 0) == 0) return "unexpected character " + msg.substr(msg.find('\''));
  if (pos == std::string::npos) {
    if (msg.rfind("missing ", 0) == 0) return msg;
    if (msg.rfind("extraneous input", 0) == 0) return "unexpected " + what;
    return "syntax error at " + what;
  }
  std::string expected = UnitAsPlain(msg.substr(pos + 11));
  int commas = 0;
  for (char c : expected) commas += c == ',';
  std::string head = msg.rfind("missing ", 0) == 0 ? msg.substr(0, pos) : "unexpected " + what;
  if (commas > 6) return head;
  return head + ", expected " + expected;
}

class ErrorListener : public antlr4::BaseErrorListener {
 public:
  ErrorListener(const SourceFile& f, Diagnostics& d) : file_(f), diags_(d) {}
  void syntaxError(antlr4::Recognizer* recognizer, antlr4::Token* offending, size_t line, size_t col,
                   const std::string& msg, std::exception_ptr) override {
    ++count;
    SourceRange r;
    // "missing ';' at 'state'" belongs after the token before 'state', as a C compiler says it.
    auto* parser = dynamic_cast<antlr4::Parser*>(recognizer);
    if (msg.rfind("missing ", 0) == 0 && parser && parser->getTokenStream()->index() > 0) {
      antlr4::Token* prev = parser->getTokenStream()->LT(-1);
      if (prev) {
        SourceRange p = TokenRange(file_, prev);
        r = SourceRange{&file_, p.end_line, p.end_col + 1, p.end_line, p.end_col + 1};
        std::string what =
            UnitAsPlain(msg.substr(8, msg.find(" at ") == std::string::npos ? std::string::npos : msg.find(" at ") - 8));
        diags_.Error(r, "expected " + what + " after '" + prev->getText() + "'");
        return;
      }
    }
    if (offending) {
      r = TokenRange(file_, offending);
    } else {
      r.file = &file_;
      r.line = static_cast<int>(line);
      r.col = static_cast<int>(col) + 1;
      r.end_line = r.line;
      r.end_col = r.col;
    }
    diags_.Error(r, Rephrase(msg, offending ? offending->getText() : ""));
  }
  int count = 0;

 private:
  const SourceFile& file_;
  Diagnostics& diags_;
};

// Reports the first byte that makes the file not UTF-8 text; true when it is text. The ANTLR
// input stream aborts the process on ill-formed UTF-8, so nothing else may reach it.
bool CheckText(const SourceFile& f, Diagnostics& diags) {
  const std::string& s = f.text;
  int line = 1, col = 1;
  for (size_t i = 0; i < s.size();) {
    int len = Utf8Length(s, i);
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (len == 0 || c == 0) {
      SourceRange r{&f, line, col, line, col};
      char buf[160];
      if (c == 0)
        std::snprintf(buf, sizeof buf, "this is not a text file: it holds a NUL byte");
      else
        std::snprintf(buf, sizeof buf,
                      "this is not UTF-8 text: byte 0x%02x begins no valid UTF-8 character here "
                      "(save the file as UTF-8)",
                      c);
      diags.Error(r, buf);
      return false;
    }
    if (c == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    i += static_cast<size_t>(len);
  }
  return true;
}

// Marks the operators inside each unit written after a number (`9.81 m/s^2`) with the UNIT_
// token types of grammar/Vsl.g4, so that the parser decides by one token where the unit ends.
// The rule is the one the grammar had as a predicate in its prediction (and still gives for
// every input: the ASTs of all bundled files and of thousands of mutated ones are the same):
// after a number, a name or a parenthesised unit begins a unit; a `*`, `/` or `^` that touches
// the tokens on both sides continues it when what follows makes a unit factor — a name that is
// not called (`2 m*f(x)` multiplies by f(x)), a parenthesised group that is a unit
// (`2 m*(s+1)` multiplies), an exponent that is an integer (`2 m^x` raises 2 m to x) and is
// not itself followed by a unit (`2 m^2 s` is (2 m)^(2 s)).
class UnitMarker {
 public:
  explicit UnitMarker(const std::vector<antlr4::Token*>& tokens) : t_(tokens) {}

  void Run() {
    for (size_t i = 0; i + 1 < t_.size();) {
      const size_t type = Type(i);
      if ((type == VslParser::NUMBER || type == VslParser::INT) && (Type(i + 1) == VslParser::ID || Is(i + 1, "(")))
        i = Literal(i + 1);
      else
        ++i;
    }
  }

 private:
  size_t Type(size_t i) const { return i < t_.size() ? t_[i]->getType() : antlr4::Token::EOF; }
  bool Is(size_t i, const char* text) const {
    return i < t_.size() && t_[i]->getType() != antlr4::Token::EOF && t_[i]->getText() == text;
  }
  // The operator at i touches the tokens on both sides (no space, no comment between).
  bool Tight(size_t i) const {
    return i > 0 && i + 1 < t_.size() && t_[i - 1]->getStopIndex() + 1 == t_[i]->getStartIndex() &&
           t_[i]->getStopIndex() + 1 == t_[i + 1]->getStartIndex();
  }
  void Mark(size_t i, size_t type) { static_cast<antlr4::CommonToken*>(t_[i])->setType(type); }

  // The end of a `unit` (Vsl.g4) that starts at i, or npos: unitFactor (('*' | '/') unitFactor)*.
  size_t Unit(size_t i, int depth = 0) const {
    for (;;) {
      if (Type(i) == VslParser::ID || Type(i) == VslParser::INT) {
        ++i;
        if (Is(i, "^")) {
          i += Is(i + 1, "-") ? 2 : 1;
          if (Type(i) != VslParser::INT) return std::string::npos;
          ++i;
        }
      } else if (Is(i, "(") && depth < kMaxNesting) {
        i = Unit(i + 1, depth + 1);
        if (i == std::string::npos || !Is(i, ")")) return std::string::npos;
        ++i;
      } else {
        return std::string::npos;
      }
      if (!Is(i, "*") && !Is(i, "/")) return i;
      ++i;
    }
  }

  // The unit literal that starts at i; returns the index after it.
  size_t Literal(size_t i) {
    for (;;) {
      // litFactor : ID (UNIT_POWER '-'? INT)? | '(' unit ')'
      if (Type(i) == VslParser::ID) {
        ++i;
        if (Is(i, "^") && Tight(i)) {
          size_t exponent = Is(i + 1, "-") ? i + 2 : i + 1;
          if (Type(exponent) == VslParser::INT && Type(exponent + 1) != VslParser::ID && !Is(exponent + 1, "(")) {
            Mark(i, VslParser::UNIT_POWER);
            i = exponent + 1;
          }
        }
      } else {
        size_t end = Unit(i + 1);
        if (end == std::string::npos || !Is(end, ")")) return i;  // a syntax error for the parser
        i = end + 1;
      }
      // (UNIT_TIMES | UNIT_DIVIDE) litFactor, continuing the unit
      if (!(Is(i, "*") || Is(i, "/")) || !Tight(i)) return i;
      const bool factor = (Type(i + 1) == VslParser::ID && !Is(i + 2, "(")) ||
                          (Is(i + 1, "(") && Unit(i + 2) != std::string::npos && Is(Unit(i + 2), ")"));
      if (!factor) return i;
      Mark(i, Is(i, "*") ? VslParser::UNIT_TIMES : VslParser::UNIT_DIVIDE);
      ++i;
    }
  }

  const std::vector<antlr4::Token*>& t_;
};

class Builder {
 public:
  Builder(const SourceFile& f, Diagnostics& d, const std::vector<antlr4::Token*>& tokens)
      : f_(f), diags_(d), tokens_(tokens) {}

  std::unique_ptr<ast::File> Build(VslParser::FileContext* ctx) {
    auto file = std::make_unique<ast::File>();
    file->source = &f_;
    for (auto* item : ctx->item()) {
      if (auto* c = item->importDecl()) {
        file->imports.push_back({Unquote(c->STRING()->getText()), CtxRange(f_, c)});
      } else if (auto* c = item->frameDecl()) {
        ast::Frame fr;
        fr.name = c->ID()->getText();
        fr.range = CtxRange(f_, c);
        for (auto* in : c->inputDecl()) fr.inputs.push_back(BuildInput(in));
        fr.rotation = BuildExpr(c->expr());
        file->frames.push_back(std::move(fr));
      } else if (auto* c = item->externDecl()) {
        ast::Extern ex;
        ex.name = c->ID()->getText();
        ex.range = CtxRange(f_, c);
        for (auto* a : c->externArg()) ex.args.emplace_back(a->ID()->getText(), BuildUnit(a->unit()));
        ex.result = BuildUnit(c->unit());
        file->externs.push_back(std::move(ex));
      } else if (auto* c = item->functionDecl()) {
        ast::Function fn;
        fn.name = c->ID()->getText();
        fn.range = CtxRange(f_, c);
        for (auto* a : c->fnArg()) fn.args.emplace_back(a->ID()->getText(), BuildType(a->type()));
        fn.result = BuildType(c->type());
        fn.body = BuildExpr(c->expr());
        file->functions.push_back(std::move(fn));
      } else if (auto* c = item->moduleDecl()) {
        file->modules.push_back(BuildModule(c));
      } else if (auto* c = item->vesselDecl()) {
        file->vessels.push_back(BuildVessel(c));
      } else if (auto* c = item->studyDecl()) {
        file->studies.push_back(BuildStudy(c));
      } else if (auto* c = item->tableDecl()) {
        file->tables.push_back(BuildTable(c));
      } else if (auto* c = item->constDecl()) {
        file->consts.push_back({c->ID()->getText(), BuildExpr(c->expr()), CtxRange(f_, c)});
      } else if (auto* c = item->enumDecl()) {
        ast::Enum en;
        auto ids = c->ID();
        en.name = ids[0]->getText();
        en.range = CtxRange(f_, c);
        for (size_t i = 1; i < ids.size(); ++i) {
          en.values.push_back(ids[i]->getText());
          en.value_ranges.push_back(TokenRange(f_, ids[i]->getSymbol()));
        }
        file->enums.push_back(std::move(en));
      }
    }
    return file;
  }

  bool too_deep = false;

 private:
  static std::string Unquote(const std::string& s) {
    std::string out;
    for (size_t i = 1; i + 1 < s.size(); ++i) {
      if (s[i] == '\\' && i + 2 < s.size()) ++i;
      out += s[i];
    }
    return out;
  }

  // The exponent of a unit factor: a small integer, or a located error (an exponent read
  // into an int would wrap: m^4294967297 would be metres).
  int Power(antlr4::tree::TerminalNode* digits, bool negative, const std::string& unit) {
    const std::string text = digits->getText();
    std::string::size_type first = text.find_first_not_of('0');
    std::string value = first == std::string::npos ? "0" : text.substr(first);
    if (value.size() > 2 || std::stoi(value) > kMaxUnitPower) {
      diags_.Error(TokenRange(f_, digits->getSymbol()),
                   "the exponent " + std::string(negative ? "-" : "") + text + " of '" + unit +
                       "' is out of range; a unit's exponent is a whole number from -" +
                       std::to_string(kMaxUnitPower) + " to " + std::to_string(kMaxUnitPower));
      return 1;
    }
    int p = std::stoi(value);
    return negative ? -p : p;
  }

  ast::UnitExpr BuildUnitFactors(antlr4::ParserRuleContext* whole,
                                 const std::vector<VslParser::UnitFactorContext*>& factors,
                                 const std::vector<antlr4::Token*>& ops) {
    ast::UnitExpr u;
    u.range = CtxRange(f_, whole);
    u.text = Text(whole);
    for (size_t i = 0; i < factors.size(); ++i) {
      bool divide = i > 0 && ops[i - 1]->getText() == "/";
      auto* fc = factors[i];
      if (fc->unit()) {
        ast::UnitExpr inner = BuildUnit(fc->unit());
        for (auto& x : inner.factors) {
          if (divide) x.power = -x.power;
          u.factors.push_back(x);
        }
        continue;
      }
      ast::UnitFactor uf;
      uf.range = CtxRange(f_, fc);
      uf.name = fc->ID() ? fc->ID()->getText() : fc->INT(0)->getText();
      if (fc->INT().size() + (fc->ID() ? 1 : 0) >= 2)
        uf.power = Power(fc->INT().back(), fc->sign != nullptr, uf.name);
      if (divide) uf.power = -uf.power;
      u.factors.push_back(uf);
    }
    return u;
  }
  ast::UnitExpr BuildUnit(VslParser::UnitContext* c) { return BuildUnitFactors(c, c->unitFactor(), c->op); }
  ast::UnitExpr BuildUnit(VslParser::UnitLiteralContext* c) {
    ast::UnitExpr u;
    u.range = CtxRange(f_, c);
    u.text = Text(c);
    auto factors = c->litFactor();
    for (size_t i = 0; i < factors.size(); ++i) {
      bool divide = i > 0 && c->op[i - 1]->getText() == "/";
      auto* fc = factors[i];
      if (fc->unit()) {
        for (auto x : BuildUnit(fc->unit()).factors) {
          if (divide) x.power = -x.power;
          u.factors.push_back(x);
        }
        continue;
      }
      ast::UnitFactor uf;
      uf.range = CtxRange(f_, fc);
      uf.name = fc->ID()->getText();
      if (fc->INT()) uf.power = Power(fc->INT(), fc->sign != nullptr, uf.name);
      if (divide) uf.power = -uf.power;
      u.factors.push_back(uf);
    }
    return u;
  }

  ast::Type BuildType(VslParser::TypeContext* c) {
    ast::Type t;
    t.is_vector = c->vec != nullptr;
    t.unit = BuildUnit(c->unit());
    t.range = CtxRange(f_, c);
    return t;
  }

  ast::Input BuildInput(VslParser::InputDeclContext* c) {
    ast::Input in;
    std::string k = c->kind->getText();
    in.kind = k == "state" ? ast::InputKind::kState
              : k == "control" ? ast::InputKind::kControl : ast::InputKind::kEnv;
    in.name = c->ID()->getText();
    in.type = BuildType(c->type());
    if (c->validRange()) in.valid = BuildValidRange(c->validRange());
    in.range = CtxRange(f_, c);
    return in;
  }

  ast::ValidRange BuildValidRange(VslParser::ValidRangeContext* c) {
    ast::ValidRange v;
    v.present = true;
    v.range = CtxRange(f_, c);
    if (c->lo) v.lo = BuildExpr(c->lo);
    if (c->hi) v.hi = BuildExpr(c->hi);
    return v;
  }

  ast::Module BuildModule(VslParser::ModuleDeclContext* c) {
    ast::Module m;
    m.name = c->ID()->getText();
    m.range = CtxRange(f_, c);
    m.native = c->native != nullptr;
    m.link = c->link != nullptr;
    if (c->library || c->address) {
      m.library = Unquote((c->library ? c->library : c->address)->getText());
      m.library_range = TokenRange(f_, c->library ? c->library : c->address);
      m.library_is_address = c->address != nullptr;
    }
    for (auto* mem : c->member()) {
      if (auto* p = mem->paramDecl()) {
        ast::Param par;
        par.name = p->ID()->getText();
        par.type = BuildType(p->type());
        if (p->validRange()) par.valid = BuildValidRange(p->validRange());
        if (p->expr()) par.default_value = BuildExpr(p->expr());
        par.range = CtxRange(f_, p);
        m.params.push_back(std::move(par));
      } else if (auto* in = mem->inputDecl()) {
        m.inputs.push_back(BuildInput(in));
      } else if (auto* l = mem->letDecl()) {
        m.order.push_back({ast::ModuleMember::Kind::kLet, static_cast<int>(m.lets.size())});
        m.lets.push_back({l->ID()->getText(), BuildExpr(l->expr()), CtxRange(f_, l)});
      } else if (auto* t = mem->tableDecl()) {
        m.order.push_back({ast::ModuleMember::Kind::kTable, static_cast<int>(m.tables.size())});
        m.tables.push_back(BuildTable(t));
      } else if (auto* fo = mem->forceDecl()) {
        ast::Output o;
        o.kind = ast::OutputKind::kForce;
        if (fo->frame) {
          o.frame = fo->frame->getText();
          o.frame_range = TokenRange(f_, fo->frame);
        }
        if (fo->atFrame) {
          o.at_frame = fo->atFrame->getText();
          o.at_frame_range = TokenRange(f_, fo->atFrame);
        }
        if (fo->at) o.at = BuildExpr(fo->at);
        if (fo->value) o.value = BuildExpr(fo->value);
        o.range = CtxRange(f_, fo);
        m.order.push_back({ast::ModuleMember::Kind::kOutput, static_cast<int>(m.outputs.size())});
        m.outputs.push_back(std::move(o));
      } else if (auto* mo = mem->momentDecl()) {
        ast::Output o;
        o.kind = ast::OutputKind::kMoment;
        if (mo->ID()) {
          o.frame = mo->ID()->getText();
          o.frame_range = TokenRange(f_, mo->ID()->getSymbol());
        }
        o.value = BuildExpr(mo->expr());
        o.range = CtxRange(f_, mo);
        m.order.push_back({ast::ModuleMember::Kind::kOutput, static_cast<int>(m.outputs.size())});
        m.outputs.push_back(std::move(o));
      } else if (auto* ou = mem->outputDecl()) {
        ast::Output o;
        o.kind = ast::OutputKind::kReport;
        o.name = ou->ID()->getText();
        if (ou->unit()) {
          o.has_unit = true;
          o.unit = BuildUnit(ou->unit());
        }
        o.value = BuildExpr(ou->expr());
        o.range = CtxRange(f_, ou);
        m.order.push_back({ast::ModuleMember::Kind::kOutput, static_cast<int>(m.outputs.size())});
        m.outputs.push_back(std::move(o));
      } else if (auto* lo = mem->linkOption()) {
        m.link_options.push_back({lo->key->getText(), BuildExpr(lo->expr()), CtxRange(f_, lo)});
      }
    }
    return m;
  }

  ast::Table BuildTable(VslParser::TableDeclContext* c) {
    ast::Table t;
    t.name = c->ID(0)->getText();
    t.range = CtxRange(f_, c);
    if (c->interp) {
      t.interp = c->interp->getText();
      t.interp_range = TokenRange(f_, c->interp);
    }
    for (auto* a : c->tableArg()) t.args.emplace_back(a->ID()->getText(), BuildUnit(a->unit()));
    t.result = BuildUnit(c->unit());
    t.extrapolate = c->outside && c->outside->getText() == "extrapolated";
    if (auto* b1 = dynamic_cast<VslParser::Table1Context*>(c->tableBody())) {
      for (auto* p : b1->tablePoint()) t.points.emplace_back(BuildExpr(p->expr(0)), BuildExpr(p->expr(1)));
    } else if (auto* b2 = dynamic_cast<VslParser::Table2Context*>(c->tableBody())) {
      for (auto* e : b2->expr()) t.cols.push_back(BuildExpr(e));
      for (auto* r : b2->tableRow()) {
        auto es = r->expr();
        std::vector<ast::ExprPtr> values;
        for (size_t i = 1; i < es.size(); ++i) values.push_back(BuildExpr(es[i]));
        t.rows.emplace_back(BuildExpr(es[0]), std::move(values));
      }
    } else if (auto* bg = dynamic_cast<VslParser::TableGridContext*>(c->tableBody())) {
      auto es = bg->expr();
      t.grid_from = BuildExpr(es[0]);
      t.grid_step = BuildExpr(es[1]);
      for (size_t i = 2; i < es.size(); ++i) t.grid_values.push_back(BuildExpr(es[i]));
    }
    return t;
  }

  ast::Vessel BuildVessel(VslParser::VesselDeclContext* c) {
    ast::Vessel v;
    v.name = c->ID()->getText();
    v.range = CtxRange(f_, c);
    for (auto* m : c->vesselMember()) {
      if (auto* p = dynamic_cast<VslParser::VesselPropertyContext*>(m)) {
        ast::Property prop;
        prop.name = p->ID()->getText();
        prop.range = CtxRange(f_, p);
        if (p->STRING()) {
          prop.is_string = true;
          prop.text = Unquote(p->STRING()->getText());
        } else {
          prop.value = BuildExpr(p->expr());
        }
        v.properties.push_back(std::move(prop));
      } else if (auto* u = dynamic_cast<VslParser::VesselUseContext*>(m)) {
        ast::Use use;
        auto ids = u->ID();
        use.module = ids[0]->getText();
        use.instance = ids.size() > 1 ? ids[1]->getText() : use.module;
        use.active = u->inactive == nullptr;
        use.range = CtxRange(f_, u);
        for (auto* b : u->binding()) use.bindings.push_back({b->ID()->getText(), BuildExpr(b->expr()), CtxRange(f_, b)});
        v.uses.push_back(std::move(use));
      }
    }
    return v;
  }

  ast::Study BuildStudy(VslParser::StudyDeclContext* c) {
    ast::Study s;
    s.name = c->ID(0)->getText();
    s.vessel = c->ID(1)->getText();
    s.vessel_range = TokenRange(f_, c->ID(1)->getSymbol());
    s.range = CtxRange(f_, c);
    for (auto* st : c->studyStmt()) {
      ast::StudyStmt stmt;
      stmt.range = CtxRange(f_, st);
      if (auto* x = dynamic_cast<VslParser::StudyFreeContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kFree;
        stmt.target = Text(x->qname());
        stmt.equation = x->ID()->getText();
        auto es = x->expr();
        // 'from' comes before 'within' in the grammar; tell them apart by count and keywords.
        bool has_from = false, has_within = false;
        for (auto* ch : x->children) {
          if (IsToken(ch, "from")) has_from = true;
          if (IsToken(ch, "within")) has_within = true;
        }
        stmt.has_start = has_from;
        stmt.has_bounds = has_within;
        for (auto* e : es) stmt.values.push_back(BuildExpr(e));
      } else if (auto* x = dynamic_cast<VslParser::StudySetContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kSet;
        stmt.target = Text(x->qname());
        stmt.values.push_back(BuildExpr(x->expr()));
      } else if (auto* x = dynamic_cast<VslParser::StudySweepContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kSweep;
        stmt.target = Text(x->qname());
        for (auto* e : x->expr()) stmt.values.push_back(BuildExpr(e));
      } else if (auto* x = dynamic_cast<VslParser::StudyInitialContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kInitial;
        stmt.target = Text(x->qname());
        stmt.values.push_back(BuildExpr(x->expr()));
      } else if (auto* x = dynamic_cast<VslParser::StudyTrimContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kTrim;
        stmt.target = Text(x->qname());
        stmt.has_bounds = true;
        for (auto* e : x->expr()) stmt.values.push_back(BuildExpr(e));
        stmt.has_start = stmt.values.size() == 3;
      } else if (auto* x = dynamic_cast<VslParser::StudyLawContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kLaw;
        stmt.target = Text(x->qname());
        stmt.values.push_back(BuildExpr(x->expr()));
      } else if (auto* x = dynamic_cast<VslParser::StudyOptionContext*>(st)) {
        stmt.kind = ast::StudyStmtKind::kOption;
        stmt.target = x->key->getText();
        for (auto* e : x->expr()) stmt.values.push_back(BuildExpr(e));
      }
      s.stmts.push_back(std::move(stmt));
    }
    return s;
  }

  ast::ExprPtr Make(ast::ExprKind k, const SourceRange& range) {
    auto e = std::make_unique<ast::Expr>();
    e->kind = k;
    e->range = range;
    return e;
  }

  // One node of the expression tree, made by `build` unless it lies deeper than 4000 levels:
  // the levels are counted as the nodes and the parentheses above it (a chain 1+1+...+1 is as
  // deep as it is long).
  template <typename Build>
  ast::ExprPtr Node(const SourceRange& range, Build build) {
    if (++depth_ > 4000) {
      if (!too_deep) diags_.Error(range, "expression nested deeper than 4000 levels");
      too_deep = true;
      --depth_;
      return Make(ast::ExprKind::kNumber, range);
    }
    ast::ExprPtr e = build();
    --depth_;
    return e;
  }

  static antlr4::ParserRuleContext* Sub(antlr4::ParserRuleContext* c, size_t i) {
    return static_cast<antlr4::ParserRuleContext*>(c->children[i]);
  }

  // An expression: `expr` (a flat list of operands and binary operators), `power` or
  // `primary` of grammar/Vsl.g4.
  ast::ExprPtr BuildExpr(antlr4::ParserRuleContext* c) {
    switch (c->getRuleIndex()) {
      case VslParser::RulePower: return BuildPower(static_cast<VslParser::PowerContext*>(c));
      case VslParser::RulePrimary: return BuildPrimary(static_cast<VslParser::PrimaryContext*>(c));
      default: {
        List list;
        for (size_t k = 0; k < c->children.size(); ++k)
          (k % 2 == 0 ? list.operands : list.ops).push_back(c->children[k]);
        return BuildList(list);
      }
    }
  }

  // How tightly a binary operator binds: or, and, comparisons, + -, * /.
  static int Precedence(const std::string& op) {
    if (op == "or") return 1;
    if (op == "and") return 2;
    if (op == "+" || op == "-") return 4;
    if (op == "*" || op == "/") return 5;
    return 3;
  }

  // Operands and the binary operators between them: operand k, op k, operand k + 1, ...
  struct List {
    std::vector<antlr4::tree::ParseTree*> operands, ops;
  };

  // The `if` deepest on the right edge of an operand (through prefix operators, right operands
  // of `^` and else branches), or null: the if whose else takes the operators after it.
  static VslParser::PowerContext* OpenIf(antlr4::tree::ParseTree* operand) {
    VslParser::PowerContext* open = nullptr;
    auto* p = dynamic_cast<VslParser::PowerContext*>(operand);
    while (p && p->children.size() > 1) {
      if (IsToken(p->children[0], "if")) open = p;
      p = dynamic_cast<VslParser::PowerContext*>(p->children.back());
    }
    return open;
  }

  antlr4::Token* Stop(antlr4::tree::ParseTree* t) const {
    return static_cast<antlr4::ParserRuleContext*>(t)->getStop();
  }
  antlr4::Token* Start(antlr4::tree::ParseTree* t) const {
    return static_cast<antlr4::ParserRuleContext*>(t)->getStart();
  }

  // A list grouped by precedence, all left-associative: the operators form a Cartesian tree
  // (the loosest, and of equals the last, at the root), made with a stack in one pass so that
  // a chain of 10^5 operators costs no more than its length. An operand that ends in an `if`
  // ends the list: its else branch takes the operators and operands after it.
  ast::ExprPtr BuildList(const List& list) {
    size_t n = list.ops.size();
    ListTree tree{&list, n, {}, {}, nullptr};
    for (size_t k = 0; k < n; ++k) {
      if ((tree.open = OpenIf(list.operands[k]))) {
        n = k;
        break;
      }
    }
    tree.n = n;
    if (n == 0) return BuildOperand(tree, 0);
    tree.left.assign(n, kNone);
    tree.right.assign(n, kNone);
    std::vector<int> precedence(n);
    std::vector<size_t> stack;
    for (size_t i = 0; i < n; ++i) {
      precedence[i] = Precedence(list.ops[i]->getText());
      size_t last = kNone;
      while (!stack.empty() && precedence[stack.back()] >= precedence[i]) {
        last = stack.back();
        stack.pop_back();
      }
      tree.left[i] = last;
      if (!stack.empty()) tree.right[stack.back()] = i;
      stack.push_back(i);
    }
    return BuildOperator(tree, stack.front(), 0, n);
  }

  static constexpr size_t kNone = static_cast<size_t>(-1);
  struct ListTree {
    const List* list;
    size_t n;                          // the operators grouped here: those before an open if
    std::vector<size_t> left, right;   // the operators below each one, or kNone: an operand
    VslParser::PowerContext* open;     // the if of operand n that takes the rest, or null
  };

  // The last token of operand k as the tree has it: an operand with an open if ends where
  // the whole list ends.
  antlr4::Token* OperandStop(const ListTree& t, size_t k) const {
    return Stop(t.open && k == t.n ? t.list->operands.back() : t.list->operands[k]);
  }

  ast::ExprPtr BuildOperand(const ListTree& t, size_t k) {
    if (!t.open || k != t.n) return BuildExpr(static_cast<antlr4::ParserRuleContext*>(t.list->operands[k]));
    return BuildAbsorbing(static_cast<VslParser::PowerContext*>(t.list->operands[k]), t);
  }

  // Operator i of the tree, over operands lo..hi.
  ast::ExprPtr BuildOperator(const ListTree& t, size_t i, size_t lo, size_t hi) {
    SourceRange range = Span(f_, Start(t.list->operands[lo]), OperandStop(t, hi));
    return Node(range, [&] {
      auto e = Make(ast::ExprKind::kBinary, range);
      e->name = t.list->ops[i]->getText();
      e->args.push_back(t.left[i] == kNone ? BuildOperand(t, i) : BuildOperator(t, t.left[i], lo, i));
      e->args.push_back(t.right[i] == kNone ? BuildOperand(t, i + 1) : BuildOperator(t, t.right[i], i + 1, hi));
      return e;
    });
  }

  // A power on the right edge of which lies t.open, the if whose else branch takes what
  // follows operand t.n in the list; each node down to it ends where the list ends.
  ast::ExprPtr BuildAbsorbing(VslParser::PowerContext* c, const ListTree& t) {
    using K = ast::ExprKind;
    SourceRange range = Span(f_, c->getStart(), Stop(t.list->operands.back()));
    return Node(range, [&] {
      auto* last = static_cast<VslParser::PowerContext*>(c->children.back());
      if (c == t.open) {  // 'if' expr 'then' expr 'else' power, and the rest of the list
        auto e = Make(K::kIf, range);
        e->args.push_back(BuildExpr(Sub(c, 1)));
        e->args.push_back(BuildExpr(Sub(c, 3)));
        List rest;
        rest.operands.push_back(last);
        rest.operands.insert(rest.operands.end(), t.list->operands.begin() + t.n + 1, t.list->operands.end());
        rest.ops.assign(t.list->ops.begin() + t.n, t.list->ops.end());
        e->args.push_back(BuildList(rest));
        return e;
      }
      if (c->op) {
        auto e = Make(K::kUnary, range);
        e->name = c->op->getText();
        e->args.push_back(BuildAbsorbing(last, t));
        return e;
      }
      if (IsToken(c->children[0], "if")) {  // an if above the open one
        auto e = Make(K::kIf, range);
        e->args.push_back(BuildExpr(Sub(c, 1)));
        e->args.push_back(BuildExpr(Sub(c, 3)));
        e->args.push_back(BuildAbsorbing(last, t));
        return e;
      }
      auto e = Make(K::kBinary, range);  // primary '^' power
      e->name = "^";
      e->args.push_back(BuildExpr(Sub(c, 0)));
      e->args.push_back(BuildAbsorbing(last, t));
      return e;
    });
  }

  ast::ExprPtr BuildPower(VslParser::PowerContext* c) {
    using K = ast::ExprKind;
    if (c->children.size() == 1) return BuildExpr(Sub(c, 0));
    SourceRange range = CtxRange(f_, c);
    return Node(range, [&] {
      if (c->op) {  // op=('-' | '+' | 'not') power
        auto e = Make(K::kUnary, range);
        e->name = c->op->getText();
        e->args.push_back(BuildExpr(Sub(c, 1)));
        return e;
      }
      if (c->children.size() == 3) {  // primary '^' power
        auto e = Make(K::kBinary, range);
        e->name = "^";
        e->args.push_back(BuildExpr(Sub(c, 0)));
        e->args.push_back(BuildExpr(Sub(c, 2)));
        return e;
      }
      auto e = Make(K::kIf, range);  // 'if' expr 'then' expr 'else' power
      for (size_t i : {1, 3, 5}) e->args.push_back(BuildExpr(Sub(c, i)));
      return e;
    });
  }

  // An operand and its trailing components `('.' ID)*`: the last k of them.
  ast::ExprPtr BuildPrimary(VslParser::PrimaryContext* c) {
    size_t k = 0;
    const size_t n = c->children.size();
    while (2 * k + 2 < n && IsToken(c->children[n - 2 * k - 2], ".") &&
           dynamic_cast<antlr4::tree::TerminalNode*>(c->children[n - 2 * k - 1]))
      ++k;
    return BuildComponents(c, k, n - 2 * k);
  }

  ast::ExprPtr BuildComponents(VslParser::PrimaryContext* c, size_t k, size_t base) {
    if (k == 0) return BuildOperand(c, base);
    auto* id = static_cast<antlr4::tree::TerminalNode*>(c->children[base + 2 * k - 1]);
    SourceRange range = Span(f_, c->getStart(), id->getSymbol());
    return Node(range, [&] {
      auto e = Make(ast::ExprKind::kMember, range);
      e->name = id->getText();
      e->args.push_back(BuildComponents(c, k - 1, base));
      return e;
    });
  }

  // The operand: the first `base` children of the primary.
  ast::ExprPtr BuildOperand(VslParser::PrimaryContext* c, size_t base) {
    using K = ast::ExprKind;
    auto* last = c->children[base - 1];
    antlr4::Token* stop = dynamic_cast<antlr4::tree::TerminalNode*>(last)
                              ? static_cast<antlr4::tree::TerminalNode*>(last)->getSymbol()
                              : static_cast<antlr4::ParserRuleContext*>(last)->getStop();
    SourceRange range = Span(f_, c->getStart(), stop);
    return Node(range, [&] {
      const size_t first = c->getStart()->getType();
      if (first == VslParser::NUMBER || first == VslParser::INT) {
        auto e = Make(K::kNumber, range);
        e->number = std::strtod(c->getStart()->getText().c_str(), nullptr);
        if (base == 2) e->unit = std::make_unique<ast::UnitExpr>(BuildUnit(c->unitLiteral()));
        return e;
      }
      if (c->value) {
        auto e = Make(K::kBool, range);
        e->number = c->value->getText() == "true" ? 1 : 0;
        return e;
      }
      if (first == VslParser::ID) {
        auto e = Make(base > 1 ? K::kCall : K::kName, range);
        e->name = c->getStart()->getText();
        for (size_t i = 2; i + 1 < base; i += 2) e->args.push_back(BuildExpr(Sub(c, i)));
        return e;
      }
      if (c->getStart()->getText() == "[") {
        auto e = Make(K::kVector, range);
        for (size_t i = 1; i < base; i += 2) e->args.push_back(BuildExpr(Sub(c, i)));
        return e;
      }
      // '(' expr ')': the parentheses count as a level, and the node is the one inside.
      return BuildExpr(Sub(c, 1));
    });
  }

  // The text of a rule's tokens without what lies between them, as ParserRuleContext::getText
  // gives it (`kg / m` is "kg/m"), without the string stream that costs for each one.
  std::string Text(antlr4::ParserRuleContext* c) const {
    std::string text;
    if (!c->getStart() || !c->getStop()) return c->getText();
    for (size_t i = c->getStart()->getTokenIndex(); i <= c->getStop()->getTokenIndex() && i < tokens_.size(); ++i)
      text += tokens_[i]->getText();
    return text;
  }

  // A child that is the token written `text` (not a rule, whose text would be all its tokens').
  static bool IsToken(antlr4::tree::ParseTree* child, const char* text) {
    auto* t = dynamic_cast<antlr4::tree::TerminalNode*>(child);
    return t && t->getSymbol()->getText() == text;
  }

  const SourceFile& f_;
  Diagnostics& diags_;
  const std::vector<antlr4::Token*>& tokens_;
  int depth_ = 0;
};

}  // namespace

std::unique_ptr<ast::File> ParseFile(const SourceFile& file, Diagnostics& diags) {
  if (!CheckText(file, diags)) return nullptr;
  SourceStream input(file.text);
  Lexer lexer(&input, file.text);
  ErrorListener listener(file, diags);
  // The tokens are counted as they are made, so that a huge input stops at the limit rather
  // than after the whole of it has become tokens.
  std::vector<std::unique_ptr<antlr4::Token>> lexed;
  for (;;) {
    std::unique_ptr<antlr4::Token> t = lexer.nextToken();
    bool eof = t->getType() == antlr4::Token::EOF;
    if (t->getChannel() == antlr4::Token::DEFAULT_CHANNEL || eof) lexed.push_back(std::move(t));
    if (eof) break;
    if (lexed.size() > kMaxTokens) {
      diags.Error(TokenRange(file, lexed.back().get()),
                  "file too large: more than " + std::to_string(kMaxTokens) + " tokens");
      return nullptr;
    }
  }
  antlr4::ListTokenSource source(std::move(lexed));
  antlr4::CommonTokenStream tokens(&source);
  tokens.fill();
  // UNKNOWN tokens are the lexer's way of passing stray characters to the parser; report them
  // here with a clearer message, once per line.
  int last_bad_line = 0;
  int bad = 0;
  int depth = 0;
  for (auto* t : tokens.getTokens()) {
    std::string s = t->getText();
    if (t->getType() == VslParser::UNKNOWN) {
      if (static_cast<int>(t->getLine()) != last_bad_line) {
        diags.Error(TokenRange(file, t), "unexpected character '" + s + "'");
        last_bad_line = static_cast<int>(t->getLine());
      }
      ++bad;
      continue;
    }
    // One character looked at, not six string comparisons a token.
    const char c = s.size() == 1 ? s[0] : '\0';
    if (c == '(' || c == '[' || c == '{') {
      if (++depth > kMaxNesting) {
        diags.Error(TokenRange(file, t), "brackets nested deeper than " + std::to_string(kMaxNesting) + " levels");
        return nullptr;
      }
    } else if (c == ')' || c == ']' || c == '}') {
      if (depth > 0) --depth;
    }
  }
  if (bad > 0) return nullptr;
  UnitMarker(tokens.getTokens()).Run();
  if (!file.text.empty() && file.text.find_first_not_of(" \t\r\n") != std::string::npos &&
      tokens.size() <= 1) {
    // Only comments: an empty file, which is valid.
  }
  // Two-stage parsing: the fast SLL prediction with a bail-out strategy first, and full LL
  // only for the inputs where SLL cannot decide (or that have syntax errors, so that the
  // messages come from the full algorithm).
  VslParser parser(&tokens);
  parser.removeErrorListeners();
  parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::SLL);
  parser.setErrorHandler(std::make_shared<antlr4::BailErrorStrategy>());
  VslParser::FileContext* tree = nullptr;
  try {
    tree = parser.file();
  } catch (const antlr4::ParseCancellationException&) {
    tree = nullptr;
  }
  if (!tree) {
    tokens.seek(0);
    parser.reset();
    parser.setErrorHandler(std::make_shared<antlr4::DefaultErrorStrategy>());
    parser.getInterpreter<antlr4::atn::ParserATNSimulator>()->setPredictionMode(antlr4::atn::PredictionMode::LL);
    parser.addErrorListener(&listener);
    tree = parser.file();
  }
  if (listener.count > 0) return nullptr;
  const std::vector<antlr4::Token*> all_tokens = tokens.getTokens();
  Builder builder(file, diags, all_tokens);
  auto result = builder.Build(tree);
  if (builder.too_deep) return nullptr;
  return result;
}

}  // namespace vsl
