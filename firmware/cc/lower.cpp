// Lowering: checked AST -> IR (ir.hpp). At -O1 every scalar local and
// parameter whose address is never taken lives in a virtual register; at -O0
// every variable lives in its frame slot. Conditions are lowered as jumps
// (lcc style); a small peephole removes jumps to the next instruction.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <set>

#include "cc/ir.hpp"
#include "arith/formats.hpp"

namespace c30::cc {

Cond negate(Cond c) {
  switch (c) {
    case Cond::kEq: return Cond::kNe;
    case Cond::kNe: return Cond::kEq;
    case Cond::kLt: return Cond::kGe;
    case Cond::kLe: return Cond::kGt;
    case Cond::kGt: return Cond::kLe;
    case Cond::kGe: return Cond::kLt;
    case Cond::kLo: return Cond::kHs;
    case Cond::kLs: return Cond::kHi;
    case Cond::kHi: return Cond::kLs;
    case Cond::kHs: return Cond::kLo;
  }
  return c;
}
Cond swap_operands(Cond c) {
  switch (c) {
    case Cond::kLt: return Cond::kGt;
    case Cond::kLe: return Cond::kGe;
    case Cond::kGt: return Cond::kLt;
    case Cond::kGe: return Cond::kLe;
    case Cond::kLo: return Cond::kHi;
    case Cond::kLs: return Cond::kHs;
    case Cond::kHi: return Cond::kLo;
    case Cond::kHs: return Cond::kLs;
    default: return c;
  }
}
const char* cond_name(Cond c) {
  static const char* const kNames[] = {"EQ", "NE", "LT", "LE", "GT", "GE", "LO", "LS", "HI", "HS"};
  return kNames[static_cast<int>(c)];
}

namespace {

Opnd reg(int r) { Opnd o; o.kind = Opnd::kReg; o.reg = r; return o; }
Opnd imm(int64_t v) { Opnd o; o.kind = Opnd::kImm; o.imm = static_cast<int32_t>(static_cast<uint32_t>(v & 0xFFFFFFFF)); return o; }
Opnd fimm(double v) { Opnd o; o.kind = Opnd::kFImm; o.f = v; return o; }
Opnd global(const std::string& s, int64_t off = 0) { Opnd o; o.kind = Opnd::kGlobal; o.sym = s; o.imm = off; return o; }
Opnd frame(int obj, int64_t off = 0) { Opnd o; o.kind = Opnd::kFrame; o.obj = obj; o.imm = off; return o; }
Opnd ind(int r, int64_t off = 0) { Opnd o; o.kind = Opnd::kInd; o.reg = r; o.imm = off; return o; }
Opnd offset(Opnd m, int64_t k) { m.imm += k; return m; }

int log2_exact(int64_t v) {
  if (v <= 0 || (v & (v - 1))) return -1;
  int k = 0;
  while ((int64_t{1} << k) != v) ++k;
  return k;
}

Cls cls_of(const Type& t) { return is_float(t) ? Cls::kFloat : Cls::kInt; }

class Lowerer {
 public:
  Lowerer(Context& ctx, const Program& prog, const LowerOptions& opt) : ctx_(ctx), prog_(prog), opt_(opt) {}

  IrUnit run() {
    for (const auto& f : prog_.funcs) if (f->body) function(*f);
    data();
    return std::move(unit_);
  }

