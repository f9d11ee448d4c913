// The random-program generator and its C30-arithmetic oracle (diffgen.hpp).
#include "diffgen.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

#include "arith/float_ops.hpp"
#include "arith/formats.hpp"
#include "arith/status.hpp"

namespace c30::cc::diff {

// ---------------------------------------------------------------- the tree
enum class Ty : uint8_t { kInt, kFloat, kUns };
inline bool is_int(Ty t) { return t != Ty::kFloat; }

struct Expr {
  enum K : uint8_t { kConst, kLocal, kGlobal, kElem, kBin, kUn, kCmp, kLAnd, kLOr, kLNot, kCast, kCall, kCond } k = kConst;
  Ty t = Ty::kInt;
  uint32_t ival = 0;
  double fval = 0;
  int idx = 0;            // local slot, global, array or function index
  bool local_array = false;
  std::string op;
  std::vector<Expr> a;    // operands, call arguments; kElem: the index
  bool constant = false;  // every leaf a constant (c30cc would fold it)
};

struct Stmt;
struct Case {
  int value = 0;  // -1: default
  std::vector<Stmt> body;
  bool brk = true;
};

struct Stmt {
  enum K : uint8_t { kAssign, kCompound, kIf, kFor, kWhile, kDo, kSwitch, kCall, kReturn, kBreakIf } k = kAssign;
  Expr lv;            // kAssign, kCompound
  std::string op;     // kCompound: "+" ...
  Expr e;             // value, condition, switch operand, returned value, call
  std::vector<Stmt> body, els;
  std::vector<Case> cases;
  int var = 0;        // loop variable slot
  int count = 0;      // loop trip count
};

struct Array {
  std::string name;
  Ty t = Ty::kInt;
  std::vector<uint32_t> init;  // words (floats as singles)
  bool declared_bare = false;  // printed without an initialiser: C's zero
};

struct Func {
  std::string name;
  Ty ret = Ty::kInt;
  bool is_void = false;        // a procedure: writes globals, called as a statement
  int nparams = 0;
  std::vector<Ty> slots;       // params first, then locals
  std::vector<uint32_t> slot_init;  // locals' initial words (floats as singles)
  std::vector<bool> loop_var;  // reserved loop counters (never assigned by statements)
  std::vector<Array> arrays;   // local arrays
  std::vector<Stmt> body;
};

struct Tree {
  std::vector<Array> scalars;  // global scalars (one word each)
  std::vector<Array> arrays;   // global arrays
  std::vector<Func> funcs;     // helpers, then main (last)
};

namespace {

constexpr int kArrayLen = 8;

uint32_t single_of(double v) { return c30::encode_single(v).word; }

class Rng {
 public:
  // The seed goes through the mixer first: seeding with seed * gamma + c made
  // seed n + 1's stream seed n's shifted by one draw, so neighbouring seeds
  // generated nearly the same program.
  explicit Rng(uint64_t seed) : s_(mix(seed + 0x632BE59BD9B4E019ull)) {}
  uint64_t next() { return mix(s_ += 0x9E3779B97F4A7C15ull); }
  int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }
  int range(int lo, int hi) { return lo + below(hi - lo + 1); }
  bool chance(int percent) { return below(100) < percent; }

 private:
  static uint64_t mix(uint64_t z) {  // splitmix64's finaliser
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint64_t s_;
};

// ---------------------------------------------------------------- generator
class Generator {
 public:
  Generator(uint64_t seed, const GenOptions& o) : r_(seed), o_(o) {}

  Tree run() {
    for (int i = 0; i < 3; ++i) tree_.scalars.push_back({"gi" + std::to_string(i), Ty::kInt, {int_const_word()}});
    for (int i = 0; i < 3; ++i) tree_.scalars.push_back({"gf" + std::to_string(i), Ty::kFloat, {single_of(float_const_value())}});
    tree_.scalars.push_back({"gu0", Ty::kUns, {int_const_word()}});
    tree_.arrays.push_back(array("ga", Ty::kInt));
    tree_.arrays.push_back(array("gb", Ty::kFloat));
    tree_.arrays.push_back(array("gc", Ty::kInt));
    tree_.arrays.push_back(array("gd", Ty::kUns));
    // without initialisers: ints 0, floats 0.0 (not the zero-filled word, 1.0)
    for (const auto& [name, t] : {std::pair{"gz", Ty::kFloat}, std::pair{"gy", Ty::kInt}}) {
      Array a{name, t, {}, true};
      a.init.assign(kArrayLen, t == Ty::kFloat ? single_of(0.0) : 0u);
      tree_.arrays.push_back(a);
    }
    tree_.scalars.push_back({"gw", Ty::kFloat, {single_of(0.0)}, true});
    const int n = o_.functions;
    for (int i = 0; i < n; ++i) {
      Func f;
      f.name = "f" + std::to_string(i);
      f.is_void = r_.chance(35);
      f.ret = any_type();
      f.nparams = r_.range(0, 4);
      for (int p = 0; p < f.nparams; ++p) add_slot(f, any_type(), 0, false);
      body(f, i);
      tree_.funcs.push_back(std::move(f));
    }
    Func m;
    m.name = o_.main_name;
    m.ret = Ty::kInt;
    body(m, n);
    tree_.funcs.push_back(std::move(m));
    return std::move(tree_);
  }

