// Register allocation: liveness over basic blocks (iterative dataflow), one
// live interval per virtual register over the linear code, then linear scan
// (Poletto & Sarkar). An interval live across a call (or a runtime helper)
// gets a callee-saved register; when none is free the cheapest interval moves
// to a register that has been free all its life, or is spilled to a frame
// slot (emit.cpp reloads through the scratch registers), or, for an address
// constant, to its pool word (mark_rematerialised). At -O0 every virtual
// register is spilled.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "cc/ir.hpp"
#include "cc/target.hpp"

namespace c30::cc {
namespace {

void uses_defs(const Inst& i, std::vector<int>& uses, std::vector<int>& defs) {
  auto use = [&](const Opnd& o) { if (o.kind == Opnd::kReg || o.kind == Opnd::kInd) uses.push_back(o.reg); };
  use(i.a);
  use(i.b);
  if (i.d.kind == Opnd::kInd) uses.push_back(i.d.reg);
  else if (i.d.kind == Opnd::kReg) defs.push_back(i.d.reg);
}

bool is_call(const Inst& i) { return i.op == Op::kCall || (i.op == Op::kBin && is_helper(static_cast<Bin>(i.sub))); }

// A spilled value that is an address constant (defined once, by a kLea of a
// global, and never stepped by a post-modify) is read from its pool word
// where it is used: storing it to a frame slot first would cost a store and
// save nothing (`LDI @LC4,R0` reads as fast as `LDI *+AR3(1),R0`). Loop
// hoisting makes such values: &adaptive[0] out of a loop that calls.
void mark_rematerialised(IrFunc& f, Allocation& al) {
  const size_t nv = f.vregs.size();
  std::vector<int> defs(nv, 0), lea_at(nv, -1);
  std::vector<bool> stepped(nv, false);
  for (size_t k = 0; k < f.code.size(); ++k) {
    const Inst& i = f.code[k];
    for (const Opnd* o : {&i.a, &i.b, &i.d}) {
      if (o->kind == Opnd::kInd && o->post != 0 && o->reg >= 0) stepped[static_cast<size_t>(o->reg)] = true;
    }
    if (i.d.kind != Opnd::kReg || i.d.reg < 0) continue;
    const size_t v = static_cast<size_t>(i.d.reg);
    ++defs[v];
    if (i.op == Op::kLea && i.a.kind == Opnd::kGlobal) lea_at[v] = static_cast<int>(k);
  }
  for (size_t v = 0; v < nv; ++v) {
    if (al.spill[v] < 0 || defs[v] != 1 || lea_at[v] < 0 || stepped[v] || f.vregs[v].cls == Cls::kFloat) continue;
    al.remat[v] = lea_at[v];
    f.frame[static_cast<size_t>(al.spill[v])].size = 0;  // no word in the frame
  }
}

}  // namespace

Allocation allocate(IrFunc& f, int opt_level) {
  const size_t n = f.code.size();
  const size_t nv = f.vregs.size();
  Allocation al;
  al.reg.assign(nv, -1);
  al.spill.assign(nv, -1);
  al.remat.assign(nv, -1);
  al.used.assign(kNumRegs, false);
  al.used_float.assign(kNumRegs, false);

  // ---- basic blocks
  std::map<int, size_t> label_at;
  for (size_t i = 0; i < n; ++i) if (f.code[i].op == Op::kLabel) label_at[f.code[i].label] = i;
  std::vector<size_t> starts;
  for (size_t i = 0; i < n; ++i) {
    if (i == 0 || f.code[i].op == Op::kLabel) starts.push_back(i);
    else {
      const Op p = f.code[i - 1].op;
      if (p == Op::kBr || p == Op::kJmp || p == Op::kRet || p == Op::kRptbEnd || p == Op::kDb) starts.push_back(i);
    }
  }
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  const size_t nb = starts.size();
  std::vector<size_t> ends(nb);
  std::map<size_t, size_t> block_of_start;
  for (size_t b = 0; b < nb; ++b) {
    ends[b] = b + 1 < nb ? starts[b + 1] : n;
    block_of_start[starts[b]] = b;
  }
  std::vector<std::vector<size_t>> succ(nb);
  for (size_t b = 0; b < nb; ++b) {
    if (ends[b] == starts[b]) continue;
    const Inst& last = f.code[ends[b] - 1];
    auto to_label = [&](int l) {
      auto it = label_at.find(l);
      if (it != label_at.end()) succ[b].push_back(block_of_start[it->second]);
    };
    if (last.op == Op::kJmp) to_label(last.label);
    else if (last.op == Op::kRet && ends[b] < n) {
      // a kRet inside the body is followed by a jump to the epilogue
      succ[b].push_back(b + 1);
    } else {
      if (last.op == Op::kBr || last.op == Op::kRptbEnd || last.op == Op::kDb) to_label(last.label);  // RPTB: the back edge
      if (b + 1 < nb) succ[b].push_back(b + 1);
    }
  }
  // ---- liveness
  std::vector<std::set<int>> use(nb), def(nb), in(nb), out(nb);
  for (size_t b = 0; b < nb; ++b) {
    for (size_t i = starts[b]; i < ends[b]; ++i) {
      std::vector<int> u, d;
      uses_defs(f.code[i], u, d);
      for (int v : u) if (!def[b].count(v)) use[b].insert(v);
      for (int v : d) def[b].insert(v);
    }
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = nb; b-- > 0;) {
      std::set<int> o;
      for (size_t s : succ[b]) o.insert(in[s].begin(), in[s].end());
      std::set<int> i2 = use[b];
      for (int v : o) if (!def[b].count(v)) i2.insert(v);
      if (o != out[b] || i2 != in[b]) { out[b] = std::move(o); in[b] = std::move(i2); changed = true; }
    }
  }
  // ---- intervals
  std::vector<long> start(nv, -1), end(nv, -1);
  auto touch = [&](int v, long p) {
    if (v < 0) return;
    const size_t k = static_cast<size_t>(v);
    if (start[k] < 0 || p < start[k]) start[k] = p;
    if (p > end[k]) end[k] = p;
  };
  for (size_t b = 0; b < nb; ++b) {
    for (int v : in[b]) touch(v, static_cast<long>(starts[b]));
    for (int v : out[b]) touch(v, static_cast<long>(ends[b]) - 1 + 1);  // live past the last instruction
    for (size_t i = starts[b]; i < ends[b]; ++i) {
      std::vector<int> u, d;
      uses_defs(f.code[i], u, d);
      for (int v : u) touch(v, static_cast<long>(i));
      for (int v : d) touch(v, static_cast<long>(i));
    }
  }
  std::vector<long> calls;
  for (size_t i = 0; i < n; ++i) if (is_call(f.code[i])) calls.push_back(static_cast<long>(i));
  auto crosses_call = [&](size_t v) {
    for (long c : calls) if (start[v] < c && end[v] > c) return true;
    return false;
  };