 private:
  // ------------------------------------------------------------ emission helpers
  Inst& add(Inst i) { f_->code.push_back(std::move(i)); return f_->code.back(); }
  int vreg(Cls c, bool ptr = false) {
    f_->vregs.push_back({c, ptr});
    return static_cast<int>(f_->vregs.size() - 1);
  }
  int new_label() { return label_count_++; }
  void label(int l) { Inst i; i.op = Op::kLabel; i.label = l; add(i); }
  void jmp(int l) { Inst i; i.op = Op::kJmp; i.label = l; add(i); }
  void mov(int d, Opnd a) {
    // retarget `t = ...; d = t` to `d = ...` when t is a temporary just defined
    if (a.kind == Opnd::kReg && !f_->code.empty()) {
      Inst& last = f_->code.back();
      if (last.d.kind == Opnd::kReg && last.d.reg == a.reg && last.op != Op::kLabel && !is_var_reg(a.reg) &&
          f_->vregs[static_cast<size_t>(a.reg)].cls == f_->vregs[static_cast<size_t>(d)].cls) {
        last.d.reg = d;
        return;
      }
    }
    Inst i; i.op = Op::kMov; i.d = reg(d); i.a = std::move(a); add(i);
  }
  bool is_var_reg(int r) const {
    for (const auto& [v, vr] : var_reg_) if (vr == r) return true;
    return false;
  }
  void store(Opnd m, Opnd a, Cls c) { Inst i; i.op = Op::kStore; i.d = std::move(m); i.a = std::move(a); i.cls = c; add(i); }
  int lea(Opnd m) {
    if (m.kind == Opnd::kInd && m.imm == 0) return m.reg;
    int d = vreg(Cls::kInt, true);
    Inst i; i.op = Op::kLea; i.d = reg(d); i.a = std::move(m); add(i);
    return d;
  }
  Opnd bin(Bin op, Opnd a, Opnd b, Cls c, bool ptr = false) {
    // constant folding
    if (a.kind == Opnd::kImm && b.kind == Opnd::kImm) {
      const int64_t x = a.imm, y = b.imm;
      const uint32_t ux = static_cast<uint32_t>(x), uy = static_cast<uint32_t>(y);
      switch (op) {
        case Bin::kAdd: return imm(x + y);
        case Bin::kSub: return imm(x - y);
        case Bin::kMul: case Bin::kMul24: return imm(static_cast<int64_t>(ux * uy));
        case Bin::kAnd: return imm(x & y);
        case Bin::kOr: return imm(x | y);
        case Bin::kXor: return imm(x ^ y);
        // as LSH/ASH shift at run time, counts outside 0..31 included (c30_shift)
        case Bin::kShl: return imm(static_cast<int64_t>(c30_shift(ux, static_cast<int32_t>(uy), false)));
        case Bin::kSar: return imm(static_cast<int64_t>(c30_shift(ux, -int64_t{static_cast<int32_t>(uy)}, true)));
        case Bin::kShr: return imm(static_cast<int64_t>(c30_shift(ux, -int64_t{static_cast<int32_t>(uy)}, false)));
        // INT_MIN / -1 overflows (undefined in C, a trap on the host): folded to
        // what the runtime's __divi/__modi give, INT_MIN and 0.
        case Bin::kDiv:
          if (y) return imm(static_cast<int32_t>(x) == INT32_MIN && static_cast<int32_t>(y) == -1
                                ? int64_t{INT32_MIN}
                                : static_cast<int32_t>(x) / static_cast<int32_t>(y));
          break;
        case Bin::kMod:
          if (y) return imm(static_cast<int32_t>(y) == -1 ? 0 : static_cast<int32_t>(x) % static_cast<int32_t>(y));
          break;
        case Bin::kDivU: if (uy) return imm(ux / uy); break;
        case Bin::kModU: if (uy) return imm(ux % uy); break;
        default: break;
      }
    }
    if (b.kind == Opnd::kImm) {
      if ((op == Bin::kAdd || op == Bin::kSub || op == Bin::kOr || op == Bin::kXor || op == Bin::kShl || op == Bin::kSar || op == Bin::kShr) && b.imm == 0) return a;
      if ((op == Bin::kMul || op == Bin::kMul24) && b.imm == 1) return a;
      const int k = log2_exact(b.imm);
      if ((op == Bin::kMul || op == Bin::kMul24) && k > 0) { op = Bin::kShl; b = imm(k); }
      else if (op == Bin::kDivU && k > 0) { op = Bin::kShr; b = imm(k); }
      else if (op == Bin::kModU && k > 0) { op = Bin::kAnd; b = imm(b.imm - 1); }
    }
    if (op == Bin::kMul && opt_.fast_mpyi) op = Bin::kMul24;
    // commutative: constant second
    if (a.kind != Opnd::kReg && (op == Bin::kAdd || op == Bin::kMul || op == Bin::kMul24 || op == Bin::kAnd || op == Bin::kOr ||
                                 op == Bin::kXor || op == Bin::kAddF || op == Bin::kMulF))
      std::swap(a, b);
    if (is_helper(op)) f_->has_call = true;
    int d = vreg(c, ptr);
    Inst i; i.op = Op::kBin; i.sub = static_cast<uint8_t>(op); i.d = reg(d); i.a = in_reg(a, c); i.b = b;
    if (i.b.kind != Opnd::kReg && i.b.kind != Opnd::kImm && i.b.kind != Opnd::kFImm) i.b = in_reg(i.b, c);
    add(i);
    return reg(d);
  }
  Opnd un(Un op, Opnd a, Cls c) {
    if (a.kind == Opnd::kImm && op == Un::kNeg) return imm(-a.imm);
    if (a.kind == Opnd::kImm && op == Un::kNot) return imm(~a.imm);
    if (a.kind == Opnd::kFImm && op == Un::kNegF) return fimm(-a.f);
    int d = vreg(c);
    Inst i; i.op = Op::kUn; i.sub = static_cast<uint8_t>(op); i.d = reg(d); i.a = in_reg(a, c); add(i);
    return reg(d);
  }
  // a value in a register (loads constants)
  Opnd in_reg(Opnd a, Cls c) {
    if (a.kind == Opnd::kReg) return a;
    int d = vreg(c);
    mov(d, a);
    return reg(d);
  }
  void branch(Cond cc, Opnd a, Opnd b, bool fcmp, int l) {
    if (a.kind != Opnd::kReg && b.kind == Opnd::kReg) { std::swap(a, b); cc = swap_operands(cc); }
    Inst i; i.op = Op::kBr; i.sub = static_cast<uint8_t>(cc); i.a = in_reg(a, fcmp ? Cls::kFloat : Cls::kInt); i.b = b; i.fcmp = fcmp; i.label = l;
    add(i);
  }

  // ------------------------------------------------------------ variables
  bool promoted(const Var& v) const { return !v.is_global && var_reg_.count(&v); }

  Opnd var_addr(const Var& v) {
    if (v.is_global) return global(v.asm_name);
    auto it = var_obj_.find(&v);
    if (it == var_obj_.end()) { ctx_.error(v.loc, "internal: variable '" + v.name + "' has no storage"); return frame(0); }
    return frame(it->second);
  }

  // ------------------------------------------------------------ functions
  void function(const Function& fn) {
    unit_.funcs.emplace_back();
    f_ = &unit_.funcs.back();
    f_->name = "_" + fn.name;
    f_->is_global = !fn.is_static;
    f_->is_interrupt = fn.is_interrupt;
    f_->vector = fn.vector;
    f_->loc = fn.loc;
    fn_ = &fn;
    var_reg_.clear();
    var_obj_.clear();
    ret_label_ = new_label();
    last_line_ = 0;
    // parameters: pushed last first, so parameter i is at AR3 - (2 + i)
    for (size_t i = 0; i < fn.params.size(); ++i) {
      const Var& p = *fn.params[i];
      FrameObj o;
      o.fixed = true;
      o.offset = -(2 + static_cast<int>(i));
      f_->frame.push_back(o);
      const int obj = static_cast<int>(f_->frame.size() - 1);
      if (opt_.opt_level >= 1 && !p.address_taken && is_scalar(*p.type)) {
        const int r = vreg(cls_of(*p.type), is_pointer(*p.type));
        var_reg_[&p] = r;
        mov(r, frame(obj));
      } else {
        var_obj_[&p] = obj;
      }
    }
    for (const auto& lv : fn.locals) {
      const Var& v = *lv;
      if (opt_.opt_level >= 1 && !v.address_taken && is_scalar(*v.type) && !v.type->is_volatile) {
        var_reg_[&v] = vreg(cls_of(*v.type), is_pointer(*v.type));
      } else {
        FrameObj o;
        o.size = std::max(1, size_words(*v.type));
        f_->frame.push_back(o);
        var_obj_[&v] = static_cast<int>(f_->frame.size() - 1);
      }
    }
    stmt(fn.body);
    label(ret_label_);
    Inst r; r.op = Op::kRet; add(r);
    peephole();
  }

  // Jumps to the next instruction go; `Br c L1; Jmp L2; L1:` becomes `Br !c L2; L1:`.
  void peephole() {
    auto& c = f_->code;
    std::vector<Inst> out;
    for (size_t i = 0; i < c.size(); ++i) {
      if (c[i].op == Op::kJmp) {
        size_t j = i + 1;
        while (j < c.size() && (c[j].op == Op::kLabel || c[j].op == Op::kLine) && c[j].label != c[i].label) ++j;
        if (j < c.size() && c[j].op == Op::kLabel && c[j].label == c[i].label) continue;
      }
      if (c[i].op == Op::kBr && i + 2 < c.size() && c[i + 1].op == Op::kJmp && c[i + 2].op == Op::kLabel &&
          c[i + 2].label == c[i].label) {
        Inst b = c[i];
        b.sub = static_cast<uint8_t>(negate(static_cast<Cond>(b.sub)));
        b.label = c[i + 1].label;
        out.push_back(b);
        ++i;
        continue;
      }
      // unreachable code after a jump up to the next label
      if (!out.empty() && (out.back().op == Op::kJmp) && c[i].op != Op::kLabel && c[i].op != Op::kLine) continue;
      out.push_back(c[i]);
    }
    c = std::move(out);
  }