 private:
  Array array(const std::string& name, Ty t) {
    Array a{name, t, {}};
    for (int k = 0; k < kArrayLen; ++k) a.init.push_back(is_int(t) ? int_const_word() : single_of(float_const_value()));
    return a;
  }
  int add_slot(Func& f, Ty t, uint32_t init, bool loop) {
    f.slots.push_back(t);
    f.slot_init.push_back(init);
    f.loop_var.push_back(loop);
    return static_cast<int>(f.slots.size() - 1);
  }

  Ty any_type() {
    const int k = r_.below(100);
    return k < 45 ? Ty::kInt : k < 85 ? Ty::kFloat : Ty::kUns;
  }
  uint32_t int_const_word() {
    const int k = r_.below(10);
    if (k < 6) return static_cast<uint32_t>(r_.range(-20, 20));
    if (k < 8) return static_cast<uint32_t>(r_.range(-5000, 5000));
    return static_cast<uint32_t>(r_.next());
  }
  // Dyadic values (exact in single, and in IEEE single too).
  double float_const_value() {
    const int k = r_.below(10);
    if (k < 6) return r_.range(-64, 64) / 8.0;
    if (k < 9) return r_.range(-100000, 100000) / 1024.0;
    return std::ldexp(r_.range(1, 255), r_.range(-20, 20)) * (r_.chance(50) ? 1 : -1);
  }

  void body(Func& f, int index) {
    fi_ = index;
    f_ = &f;
    // now and then many locals: register pressure, spills
    const int nlocals = r_.chance(15) ? r_.range(8, 14) : r_.range(1, 5);
    for (int i = 0; i < nlocals; ++i) {
      const Ty t = any_type();
      add_slot(f, t, is_int(t) ? int_const_word() : single_of(float_const_value()), false);
    }
    if (r_.chance(30)) f.arrays.push_back(array("la", Ty::kInt));
    if (r_.chance(30)) f.arrays.push_back(array("lb", Ty::kFloat));
    depth_ = 0;
    block(f.body, o_.max_stmts);
    Stmt ret;
    ret.k = Stmt::kReturn;
    if (!f.is_void) ret.e = expr(f.ret, o_.max_depth);
    f.body.push_back(std::move(ret));
  }

  void block(std::vector<Stmt>& out, int max) {
    const int n = r_.range(1, max);
    for (int i = 0; i < n; ++i) out.push_back(stmt());
  }

  bool writes_globals() const { return f_->is_void || fi_ == o_.functions; }

  Stmt stmt() {
    Stmt s;
    const int nest = depth_ < 2 ? 30 : 0;
    const int k = r_.below(100);
    if (k < nest / 2) {
      s.k = Stmt::kIf;
      s.e = cond();
      ++depth_;
      block(s.body, 3);
      if (r_.chance(50)) block(s.els, 3);
      --depth_;
      return s;
    }
    if (k < nest) {
      const int which = r_.below(4);
      if (which == 3) {
        s.k = Stmt::kSwitch;
        s.e = expr(Ty::kInt, 2);
        s.e = bin("&", std::move(s.e), int_const(3));
        ++depth_;
        const int ncase = r_.range(1, 4);
        for (int c = 0; c < ncase; ++c) {
          Case cs;
          cs.value = (c == ncase - 1 && r_.chance(40)) ? -1 : c;
          block(cs.body, 2);
          cs.brk = r_.chance(70);
          s.cases.push_back(std::move(cs));
        }
        --depth_;
        return s;
      }
      s.k = which == 0 ? Stmt::kFor : which == 1 ? Stmt::kWhile : Stmt::kDo;
      s.var = add_slot(*f_, Ty::kInt, 0, true);
      s.count = r_.range(1, depth_ == 0 ? 8 : 4);
      ++depth_;
      // the counter indexes arrays only inside a for or do loop (0 .. count-1 there)
      const bool indexes = s.k != Stmt::kWhile;
      if (indexes) index_vars_.push_back(s.var);
      block(s.body, 3);
      if (r_.chance(20)) {
        Stmt b;
        b.k = Stmt::kBreakIf;
        b.e = cond();
        s.body.insert(s.body.begin() + r_.below(static_cast<int>(s.body.size()) + 1), std::move(b));
      }
      if (indexes) index_vars_.pop_back();
      --depth_;
      return s;
    }
    if (k < 40 && r_.chance(30) && !f_->is_void && depth_ > 0) {
      s.k = Stmt::kReturn;
      s.e = expr(f_->ret, 2);
      return s;
    }
    if (k < 48 && writes_globals()) {
      // a call of a procedure with a lower index
      std::vector<int> procs;
      for (int i = 0; i < fi_; ++i) if (tree_.funcs[static_cast<size_t>(i)].is_void) procs.push_back(i);
      if (!procs.empty()) {
        s.k = Stmt::kCall;
        s.e = call(procs[static_cast<size_t>(r_.below(static_cast<int>(procs.size())))], 2);
        return s;
      }
    }
    s.k = r_.chance(25) ? Stmt::kCompound : Stmt::kAssign;
    s.lv = lvalue();
    if (s.k == Stmt::kCompound) {
      static const char* const kIntOps[] = {"+", "-", "*", "&", "|", "^", "<<", ">>"};
      static const char* const kFloatOps[] = {"+", "-", "*"};
      if (is_int(s.lv.t)) {
        s.op = kIntOps[r_.below(8)];
        s.e = (s.op == "<<" || s.op == ">>") ? shift_count(1) : expr(s.lv.t, o_.max_depth - 1);
      } else {
        s.op = kFloatOps[r_.below(3)];
        s.e = expr(Ty::kFloat, o_.max_depth - 1);
      }
    } else {
      s.e = expr(s.lv.t, o_.max_depth);
    }
    return s;
  }

