// IR optimisations between lowering and register allocation (-O1 and up).
//
// fold_loads: a value loaded from memory and used once, later in the same
// basic block with no store, call or label in between (and no change of the
// address register), becomes that instruction's memory operand (the C30's G format
// reads *+ARn(d) or @global directly: `MPYF *+AR1(12),R4`). The count of
// instructions is the same as LDF + MPYF3, but the temporary needs no
// register, so fewer long-lived values are pushed out to the frame.
//   t7 = *(v2+12); t8 = t7 * t5   ->   t8 = *(v2+12) * t5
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
      } else if (is_reg(use.a, t) && (b == Bin::kSub || b == Bin::kSubF) && !is_reg(use.b, t)) {
        use.a = ld.a;  // emit: LDF mem,d; SUBF b,d (or SUBRF mem,d when d is b)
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

void optimize(IrFunc& f, int opt_level) {
  if (opt_level >= 1) fold_loads(f);
}

}  // namespace c30::cc