  // A statement's source line as a kLine marker, always: whether it is printed
  // (a comment, a .line) is the emitter's choice, so the passes see the same
  // code with comments, without them and with -g (they changed -O2's choices).
  void line(Loc at) {
    if (at.line == 0 || at.line == last_line_) return;
    last_line_ = at.line;
    const std::string* t = ctx_.line_text(at.file, at.line);
    Inst i;
    i.op = Op::kLine;
    std::string file = at.file >= 0 && static_cast<size_t>(at.file) < ctx_.files.size() ? ctx_.files[static_cast<size_t>(at.file)] : "";
    const size_t slash = file.find_last_of('/');
    if (slash != std::string::npos) file = file.substr(slash + 1);
    i.text = file + ":" + std::to_string(at.line) + ": " + (t ? *t : std::string());
    add(i);
  }

  // ------------------------------------------------------------ statements
  void stmt(const NodeP& s) {
    if (!s) return;
    if (s->kind != NK::kBlock) line(s->loc);
    switch (s->kind) {
      case NK::kBlock: for (auto& c : s->list) stmt(c); return;
      case NK::kExprStmt: expr(s->lhs); return;
      case NK::kEmpty: return;
      case NK::kAsm: { Inst i; i.op = Op::kAsm; i.text = s->str; add(i); return; }
      case NK::kDecl: local_init(*s->var); return;
      case NK::kIf: {
        const int t = new_label(), e = new_label(), end = new_label();
        cond(s->cond, t, e);
        label(t);
        stmt(s->then);
        jmp(end);
        label(e);
        stmt(s->els);
        label(end);
        return;
      }
      case NK::kWhile: {
        const int top = new_label(), body = new_label(), end = new_label();
        label(top);
        cond(s->cond, body, end);
        label(body);
        loop_push(end, top);
        stmt(s->body);
        loop_pop();
        jmp(top);
        label(end);
        return;
      }
      case NK::kDoWhile: {
        const int top = new_label(), next = new_label(), end = new_label();
        label(top);
        loop_push(end, next);
        stmt(s->body);
        loop_pop();
        label(next);
        cond(s->cond, top, end);
        label(end);
        return;
      }
      case NK::kFor: {
        if (opt_.opt_level >= 2 && repeat_block_loop(s)) return;
        const int top = new_label(), body = new_label(), next = new_label(), end = new_label();
        stmt(s->init);
        // a counted loop the RPTB path refused: its counter for DBU (decrement_branches),
        // counting in ARn's 24 bits; a counter it does not use is dead code
        const Var* cv = nullptr;
        int64_t c0 = 0, c1 = 0;
        if (opt_.opt_level >= 2 && counted_for(s, cv, c0, c1) && c1 - c0 <= 0x800000) {
          CountedLoop cl;
          cl.body = body;
          cl.index = var_reg_[cv];
          cl.bound = imm(c1).imm;
          cl.counter = vreg(Cls::kInt);
          f_->vregs[static_cast<size_t>(cl.counter)].counter = true;
          mov(cl.counter, imm(c1 - c0 - 1));
          f_->counted.push_back(cl);
        }
        // rotated loop: test once before, then at the bottom
        if (s->cond) cond(s->cond, body, end);
        label(body);
        loop_push(end, next);
        stmt(s->body);
        loop_pop();
        label(next);
        if (s->inc) expr(s->inc);
        label(top);
        if (s->cond) cond(s->cond, body, end);
        else jmp(body);
        label(end);
        return;
      }
      case NK::kBreak: jmp(breaks_.back()); return;
      case NK::kContinue: jmp(continues_.back()); return;
      case NK::kReturn: {
        Inst r;
        r.op = Op::kRet;
        if (s->lhs) {
          r.a = value(s->lhs);
          r.cls = cls_of(*s->lhs->type);
        }
        // the epilogue is at ret_label_: a kRet with a value moves it to R0 then jumps
        add(r);
        jmp(ret_label_);
        return;
      }
      case NK::kSwitch: {
        Opnd v = in_reg(value(s->cond), Cls::kInt);
        const int end = new_label();
        int deflt = end;
        for (auto& c : s->cases) {
          c->label = new_label();
          if (c->kind == NK::kDefault) deflt = c->label;
          else branch(Cond::kEq, v, imm(c->ival), false, c->label);
        }
        jmp(deflt);
        breaks_.push_back(end);
        stmt(s->body);
        breaks_.pop_back();
        label(end);
        return;
      }
      case NK::kCase: case NK::kDefault:
        label(s->label);
        stmt(s->body);
        return;
      default: return;
    }
  }
  // -O2: `for (i = c0; i < c1; i++) body` with c1 > c0 constants, i an integer
  // in a register that the body does not assign, and a body that calls nothing
  // and jumps nowhere outside itself, becomes RPTB (docs/c-subset.md): RC =
  // c1 - c0 - 1, the block is the body and the increment, no compare and no
  // branch per iteration. Returns false (having emitted nothing) otherwise.
  bool repeat_block_loop(const NodeP& s) {
    const Var* v = nullptr;
    int64_t c0 = 0, c1 = 0;
    if (!counted_for(s, v, c0, c1)) return false;
    const int64_t n = c1 - c0;
    // lower the body first; keep the result only if the block is self-contained
    const size_t mark = f_->code.size();
    const int saved_labels = label_count_;
    const uint32_t saved_line = last_line_;
    const size_t saved_counted = f_->counted.size();
    stmt(s->init);
    const size_t rpt_at = f_->code.size();
    const int body = new_label(), next = new_label(), end = new_label();
    label(body);
    loop_push(end, next);
    stmt(s->body);
    loop_pop();
    label(next);
    expr(s->inc);
    bool ok = f_->code.size() > rpt_at + 3;  // something besides the labels
    std::set<int> inside;
    for (size_t k = rpt_at; k < f_->code.size(); ++k) if (f_->code[k].op == Op::kLabel) inside.insert(f_->code[k].label);
    for (size_t k = rpt_at; ok && k < f_->code.size(); ++k) {
      const Inst& i = f_->code[k];
      if (i.op == Op::kCall || i.op == Op::kRet || i.op == Op::kAsm || i.op == Op::kRptb) ok = false;
      if (i.op == Op::kBin && is_helper(static_cast<Bin>(i.sub))) ok = false;
      if ((i.op == Op::kBr || i.op == Op::kJmp) && !inside.count(i.label)) ok = false;
    }
    if (!ok) {
      f_->code.resize(mark);
      f_->counted.resize(saved_counted);  // (the inner loops' entries name discarded code)
      label_count_ = saved_labels;
      last_line_ = saved_line;
      return false;
    }
    Inst r;
    r.op = Op::kRptb;
    r.a = imm(n);
    r.label = end;
    f_->code.insert(f_->code.begin() + static_cast<std::ptrdiff_t>(rpt_at), r);
    Inst e;
    e.op = Op::kRptbEnd;
    e.label = body;
    e.nargs = end;
    add(e);
    return true;
  }
  // `for (i = c0; i < c1; i++)` with c1 > c0 constants, i an integer in a register
  // that the body does not assign: the body runs c1 - c0 times.
  bool counted_for(const NodeP& s, const Var*& v, int64_t& c0, int64_t& c1) {
    if (fn_->is_interrupt || !s->cond || !s->inc || !s->init) return false;
    // the loop variable and its start value
    v = nullptr;
    c0 = 0;
    if (s->init->kind == NK::kExprStmt && s->init->lhs->kind == NK::kAssign && s->init->lhs->lhs->kind == NK::kVar &&
        s->init->lhs->rhs->kind == NK::kNum) {
      v = s->init->lhs->lhs->var.get();
      c0 = s->init->lhs->rhs->ival;
    } else if (s->init->kind == NK::kBlock && s->init->list.size() == 1 && s->init->list[0]->kind == NK::kDecl) {
      v = s->init->list[0]->var.get();
      if (!v->has_init || v->init.is_list || !v->init.expr || v->init.expr->kind != NK::kNum) return false;
      c0 = v->init.expr->ival;
    }
    if (!v || !promoted(*v) || !is_integer(*v->type)) return false;
    const NodeP& c = s->cond;
    if (c->kind != NK::kBinary || c->op != "<" || c->lhs->kind != NK::kVar || c->lhs->var.get() != v || c->rhs->kind != NK::kNum)
      return false;
    c1 = c->rhs->ival;
    const NodeP& inc = s->inc;
    const bool step1 = ((inc->kind == NK::kPostInc || inc->kind == NK::kPreInc) && inc->lhs->kind == NK::kVar && inc->lhs->var.get() == v) ||
                       (inc->kind == NK::kCompound && inc->op == "+" && inc->lhs->kind == NK::kVar && inc->lhs->var.get() == v &&
                        inc->rhs->kind == NK::kNum && inc->rhs->ival == 1);
    const int64_t n = c1 - c0;
    if (!step1 || n <= 0 || n > 0x7FFFFFFF || (v->type->is_unsigned && (c0 < 0 || c1 < 0))) return false;
    return !assigns(s->body, v);
  }
  // Does statement/expression `n` assign (or increment) the variable v?
  static bool assigns(const NodeP& n, const Var* v) {
    if (!n) return false;
    switch (n->kind) {
      case NK::kAssign: case NK::kCompound: case NK::kPreInc: case NK::kPreDec: case NK::kPostInc: case NK::kPostDec:
        if (n->lhs && n->lhs->kind == NK::kVar && n->lhs->var.get() == v) return true;
        break;
      case NK::kDecl:
        if (n->var.get() == v) return true;
        if (n->var && n->var->has_init && init_assigns(n->var->init, v)) return true;
        break;
      default: break;
    }
    for (const NodeP* k : {&n->lhs, &n->rhs, &n->cond, &n->then, &n->els, &n->init, &n->inc, &n->body})
      if (assigns(*k, v)) return true;
    for (const auto& k : n->list) if (assigns(k, v)) return true;
    return false;
  }
  static bool init_assigns(const Init& in, const Var* v) {
    if (in.expr && assigns(in.expr, v)) return true;
    for (const auto& k : in.list) if (init_assigns(k, v)) return true;
    return false;
  }