  Expr lvalue() {
    // globals only where this function may write them
    for (int tries = 0; tries < 20; ++tries) {
      const int k = r_.below(10);
      if (k < 5) {
        std::vector<int> ok;
        for (size_t i = 0; i < f_->slots.size(); ++i) if (!f_->loop_var[i]) ok.push_back(static_cast<int>(i));
        if (ok.empty()) continue;
        return local(ok[static_cast<size_t>(r_.below(static_cast<int>(ok.size())))]);
      }
      if (k < 7 && !f_->arrays.empty()) return elem(true, r_.below(static_cast<int>(f_->arrays.size())));
      if (!writes_globals()) continue;
      if (k < 8) return global(r_.below(static_cast<int>(tree_.scalars.size())));
      return elem(false, r_.below(static_cast<int>(tree_.arrays.size())));
    }
    return local(0 < f_->slots.size() && !f_->loop_var[0] ? 0 : add_slot(*f_, Ty::kInt, 0, false));
  }

  Expr local(int slot) {
    Expr e;
    e.k = Expr::kLocal;
    e.idx = slot;
    e.t = f_->slots[static_cast<size_t>(slot)];
    return e;
  }
  Expr global(int i) {
    Expr e;
    e.k = Expr::kGlobal;
    e.idx = i;
    e.t = tree_.scalars[static_cast<size_t>(i)].t;
    return e;
  }
  Expr elem(bool is_local, int i) {
    Expr e;
    e.k = Expr::kElem;
    e.local_array = is_local;
    e.idx = i;
    e.t = (is_local ? f_->arrays : tree_.arrays)[static_cast<size_t>(i)].t;
    // index: a loop variable in range, or anything masked to 0..7
    const std::vector<int>& lv = index_vars_;
    if (!lv.empty() && r_.chance(50)) e.a.push_back(local(lv[static_cast<size_t>(r_.below(static_cast<int>(lv.size())))]));
    else if (r_.chance(30)) e.a.push_back(int_const(static_cast<uint32_t>(r_.below(kArrayLen))));
    else e.a.push_back(bin("&", expr(Ty::kInt, 1), int_const(kArrayLen - 1)));
    return e;
  }
  Expr int_const(uint32_t v) {
    Expr e;
    e.k = Expr::kConst;
    e.t = Ty::kInt;
    e.ival = v;
    e.constant = true;
    return e;
  }
  Expr float_const(double v) {
    Expr e;
    e.k = Expr::kConst;
    e.t = Ty::kFloat;
    e.fval = v;
    e.constant = true;
    return e;
  }
  Expr bin(const std::string& op, Expr x, Expr y) {
    Expr e;
    e.k = Expr::kBin;
    e.t = x.t;
    e.op = op;
    e.constant = x.constant && y.constant;
    e.a.push_back(std::move(x));
    e.a.push_back(std::move(y));
    return e;
  }
  static Expr typed(Expr e, Ty t) { e.t = t; return e; }
  // An int expression where type t is wanted: an explicit (unsigned) conversion.
  static Expr as_type(Expr e, Ty t) {
    if (e.t == t) return e;
    Expr c;
    c.k = Expr::kCast;
    c.t = t;
    c.constant = e.constant;
    c.a.push_back(std::move(e));
    return c;
  }
  Expr shift_count(int depth) {
    if (r_.chance(60)) return int_const(static_cast<uint32_t>(r_.below(32)));
    return bin("&", expr(Ty::kInt, depth), int_const(31));
  }
  // A leaf that reads a variable (so an operation on it is not folded).
  Expr variable(Ty t) {
    std::vector<int> ok;
    for (size_t i = 0; i < f_->slots.size(); ++i) if (f_->slots[i] == t) ok.push_back(static_cast<int>(i));
    if (!ok.empty() && r_.chance(60)) return local(ok[static_cast<size_t>(r_.below(static_cast<int>(ok.size())))]);
    std::vector<int> g;
    for (size_t i = 0; i < tree_.scalars.size(); ++i) if (tree_.scalars[i].t == t) g.push_back(static_cast<int>(i));
    if (r_.chance(50)) return global(g[static_cast<size_t>(r_.below(static_cast<int>(g.size())))]);
    std::vector<std::pair<bool, int>> arrs;
    for (size_t i = 0; i < tree_.arrays.size(); ++i) if (tree_.arrays[i].t == t) arrs.push_back({false, static_cast<int>(i)});
    for (size_t i = 0; i < f_->arrays.size(); ++i) if (f_->arrays[i].t == t) arrs.push_back({true, static_cast<int>(i)});
    const auto& p = arrs[static_cast<size_t>(r_.below(static_cast<int>(arrs.size())))];
    return elem(p.first, p.second);
  }
  Expr unfolded(Expr e, Ty t) {
    if (!e.constant) return e;
    return bin("+", variable(t), std::move(e));
  }

