// -O2 loop passes beyond RPTB strength reduction (optimize.cpp calls them):
//
// hoist_invariants: a pure computation inside a loop whose operands the loop
//   never changes (`m + i*4` inside the j loop of m[i][j]) moves before the loop,
//   so the address becomes a loop-invariant base for strength_reduce.
// reduce_outer: in an ordinary (branching) counted loop, a value base + i*s is
//   kept in its own register, set before the loop and stepped by s after i++
//   (or by the post-increment of its last access): the row pointer of m[i][j],
//   the element pointers of a loop that calls a function.
// merge_pointers: an inner RPTB loop's pointer copied from such a row pointer,
//   that the inner loop advances by exactly the row's step, becomes the row
//   pointer itself (the hand-written `*AR1++` running through the whole matrix).
// propagate_constants: a register known to hold a constant in a basic block
//   is replaced by the immediate (`p = base + 0` becomes `p = base`).
// remove_dead_counters: a variable only read by its own increments is dropped.
// decrement_branches: a counted loop lowering marked (CountedLoop) whose back
//   branch `if (i < c1) goto body` is still the loop's only test becomes
//   `DB ARn, body` on the counter set to c1 - c0 - 1 before the loop.
#include <cstdint>
#include <vector>

#include "cc/ir.hpp"