  void loop_push(int brk, int cont) { breaks_.push_back(brk); continues_.push_back(cont); }
  void loop_pop() { breaks_.pop_back(); continues_.pop_back(); }

  void local_init(const Var& v) {
    if (!v.has_init) return;
    if (promoted(v)) {
      Opnd x = value(v.init.expr);
      mov(var_reg_[&v], x);
      return;
    }
    init_mem(v.init, v.type, var_addr(v));
  }

  void init_mem(const Init& in, const TypeP& t, Opnd m) {
    if (t->kind == TK::kArray) {
      const int es = size_words(*t->base);
      if (!in.is_list && in.expr && in.expr->kind == NK::kStr) {
        const std::string& s = in.expr->str;
        for (int i = 0; i < t->len; ++i) {
          const int64_t ch = i < static_cast<int>(s.size()) ? static_cast<unsigned char>(s[static_cast<size_t>(i)]) : 0;
          store(offset(m, i), in_reg(imm(ch), Cls::kInt), Cls::kInt);
        }
        return;
      }
      for (int i = 0; i < t->len; ++i) {
        if (i < static_cast<int>(in.list.size())) init_mem(in.list[static_cast<size_t>(i)], t->base, offset(m, i * es));
        else zero_mem(offset(m, i * es), t->base);
      }
      return;
    }
    if (t->kind == TK::kStruct) {
      if (!in.is_list) { copy_words(m, addr(in.expr), t->sdef->size); return; }
      for (size_t i = 0; i < t->sdef->members.size(); ++i) {
        const Member& mb = t->sdef->members[i];
        if (i < in.list.size()) init_mem(in.list[i], mb.type, offset(m, mb.offset));
        else zero_mem(offset(m, mb.offset), mb.type);
      }
      return;
    }
    Opnd x = value(in.expr);
    store(m, in_reg(x, cls_of(*t)), cls_of(*t));
  }
  // Zero of type t: integer words 0, float words 0.0 (the C30's zero is 0x80000000,
  // word 0 is 1.0), so a zero-filled object is never what C calls zero for floats.
  void zero_mem(Opnd m, const TypeP& t) {
    std::vector<bool> fl;
    float_words(*t, fl);
    Opnd zi, zf;
    for (size_t i = 0; i < fl.size(); ++i) {
      Opnd& z = fl[i] ? zf : zi;
      if (z.kind == Opnd::kNone) z = in_reg(fl[i] ? fimm(0.0) : imm(0), fl[i] ? Cls::kFloat : Cls::kInt);
      store(offset(m, static_cast<int64_t>(i)), z, fl[i] ? Cls::kFloat : Cls::kInt);
    }
  }
  void copy_words(Opnd dst, Opnd src, int n) {
    for (int i = 0; i < n; ++i) {
      int t = vreg(Cls::kInt);
      mov(t, offset(src, i));
      store(offset(dst, i), reg(t), Cls::kInt);
    }
  }