  Expr call(int fi, int depth) {
    const Func& g = tree_.funcs[static_cast<size_t>(fi)];
    Expr e;
    e.k = Expr::kCall;
    e.idx = fi;
    e.t = g.ret;
    for (int p = 0; p < g.nparams; ++p) e.a.push_back(expr(g.slots[static_cast<size_t>(p)], depth));
    return e;
  }

  Expr cond() {
    Expr c = expr(Ty::kInt, 3);
    if (c.k != Expr::kCmp && r_.chance(60)) {
      const Ty t = r_.chance(50) ? Ty::kInt : Ty::kFloat;
      c = cmp(t, 2);
    }
    return c;
  }
  Expr cmp(Ty t, int depth) {
    static const char* const kOps[] = {"<", "<=", ">", ">=", "==", "!="};
    Expr e;
    e.k = Expr::kCmp;
    e.t = Ty::kInt;
    e.op = kOps[r_.below(6)];
    Expr x = unfolded(expr(t, depth), t);
    e.a.push_back(std::move(x));
    e.a.push_back(expr(t, depth));
    return e;
  }

  Expr expr(Ty t, int depth) {
    if (depth <= 0 || r_.chance(25)) {
      if (r_.chance(30)) {
        if (t == Ty::kFloat) return float_const(float_const_value());
        Expr c = int_const(int_const_word());
        c.t = t;
        return c;
      }
      return variable(t);
    }
    const int k = r_.below(100);
    if (k < 8) {
      // a call of a pure function with a lower index
      std::vector<int> fs;
      for (int i = 0; i < fi_; ++i) {
        const Func& g = tree_.funcs[static_cast<size_t>(i)];
        if (!g.is_void && g.ret == t) fs.push_back(i);
      }
      if (!fs.empty()) return call(fs[static_cast<size_t>(r_.below(static_cast<int>(fs.size())))], depth - 1);
    }
    if (k < 14) {
      Expr e;
      e.k = Expr::kCond;
      e.t = t;
      e.a.push_back(cond());
      e.a.push_back(expr(t, depth - 1));
      e.a.push_back(expr(t, depth - 1));
      return e;
    }
    if (k < 22) {
      Expr e;
      e.k = Expr::kCast;
      e.t = t;
      // float <-> int, float <-> unsigned, int <-> unsigned
      Ty from = t == Ty::kFloat ? (r_.chance(70) ? Ty::kInt : Ty::kUns) : r_.chance(75) ? Ty::kFloat : (t == Ty::kInt ? Ty::kUns : Ty::kInt);
      e.a.push_back(unfolded(expr(from, depth - 1), from));
      return e;
    }
    if (is_int(t)) {
      if (k < 30 && t == Ty::kInt) return cmp(any_type(), depth - 1);
      if (k < 34) {
        Expr e;
        e.k = r_.chance(50) ? Expr::kLAnd : Expr::kLOr;
        e.t = Ty::kInt;  // C: && and || are int; in an unsigned context, converted
        e.a.push_back(expr(any_type(), depth - 1));
        e.a.push_back(expr(any_type(), depth - 1));
        return as_type(std::move(e), t);
      }
      if (k < 40) {
        Expr e;
        e.k = r_.chance(33) ? Expr::kLNot : Expr::kUn;
        e.t = e.k == Expr::kLNot ? Ty::kInt : t;  // C: !x is int
        e.op = r_.chance(50) ? "-" : "~";
        e.a.push_back(expr(e.k == Expr::kLNot ? any_type() : t, depth - 1));
        e.constant = e.a[0].constant;
        return as_type(std::move(e), t);
      }
      static const char* const kOps[] = {"+", "-", "*", "&", "|", "^", "<<", ">>", "/", "%", "+", "-"};
      const std::string op = kOps[r_.below(12)];
      Expr x = expr(t, depth - 1);
      if (op == "<<" || op == ">>") return bin(op, std::move(x), shift_count(depth - 1));
      if (op == "/" || op == "%") {
        // a positive divisor: a constant 1..40 or (e & 15) + 1
        Expr d = r_.chance(40) ? typed(int_const(static_cast<uint32_t>(r_.range(1, 40))), t)
                               : bin("+", bin("&", expr(t, depth - 1), typed(int_const(15), t)), typed(int_const(1), t));
        return bin(op, std::move(x), std::move(d));
      }
      return bin(op, std::move(x), expr(t, depth - 1));
    }
    if (k < 30) {
      Expr e;
      e.k = Expr::kUn;
      e.t = Ty::kFloat;
      e.op = "-";
      e.a.push_back(unfolded(expr(Ty::kFloat, depth - 1), Ty::kFloat));
      return e;
    }
    if (k < 36) {
      // division by a power of two (c30cc multiplies by the exact reciprocal)
      return bin("/", unfolded(expr(Ty::kFloat, depth - 1), Ty::kFloat), float_const(std::ldexp(1.0, r_.range(-3, 4))));
    }
    static const char* const kOps[] = {"+", "-", "*"};
    Expr x = expr(Ty::kFloat, depth - 1);
    Expr y = expr(Ty::kFloat, depth - 1);
    if (x.constant && y.constant) x = unfolded(std::move(x), Ty::kFloat);
    return bin(kOps[r_.below(3)], std::move(x), std::move(y));
  }

  Rng r_;
  GenOptions o_;
  Tree tree_;
  Func* f_ = nullptr;
  int fi_ = 0;
  int depth_ = 0;
  std::vector<int> index_vars_;
};

// ---------------------------------------------------------------- printer
class Printer {
 public:
  explicit Printer(const Tree& t) : t_(t) {}