  auto spill = [&](size_t v) {
    // a float spills all 40 bits (STF + STI of the mantissa word): where the
    // allocator puts a value must not change what it is
    FrameObj o;
    if (f.vregs[v].cls == Cls::kFloat) o.size = 2;
    f.frame.push_back(o);
    al.spill[v] = static_cast<int>(f.frame.size() - 1);
    al.reg[v] = -1;
  };

  std::vector<size_t> order;
  for (size_t v = 0; v < nv; ++v) if (start[v] >= 0) order.push_back(v);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return start[a] < start[b] || (start[a] == start[b] && a < b); });

  if (opt_level == 0) {
    for (size_t v : order) spill(v);
    return al;
  }

  // ---- spill weights: each use or definition counts 10^depth (depth = loops around
  // it, from back edges in the linear code), so a value used in a loop stays in a
  // register before one used twice outside
  std::vector<int> depth(n + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Inst& ci = f.code[i];
    if (ci.op != Op::kBr && ci.op != Op::kJmp && ci.op != Op::kRptbEnd && ci.op != Op::kDb) continue;
    auto it = label_at.find(ci.label);
    if (it == label_at.end() || it->second > i) continue;
    for (size_t k = it->second; k <= i; ++k) ++depth[k];
  }
  std::vector<double> weight(nv, 0.0);
  for (size_t i = 0; i < n; ++i) {
    std::vector<int> u, d;
    uses_defs(f.code[i], u, d);
    const double w = std::pow(10.0, std::min(depth[i], 4));
    for (int v : u) weight[static_cast<size_t>(v)] += w;
    for (int v : d) weight[static_cast<size_t>(v)] += w;
  }
  // cost of keeping v out of a register, per instruction of its interval: the
  // cheapest to spill is the one used least often for the registers it blocks
  auto spill_cost = [&](size_t v) { return weight[v] / static_cast<double>(end[v] - start[v] + 4); };

  // the registers v may live in, in order of preference
  auto pool_of = [&](size_t v) {
    const VReg& vr = f.vregs[v];
    const bool across = crosses_call(v);
    std::vector<int> pool;
    auto append = [&](const auto& arr) { for (int r : arr) pool.push_back(r); };
    if (vr.cls == Cls::kFloat) {
      if (!across) append(Target::kCallerFloat);
      append(Target::kCalleeFloat);
    } else if (vr.counter) {
      // DB counts in an AR only (else emit.cpp falls back to SUBI and BGE on the frame slot)
      if (!across) append(Target::kCallerAr);
      append(Target::kCalleeAr);
    } else if (vr.ptr) {
      // an address belongs in an AR (*+ARn(d) needs no copy to AR0): every AR before any R
      if (!across) append(Target::kCallerAr);
      append(Target::kCalleeAr);
      if (!across) append(Target::kCallerExt);
      append(Target::kCalleeExt);
    } else {
      if (!across) append(Target::kCallerInt);
      append(Target::kCalleeInt);
    }
    return pool;
  };

  std::vector<bool> busy(kNumRegs, false);
  // the last instruction at which each register holds a value so far: a
  // register no interval has touched since an interval's start could have
  // held that interval from its start
  std::vector<long> last_end(kNumRegs, -1);
  std::vector<size_t> active;
  for (size_t v : order) {
    // expire: an interval that ends where v starts gives v its register (the
    // instruction reads its sources before it writes: `ADDF R2,R2` for d = a + b)
    for (auto it = active.begin(); it != active.end();) {
      if (end[*it] < start[v] || (end[*it] == start[v] && end[*it] > start[*it])) {
        busy[static_cast<size_t>(al.reg[*it])] = false;
        it = active.erase(it);
      } else {
        ++it;
      }
    }
    const VReg& vr = f.vregs[v];
    const std::vector<int> pool = pool_of(v);
    int chosen = -1;
    for (int r : pool) if (!busy[static_cast<size_t>(r)]) { chosen = r; break; }
    if (chosen < 0) {
      // spill the cheapest of v and the active intervals whose register fits v
      size_t victim = v;
      double cheapest = spill_cost(v);
      for (size_t a : active) {
        const int r = al.reg[a];
        if (std::find(pool.begin(), pool.end(), r) == pool.end()) continue;
        const double c = spill_cost(a);
        if (c < cheapest || (c == cheapest && end[a] > end[victim])) { cheapest = c; victim = a; }
      }
      if (victim == v) { spill(v); continue; }
      chosen = al.reg[victim];
      // rather than spill the victim, move it to a register of its own pool
      // that has been free for its whole life so far (an integer in R4 to a
      // free AR6, so that a float can have R4)
      int moved = -1;
      for (int r : pool_of(victim)) {
        const size_t k = static_cast<size_t>(r);
        if (r != chosen && !busy[k] && last_end[k] < start[victim]) { moved = r; break; }
      }
      if (moved >= 0) {
        al.reg[victim] = moved;
        busy[static_cast<size_t>(moved)] = true;
        al.used[static_cast<size_t>(moved)] = true;
        if (f.vregs[victim].cls == Cls::kFloat) al.used_float[static_cast<size_t>(moved)] = true;
        last_end[static_cast<size_t>(moved)] = std::max(last_end[static_cast<size_t>(moved)], end[victim]);
      } else {
        spill(victim);
        active.erase(std::find(active.begin(), active.end(), victim));
      }
    }
    al.reg[v] = chosen;
    busy[static_cast<size_t>(chosen)] = true;
    last_end[static_cast<size_t>(chosen)] = std::max(last_end[static_cast<size_t>(chosen)], end[v]);
    al.used[static_cast<size_t>(chosen)] = true;
    if (vr.cls == Cls::kFloat) al.used_float[static_cast<size_t>(chosen)] = true;
    active.push_back(v);
  }
  mark_rematerialised(f, al);
  return al;
}

}  // namespace c30::cc
