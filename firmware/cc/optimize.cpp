// IR optimisations between lowering and register allocation (-O1 and up).
//
// fold_loads: a value loaded from memory and used once, later in the same
// basic block with no store, call or label in between (and no change of the
// address register), becomes that instruction's memory operand (the C30's G format
// reads *+ARn(d) or @global directly: `MPYF *+AR1(12),R4`). The count of
// instructions is the same as LDF + MPYF3, but the temporary needs no
// register, so fewer long-lived values are pushed out to the frame.
//   t7 = *(v2+12); t8 = t7 * t5   ->   t8 = *(v2+12) * t5
#include <algorithm>
#include <climits>
#include <cstdint>
#include <vector>

#include "cc/ir.hpp"

namespace c30::cc {
namespace {

bool commutative(Bin b) {
  return b == Bin::kAdd || b == Bin::kMul24 || b == Bin::kAnd || b == Bin::kOr || b == Bin::kXor || b == Bin::kAddF ||
         b == Bin::kMulF;
}

bool is_reg(const Opnd& o, int v) { return o.kind == Opnd::kReg && o.reg == v; }

}  // namespace

void fold_loads(IrFunc& f) {
  const size_t nv = f.vregs.size();
  std::vector<int> uses(nv, 0), defs(nv, 0);
  for (const Inst& i : f.code) {
    for (const Opnd* o : {&i.a, &i.b})
      if (o->kind == Opnd::kReg || o->kind == Opnd::kInd) ++uses[static_cast<size_t>(o->reg)];
    if (i.d.kind == Opnd::kInd) ++uses[static_cast<size_t>(i.d.reg)];
    else if (i.d.kind == Opnd::kReg) ++defs[static_cast<size_t>(i.d.reg)];
  }
  std::vector<bool> dead(f.code.size(), false);
  for (size_t k = 0; k + 1 < f.code.size(); ++k) {
    Inst& ld = f.code[k];
    if (ld.op != Op::kMov || ld.d.kind != Opnd::kReg || !ld.a.is_mem()) continue;
    const int t = ld.d.reg;
    const size_t tv = static_cast<size_t>(t);
    if (uses[tv] != 1 || defs[tv] != 1 || (ld.a.kind == Opnd::kInd && ld.a.reg == t)) continue;
    // the one use, if nothing between could change the memory or the address
    size_t u = k + 1;
    bool found = false;
    for (; u < f.code.size(); ++u) {
      const Inst& x = f.code[u];
      const bool reads_t = is_reg(x.a, t) || is_reg(x.b, t) || (x.a.kind == Opnd::kInd && x.a.reg == t) ||
                           (x.b.kind == Opnd::kInd && x.b.reg == t) || (x.d.kind == Opnd::kInd && x.d.reg == t);
      if (reads_t) { found = true; break; }
      if (x.op == Op::kLine) continue;
      if (ld.vol || u - k > 24) break;  // a volatile read stays where it is
      if (x.op != Op::kMov && x.op != Op::kBin && x.op != Op::kUn && x.op != Op::kLea && x.op != Op::kItoF &&
          x.op != Op::kUtoF && x.op != Op::kFtoI && x.op != Op::kSetCC)
        break;
      if (x.op == Op::kBin && is_helper(static_cast<Bin>(x.sub))) break;
      if (x.op == Op::kMov && x.vol) break;
      if (ld.a.kind == Opnd::kInd && x.d.kind == Opnd::kReg && x.d.reg == ld.a.reg) break;
    }
    if (!found) continue;
    Inst& use = f.code[u];
    bool folded = false;
    if (use.op == Op::kBin && use.d.kind == Opnd::kReg && f.vregs[static_cast<size_t>(use.d.reg)].cls == f.vregs[tv].cls) {
      const Bin b = static_cast<Bin>(use.sub);
      if (is_reg(use.b, t)) {
        use.b = ld.a;
        folded = true;
      } else if (is_reg(use.a, t) && commutative(b) && use.b.kind == Opnd::kReg) {
        use.a = use.b;
        use.b = ld.a;
        folded = true;
      } else if (is_reg(use.a, t) && (b == Bin::kSub || b == Bin::kSubF || is_helper(b)) && !is_reg(use.b, t)) {
        use.a = ld.a;  // emit: LDF mem,d; SUBF b,d (or SUBRF mem,d when d is b); a helper: LDF mem,R0
        folded = true;
      }
    } else if ((use.op == Op::kBr || use.op == Op::kSetCC) && is_reg(use.b, t)) {
      use.b = ld.a;
      folded = true;
    } else if (use.op == Op::kMov && is_reg(use.a, t) && use.d.kind == Opnd::kReg &&
               f.vregs[static_cast<size_t>(use.d.reg)].cls == f.vregs[tv].cls) {
      use.a = ld.a;
      folded = true;
    }
    if (folded) dead[k] = true;
  }
  std::vector<Inst> out;
  out.reserve(f.code.size());
  for (size_t k = 0; k < f.code.size(); ++k) if (!dead[k]) out.push_back(std::move(f.code[k]));
  f.code = std::move(out);
}

namespace {

bool pure(const Inst& i) {
  if (i.op == Op::kMov) return !i.vol && i.d.kind == Opnd::kReg;
  if (i.op == Op::kBin) return !is_helper(static_cast<Bin>(i.sub)) && i.d.kind == Opnd::kReg;
  return (i.op == Op::kLea || i.op == Op::kUn || i.op == Op::kSetCC) && i.d.kind == Opnd::kReg;
}

template <class F>
void for_each_use(Inst& i, F&& f) {
  for (Opnd* o : {&i.a, &i.b}) if (o->kind == Opnd::kReg || o->kind == Opnd::kInd) f(*o);
  if (i.d.kind == Opnd::kInd) f(i.d);
}

std::vector<int> use_counts(IrFunc& f) {
  std::vector<int> uses(f.vregs.size(), 0);
  for (Inst& i : f.code) for_each_use(i, [&](Opnd& o) { ++uses[static_cast<size_t>(o.reg)]; });
  return uses;
}

// Removes pure instructions whose result nobody reads (until nothing changes).
void remove_dead(IrFunc& f) {
  for (bool changed = true; changed;) {
    changed = false;
    const std::vector<int> uses = use_counts(f);
    std::vector<Inst> out;
    out.reserve(f.code.size());
    for (Inst& i : f.code) {
      // (a loop counter's set waits for decrement_branches, which may give it its use)
      if (pure(i) && uses[static_cast<size_t>(i.d.reg)] == 0 && !f.vregs[static_cast<size_t>(i.d.reg)].counter) {
        changed = true;
        continue;
      }
      out.push_back(std::move(i));
    }
    f.code = std::move(out);
  }
}

std::vector<bool> g_targets;  // per label: some branch goes there (set by strength_reduce)

bool ends_straight_line(const Inst& i) {
  if (i.op == Op::kLabel) return i.label < 0 || static_cast<size_t>(i.label) >= g_targets.size() || g_targets[static_cast<size_t>(i.label)];
  return i.op == Op::kBr || i.op == Op::kJmp || i.op == Op::kRet || i.op == Op::kRptb ||
         i.op == Op::kRptbEnd || i.op == Op::kCall || i.op == Op::kAsm;
}

// One RPTB loop [rb, re] (kRptb at rb, kRptbEnd at re). Returns true if it changed the code.
bool reduce_loop(IrFunc& f, size_t rb, size_t re) {
  auto& code = f.code;
  // the counter: the block's last instruction is i = i + 1
  size_t inc = re;
  while (inc > rb + 1 && (code[inc - 1].op == Op::kLabel || code[inc - 1].op == Op::kLine)) --inc;
  if (inc <= rb + 1) return false;
  --inc;
  const Inst& ci = code[inc];
  if (ci.op != Op::kBin || static_cast<Bin>(ci.sub) != Bin::kAdd || ci.d.kind != Opnd::kReg || !is_reg(ci.a, ci.d.reg) ||
      ci.b.kind != Opnd::kImm || ci.b.imm != 1)
    return false;
  const int iv = ci.d.reg;
  const size_t nv = f.vregs.size();
  std::vector<int> defs_in(nv, 0);
  for (size_t k = rb + 1; k < re; ++k)
    if (code[k].d.kind == Opnd::kReg) ++defs_in[static_cast<size_t>(code[k].d.reg)];
  if (defs_in[static_cast<size_t>(iv)] != 1) return false;
  auto invariant = [&](const Opnd& o) { return o.kind == Opnd::kReg && defs_in[static_cast<size_t>(o.reg)] == 0; };
  // derived induction values: vreg -> stride (i itself: 1); the definitions of hoistable constants (lea)
  std::vector<int64_t> stride(nv, 0);
  std::vector<size_t> lea_at(nv, SIZE_MAX);
  stride[static_cast<size_t>(iv)] = 1;
  struct Cand { size_t def; int base_reg; size_t base_lea; int index; int64_t s; };
  std::vector<Cand> cands;
  for (size_t k = rb + 1; k < inc; ++k) {
    const Inst& x = code[k];
    if (x.d.kind != Opnd::kReg || defs_in[static_cast<size_t>(x.d.reg)] != 1) continue;
    const size_t dv = static_cast<size_t>(x.d.reg);
    if (x.op == Op::kLea && (x.a.kind == Opnd::kGlobal || x.a.kind == Opnd::kFrame)) { lea_at[dv] = k; continue; }
    if (x.op != Op::kBin) continue;
    const Bin b = static_cast<Bin>(x.sub);
    if (b == Bin::kShl && x.a.kind == Opnd::kReg && x.a.reg == iv && x.b.kind == Opnd::kImm && x.b.imm >= 0 && x.b.imm <= 7) {
      stride[dv] = int64_t{1} << x.b.imm;
      continue;
    }
    if (b != Bin::kAdd || x.a.kind != Opnd::kReg || x.b.kind != Opnd::kReg) continue;
    for (int side = 0; side < 2; ++side) {
      const Opnd& ix = side ? x.a : x.b;
      const Opnd& bs = side ? x.b : x.a;
      const int64_t s = stride[static_cast<size_t>(ix.reg)];
      if (s == 0 || bs.reg == iv) continue;
      const size_t bl = lea_at[static_cast<size_t>(bs.reg)];
      if (!invariant(bs) && bl == SIZE_MAX) continue;
      cands.push_back({k, bs.reg, bl, ix.reg, s});
      break;
    }
  }
  bool changed = false;
  for (const Cand& c : cands) {
    const int d = code[c.def].d.reg;
    // every use of d: a memory base inside the loop, after the definition, in its straight-line run
    bool ok = true;
    size_t last_use = c.def;
    for (size_t k = 0; k < code.size() && ok; ++k) {
      Inst& x = code[k];
      for_each_use(x, [&](Opnd& o) {
        if (o.reg != d) return;
        if (o.kind != Opnd::kInd || k <= c.def || k >= inc) ok = false;
        last_use = std::max(last_use, k);
      });
    }
    for (size_t k = c.def + 1; ok && k <= last_use; ++k) if (ends_straight_line(code[k])) ok = false;
    if (!ok || last_use == c.def) continue;
    // p = base + index * stride before the loop (index = i there), p += stride at its end
    const int p = static_cast<int>(f.vregs.size());
    f.vregs.push_back({Cls::kInt, true});
    std::vector<Inst> pre;
    Opnd base;
    if (c.base_lea != SIZE_MAX) {
      Inst l = code[c.base_lea];
      const int t = static_cast<int>(f.vregs.size());
      f.vregs.push_back({Cls::kInt, true});
      l.d.reg = t;
      pre.push_back(l);
      base.kind = Opnd::kReg;
      base.reg = t;
    } else {
      base.kind = Opnd::kReg;
      base.reg = c.base_reg;
    }
    Opnd iop;
    iop.kind = Opnd::kReg;
    iop.reg = iv;
    if (c.s != 1) {
      const int t = static_cast<int>(f.vregs.size());
      f.vregs.push_back({Cls::kInt, false});
      Inst sh;
      sh.op = Op::kBin;
      sh.sub = static_cast<uint8_t>(Bin::kShl);
      sh.d.kind = Opnd::kReg;
      sh.d.reg = t;
      sh.a = iop;
      sh.b.kind = Opnd::kImm;
      int k = 0;
      while ((int64_t{1} << k) != c.s) ++k;
      sh.b.imm = k;
      pre.push_back(sh);
      iop.reg = t;
    }
    Inst init;
    init.op = Op::kBin;
    init.sub = static_cast<uint8_t>(Bin::kAdd);
    init.d.kind = Opnd::kReg;
    init.d.reg = p;
    init.a = base;
    init.b = iop;
    pre.push_back(init);
    // every access at the same offset k (st[i].b): p starts at base + k and reads at 0
    int64_t common = INT64_MIN;
    bool same = true;
    for (size_t k = c.def + 1; k <= last_use; ++k)
      for_each_use(code[k], [&](Opnd& o) {
        if (o.reg != d) return;
        if (common == INT64_MIN) common = o.imm;
        else if (o.imm != common) same = false;
      });
    if (same && common != 0 && common != INT64_MIN) {
      Inst off = init;
      off.a.reg = p;
      off.b.kind = Opnd::kImm;
      off.b.imm = common;
      pre.push_back(off);
      for (size_t k = c.def + 1; k <= last_use; ++k)
        for_each_use(code[k], [&](Opnd& o) { if (o.reg == d) o.imm = 0; });
    }
    // uses of d -> p; the last one steps p when it reads at offset 0, else an add
    for (size_t k = c.def + 1; k <= last_use; ++k) for_each_use(code[k], [&](Opnd& o) { if (o.reg == d) o.reg = p; });
    code[c.def].d.reg = static_cast<int>(f.vregs.size());  // the old definition: dead now
    f.vregs.push_back(f.vregs[static_cast<size_t>(d)]);
    bool stepped = false;
    bool straight = true;
    for (size_t k = last_use + 1; k < inc; ++k) if (ends_straight_line(code[k])) straight = false;
    if (straight && c.s <= 255) {
      Inst& lu = code[last_use];
      Opnd* last = nullptr;
      int n_in_last = 0;
      for_each_use(lu, [&](Opnd& o) { if (o.reg == p) { last = &o; ++n_in_last; } });
      if (n_in_last == 1 && last->kind == Opnd::kInd && last->imm == 0) {
        last->post = static_cast<int>(c.s);
        stepped = true;
      }
    }
    if (!stepped) {
      Inst st;
      st.op = Op::kBin;
      st.sub = static_cast<uint8_t>(Bin::kAdd);
      st.d.kind = Opnd::kReg;
      st.d.reg = p;
      st.a.kind = Opnd::kReg;
      st.a.reg = p;
      st.b.kind = Opnd::kImm;
      st.b.imm = c.s;
      code.insert(code.begin() + static_cast<std::ptrdiff_t>(inc), st);
      ++inc;
      ++re;
    }
    code.insert(code.begin() + static_cast<std::ptrdiff_t>(rb), pre.begin(), pre.end());
    return true;  // positions moved: the caller rescans
  }
  (void)changed;
  return false;
}

// The counter of a RPTB loop that nothing in the loop reads any more steps once,
// after the loop, by the trip count (RC counts the trips).
void drop_counters(IrFunc& f) {
  auto& code = f.code;
  for (size_t rb = 0; rb < code.size(); ++rb) {
    if (code[rb].op != Op::kRptb) continue;
    size_t re = rb + 1;
    while (re < code.size() && !(code[re].op == Op::kRptbEnd && code[re].nargs == code[rb].label)) ++re;
    if (re >= code.size()) continue;
    size_t inc = re;
    while (inc > rb + 1 && (code[inc - 1].op == Op::kLabel || code[inc - 1].op == Op::kLine)) --inc;
    if (inc <= rb + 1) continue;
    --inc;
    const Inst ci = code[inc];
    if (ci.op != Op::kBin || static_cast<Bin>(ci.sub) != Bin::kAdd || ci.d.kind != Opnd::kReg || !is_reg(ci.a, ci.d.reg) ||
        ci.b.kind != Opnd::kImm || ci.b.imm != 1)
      continue;
    // (only in a straight-line body: labels before the increment may be branch
    // targets, and the block's last instruction must stay inside the block)
    bool read = false;
    for (size_t k = rb + 1; k < re; ++k) {
      if (code[k].op == Op::kBr || code[k].op == Op::kJmp) read = true;
      if (k == inc) continue;
      for_each_use(code[k], [&](Opnd& o) { if (o.reg == ci.d.reg) read = true; });
      if (code[k].d.kind == Opnd::kReg && code[k].d.reg == ci.d.reg) read = true;
    }
    // keep a body of at least one instruction
    size_t others = 0;
    for (size_t k = rb + 1; k < re; ++k)
      if (k != inc && code[k].op != Op::kLabel && code[k].op != Op::kLine) ++others;
    if (read || others == 0) continue;
    Inst after = ci;
    after.b.imm = code[rb].a.imm;
    code.erase(code.begin() + static_cast<std::ptrdiff_t>(inc));
    --re;
    code.insert(code.begin() + static_cast<std::ptrdiff_t>(re + 1), after);
  }
}

// A constant loaded into a register inside a RPTB loop (`w[i] = 7`: LDI 7,R3), whose
// register nothing else defines, is loaded once before the loop.
void hoist_constants(IrFunc& f) {
  auto& code = f.code;
  std::vector<int> defs(f.vregs.size(), 0);
  for (const Inst& i : code) if (i.d.kind == Opnd::kReg) ++defs[static_cast<size_t>(i.d.reg)];
  for (size_t rb = 0; rb < code.size(); ++rb) {
    if (code[rb].op != Op::kRptb) continue;
    size_t re = rb + 1;
    while (re < code.size() && !(code[re].op == Op::kRptbEnd && code[re].nargs == code[rb].label)) ++re;
    for (size_t k = rb + 1; k < re; ++k) {
      Inst& x = code[k];
      if (x.op != Op::kMov || x.d.kind != Opnd::kReg || (x.a.kind != Opnd::kImm && x.a.kind != Opnd::kFImm) ||
          defs[static_cast<size_t>(x.d.reg)] != 1)
        continue;
      bool outside = false;
      for (size_t j = 0; j < code.size(); ++j) {
        if (j > rb && j < re) continue;
        for_each_use(code[j], [&](Opnd& o) { if (o.reg == x.d.reg) outside = true; });
      }
      if (outside) continue;
      Inst h = x;
      code.erase(code.begin() + static_cast<std::ptrdiff_t>(k));
      code.insert(code.begin() + static_cast<std::ptrdiff_t>(rb), h);
      ++rb;
    }
  }
}

}  // namespace

// -O2 strength reduction in RPTB loops: an address base + i * s (s a power of two,
// base loop-invariant) becomes a pointer p = base + i * s set before the loop; the
// last access through it post-increments (*ARn++(s)), so the loop computes no address.
//   for (i = 0; i < 64; i++) s += a[i] * b[i];   ->   LDF *AR1++,R4; MPYF *AR2++,R4; ADDF R4,R2
void strength_reduce(IrFunc& f) {
  g_targets.clear();
  for (const Inst& i : f.code) {
    if (i.op == Op::kBr || i.op == Op::kJmp || i.op == Op::kRptbEnd) {
      if (i.label >= 0 && static_cast<size_t>(i.label) >= g_targets.size()) g_targets.resize(static_cast<size_t>(i.label) + 1, false);
      if (i.label >= 0) g_targets[static_cast<size_t>(i.label)] = true;
    }
    if (i.op == Op::kLabel && i.label >= 0 && static_cast<size_t>(i.label) >= g_targets.size())
      g_targets.resize(static_cast<size_t>(i.label) + 1, false);
  }
  for (bool again = true; again;) {
    again = false;
    for (size_t rb = 0; rb < f.code.size() && !again; ++rb) {
      if (f.code[rb].op != Op::kRptb) continue;
      size_t re = rb + 1;
      while (re < f.code.size() && !(f.code[re].op == Op::kRptbEnd && f.code[re].nargs == f.code[rb].label)) ++re;
      if (re < f.code.size() && reduce_loop(f, rb, re)) again = true;
    }
  }
  remove_dead(f);
  drop_counters(f);
  hoist_constants(f);
  remove_dead(f);
}

void optimize(IrFunc& f, int opt_level) {
  if (opt_level >= 1) fold_loads(f);
  // (not around inline assembly: it may rely on an order or flags this pass cannot see)
  f.schedule = opt_level >= 2 && std::none_of(f.code.begin(), f.code.end(), [](const Inst& i) { return i.op == Op::kAsm; });
  if (opt_level >= 2 && !f.is_interrupt) {
    hoist_invariants(f, true);  // a row base m + i*4 inside the j loop becomes invariant
    strength_reduce(f);
    propagate_constants(f);
    hoist_invariants(f, false);
    reduce_outer(f);
    propagate_constants(f);
    merge_pointers(f);
    rematerialize(f);
    decrement_branches(f);
    remove_dead_counters(f);
    drop_empty(f);
  }
}

}  // namespace c30::cc