  // ------------------------------------------------------------ conditions
  // Jumps to `t` when the scalar `e` is nonzero, to `f` otherwise.
  void cond(const NodeP& e, int t, int f) {
    switch (e->kind) {
      case NK::kLogAnd: {
        const int mid = new_label();
        cond(e->lhs, mid, f);
        label(mid);
        cond(e->rhs, t, f);
        return;
      }
      case NK::kLogOr: {
        const int mid = new_label();
        cond(e->lhs, t, mid);
        label(mid);
        cond(e->rhs, t, f);
        return;
      }
      case NK::kNot: cond(e->lhs, f, t); return;
      case NK::kNum: jmp(e->ival ? t : f); return;
      case NK::kBinary: {
        Cond cc;
        bool fcmp = false;
        if (comparison(*e, cc, fcmp)) {
          Opnd a = value(e->lhs), b = value(e->rhs);
          branch(cc, a, b, fcmp, t);
          jmp(f);
          return;
        }
        break;
      }
      default: break;
    }
    Opnd v = value(e);
    const bool fl = is_float(*e->type);
    branch(Cond::kNe, v, fl ? fimm(0.0) : imm(0), fl, t);
    jmp(f);
  }

  bool comparison(const Node& e, Cond& cc, bool& fcmp) {
    const std::string& o = e.op;
    if (o != "==" && o != "!=" && o != "<" && o != "<=" && o != ">" && o != ">=") return false;
    TypeP lt = e.lhs->type;
    if (lt->kind == TK::kArray) lt = pointer_to(lt->base);
    fcmp = is_float(*lt);
    const bool uns = is_pointer(*lt) || (is_integer(*lt) && lt->is_unsigned);
    if (o == "==") cc = Cond::kEq;
    else if (o == "!=") cc = Cond::kNe;
    else if (o == "<") cc = uns ? Cond::kLo : Cond::kLt;
    else if (o == "<=") cc = uns ? Cond::kLs : Cond::kLe;
    else if (o == ">") cc = uns ? Cond::kHi : Cond::kGt;
    else cc = uns ? Cond::kHs : Cond::kGe;
    return true;
  }

  // ------------------------------------------------------------ expressions
  // A value computed for its effects only: x++ is lowered as ++x.
  void expr(const NodeP& e) {
    if (e->kind == NK::kPostInc || e->kind == NK::kPostDec) {
      Node pre = *e;
      pre.kind = e->kind == NK::kPostInc ? NK::kPreInc : NK::kPreDec;
      (void)value(std::make_shared<Node>(pre));
      return;
    }
    (void)value(e);
  }

  // Address of an lvalue (or of a struct/array-valued expression) as a memory operand.
  Opnd addr(const NodeP& e) {
    switch (e->kind) {
      case NK::kVar: return var_addr(*e->var);
      case NK::kStr: return global(e->sym);
      case NK::kFuncRef: return global("_" + e->fn->name);
      case NK::kDeref: return ind(ptr_reg(value(e->lhs)));
      case NK::kArrow: return ind(ptr_reg(value(e->lhs)), e->member->offset);
      case NK::kMember: return offset(addr(e->lhs), e->member->offset);
      case NK::kIndex: {
        const int es = size_words(*e->type);
        Opnd i = value(e->rhs);
        if (e->lhs->type->kind == TK::kArray && i.kind == Opnd::kImm) return offset(addr(e->lhs), i.imm * es);
        Opnd p = value(e->lhs);  // decays
        if (i.kind == Opnd::kImm) return ind(ptr_reg(p), i.imm * es);
        Opnd scaled = bin(Bin::kMul24, i, imm(es), Cls::kInt);
        return ind(ptr_reg(bin(Bin::kAdd, p, scaled, Cls::kInt, true)));
      }
      case NK::kComma: expr(e->lhs); return addr(e->rhs);
      case NK::kCall: {
        ctx_.unsupported(e->loc, "a struct-valued call");
        return global("0");
      }
      default:
        ctx_.error(e->loc, "internal: not addressable");
        return global("0");
    }
  }
  int ptr_reg(Opnd p) {
    // a base address belongs in an AR (regalloc.cpp), also a constant one:
    // `*(volatile unsigned *)0x804005 = x` is LDI @LC,AR1; STI x,*AR1
    const int r = p.kind == Opnd::kReg ? p.reg : in_reg(p, Cls::kInt).reg;
    f_->vregs[static_cast<size_t>(r)].ptr = true;
    return r;
  }

  Opnd load(Opnd m, const Type& t) {
    if (t.kind == TK::kArray || t.kind == TK::kStruct || t.kind == TK::kFunc) return reg(lea(m));
    int d = vreg(cls_of(t), is_pointer(t));
    mov(d, m);
    if (t.is_volatile) f_->code.back().vol = true;
    return reg(d);
  }

  Opnd convert(Opnd v, const Type& from_in, const Type& to) {
    TypeP from = from_in.kind == TK::kArray ? pointer_to(from_in.base) : std::make_shared<Type>(from_in);
    if (to.kind == TK::kVoid) return v;
    if (is_float(to) && !is_float(*from)) {
      if (v.kind == Opnd::kImm) return fimm(from->is_unsigned ? static_cast<double>(static_cast<uint32_t>(v.imm)) : static_cast<double>(v.imm));
      int d = vreg(Cls::kFloat);
      Inst i; i.op = from->is_unsigned ? Op::kUtoF : Op::kItoF; i.d = reg(d); i.a = in_reg(v, Cls::kInt); add(i);
      return reg(d);
    }
    if (!is_float(to) && is_float(*from)) {
      if (v.kind == Opnd::kFImm) {
        // As the run-time sequence converts (docs/c-subset.md): toward zero,
        // saturated to INT_MIN..INT_MAX by FIX; (unsigned)f is (unsigned)(int)f.
        const double t = std::trunc(v.f);
        return imm(!(t < 2147483647.0) ? (std::isnan(t) ? 0 : INT32_MAX) : t <= -2147483648.0 ? INT32_MIN : static_cast<int64_t>(t));
      }
      int d = vreg(Cls::kInt, is_pointer(to));
      Inst i; i.op = Op::kFtoI; i.d = reg(d); i.a = in_reg(v, Cls::kFloat); add(i);
      return reg(d);
    }
    if (is_float(to) && v.kind == Opnd::kFImm) return fimm(static_cast<double>(static_cast<float>(v.f)));
    return v;
  }

