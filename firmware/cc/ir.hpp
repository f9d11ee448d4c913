// c30cc's IR: per function, a linear list of three-address instructions over
// virtual registers (int or float class), with labels and explicit branches.
// Memory operands name a global (+offset), a frame object (+offset) or a
// virtual register holding an address (+offset). lower.cpp produces it,
// regalloc.cpp assigns registers, emit.cpp selects C30 instructions for it.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "cc/cc.hpp"

namespace c30::cc {

enum class Cls : uint8_t { kInt, kFloat };

struct Opnd {
  enum Kind : uint8_t { kNone, kReg, kImm, kFImm, kGlobal, kFrame, kInd } kind = kNone;
  int reg = -1;      // kReg; kInd: the base (virtual) register
  int64_t imm = 0;   // kImm value; kGlobal/kFrame/kInd: word offset
  double f = 0;      // kFImm
  std::string sym;   // kGlobal
  int obj = -1;      // kFrame: frame object index
  int post = 0;      // kInd: after the access the base register steps by `post` (*ARn++(k)); imm is then 0
  bool is_mem() const { return kind == kGlobal || kind == kFrame || kind == kInd; }
};

enum class Op : uint8_t {
  kMov,    // d = a                  (a: reg, imm, fimm or memory; class of d)
  kStore,  // mem d = a              (a: reg)
  kLea,    // d = address of mem a
  kBin,    // d = a <bin> b          (a: reg; b: reg or imm)
  kUn,     // d = <un> a
  kItoF, kUtoF, kFtoI,  // conversions; FtoI truncates toward zero (C)
  kBr,     // if (a <cond> b) goto label   (fcmp: float compare)
  kSetCC,  // d = (a <cond> b)
  kJmp, kLabel,
  kArg,    // push a (arguments are pushed last first)
  kCall,   // d = call sym / call a;  nargs words popped after
  kRet,    // return a (optional)
  kAsm,    // text verbatim
  kRptb,   // -O2: repeat the block up to the matching kRptbEnd a times (imm > 0); label = end label
  kRptbEnd,// the block's last IR instruction was the one before; label = the block's first label
           // (the back edge, for liveness), nargs = the end label
  kLine,   // source line comment (text)
  kDb,     // -O2 counted loop: d = a = the counter; a -= 1, then goto label if a >= 0 (DBU ARn)
};

enum class Bin : uint8_t { kAdd, kSub, kMul24, kMul, kDiv, kMod, kDivU, kModU, kAnd, kOr, kXor, kShl, kSar, kShr,
                           kAddF, kSubF, kMulF, kDivF };
// kNarrowF: an explicit (float) of a float value: the stored precision (below).
enum class Un : uint8_t { kNeg, kNot, kNegF, kNarrowF };
enum class Cond : uint8_t { kEq, kNe, kLt, kLe, kGt, kGe, kLo, kLs, kHi, kHs };

inline bool is_helper(Bin b) { return b == Bin::kMul || b == Bin::kDiv || b == Bin::kMod || b == Bin::kDivU || b == Bin::kModU || b == Bin::kDivF; }
Cond negate(Cond c);
Cond swap_operands(Cond c);
const char* cond_name(Cond c);

struct Inst {
  Op op = Op::kMov;
  Opnd d, a, b;
  uint8_t sub = 0;      // Bin / Un / Cond
  bool fcmp = false;    // kBr / kSetCC on floats
  int label = -1;       // kBr, kJmp, kLabel
  std::string text;     // kCall symbol, kAsm, kLine
  int nargs = 0;        // kCall
  Cls cls = Cls::kInt;  // kStore/kArg/kRet value class, kCall result class
  bool vol = false;     // kMov from memory: a volatile object (never moved or folded)
};

struct VReg {
  Cls cls = Cls::kInt;
  bool ptr = false;  // holds an address: prefer an AR
  bool counter = false;  // a kDb counter: an AR or the frame, never R0-R7
};

struct FrameObj {
  int size = 1;
  int offset = 0;      // from AR3 (params negative)
  bool fixed = false;  // a parameter slot
};

// A `for (i = c0; i < c1; i++)` loop lowering could count: `counter = c1 - c0 - 1` was
// set right after `i = c0`; decrement_branches may turn the back branch into kDb.
struct CountedLoop {
  int body = -1;     // the body's label (the back branch's target)
  int index = -1;    // i's vreg
  int64_t bound = 0; // c1
  int counter = -1;  // the counter's vreg
};

struct IrFunc {
  std::string name;    // assembly name
  bool is_global = true, is_interrupt = false;
  int vector = -1;
  std::vector<Inst> code;
  std::vector<VReg> vregs;
  std::vector<FrameObj> frame;
  Loc loc;
  bool has_call = false;
  bool schedule = false;  // -O2: emit.cpp runs schedule() over the function's lines
  std::vector<CountedLoop> counted;  // -O2: set by lower.cpp
};

struct IrUnit {
  std::vector<IrFunc> funcs;
  std::vector<std::string> data;  // assembly lines of .data/.bss (globals, strings)
  std::set<std::string> data_refs;  // symbols those words name (the emitter declares the undefined ones .ref)
};

// (Source lines are always lowered as kLine markers; EmitOptions says what to print.)
struct LowerOptions {
  int opt_level = 1;
  bool fast_mpyi = false;  // int * int with MPYI (24-bit operands) instead of __mpyi
};

IrUnit lower(Context& ctx, const Program& prog, const LowerOptions& opt);

// IR optimisations before allocation (optimize.cpp): memory operands folded into their one use.
void optimize(IrFunc& f, int opt_level);
// -O2 loop passes (loops.cpp): rptb_only picks RPTB blocks, else branching loops.
void hoist_invariants(IrFunc& f, bool rptb_only);
void reduce_outer(IrFunc& f);
void merge_pointers(IrFunc& f);
void propagate_constants(IrFunc& f);
void remove_dead_counters(IrFunc& f);
void rematerialize(IrFunc& f);
void drop_empty(IrFunc& f);  // the kLine instructions with no text the passes left
void decrement_branches(IrFunc& f);  // counted branching loops -> kDb (DBU ARn)

// Register allocation: for each virtual register, a physical register or a
// spill frame object (the function gains frame objects for spills).
struct Allocation {
  std::vector<int> reg;    // per vreg: physical register or -1
  std::vector<int> spill;  // per vreg: frame object or -1
  // per vreg: for a spilled address constant (its only definition a kLea of a
  // global, never stepped), the index of that kLea, else -1: its uses read the
  // pool word the kLea would load, so the value needs no frame slot and its
  // definition no store (rematerialised)
  std::vector<int> remat;
  std::vector<bool> used;  // per physical register
  std::vector<bool> used_float;  // per physical register: ever holds a float
};
Allocation allocate(IrFunc& f, int opt_level);

// -O2 post-pass over one function's assembly lines (schedule.cpp): reordering against
// register conflicts, parallel load/store pairs, delayed branches.
void schedule(std::vector<std::string>& lines);

// Assembly for one unit.
struct EmitOptions {
  bool source_comments = true;  // kLine as "; file:line: text"
  bool line_info = false;       // -g: kLine as .file/.line, functions in .func/.endfunc
};
std::string emit(const IrUnit& unit, std::vector<Allocation>& allocs, const EmitOptions& options = {});

}  // namespace c30::cc