  std::string run() {
    out_ += "/* generated by c30cc's differential tester (tests/unit/cc/diffgen.cpp) */\n";
    for (const auto& s : t_.scalars)
      out_ += type(s.t) + " " + s.name + (s.declared_bare ? "" : " = " + word_text(s.t, s.init[0])) + ";\n";
    for (const auto& a : t_.arrays) out_ += array_decl(a) + ";\n";
    for (const auto& f : t_.funcs) function(f);
    return out_;
  }

 private:
  static std::string type(Ty t) { return t == Ty::kInt ? "int" : t == Ty::kUns ? "unsigned" : "float"; }
  static std::string int_text(uint32_t w) {
    const auto v = static_cast<int32_t>(w);
    if (v == INT32_MIN) return "(-2147483647 - 1)";
    if (v < 0) return "(" + std::to_string(v) + ")";
    return std::to_string(v);
  }
  static std::string float_text(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", std::fabs(v));
    std::string s = b;
    if (s.find('.') == std::string::npos && s.find('e') == std::string::npos) s += ".0";
    return v < 0 ? "(-" + s + ")" : s;
  }
  static std::string word_text(Ty t, uint32_t w) {
    return t == Ty::kInt ? int_text(w) : t == Ty::kUns ? std::to_string(w) + "u" : float_text(c30::single_to_double(w));
  }
  static std::string array_decl(const Array& a) {
    std::string s = type(a.t) + " " + a.name + "[" + std::to_string(kArrayLen) + "]";
    if (a.declared_bare) return s;
    s += " = {";
    for (size_t i = 0; i < a.init.size(); ++i) s += (i ? ", " : "") + word_text(a.t, a.init[i]);
    return s + "}";
  }
  std::string slot_name(int i) const {
    return i < f_->nparams ? "p" + std::to_string(i) : (f_->loop_var[static_cast<size_t>(i)] ? "i" : "v") + std::to_string(i);
  }

  void function(const Func& f) {
    f_ = &f;
    out_ += "\n" + std::string(f.is_void ? "void" : type(f.ret)) + " " + f.name + "(";
    if (f.nparams == 0) out_ += "void";
    for (int p = 0; p < f.nparams; ++p) out_ += (p ? ", " : "") + type(f.slots[static_cast<size_t>(p)]) + " " + slot_name(p);
    out_ += ") {\n";
    for (size_t i = static_cast<size_t>(f.nparams); i < f.slots.size(); ++i)
      out_ += "  " + type(f.slots[i]) + " " + slot_name(static_cast<int>(i)) + " = " + word_text(f.slots[i], f.slot_init[i]) + ";\n";
    for (const auto& a : f.arrays) out_ += "  " + array_decl(a) + ";\n";
    for (const auto& s : f.body) stmt(s, 1);
    out_ += "}\n";
  }

  void stmt(const Stmt& s, int ind) {
    const std::string pad(static_cast<size_t>(ind) * 2, ' ');
    switch (s.k) {
      case Stmt::kAssign: out_ += pad + expr(s.lv) + " = " + expr(s.e) + ";\n"; return;
      case Stmt::kCompound: out_ += pad + expr(s.lv) + " " + s.op + "= " + expr(s.e) + ";\n"; return;
      case Stmt::kCall: out_ += pad + expr(s.e) + ";\n"; return;
      case Stmt::kReturn: out_ += pad + (f_->is_void ? "return;\n" : "return " + expr(s.e) + ";\n"); return;
      case Stmt::kBreakIf: out_ += pad + "if (" + expr(s.e) + ") break;\n"; return;
      case Stmt::kIf:
        out_ += pad + "if (" + expr(s.e) + ") {\n";
        for (const auto& c : s.body) stmt(c, ind + 1);
        if (!s.els.empty()) {
          out_ += pad + "} else {\n";
          for (const auto& c : s.els) stmt(c, ind + 1);
        }
        out_ += pad + "}\n";
        return;
      case Stmt::kFor: {
        const std::string v = slot_name(s.var);
        out_ += pad + "for (" + v + " = 0; " + v + " < " + std::to_string(s.count) + "; " + v + "++) {\n";
        for (const auto& c : s.body) stmt(c, ind + 1);
        out_ += pad + "}\n";
        return;
      }
      case Stmt::kWhile: {
        const std::string v = slot_name(s.var);
        out_ += pad + v + " = 0;\n" + pad + "while (" + v + " < " + std::to_string(s.count) + ") {\n";
        out_ += pad + "  " + v + " += 1;\n";
        for (const auto& c : s.body) stmt(c, ind + 1);
        out_ += pad + "}\n";
        return;
      }
      case Stmt::kDo: {
        const std::string v = slot_name(s.var);
        out_ += pad + v + " = 0;\n" + pad + "do {\n";
        for (const auto& c : s.body) stmt(c, ind + 1);
        out_ += pad + "} while (++" + v + " < " + std::to_string(s.count) + ");\n";
        return;
      }
      case Stmt::kSwitch:
        out_ += pad + "switch (" + expr(s.e) + ") {\n";
        for (const auto& c : s.cases) {
          out_ += pad + (c.value < 0 ? std::string("default:") : "case " + std::to_string(c.value) + ":") + " {\n";
          for (const auto& b : c.body) stmt(b, ind + 1);
          if (c.brk) out_ += pad + "  break;\n";
          out_ += pad + "}\n";
        }
        out_ += pad + "}\n";
        return;
    }
  }