  // An rvalue: a register or a constant.
  Opnd value(const NodeP& e) {
    switch (e->kind) {
      case NK::kNum: return imm(e->ival);
      case NK::kFNum: return fimm(e->fval);
      case NK::kError: return imm(0);
      case NK::kVar: {
        const Var& v = *e->var;
        if (promoted(v)) return reg(var_reg_[&v]);
        return load(var_addr(v), *e->type);
      }
      case NK::kStr: case NK::kFuncRef: return reg(lea(addr(e)));
      case NK::kAddr: {
        if (e->lhs->kind == NK::kFuncRef) return reg(lea(addr(e->lhs)));
        return reg(lea(addr(e->lhs)));
      }
      case NK::kDeref: case NK::kIndex: case NK::kMember: case NK::kArrow: return load(addr(e), *e->type);
      case NK::kCast: {
        // C11 6.3.1.8p2: a cast removes extra precision. A float in a register
        // has a 32-bit mantissa; a written (float) gives it the 24 bits a store
        // keeps. (The checker's own conversions, double to float among them, keep
        // the register's bits: docs/c-subset.md, "Float precision".)
        // An integer converted to float at run time (FLOAT) has all 32 bits
        // too: the written cast narrows it the same way. (A constant is
        // converted at compile time, to the nearest single.)
        const Opnd v = value(e->lhs);
        if (e->written_cast && is_float(*e->type) && is_float(*e->lhs->type) && v.kind == Opnd::kReg)
          return un(Un::kNarrowF, v, Cls::kFloat);
        const Opnd converted = convert(v, *e->lhs->type, *e->type);
        if (e->written_cast && is_float(*e->type) && !is_float(*e->lhs->type) && converted.kind == Opnd::kReg)
          return un(Un::kNarrowF, converted, Cls::kFloat);
        return converted;
      }
      case NK::kComma: expr(e->lhs); return value(e->rhs);
      case NK::kAssign: return assign(e);
      case NK::kCompound: return compound(e);
      case NK::kPreInc: case NK::kPreDec: case NK::kPostInc: case NK::kPostDec: return incdec(e);
      case NK::kNeg: {
        Opnd a = value(e->lhs);
        return is_float(*e->type) ? un(Un::kNegF, a, Cls::kFloat) : un(Un::kNeg, a, Cls::kInt);
      }
      case NK::kPlus: return value(e->lhs);
      case NK::kBitNot: return un(Un::kNot, value(e->lhs), Cls::kInt);
      case NK::kNot: case NK::kLogAnd: case NK::kLogOr: return bool_value(e);
      case NK::kCond: {
        const int t = new_label(), f = new_label(), end = new_label();
        const bool is_void = e->type->kind == TK::kVoid;
        const Cls c = is_void ? Cls::kInt : cls_of(*e->type);
        const int d = vreg(c, is_pointer(*e->type));
        cond(e->cond, t, f);
        label(t);
        Opnd a = value(e->then);
        if (!is_void) mov(d, a);
        jmp(end);
        label(f);
        Opnd b = value(e->els);
        if (!is_void) mov(d, b);
        label(end);
        return reg(d);
      }
      case NK::kCall: return call(e);
      case NK::kBinary: return binary(e);
      default:
        ctx_.error(e->loc, "internal: cannot lower expression");
        return imm(0);
    }
  }

  Opnd bool_value(const NodeP& e) {
    const int t = new_label(), f = new_label(), end = new_label();
    const int d = vreg(Cls::kInt);
    cond(e, t, f);
    label(t);
    mov(d, imm(1));
    jmp(end);
    label(f);
    mov(d, imm(0));
    label(end);
    return reg(d);
  }

  Opnd assign(const NodeP& e) {
    const Type& t = *e->lhs->type;
    if (t.kind == TK::kStruct) {
      Opnd src = addr(e->rhs);
      Opnd dst = addr(e->lhs);
      copy_words(dst, src, t.sdef ? t.sdef->size : 0);
      return imm(0);
    }
    Opnd v = value(e->rhs);
    if (e->lhs->kind == NK::kVar && promoted(*e->lhs->var)) {
      const int r = var_reg_[e->lhs->var.get()];
      mov(r, v);
      return reg(r);
    }
    Opnd m = addr(e->lhs);
    v = in_reg(v, cls_of(t));
    store(m, v, cls_of(t));
    return v;
  }

  // The arithmetic of `a op b` for operands already converted to `t`.
  Opnd arith(const std::string& o, Opnd a, Opnd b, const Type& t, const NodeP& lhs_for_ptr) {
    if (is_pointer(t) && (o == "+" || o == "-")) {
      const int es = size_words(*t.base);
      Opnd scaled = bin(Bin::kMul24, b, imm(es), Cls::kInt);
      return bin(o == "+" ? Bin::kAdd : Bin::kSub, a, scaled, Cls::kInt, true);
    }
    (void)lhs_for_ptr;
    if (is_float(t)) {
      const Bin op = o == "+" ? Bin::kAddF : o == "-" ? Bin::kSubF : o == "*" ? Bin::kMulF : Bin::kDivF;
      if (op == Bin::kDivF && b.kind == Opnd::kFImm && b.f != 0.0) {
        // exact reciprocal of a power of two: multiply
        int ex = 0;
        const double m = std::frexp(b.f, &ex);
        if (std::fabs(m) == 0.5) return bin(Bin::kMulF, a, fimm(1.0 / b.f), Cls::kFloat);
      }
      if (a.kind == Opnd::kFImm && b.kind == Opnd::kFImm && op != Bin::kDivF) {
        // fold in host float (the C30 result can differ in the last bit; see docs)
        const float x = static_cast<float>(a.f), y = static_cast<float>(b.f);
        return fimm(op == Bin::kAddF ? x + y : op == Bin::kSubF ? x - y : x * y);
      }
      return bin(op, a, b, Cls::kFloat);
    }
    const bool u = t.is_unsigned;
    Bin op;
    if (o == "+") op = Bin::kAdd;
    else if (o == "-") op = Bin::kSub;
    else if (o == "*") op = Bin::kMul;
    else if (o == "/") op = u ? Bin::kDivU : Bin::kDiv;
    else if (o == "%") op = u ? Bin::kModU : Bin::kMod;
    else if (o == "&") op = Bin::kAnd;
    else if (o == "|") op = Bin::kOr;
    else if (o == "^") op = Bin::kXor;
    else if (o == "<<") op = Bin::kShl;
    else op = u ? Bin::kShr : Bin::kSar;
    // (A constant count is not masked to 0..31: it shifts as a variable one
    // does, c30_shift; the checker warns about counts outside 0..31.)
    return bin(op, a, b, Cls::kInt);
  }