namespace c30::cc {
namespace {

template <class F>
void each_use(Inst& i, F&& f) {
  for (Opnd* o : {&i.a, &i.b}) if (o->kind == Opnd::kReg || o->kind == Opnd::kInd) f(*o);
  if (i.d.kind == Opnd::kInd) f(i.d);
}

int def_of(const Inst& i) { return i.d.kind == Opnd::kReg ? i.d.reg : -1; }

bool uses(const Inst& i, int v) {
  for (const Opnd* o : {&i.a, &i.b}) if ((o->kind == Opnd::kReg || o->kind == Opnd::kInd) && o->reg == v) return true;
  return i.d.kind == Opnd::kInd && i.d.reg == v;
}

// Registers an instruction changes: its destination and the bases it post-increments.
template <class F>
void each_write(const Inst& i, F&& f) {
  if (i.d.kind == Opnd::kReg) f(i.d.reg);
  for (const Opnd* o : {&i.a, &i.b, &i.d}) if (o->kind == Opnd::kInd && o->post != 0) f(o->reg);
}

std::vector<int> def_counts(const IrFunc& f) {
  std::vector<int> defs(f.vregs.size(), 0);
  for (const Inst& i : f.code) if (def_of(i) >= 0) ++defs[static_cast<size_t>(i.d.reg)];
  return defs;
}

// Pure, cannot trap and reads no memory: safe to compute once more or earlier.
bool movable(const Inst& i) {
  if (i.d.kind != Opnd::kReg) return false;
  switch (i.op) {
    case Op::kMov: return !i.vol && !i.a.is_mem();
    case Op::kLea: return i.a.kind == Opnd::kGlobal || i.a.kind == Opnd::kFrame;
    case Op::kBin: return !is_helper(static_cast<Bin>(i.sub)) && !i.a.is_mem() && !i.b.is_mem();
    case Op::kUn: return !i.a.is_mem();
    default: return false;
  }
}

Opnd reg(int v) {
  Opnd o;
  o.kind = Opnd::kReg;
  o.reg = v;
  return o;
}
Opnd imm(int64_t v) {
  Opnd o;
  o.kind = Opnd::kImm;
  o.imm = v;
  return o;
}
Inst bin(Bin b, int d, Opnd a, Opnd c) {
  Inst i;
  i.op = Op::kBin;
  i.sub = static_cast<uint8_t>(b);
  i.d = reg(d);
  i.a = a;
  i.b = c;
  return i;
}
int new_vreg(IrFunc& f, Cls c, bool ptr) {
  f.vregs.push_back({c, ptr});
  return static_cast<int>(f.vregs.size()) - 1;
}

// A loop: [head, back]. RPTB: head is the kRptb, back its kRptbEnd. Branching:
// head is a label, back the one branch to it from below.
struct Loop {
  size_t head, back;
  bool rptb;
};

size_t rptb_end(const std::vector<Inst>& code, size_t rb) {
  size_t re = rb + 1;
  while (re < code.size() && !(code[re].op == Op::kRptbEnd && code[re].nargs == code[rb].label)) ++re;
  return re;
}

// Nothing outside [head, back] branches into it: code placed before head runs on every entry.
bool single_entry(const std::vector<Inst>& code, const Loop& l) {
  std::vector<int> inside;
  for (size_t k = l.head; k <= l.back; ++k) if (code[k].op == Op::kLabel) inside.push_back(code[k].label);
  for (size_t k = 0; k < code.size(); ++k) {
    if (k >= l.head && k <= l.back) continue;
    const Inst& x = code[k];
    if (x.op != Op::kBr && x.op != Op::kJmp) continue;
    for (int lb : inside) if (x.label == lb) return false;
  }
  return true;
}

std::vector<Loop> loops(const std::vector<Inst>& code) {
  std::vector<Loop> out;
  for (size_t k = 0; k < code.size(); ++k) {
    if (code[k].op == Op::kRptb) {
      const size_t re = rptb_end(code, k);
      if (re < code.size()) out.push_back({k, re, true});
    }
    if (code[k].op != Op::kBr && code[k].op != Op::kJmp) continue;
    for (size_t h = 0; h < k; ++h)
      if (code[h].op == Op::kLabel && code[h].label == code[k].label) out.push_back({h, k, false});
  }
  return out;
}

// Moves invariant computations of loop l before it. Returns true if it moved any.
bool hoist_loop(IrFunc& f, const Loop& l) {
  auto& code = f.code;
  if (!single_entry(code, l)) return false;
  const std::vector<int> defs = def_counts(f);
  std::vector<int> defs_in(f.vregs.size(), 0);
  for (size_t k = l.head; k <= l.back; ++k) each_write(code[k], [&](int v) { ++defs_in[static_cast<size_t>(v)]; });
  std::vector<Inst> pre;
  std::vector<bool> moved(code.size(), false);
  for (size_t k = l.head + 1; k < l.back; ++k) {
    Inst& x = code[k];
    if (!movable(x)) continue;
    const size_t d = static_cast<size_t>(x.d.reg);
    if (defs[d] != 1 || defs_in[d] != 1) continue;  // (a pointer stepped in the loop is no invariant)
    if (f.vregs[d].counter) continue;                // set again on each entry of its own loop
    bool inv = true;
    each_use(x, [&](Opnd& o) { if (defs_in[static_cast<size_t>(o.reg)] != 0) inv = false; });
    if (!inv) continue;
    // read only in the loop, after this definition: a loop that runs no pass (a while
    // loop's test) or a read of the previous pass's value would see the difference
    bool elsewhere = false;
    for (size_t j = 0; j < code.size() && !elsewhere; ++j)
      if ((j <= k || j > l.back) && uses(code[j], x.d.reg)) elsewhere = true;
    if (elsewhere) continue;
    pre.push_back(x);
    moved[k] = true;
    defs_in[d] = 0;  // later computations from it are invariant too
  }
  if (pre.empty()) return false;
  std::vector<Inst> out;
  out.reserve(code.size());
  for (size_t k = 0; k < code.size(); ++k) {
    if (k == l.head) out.insert(out.end(), pre.begin(), pre.end());
    if (!moved[k]) out.push_back(std::move(code[k]));
  }
  code = std::move(out);
  return true;
}

bool flow_break(const Inst& i) {
  return i.op == Op::kLabel || i.op == Op::kBr || i.op == Op::kJmp || i.op == Op::kRet || i.op == Op::kRptb ||
         i.op == Op::kRptbEnd || i.op == Op::kAsm;
}

// Positions inside a nested RPTB block of [from, to): they run more than once per pass.
std::vector<bool> in_repeat(const std::vector<Inst>& code, size_t from, size_t to) {
  std::vector<bool> r(code.size(), false);
  for (size_t k = from; k < to; ++k)
    if (code[k].op == Op::kRptb) {
      const size_t re = rptb_end(code, k);
      for (size_t j = k; j <= re && j < r.size(); ++j) r[j] = true;
    }
  return r;
}

// One branching loop whose body runs straight from head to back (nested RPTB
// blocks allowed) and ends with i = i + c: values base + (i << k) become
// registers of their own. Returns true if it changed the code.
bool reduce_branch_loop(IrFunc& f, const Loop& l) {
  auto& code = f.code;
  if (l.rptb || code[l.back].op != Op::kBr || !single_entry(code, l)) return false;
  const std::vector<bool> rep = in_repeat(code, l.head, l.back);
  for (size_t k = l.head + 1; k < l.back; ++k) {
    const Inst& x = code[k];
    if (rep[k]) continue;
    if (x.op == Op::kBr || x.op == Op::kJmp || x.op == Op::kRet || x.op == Op::kAsm) return false;
  }
  // the counter: the register the back branch tests, stepped once per pass by i = i + c
  const Inst& br = code[l.back];
  if (br.a.kind != Opnd::kReg) return false;
  size_t inc = SIZE_MAX;
  for (size_t k = l.head + 1; k < l.back; ++k) if (def_of(code[k]) == br.a.reg) inc = k;
  if (inc == SIZE_MAX) return false;
  const Inst ci = code[inc];
  if (ci.op != Op::kBin || static_cast<Bin>(ci.sub) != Bin::kAdd || ci.a.kind != Opnd::kReg ||
      ci.a.reg != ci.d.reg || ci.b.kind != Opnd::kImm || rep[inc])
    return false;
  const int iv = ci.d.reg;
  const size_t nv = f.vregs.size();
  std::vector<int> defs_in(nv, 0);
  for (size_t k = l.head; k <= l.back; ++k) each_write(code[k], [&](int v) { ++defs_in[static_cast<size_t>(v)]; });
  if (defs_in[static_cast<size_t>(iv)] != 1) return false;
  const std::vector<int> defs = def_counts(f);
  // stride per vreg (0: not derived from i) and the instruction computing it
  std::vector<int64_t> stride(nv, 0);
  std::vector<size_t> def_at(nv, SIZE_MAX);
  std::vector<bool> mod24(nv, false);  // through MPYI (24-bit operands): exact for addresses only
  stride[static_cast<size_t>(iv)] = ci.b.imm;
  for (size_t k = l.head + 1; k < inc; ++k) {
    const Inst& x = code[k];
    if (rep[k] || x.op != Op::kBin || def_of(x) < 0 || x.a.kind != Opnd::kReg) continue;
    const size_t dv = static_cast<size_t>(x.d.reg);
    if (defs[dv] != 1 || f.vregs[dv].cls != Cls::kInt) continue;
    const Bin b = static_cast<Bin>(x.sub);
    const int64_t sa = stride[static_cast<size_t>(x.a.reg)];
    if (b == Bin::kShl && x.b.kind == Opnd::kImm && x.b.imm >= 0 && x.b.imm <= 16 && sa != 0) {
      stride[dv] = sa * (int64_t{1} << x.b.imm);
      mod24[dv] = mod24[static_cast<size_t>(x.a.reg)];
    } else if (b == Bin::kMul24 && x.b.kind == Opnd::kImm && x.b.imm > 0 && x.b.imm <= 4096 && sa != 0) {
      stride[dv] = sa * x.b.imm;
      mod24[dv] = true;
    } else if (b == Bin::kAdd && x.b.kind == Opnd::kReg) {
      const int64_t sb = stride[static_cast<size_t>(x.b.reg)];
      const bool ia = defs_in[static_cast<size_t>(x.a.reg)] == 0, ib = defs_in[static_cast<size_t>(x.b.reg)] == 0;
      if ((sa != 0 && ib) || (sb != 0 && ia)) {
        stride[dv] = sa != 0 ? sa : sb;
        mod24[dv] = mod24[static_cast<size_t>(sa != 0 ? x.a.reg : x.b.reg)];
      }
    } else if (b == Bin::kAdd && x.b.kind == Opnd::kImm && sa != 0) {
      stride[dv] = sa;
      mod24[dv] = mod24[static_cast<size_t>(x.a.reg)];
    }
    if (stride[dv] != 0) def_at[dv] = k;
  }
  // a candidate: derived, every use after its definition and before i++, and it is
  // no mere step (i << k used only to form another candidate stays as it is)
  for (size_t dv = 0; dv < nv; ++dv) {
    if (def_at[dv] == SIZE_MAX || static_cast<int>(dv) == iv) continue;
    const int d = static_cast<int>(dv);
    const size_t k0 = def_at[dv];
    bool ok = true, any = false, only_steps = true;
    size_t last = k0;
    for (size_t k = 0; k < code.size() && ok; ++k) {
      if (k == k0 || !uses(code[k], d)) continue;
      any = true;
      if (k <= k0 || k >= inc) ok = false;
      const int ud = def_of(code[k]);
      if (ud < 0 || def_at[static_cast<size_t>(ud)] == SIZE_MAX) only_steps = false;
      // a value through MPYI steps exactly only modulo 2^24: an address, into an address register
      bool as_address = true;
      each_use(code[k], [&](Opnd& o) { if (o.reg == d && o.kind != Opnd::kInd) as_address = false; });
      if (mod24[dv] && !as_address && !(ud >= 0 && f.vregs[static_cast<size_t>(ud)].ptr && code[k].op != Op::kBin)) ok = false;
      last = k;
    }
    if (!ok || !any || only_steps || defs_in[dv] != 1) continue;
    // before the loop: the chain that computes d from i, on fresh registers
    std::vector<Inst> pre;
    std::vector<int> fresh(nv, -1);
    auto copy_chain = [&](auto&& self, int v) -> int {
      const size_t vi = static_cast<size_t>(v);
      if (v == iv || stride[vi] == 0) return v;  // i itself or an invariant
      if (fresh[vi] >= 0) return fresh[vi];
      Inst x = code[def_at[vi]];
      if (x.a.kind == Opnd::kReg) x.a.reg = self(self, x.a.reg);
      if (x.b.kind == Opnd::kReg) x.b.reg = self(self, x.b.reg);
      x.d.reg = v == d ? d : new_vreg(f, Cls::kInt, f.vregs[vi].ptr);
      fresh[vi] = x.d.reg;
      pre.push_back(x);
      return x.d.reg;
    };
    copy_chain(copy_chain, d);
    const int64_t s = stride[dv];
    code[k0] = Inst{};  // the old definition
    code[k0].op = Op::kLine;
    code[k0].text = "";
    // step: the last access post-increments when it reads at offset 0 and runs once per pass
    // (no branch in the loop: every instruction outside a nested block runs once per pass)
    bool stepped = false;
    if (!rep[last] && s > 0 && s <= 255) {
      Opnd* at = nullptr;
      int n = 0;
      each_use(code[last], [&](Opnd& o) { if (o.reg == d) { at = &o; ++n; } });
      if (n == 1 && at->kind == Opnd::kInd && at->imm == 0 && at->post == 0 && code[last].op != Op::kLea) {
        at->post = static_cast<int>(s);
        stepped = true;
      }
    }
    if (!stepped) code.insert(code.begin() + static_cast<std::ptrdiff_t>(inc + 1), bin(Bin::kAdd, d, reg(d), imm(s)));
    code.insert(code.begin() + static_cast<std::ptrdiff_t>(l.head), pre.begin(), pre.end());
    return true;
  }
  return false;
}

// The sum of the post-increments of v in a straight RPTB body [rb, re], or 0
// if v is read there any other way.
int64_t advance_in(std::vector<Inst>& code, size_t rb, size_t re, int v) {
  int64_t sum = 0;
  bool other = false;
  for (size_t k = rb + 1; k < re; ++k) {
    if (code[k].op == Op::kBr || code[k].op == Op::kJmp) return 0;  // (labels: no branch reaches them)
    if (def_of(code[k]) == v) return 0;
    each_use(code[k], [&](Opnd& o) {
      if (o.reg != v) return;
      if (o.kind == Opnd::kInd && o.post > 0 && o.imm == 0) sum += o.post;
      else other = true;
    });
  }
  return other ? 0 : sum;
}

void remove_dead_once(IrFunc& f) {
  const size_t nv = f.vregs.size();
  std::vector<int> other(nv, 0);
  std::vector<bool> impure(nv, false);
  for (Inst& i : f.code) {
    const int d = def_of(i);
    each_use(i, [&](Opnd& o) { if (o.reg != d || o.kind != Opnd::kReg || i.op == Op::kDb) ++other[static_cast<size_t>(o.reg)]; });
    bool steps = false;
    for (const Opnd* o : {&i.a, &i.b}) if (o->kind == Opnd::kInd && o->post != 0) steps = true;
    if (d >= 0 && (steps || !(movable(i) || (i.op == Op::kMov && !i.vol)))) impure[static_cast<size_t>(d)] = true;
  }
  std::vector<Inst> out;
  for (Inst& i : f.code) {
    const int d = def_of(i);
    if (d >= 0 && other[static_cast<size_t>(d)] == 0 && !impure[static_cast<size_t>(d)] && i.op != Op::kCall) continue;
    out.push_back(std::move(i));
  }
  f.code = std::move(out);
}


}  // namespace

void hoist_invariants(IrFunc& f, bool rptb_only) {
  for (bool again = true; again;) {
    again = false;
    for (const Loop& l : loops(f.code)) {
      if (rptb_only != l.rptb) continue;
      if (hoist_loop(f, l)) { again = true; break; }
    }
  }
}

void reduce_outer(IrFunc& f) {
  for (int guard = 0; guard < 64; ++guard) {
    bool changed = false;
    for (const Loop& l : loops(f.code))
      if (reduce_branch_loop(f, l)) { changed = true; break; }
    if (!changed) break;
  }
  std::vector<Inst> out;
  for (Inst& i : f.code) if (!(i.op == Op::kLine && i.text.empty())) out.push_back(std::move(i));
  f.code = std::move(out);
}

void drop_empty(IrFunc& f) {
  std::vector<Inst> out;
  for (Inst& i : f.code) if (!(i.op == Op::kLine && i.text.empty())) out.push_back(std::move(i));
  f.code = std::move(out);
}

//   p = q; RPTB n { ... *p++ ... }; ...; q = q + T   (the block advances p by T)
//   ->     RPTB n { ... *q++ ... }; ...
void merge_pointers(IrFunc& f) {
  auto& code = f.code;
  const std::vector<int> defs = def_counts(f);
  // labels some branch goes to
  std::vector<bool> aimed;
  for (const Inst& i : code) {
    if (i.label < 0) continue;
    if (static_cast<size_t>(i.label) >= aimed.size()) aimed.resize(static_cast<size_t>(i.label) + 1, false);
    if (i.op == Op::kBr || i.op == Op::kJmp || i.op == Op::kRptbEnd) aimed[static_cast<size_t>(i.label)] = true;
  }
  for (size_t m = 0; m + 1 < code.size(); ++m) {
    const Inst& cp = code[m];
    if (cp.op != Op::kMov || def_of(cp) < 0 || cp.a.kind != Opnd::kReg) continue;
    const int p = cp.d.reg, q = cp.a.reg;
    if (defs[static_cast<size_t>(p)] != 1 || f.vregs[static_cast<size_t>(p)].cls != Cls::kInt) continue;
    size_t rb = m + 1;
    while (rb < code.size() && code[rb].op != Op::kRptb && !flow_break(code[rb]) && !uses(code[rb], p) &&
           !uses(code[rb], q) && def_of(code[rb]) != q)
      ++rb;
    if (rb >= code.size() || code[rb].op != Op::kRptb || code[rb].a.kind != Opnd::kImm) continue;
    const size_t re = rptb_end(code, rb);
    if (re >= code.size()) continue;
    const int64_t adv = advance_in(code, rb, re, p) * code[rb].a.imm;
    if (adv == 0) continue;
    // p is dead after the block; the next thing that touches q is q = q + adv, in straight code
    bool p_out = false;
    for (size_t k = 0; k < code.size(); ++k) if ((k < rb || k > re) && k != m && uses(code[k], p)) p_out = true;
    if (p_out) continue;
    size_t st = SIZE_MAX;
    bool q_in = false;
    for (size_t k = rb; k <= re; ++k) if (uses(code[k], q) || def_of(code[k]) == q) q_in = true;
    if (q_in) continue;
    for (size_t k = re + 1; k < code.size(); ++k) {
      const Inst& x = code[k];
      if (def_of(x) == q) {
        if (x.op == Op::kBin && static_cast<Bin>(x.sub) == Bin::kAdd && x.a.kind == Opnd::kReg && x.a.reg == q &&
            x.b.kind == Opnd::kImm && x.b.imm == adv)
          st = k;
        break;
      }
      if (uses(code[k], q) || (x.op == Op::kLabel && aimed[static_cast<size_t>(x.label)]) || x.op == Op::kBr ||
          x.op == Op::kJmp || x.op == Op::kRet || x.op == Op::kRptb || x.op == Op::kAsm)
        break;
    }
    if (st == SIZE_MAX) continue;
    for (size_t k = rb; k <= re; ++k) each_use(code[k], [&](Opnd& o) { if (o.reg == p) o.reg = q; });
    f.vregs[static_cast<size_t>(q)].ptr = true;
    code.erase(code.begin() + static_cast<std::ptrdiff_t>(st));
    code.erase(code.begin() + static_cast<std::ptrdiff_t>(m));
    merge_pointers(f);
    return;
  }
}

namespace {
bool decide(Cond c, int64_t a64, int64_t b64) {
  const int32_t a = static_cast<int32_t>(a64), b = static_cast<int32_t>(b64);
  const uint32_t ua = static_cast<uint32_t>(a), ub = static_cast<uint32_t>(b);
  switch (c) {
    case Cond::kEq: return a == b;
    case Cond::kNe: return a != b;
    case Cond::kLt: return a < b;
    case Cond::kLe: return a <= b;
    case Cond::kGt: return a > b;
    case Cond::kGe: return a >= b;
    case Cond::kLo: return ua < ub;
    case Cond::kLs: return ua <= ub;
    case Cond::kHi: return ua > ub;
    case Cond::kHs: return ua >= ub;
  }
  return false;
}
}  // namespace

void propagate_constants(IrFunc& f) {
  std::vector<int64_t> val(f.vregs.size(), 0);
  std::vector<bool> known(f.vregs.size(), false);
  for (Inst& i : f.code) {
    if (i.op == Op::kLabel || i.op == Op::kRptb || i.op == Op::kRptbEnd || i.op == Op::kCall || i.op == Op::kAsm)
      known.assign(known.size(), false);
    if (i.op == Op::kBin && static_cast<Bin>(i.sub) <= Bin::kSub && i.b.kind == Opnd::kReg && known[static_cast<size_t>(i.b.reg)] &&
        f.vregs[static_cast<size_t>(i.b.reg)].cls == Cls::kInt)
      i.b = imm(val[static_cast<size_t>(i.b.reg)]);
    if (i.op == Op::kBin && static_cast<Bin>(i.sub) == Bin::kAdd && i.a.kind == Opnd::kReg && i.b.kind == Opnd::kReg &&
        known[static_cast<size_t>(i.a.reg)] && f.vregs[static_cast<size_t>(i.a.reg)].cls == Cls::kInt) {
      const int64_t c = val[static_cast<size_t>(i.a.reg)];
      i.a = i.b;
      i.b = imm(c);
    }
    if (i.op == Op::kBin && i.a.kind == Opnd::kReg && known[static_cast<size_t>(i.a.reg)] && i.b.kind == Opnd::kImm &&
        f.vregs[static_cast<size_t>(i.a.reg)].cls == Cls::kInt) {
      const uint32_t x = static_cast<uint32_t>(val[static_cast<size_t>(i.a.reg)]), y = static_cast<uint32_t>(i.b.imm);
      const Bin b = static_cast<Bin>(i.sub);
      bool fold = true;
      uint32_t r = 0;
      if (b == Bin::kAdd) r = x + y;
      else if (b == Bin::kSub) r = x - y;
      else if (b == Bin::kShl && y < 32) r = x << y;
      else if (b == Bin::kAnd) r = x & y;
      else if (b == Bin::kOr) r = x | y;
      else if (b == Bin::kXor) r = x ^ y;
      else fold = false;
      if (fold) {
        i.op = Op::kMov;
        i.a = imm(static_cast<int32_t>(r));
        i.b = Opnd{};
      }
    }
    if (i.op == Op::kBr && !i.fcmp && i.a.kind == Opnd::kReg && known[static_cast<size_t>(i.a.reg)] && i.b.kind == Opnd::kImm) {
      // a loop's entry test on the constant start value
      if (decide(static_cast<Cond>(i.sub), val[static_cast<size_t>(i.a.reg)], i.b.imm)) {
        i.op = Op::kJmp;
      } else {
        i.op = Op::kLine;
        i.text.clear();
      }
      i.a = i.b = Opnd{};
    }
    if (i.op == Op::kBin && (static_cast<Bin>(i.sub) == Bin::kAdd || static_cast<Bin>(i.sub) == Bin::kSub) &&
        i.b.kind == Opnd::kImm && i.b.imm == 0 && i.a.kind == Opnd::kReg) {
      i.op = Op::kMov;
      i.b = Opnd{};
    }
    for (const Opnd* o : {&i.a, &i.b, &i.d}) if (o->kind == Opnd::kInd && o->post != 0) known[static_cast<size_t>(o->reg)] = false;
    const int d = def_of(i);
    if (d < 0) continue;
    const size_t dv = static_cast<size_t>(d);
    known[dv] = i.op == Op::kMov && i.a.kind == Opnd::kImm && f.vregs[dv].cls == Cls::kInt;
    if (known[dv]) val[dv] = i.a.imm;
  }
}

// A hoisted address constant whose one use copies it (p = &v[0] before a loop that
// steps p) is loaded straight into the copy: one register fewer, the same count.
void rematerialize(IrFunc& f) {
  const std::vector<int> defs = def_counts(f);
  std::vector<int> n_uses(f.vregs.size(), 0);
  std::vector<size_t> use_at(f.vregs.size(), SIZE_MAX), def_at(f.vregs.size(), SIZE_MAX);
  for (size_t k = 0; k < f.code.size(); ++k) {
    each_use(f.code[k], [&](Opnd& o) { ++n_uses[static_cast<size_t>(o.reg)]; use_at[static_cast<size_t>(o.reg)] = k; });
    if (def_of(f.code[k]) >= 0) def_at[static_cast<size_t>(f.code[k].d.reg)] = k;
  }
  for (size_t v = 0; v < f.vregs.size(); ++v) {
    if (defs[v] != 1 || n_uses[v] != 1) continue;
    const Inst& l = f.code[def_at[v]];
    Inst& u = f.code[use_at[v]];
    if (l.op != Op::kLea || l.a.kind != Opnd::kGlobal || u.op != Op::kMov || u.a.kind != Opnd::kReg || u.a.reg != static_cast<int>(v))
      continue;
    u.op = Op::kLea;
    u.a = l.a;
  }
}

void remove_dead_counters(IrFunc& f) {
  for (size_t before = SIZE_MAX; before != f.code.size();) {
    before = f.code.size();
    remove_dead_once(f);
  }
}

namespace {

// Is the loop of cl still as lowering left it, its back branch testing i < c1 once per
// pass with i stepped by 1 just before? Then the k-th test (k = 1, 2, ...) sees
// i = c0 + k, so it branches exactly while the counter, decremented from c1 - c0 - 1,
// stays >= 0. Returns the back branch's position, or SIZE_MAX.
size_t counted_back_branch(const IrFunc& f, const CountedLoop& cl, const std::vector<bool>& rep) {
  const auto& code = f.code;
  size_t m = SIZE_MAX, h = SIZE_MAX, b = SIZE_MAX;
  int counter_defs = 0;
  for (size_t k = 0; k < code.size(); ++k) {
    if (def_of(code[k]) == cl.counter) { ++counter_defs; m = k; }
    if (uses(code[k], cl.counter)) return SIZE_MAX;
    if (code[k].op == Op::kLabel && code[k].label == cl.body) h = k;
  }
  if (counter_defs != 1 || h == SIZE_MAX || m > h || rep[h]) return SIZE_MAX;
  const Inst& init = code[m];
  if (init.op != Op::kMov || init.a.kind != Opnd::kImm) return SIZE_MAX;
  // entry: only past the counter's set (no label between), i unchanged since i = c0
  for (size_t k = m + 1; k < h; ++k) {
    const Inst& x = code[k];
    if (x.op == Op::kLabel || x.op == Op::kAsm || x.op == Op::kRptb || x.op == Op::kRptbEnd || x.op == Op::kCall) return SIZE_MAX;
    bool writes_i = false;
    each_write(x, [&](int v) { if (v == cl.index) writes_i = true; });
    if (writes_i) return SIZE_MAX;
  }
  // the one branch to the body from below it
  for (size_t k = 0; k < code.size(); ++k) {
    const Inst& x = code[k];
    if ((x.op != Op::kBr && x.op != Op::kJmp && x.op != Op::kDb) || x.label != cl.body) continue;
    if (k > m && k < h) continue;  // the entry test
    if (k < h || b != SIZE_MAX) return SIZE_MAX;
    b = k;
  }
  if (b == SIZE_MAX) return SIZE_MAX;
  const Inst& br = code[b];
  if (br.op != Op::kBr || br.fcmp || br.a.kind != Opnd::kReg || br.a.reg != cl.index || br.b.kind != Opnd::kImm ||
      br.b.imm != cl.bound || (static_cast<Cond>(br.sub) != Cond::kLt && static_cast<Cond>(br.sub) != Cond::kLo))
    return SIZE_MAX;
  // nothing outside [h, b] branches into it past the body label
  std::vector<int> inside;
  for (size_t k = h + 1; k <= b; ++k) {
    if (code[k].op == Op::kLabel) inside.push_back(code[k].label);
    if (code[k].op == Op::kAsm) return SIZE_MAX;
  }
  for (size_t k = 0; k < code.size(); ++k) {
    if (k >= h && k <= b) continue;
    const Inst& x = code[k];
    if (x.op != Op::kBr && x.op != Op::kJmp && x.op != Op::kDb) continue;
    for (int lb : inside) if (x.label == lb) return SIZE_MAX;
  }
  // i's one write in the loop: i = i + 1, in the straight run that ends at the branch
  size_t q = SIZE_MAX;
  for (size_t k = h; k < b; ++k) {
    bool w = false;
    each_write(code[k], [&](int v) { if (v == cl.index) w = true; });
    if (!w) continue;
    if (q != SIZE_MAX) return SIZE_MAX;
    q = k;
  }
  if (q == SIZE_MAX) return SIZE_MAX;
  const Inst& inc = code[q];
  if (inc.op != Op::kBin || static_cast<Bin>(inc.sub) != Bin::kAdd || inc.d.kind != Opnd::kReg || inc.a.kind != Opnd::kReg ||
      inc.a.reg != cl.index || inc.b.kind != Opnd::kImm || inc.b.imm != 1)
    return SIZE_MAX;
  // (lowering's `top` label between them is no target)
  auto aimed_at = [&](int lb) {
    for (const Inst& x : code)
      if ((x.op == Op::kBr || x.op == Op::kJmp || x.op == Op::kDb || x.op == Op::kRptbEnd) && x.label == lb) return true;
    return false;
  };
  for (size_t k = q + 1; k < b; ++k) {
    if (code[k].op == Op::kLabel && !aimed_at(code[k].label)) continue;
    if (flow_break(code[k]) || code[k].op == Op::kDb) return SIZE_MAX;
  }
  return b;
}

}  // namespace

void decrement_branches(IrFunc& f) {
  for (const CountedLoop& cl : f.counted) {
    const std::vector<bool> rep = in_repeat(f.code, 0, f.code.size());  // DB inside RPTB: no (TI-UG 7-6)
    const size_t b = counted_back_branch(f, cl, rep);
    if (b == SIZE_MAX) continue;
    Inst db;
    db.op = Op::kDb;
    db.d = reg(cl.counter);
    db.a = reg(cl.counter);
    db.label = cl.body;
    f.code[b] = db;
  }
}

}  // namespace c30::cc