  std::string expr(const Expr& e) {
    switch (e.k) {
      case Expr::kConst: return e.t == Ty::kFloat ? float_text(e.fval) : word_text(e.t, e.ival);
      case Expr::kLocal: return slot_name(e.idx);
      case Expr::kGlobal: return t_.scalars[static_cast<size_t>(e.idx)].name;
      case Expr::kElem:
        return (e.local_array ? f_->arrays : t_.arrays)[static_cast<size_t>(e.idx)].name + "[" + expr(e.a[0]) + "]";
      case Expr::kBin: case Expr::kCmp: return "(" + expr(e.a[0]) + " " + e.op + " " + expr(e.a[1]) + ")";
      case Expr::kLAnd: return "(" + expr(e.a[0]) + " && " + expr(e.a[1]) + ")";
      case Expr::kLOr: return "(" + expr(e.a[0]) + " || " + expr(e.a[1]) + ")";
      case Expr::kUn: return "(" + e.op + expr(e.a[0]) + ")";
      case Expr::kLNot: return "(!" + expr(e.a[0]) + ")";
      case Expr::kCast: return "((" + type(e.t) + ")" + expr(e.a[0]) + ")";
      case Expr::kCond: return "(" + expr(e.a[0]) + " ? " + expr(e.a[1]) + " : " + expr(e.a[2]) + ")";
      case Expr::kCall: {
        std::string s = t_.funcs[static_cast<size_t>(e.idx)].name + "(";
        for (size_t i = 0; i < e.a.size(); ++i) s += (i ? ", " : "") + expr(e.a[i]);
        return s + ")";
      }
    }
    return "?";
  }

  const Tree& t_;
  const Func* f_ = nullptr;
  std::string out_;
};

// ---------------------------------------------------------------- oracle
struct Val {
  uint32_t i = 0;
  Extended f = kZero;
};

Extended load_single(uint32_t w) { return c30::from_single(w); }
Extended through_memory(Extended x) { return c30::from_single(c30::to_single(x)); }

struct GiveUp {};

class Oracle {
 public:
  Oracle(const Tree& t, const Model& m) : t_(t), m_(m) {
    for (const auto& s : t.scalars) scalars_.push_back(s.init[0]);
    for (const auto& a : t.arrays) arrays_.push_back(a.init);
  }

  Expected run() {
    Expected e;
    try {
      Val v = call(static_cast<int>(t_.funcs.size() - 1), {});
      e.exit_code = static_cast<int32_t>(v.i);
    } catch (const GiveUp&) {
      e.ok = false;
      e.error = "step budget exhausted";
      return e;
    }
    for (uint32_t w : scalars_) e.words.push_back({w});
    for (const auto& a : arrays_) e.words.push_back(a);
    return e;
  }

 private:
  struct Frame {
    const Func* f;
    std::vector<Val> slots;
    std::vector<std::vector<uint32_t>> arrays;
  };
  enum class Flow { kNext, kBreak, kReturn };

  Val call(int fi, const std::vector<Val>& args) {
    const Func& f = t_.funcs[static_cast<size_t>(fi)];
    Frame fr{&f, {}, {}};
    fr.slots.resize(f.slots.size());
    for (size_t i = 0; i < f.slots.size(); ++i) {
      if (static_cast<int>(i) < f.nparams) {
        fr.slots[i] = args[i];
        if (f.slots[i] == Ty::kFloat) fr.slots[i].f = through_memory(args[i].f);  // PUSHF
      } else if (f.slots[i] == Ty::kFloat) {
        fr.slots[i].f = load_single(f.slot_init[i]);
      } else {
        fr.slots[i].i = f.slot_init[i];
      }
    }
    for (const auto& a : f.arrays) fr.arrays.push_back(a.init);
    Frame* saved = fr_;
    fr_ = &fr;
    ret_ = Val{};
    (void)block(f.body);
    Val r = ret_;
    fr_ = saved;
    return r;
  }

  Flow block(const std::vector<Stmt>& b) {
    for (const auto& s : b) {
      const Flow fl = stmt(s);
      if (fl != Flow::kNext) return fl;
    }
    return Flow::kNext;
  }

  Flow loop_body(const Stmt& s, bool& stop) {
    const Flow fl = block(s.body);
    if (fl == Flow::kReturn) return fl;
    stop = fl == Flow::kBreak;
    return Flow::kNext;
  }