  Opnd binary(const NodeP& e) {
    Cond cc;
    bool fcmp = false;
    if (comparison(*e, cc, fcmp)) {
      Opnd a = value(e->lhs), b = value(e->rhs);
      if (a.kind != Opnd::kReg && b.kind == Opnd::kReg) { std::swap(a, b); cc = swap_operands(cc); }
      int d = vreg(Cls::kInt);
      Inst i; i.op = Op::kSetCC; i.sub = static_cast<uint8_t>(cc); i.fcmp = fcmp; i.d = reg(d);
      i.a = in_reg(a, fcmp ? Cls::kFloat : Cls::kInt); i.b = b;
      add(i);
      return reg(d);
    }
    Opnd a = value(e->lhs), b = value(e->rhs);
    if (e->op == "-" && is_pointer(*decayed(e->lhs->type)) && is_pointer(*decayed(e->rhs->type))) {
      Opnd diff = bin(Bin::kSub, a, b, Cls::kInt);
      const int es = size_words(*decayed(e->lhs->type)->base);
      const int k = log2_exact(es);
      if (es == 1) return diff;
      if (k > 0) return bin(Bin::kSar, diff, imm(k), Cls::kInt);
      return bin(Bin::kDiv, diff, imm(es), Cls::kInt);
    }
    return arith(e->op, a, b, *decayed(e->type), e->lhs);
  }
  static TypeP decayed(const TypeP& t) { return t->kind == TK::kArray ? pointer_to(t->base) : t; }

  // lhs op= rhs: the operation is done in the type the checker gave rhs (the
  // common type), then converted back to the type of lhs.
  Opnd compound(const NodeP& e) {
    const Type& lt = *e->lhs->type;
    const bool prom = e->lhs->kind == NK::kVar && promoted(*e->lhs->var);
    Opnd m;
    Opnd old;
    if (prom) old = reg(var_reg_[e->lhs->var.get()]);
    else {
      m = addr(e->lhs);
      old = load(m, lt);
    }
    Opnd r = value(e->rhs);
    Opnd res;
    if (is_pointer(lt)) {
      res = arith(e->op, old, r, lt, e->lhs);
    } else {
      const Type& opt = (e->op == "<<" || e->op == ">>") ? lt : *e->rhs->type;
      Opnd a = convert(old, lt, opt);
      res = arith(e->op, a, r, opt, e->lhs);
      res = convert(res, opt, lt);
    }
    if (prom) {
      mov(var_reg_[e->lhs->var.get()], res);
      return reg(var_reg_[e->lhs->var.get()]);
    }
    res = in_reg(res, cls_of(lt));
    store(m, res, cls_of(lt));
    return res;
  }

  Opnd incdec(const NodeP& e) {
    const Type& t = *e->lhs->type;
    const bool inc = e->kind == NK::kPreInc || e->kind == NK::kPostInc;
    const bool post = e->kind == NK::kPostInc || e->kind == NK::kPostDec;
    const bool prom = e->lhs->kind == NK::kVar && promoted(*e->lhs->var);
    Opnd m, old;
    if (prom) old = reg(var_reg_[e->lhs->var.get()]);
    else {
      m = addr(e->lhs);
      old = load(m, t);
    }
    Opnd saved = old;
    if (post && prom) {
      const int c = vreg(cls_of(t), is_pointer(t));
      mov(c, old);
      saved = reg(c);
    }
    Opnd res;
    if (is_float(t)) res = bin(inc ? Bin::kAddF : Bin::kSubF, old, fimm(1.0), Cls::kFloat);
    else if (is_pointer(t)) res = bin(inc ? Bin::kAdd : Bin::kSub, old, imm(size_words(*t.base)), Cls::kInt, true);
    else res = bin(inc ? Bin::kAdd : Bin::kSub, old, imm(1), Cls::kInt);
    if (prom) mov(var_reg_[e->lhs->var.get()], res);
    else store(m, res, cls_of(t));
    return post ? saved : (prom ? reg(var_reg_[e->lhs->var.get()]) : res);
  }

  Opnd call(const NodeP& e) {
    std::vector<Opnd> args;
    std::vector<Cls> classes;
    for (auto& a : e->list) {
      const Cls c = cls_of(*decayed(a->type));
      args.push_back(in_reg(value(a), c));
      classes.push_back(c);
    }
    Opnd target;
    std::string sym;
    if (e->lhs->kind == NK::kFuncRef) sym = "_" + e->lhs->fn->name;
    else target = in_reg(value(e->lhs), Cls::kInt);
    for (size_t i = args.size(); i-- > 0;) {
      Inst a; a.op = Op::kArg; a.a = args[i]; a.cls = classes[i]; add(a);
    }
    const TypeP& rt = e->type;
    Inst c; c.op = Op::kCall; c.text = sym; c.a = target; c.nargs = static_cast<int>(args.size());
    f_->has_call = true;
    int d = -1;
    if (rt->kind != TK::kVoid) {
      c.cls = cls_of(*rt);
      d = vreg(c.cls, is_pointer(*rt));
      c.d = reg(d);
    }
    add(c);
    return d >= 0 ? reg(d) : imm(0);
  }

  // ------------------------------------------------------------ data
  void data() {
    auto& out = unit_.data;
    for (const auto& g : prog_.globals) {
      const Var& v = *g;
      if (!v.defined) continue;
      const int size = std::max(1, size_words(*v.type));
      if (!v.is_static) out.push_back("\t.global\t" + v.asm_name);
      std::vector<bool> fl;
      float_words(*v.type, fl);
      const bool has_float = std::find(fl.begin(), fl.end(), true) != fl.end();
      if (!v.has_init && !has_float) {
        out.push_back("\t.bss\t" + v.asm_name + "," + std::to_string(size));
        continue;
      }
      // an object with float words and no initialiser goes to .data with explicit
      // 0.0 words: .bss is zero-filled, and the word 0 is 1.0 in the C30's format
      out.push_back("\t.data");
      out.push_back(v.asm_name + ":");
      std::vector<std::string> words;
      data_init(v.init, v.type, words);
      for (auto& w : words) out.push_back("\t" + w);
    }
    for (const auto& s : prog_.strings) {
      out.push_back("\t.data");
      out.push_back(s.label + ":");
      std::string line;
      for (unsigned char ch : s.text) line += (line.empty() ? "" : ",") + std::to_string(ch);
      line += line.empty() ? "0" : ",0";
      out.push_back("\t.word\t" + line);
    }
  }