  Flow stmt(const Stmt& s) {
    if (++steps_ > 2'000'000) throw GiveUp{};
    switch (s.k) {
      case Stmt::kAssign: store(s.lv, eval(s.e)); return Flow::kNext;
      case Stmt::kCompound: {
        // c30cc reads the old value first, then the operand (either order gives
        // the same result here: nothing in an expression writes a variable)
        const Val old = eval(s.lv);
        const Val r = eval(s.e);
        store(s.lv, is_int(s.lv.t) ? Val{int_op(s.op, old.i, r.i, s.lv.t == Ty::kUns), kZero} : Val{0, float_op(s.op, old.f, r.f)});
        return Flow::kNext;
      }
      case Stmt::kCall: (void)eval(s.e); return Flow::kNext;
      case Stmt::kReturn:
        if (!fr_->f->is_void) {
          ret_ = eval(s.e);
        }
        return Flow::kReturn;
      case Stmt::kBreakIf: return truth(eval(s.e), Ty::kInt) ? Flow::kBreak : Flow::kNext;
      case Stmt::kIf: return truth(eval(s.e), Ty::kInt) ? block(s.body) : block(s.els);
      case Stmt::kFor: case Stmt::kWhile: case Stmt::kDo: {
        Val& v = fr_->slots[static_cast<size_t>(s.var)];
        v.i = 0;
        const bool test_first = s.k != Stmt::kDo;
        for (;;) {
          if (test_first && static_cast<int32_t>(v.i) >= s.count) break;
          if (s.k == Stmt::kWhile) v.i += 1;
          bool stop = false;
          if (loop_body(s, stop) == Flow::kReturn) return Flow::kReturn;
          if (stop) break;
          if (s.k == Stmt::kFor) v.i += 1;
          if (s.k == Stmt::kDo && static_cast<int32_t>(++v.i) >= s.count) break;
        }
        return Flow::kNext;
      }
      case Stmt::kSwitch: {
        const int32_t x = static_cast<int32_t>(eval(s.e).i);
        size_t start = s.cases.size();
        for (size_t c = 0; c < s.cases.size(); ++c) if (s.cases[c].value == x) start = c;
        if (start == s.cases.size())
          for (size_t c = 0; c < s.cases.size(); ++c) if (s.cases[c].value < 0) start = c;
        for (size_t c = start; c < s.cases.size(); ++c) {
          const Flow fl = block(s.cases[c].body);
          if (fl == Flow::kReturn) return fl;
          if (fl == Flow::kBreak || s.cases[c].brk) break;
        }
        return Flow::kNext;
      }
    }
    return Flow::kNext;
  }

  bool truth(const Val& v, Ty t) {
    if (is_int(t)) return v.i != 0;
    return !c30::is_zero(v.f);
  }

  void store(const Expr& lv, Val v) {
    if (lv.k == Expr::kLocal) {
      Val& s = fr_->slots[static_cast<size_t>(lv.idx)];
      if (is_int(lv.t)) s.i = v.i;
      else s.f = m_.locals_in_memory ? through_memory(v.f) : v.f;
      return;
    }
    const uint32_t w = is_int(lv.t) ? v.i : c30::to_single(v.f);
    if (lv.k == Expr::kGlobal) { scalars_[static_cast<size_t>(lv.idx)] = w; return; }
    const uint32_t k = eval(lv.a[0]).i;
    auto& arr = lv.local_array ? fr_->arrays[static_cast<size_t>(lv.idx)] : arrays_[static_cast<size_t>(lv.idx)];
    arr.at(k) = w;
  }

  static uint32_t int_op(const std::string& op, uint32_t a, uint32_t b, bool uns) {
    const auto sa = static_cast<int32_t>(a), sb = static_cast<int32_t>(b);
    if (op == "+") return a + b;
    if (op == "-") return a - b;
    if (op == "*") return a * b;
    if (op == "&") return a & b;
    if (op == "|") return a | b;
    if (op == "^") return a ^ b;
    if (op == "<<") return a << (b & 31);
    if (op == ">>") return uns ? a >> (b & 31) : static_cast<uint32_t>(sa >> (b & 31));
    if (op == "/") return uns ? a / b : static_cast<uint32_t>(sa / sb);
    if (op == "%") return uns ? a % b : static_cast<uint32_t>(sa % sb);
    throw std::logic_error("int op " + op);
  }
  static Extended float_op(const std::string& op, Extended a, Extended b) {
    uint32_t st = 0;
    if (op == "+") return c30::addf(a, b, st);
    if (op == "-") return c30::subf(a, b, st);
    if (op == "*") return c30::mpyf(a, b, st);
    throw std::logic_error("float op " + op);
  }
  static Extended constant(double v) { return c30::encode_extended(v).value; }

  static uint32_t fix_trunc(Extended x) {
    // C: truncation toward zero, from the exact value (a 32-bit mantissa fits a
    // double), not from the instruction sequence c30cc emits; beyond int's
    // range (undefined in C) saturated as FIX does.
    const double v = std::trunc(c30::to_double(x));
    if (v >= 2147483647.0) return 0x7FFFFFFFu;
    if (v <= -2147483648.0) return 0x80000000u;
    return static_cast<uint32_t>(static_cast<int32_t>(v));
  }

  Val eval(const Expr& e) {
    Val v;
    switch (e.k) {
      case Expr::kConst:
        if (is_int(e.t)) v.i = e.ival; else v.f = constant(e.fval);
        return v;
      case Expr::kLocal: return fr_->slots[static_cast<size_t>(e.idx)];
      case Expr::kGlobal: {
        const uint32_t w = scalars_[static_cast<size_t>(e.idx)];
        if (is_int(e.t)) v.i = w; else v.f = load_single(w);
        return v;
      }
      case Expr::kElem: {
        const uint32_t k = eval(e.a[0]).i;
        const auto& arr = e.local_array ? fr_->arrays[static_cast<size_t>(e.idx)] : arrays_[static_cast<size_t>(e.idx)];
        const uint32_t w = arr.at(k);
        if (is_int(e.t)) v.i = w; else v.f = load_single(w);
        return v;
      }
      case Expr::kBin: {
        const Val a = eval(e.a[0]), b = eval(e.a[1]);
        if (is_int(e.t)) { v.i = int_op(e.op, a.i, b.i, e.t == Ty::kUns); return v; }
        if (e.op == "/") {  // by a power of two: times the exact reciprocal
          uint32_t st = 0;
          v.f = c30::mpyf(a.f, constant(1.0 / e.a[1].fval), st);
          return v;
        }
        v.f = float_op(e.op, a.f, b.f);
        return v;
      }
      case Expr::kUn: {
        const Val a = eval(e.a[0]);
        uint32_t st = 0;
        if (e.t == Ty::kFloat) v.f = c30::negf(a.f, st);
        else v.i = e.op == "-" ? 0u - a.i : ~a.i;
        return v;
      }
      case Expr::kLNot: v.i = !truth(eval(e.a[0]), e.a[0].t); return v;
      case Expr::kCmp: {
        const Val a = eval(e.a[0]), b = eval(e.a[1]);
        bool lt, eq;
        if (e.a[0].t == Ty::kUns) {
          lt = a.i < b.i;
          eq = a.i == b.i;
        } else if (e.a[0].t == Ty::kInt) {
          lt = static_cast<int32_t>(a.i) < static_cast<int32_t>(b.i);
          eq = a.i == b.i;
        } else {
          uint32_t st = 0;
          c30::cmpf(a.f, b.f, st);
          lt = (st & c30::st::kN) != 0;
          eq = (st & c30::st::kZ) != 0;
        }
        bool r = false;
        if (e.op == "<") r = lt;
        else if (e.op == "<=") r = lt || eq;
        else if (e.op == ">") r = !lt && !eq;
        else if (e.op == ">=") r = !lt;
        else if (e.op == "==") r = eq;
        else r = !eq;
        v.i = r;
        return v;
      }
      case Expr::kLAnd: v.i = truth(eval(e.a[0]), e.a[0].t) && truth(eval(e.a[1]), e.a[1].t); return v;
      case Expr::kLOr: v.i = truth(eval(e.a[0]), e.a[0].t) || truth(eval(e.a[1]), e.a[1].t); return v;
      case Expr::kCast: {
        const Val a = eval(e.a[0]);
        uint32_t st = 0;
        const Ty from = e.a[0].t;
        if (e.t == Ty::kFloat) {
          v.f = c30::float_(a.i, st);
          if (from == Ty::kUns) {
            // FLOAT reads the word as signed; c30cc adds 2^32 when the result is negative
            const bool neg = static_cast<int32_t>(a.i) < 0;
            v.f = c30::addf(v.f, neg ? constant(4294967296.0) : kZero, st);
          }
          // The generated casts are written ones: narrowed to what a store keeps (docs/c-subset.md).
          v.f = c30::from_single(c30::stf(v.f));
        } else if (from == Ty::kFloat) {
          v.i = fix_trunc(a.f);
        } else {
          v.i = a.i;  // int <-> unsigned: the same word
        }
        return v;
      }
      case Expr::kCond: return truth(eval(e.a[0]), Ty::kInt) ? eval(e.a[1]) : eval(e.a[2]);
      case Expr::kCall: {
        std::vector<Val> args;
        for (const auto& x : e.a) args.push_back(eval(x));
        return call(e.idx, args);
      }
    }
    return v;
  }

  const Tree& t_;
  Model m_;
  std::vector<uint32_t> scalars_;
  std::vector<std::vector<uint32_t>> arrays_;
  Frame* fr_ = nullptr;
  Val ret_;
  uint64_t steps_ = 0;
};

}  // namespace

Generated generate(uint64_t seed, const GenOptions& options) {
  auto tree = std::make_shared<Tree>(Generator(seed, options).run());
  Generated g;
  g.seed = seed;
  g.source = Printer(*tree).run();
  for (const auto& s : tree->scalars) g.watched.push_back({"_" + s.name, 1});
  for (const auto& a : tree->arrays) g.watched.push_back({"_" + a.name, kArrayLen});
  g.tree = tree;
  return g;
}

Expected evaluate(const Generated& program, const Model& model) { return Oracle(*program.tree, model).run(); }

std::string frozen_test(const Generated& g, const Expected& want) {
  std::string s = "/* A frozen differential-test program (seed " + std::to_string(g.seed) +
                  "): tests/unit/cc/diffgen.cpp generated it and its oracle computed\n"
                  "   the words main checks; they are the same at -O0 and -O1. */\n" + g.source;
  // INT_MIN written as C can: 2147483648 is no int constant (c30cc warns).
  const std::string code = want.exit_code == INT32_MIN ? "(-2147483647 - 1)" : std::to_string(want.exit_code);
  s += "\nint main(void) {\n  unsigned *p;\n  if (gen_main() != " + code + ") return 1;\n";
  int check = 1;
  for (size_t i = 0; i < g.watched.size(); ++i) {
    const std::string name = g.watched[i].first.substr(1);
    s += "  p = (unsigned *)&" + name + (g.watched[i].second > 1 ? "[0]" : "") + ";\n";
    for (int k = 0; k < g.watched[i].second; ++k) {
      char line[96];
      std::snprintf(line, sizeof line, "  if (p[%d] != 0x%08Xu) return %d;\n", k, want.words[i][static_cast<size_t>(k)], ++check);
      s += line;
    }
  }
  return s + "  return 0;\n}\n";
}

}  // namespace c30::cc::diff