  void data_init(const Init& in, const TypeP& t, std::vector<std::string>& w) {
    if (t->kind == TK::kArray) {
      if (!in.is_list && in.expr && in.expr->kind == NK::kStr) {
        const std::string& s = in.expr->str;
        for (int i = 0; i < t->len; ++i)
          w.push_back(".word\t" + std::to_string(i < static_cast<int>(s.size()) ? static_cast<unsigned char>(s[static_cast<size_t>(i)]) : 0));
        return;
      }
      for (int i = 0; i < t->len; ++i) {
        if (i < static_cast<int>(in.list.size())) data_init(in.list[static_cast<size_t>(i)], t->base, w);
        else zero_words(*t->base, w);
      }
      return;
    }
    if (t->kind == TK::kStruct) {
      for (size_t i = 0; i < t->sdef->members.size(); ++i) {
        const Member& m = t->sdef->members[i];
        if (i < in.list.size()) data_init(in.list[i], m.type, w);
        else zero_words(*m.type, w);
      }
      return;
    }
    ConstVal c;
    if (!in.expr || !const_value(*in.expr, c)) {
      if (in.expr) ctx_.error(in.expr->loc, "initializer element is not constant");
      zero_words(*t, w);
      return;
    }
    if (is_float(*t)) {
      const double f = c.is_float ? c.f : static_cast<double>(c.i);
      w.push_back(".word\t" + hex32(c30::encode_single(f).word));
    } else if (!c.sym.empty()) {
      w.push_back(".word\t" + c.sym + (c.i ? (c.i > 0 ? "+" : "") + std::to_string(c.i) : ""));
      unit_.data_refs.insert(c.sym);
    } else {
      const int64_t i = c.is_float ? static_cast<int64_t>(std::trunc(c.f)) : c.i;
      w.push_back(".word\t" + hex32(static_cast<uint32_t>(i)));
    }
  }
  // Per word of an object of type t: does it hold a float?
  static void float_words(const Type& t, std::vector<bool>& out) {
    if (t.kind == TK::kArray) {
      for (int i = 0; i < std::max(0, t.len); ++i) float_words(*t.base, out);
    } else if (t.kind == TK::kStruct && t.sdef) {
      const size_t base = out.size();
      out.resize(base + static_cast<size_t>(std::max(0, t.sdef->size)), false);
      for (const Member& m : t.sdef->members) {
        std::vector<bool> sub;
        float_words(*m.type, sub);
        for (size_t k = 0; k < sub.size(); ++k)
          if (base + static_cast<size_t>(m.offset) + k < out.size()) out[base + static_cast<size_t>(m.offset) + k] = sub[k];
      }
    } else {
      out.push_back(is_float(t));
    }
  }
  void zero_words(const Type& t, std::vector<std::string>& w) {
    std::vector<bool> fl;
    float_words(t, fl);
    for (bool f : fl) w.push_back(f ? ".word\t" + hex32(c30::encode_single(0.0).word) : std::string(".word\t0"));
  }
  static std::string hex32(uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "0%08Xh", v);
    return b;
  }

  struct ConstVal {
    bool is_float = false;
    int64_t i = 0;
    double f = 0;
    std::string sym;
  };
  bool const_value(const Node& n, ConstVal& c) {
    switch (n.kind) {
      case NK::kNum: c.i = n.ival; return true;
      case NK::kFNum: c.is_float = true; c.f = n.fval; return true;
      case NK::kStr: c.sym = n.sym; return true;
      case NK::kFuncRef: c.sym = "_" + n.fn->name; return true;
      case NK::kVar: if (n.var->is_global) { c.sym = n.var->asm_name; return true; } return false;
      case NK::kAddr: return const_addr(*n.lhs, c);
      case NK::kCast: {
        if (!const_value(*n.lhs, c)) return false;
        if (is_float(*n.type) && !c.is_float && c.sym.empty()) {
          c.f = n.lhs->type->is_unsigned ? static_cast<double>(static_cast<uint32_t>(c.i)) : static_cast<double>(c.i);
          c.is_float = true;
        } else if (is_integer(*n.type) && c.is_float) {
          c.i = static_cast<int64_t>(std::trunc(c.f));
          c.is_float = false;
        }
        return true;
      }
      case NK::kNeg:
        if (!const_value(*n.lhs, c) || !c.sym.empty()) return false;
        if (c.is_float) c.f = -c.f; else c.i = -c.i;
        return true;
      case NK::kBinary: {
        ConstVal a, b;
        if (!const_value(*n.lhs, a) || !const_value(*n.rhs, b)) return false;
        if (!a.sym.empty() || !b.sym.empty()) {
          // address +/- integer
          if (!b.sym.empty() || b.is_float || (n.op != "+" && n.op != "-")) return false;
          const int es = is_pointer(*n.type) ? size_words(*n.type->base) : 1;
          c = a;
          c.i += (n.op == "+" ? b.i : -b.i) * es;
          return true;
        }
        if (a.is_float || b.is_float) {
          const double x = a.is_float ? a.f : static_cast<double>(a.i), y = b.is_float ? b.f : static_cast<double>(b.i);
          c.is_float = true;
          if (n.op == "+") c.f = x + y;
          else if (n.op == "-") c.f = x - y;
          else if (n.op == "*") c.f = x * y;
          else if (n.op == "/" && y != 0) c.f = x / y;
          else return false;
          return true;
        }
        return eval_const_int(n, c.i);
      }
      default: {
        int64_t v = 0;
        if (eval_const_int(n, v)) { c.i = v; return true; }
        return false;
      }
    }
  }
  bool const_addr(const Node& n, ConstVal& c) {
    switch (n.kind) {
      case NK::kVar: c.sym = n.var->asm_name; return n.var->is_global;
      case NK::kFuncRef: c.sym = "_" + n.fn->name; return true;
      case NK::kMember: if (!const_addr(*n.lhs, c)) return false; c.i += n.member->offset; return true;
      case NK::kIndex: {
        int64_t k = 0;
        if (!const_addr(*n.lhs, c) || !eval_const_int(*n.rhs, k)) return false;
        c.i += k * size_words(*n.type);
        return true;
      }
      default: return false;
    }
  }

  Context& ctx_;
  const Program& prog_;
  LowerOptions opt_;
  IrUnit unit_;
  IrFunc* f_ = nullptr;
  const Function* fn_ = nullptr;
  std::map<const Var*, int> var_reg_;
  std::map<const Var*, int> var_obj_;
  std::vector<int> breaks_, continues_;
  int label_count_ = 0;
  int ret_label_ = 0;
  uint32_t last_line_ = 0;
};

}  // namespace

IrUnit lower(Context& ctx, const Program& prog, const LowerOptions& opt) { return Lowerer(ctx, prog, opt).run(); }

}  // namespace c30::cc
