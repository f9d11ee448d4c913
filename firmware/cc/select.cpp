// Instruction selection (the emitter's first half, emitter.hpp): IR +
// allocation -> C30 instruction lines. Each IR instruction becomes the
// shortest C30 sequence for its operands: the 2-operand form when the
// destination is the first source, the 3-operand form for two registers,
// G-format sources (immediate, direct @global, indirect *+ARn(d)) folded in
// where the instruction allows them. Constants that do not fit an immediate
// field go to the constant pool (emit.cpp) and are read by direct addressing
// (small memory model: DP is the data page). Scratch registers R0, R1, AR0
// (target.hpp) carry spilled values and addresses within one instruction.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>

#include "arith/formats.hpp"
#include "cc/ir.hpp"
#include "cc/target.hpp"

#include "cc/emitter.hpp"

namespace c30::cc::emitter {

namespace {

bool short_float_ok(double v, std::string& text) {
  if (v == 0.0) { text = "0.0"; return true; }
  const double a = std::fabs(v);
  if (a < 0.0078125 || a >= 256.0) return false;
  const auto e = c30::encode_short(v);
  if (c30::short_to_double(static_cast<uint16_t>(e.word)) != v) return false;
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  text = b;
  if (text.find('.') == std::string::npos && text.find('e') == std::string::npos) text += ".0";
  return true;
}

}  // namespace

// ------------------------------------------------------------ operands
int Emitter::phys(const Opnd& o) const { return o.kind == Opnd::kReg ? al_->reg[static_cast<size_t>(o.reg)] : -1; }

int Emitter::spill_obj(int v) const { return al_->spill[static_cast<size_t>(v)]; }

// *+ARn(k) for any k (large k through AR0)
std::string Emitter::disp(int ar, int64_t k) {
  if (k == 0) return std::string("*") + reg_name(ar);
  if (k > 0 && k <= Target::kMaxDisplacement) return std::string("*+") + reg_name(ar) + "(" + std::to_string(k) + ")";
  if (k < 0 && -k <= Target::kMaxDisplacement) return std::string("*-") + reg_name(ar) + "(" + std::to_string(-k) + ")";
  if (ar != kAR0) ins("LDI", std::string(reg_name(ar)) + ",AR0");
  ins("ADDI", imm_text(k, ImmKind::kSigned) + ",AR0");
  return "*AR0";
}

std::string Emitter::slot(int obj, int64_t off) { return disp(kAR3, f_->frame[static_cast<size_t>(obj)].offset + off); }

std::string Emitter::mem(const Opnd& m) {
  switch (m.kind) {
    case Opnd::kGlobal: {
      refs_.insert(m.sym);
      std::string s = "@" + m.sym;
      if (m.imm > 0) s += "+" + std::to_string(m.imm);
      else if (m.imm < 0) s += std::to_string(m.imm);
      return s;
    }
    case Opnd::kFrame: return slot(m.obj, m.imm);
    case Opnd::kInd: {
      Opnd base;
      base.kind = Opnd::kReg;
      base.reg = m.reg;
      const int r = phys(base);
      if (m.post != 0) {
        if (r >= kAR0 && r <= kAR7) return std::string("*") + reg_name(r) + "++" + (m.post == 1 ? "" : "(" + std::to_string(m.post) + ")");
        post_.push_back(m);  // not in an AR: read through AR0, step the base after the instruction
      }
      if (r >= kAR0 && r <= kAR7) return disp(r, m.imm);
      ins("LDI", src(base, ImmKind::kSigned, Cls::kInt) + ",AR0");
      return disp(kAR0, m.imm);
    }
    default: return "?";
  }
}

std::string Emitter::imm_text(int64_t v, ImmKind k) {
  const int32_t s = static_cast<int32_t>(static_cast<uint32_t>(v & 0xFFFFFFFF));
  if (k == ImmKind::kSigned && s >= -32768 && s <= 32767) return std::to_string(s);
  if (k == ImmKind::kUnsigned && s >= 0 && s <= 65535) return std::to_string(s);
  return "@" + pool(hex32(static_cast<uint32_t>(s)));
}

std::string Emitter::fimm_text(double v) {
  std::string t;
  if (short_float_ok(v, t)) return t;
  return "@" + pool(hex32(c30::encode_single(v).word));
}

// A spilled float holds 40 bits in two words: the single (exponent, sign,
// 23 fraction bits) and the mantissa word; LDF then LDI brings all back.
bool Emitter::spilled_float(const Opnd& o) const {
  return o.kind == Opnd::kReg && phys(o) < 0 && f_->vregs[static_cast<size_t>(o.reg)].cls == Cls::kFloat;
}

std::string Emitter::reload(const Opnd& o, int r) {
  const int obj = spill_obj(o.reg);
  const std::string w0 = slot(obj, 0);
  ins("LDF", w0 + "," + reg_name(r));
  const std::string w1 = slot(obj, 1);
  ins("LDI", w1 + "," + reg_name(r));
  return reg_name(r);
}

// A G-format source: register, immediate, direct or indirect. A spilled
// float is no memory operand (STF kept only 32 of its 40 bits): it is
// reloaded into `scratch`.
std::string Emitter::src(const Opnd& o, ImmKind k, Cls c, int scratch) {
  switch (o.kind) {
    case Opnd::kReg: {
      const int r = phys(o);
      if (r >= 0) return reg_name(r);
      if (spilled_float(o)) return reload(o, scratch);
      if (const Inst* l = remat_lea(o.reg)) return global_address_word(l->a);
      return slot(spill_obj(o.reg));
    }
    case Opnd::kImm:
      if (c == Cls::kFloat) return fimm_text(static_cast<double>(o.imm));
      return imm_text(o.imm, k);
    case Opnd::kFImm: return fimm_text(o.f);
    default: return mem(o);
  }
}

// Does operand text s name register r (as a whole word: AR3 does not name R3)?
bool Emitter::mentions(const std::string& s, const std::string& r) {
  for (size_t p = s.find(r); p != std::string::npos; p = s.find(r, p + 1)) {
    const bool left = p == 0 || !std::isalnum(static_cast<unsigned char>(s[p - 1]));
    const size_t e = p + r.size();
    const bool right = e >= s.size() || !std::isalnum(static_cast<unsigned char>(s[e]));
    if (left && right) return true;
  }
  return false;
}

bool Emitter::is_register_text(const std::string& s) { return !s.empty() && s[0] != '*' && s[0] != '@' && (s[0] == 'R' || s[0] == 'A'); }

// An indirect operand the three-operand (T format) instructions take: the
// 8-bit mode field, whose displacement is 0 or 1 or an index register
// (c30-facts.md §4.2, "T-format and parallel operands"). The forms mem() writes.
bool Emitter::is_three_operand_indirect(const std::string& s) {
  static const std::regex kForm(
      R"(\*AR[0-7]|\*(\+\+|--|\+|-)AR[0-7](\((0|1|IR0|IR1)\))?|\*AR[0-7](\+\+|--)(\((0|1|IR0|IR1)\))?)");
  return std::regex_match(s, kForm);
}

std::string Emitter::in_reg(const Opnd& o, Cls c, int scratch, ImmKind k) {
  const int r = phys(o);
  if (r >= 0) return reg_name(r);
  if (spilled_float(o)) return reload(o, scratch);
  ins(c == Cls::kFloat ? "LDF" : "LDI", src(o, k, c) + "," + reg_name(scratch));
  return reg_name(scratch);
}

// destination register (scratch when spilled) and its write-back
std::string Emitter::dst(const Opnd& d, int scratch) {
  const int r = phys(d);
  return r >= 0 ? reg_name(r) : reg_name(scratch);
}

void Emitter::commit(const Opnd& d, const std::string& reg_text, Cls c) {
  if (phys(d) >= 0) return;
  if (remat_lea(d.reg)) return;  // read from its pool word where used
  const int obj = spill_obj(d.reg);
  if (c == Cls::kFloat && f_->vregs[static_cast<size_t>(d.reg)].cls == Cls::kFloat) {
    const std::string w0 = slot(obj, 0);
    ins("STF", reg_text + "," + w0);
    const std::string w1 = slot(obj, 1);
    ins("STI", reg_text + "," + w1);
    return;
  }
  ins(c == Cls::kFloat ? "STF" : "STI", reg_text + "," + slot(obj));
}

Cls Emitter::cls(const Opnd& d) const { return d.kind == Opnd::kReg ? f_->vregs[static_cast<size_t>(d.reg)].cls : Cls::kInt; }

// ------------------------------------------------------------ instructions
void Emitter::inst(const Inst& i, bool last) {
  inst_body(i, last);
  for (const Opnd& m : post_) {
    Opnd base;
    base.kind = Opnd::kReg;
    base.reg = m.reg;
    const int r = phys(base);
    if (r >= 0) ins("ADDI", std::to_string(m.post) + "," + reg_name(r));
    else {
      const std::string sl = slot(spill_obj(m.reg));
      ins("LDI", sl + ",R0");
      ins("ADDI", std::to_string(m.post) + ",R0");
      ins("STI", "R0," + sl);
    }
  }
  post_.clear();
}

void Emitter::inst_body(const Inst& i, bool last) {
  switch (i.op) {
    case Op::kLabel: line(label_name(i.label) + ":"); return;
    case Op::kLine: source_line(i.text); return;
    case Op::kAsm: line(i.text); return;
    case Op::kJmp: ins("B", label_name(i.label)); return;
    case Op::kRptb:
      // RC = count - 1; RPTB sets RS to the next instruction and RE to the end label
      ins("LDI", imm_text(i.a.imm - 1, ImmKind::kSigned) + ",RC");
      ins("RPTB", label_name(i.label));
      return;
    case Op::kRptbEnd: finish_repeat(label_name(i.nargs)); return;
    case Op::kMov: mov(i); return;
    case Op::kStore: {
      const std::string a = in_reg(i.a, i.cls, kR0);
      ins(i.cls == Cls::kFloat ? "STF" : "STI", a + "," + mem(i.d));
      return;
    }
    case Op::kLea: lea(i); return;
    case Op::kBin: binop(i); return;
    case Op::kUn: {
      const Cls c = cls(i.d);
      const std::string a = src(i.a, ImmKind::kSigned, c);
      const std::string d = dst(i.d, kR0);
      const Un u = static_cast<Un>(i.sub);
      if (u == Un::kNarrowF) {
        // The 8 low mantissa bits cleared, as STF drops them: ANDN is an integer
        // operation on the low 32 bits, so the exponent byte stays.
        ins("LDF", a + "," + d);
        ins("ANDN", "255," + d);
      } else {
        ins(u == Un::kNeg ? "NEGI" : u == Un::kNot ? "NOT" : "NEGF", a + "," + d);
      }
      commit(i.d, d, c);
      return;
    }
    case Op::kItoF: case Op::kUtoF: {
      const std::string a = src(i.a, ImmKind::kSigned, Cls::kInt);
      const std::string d = dst(i.d, kR0);
      ins("FLOAT", a + "," + d);
      if (i.op == Op::kUtoF) {
        // FLOAT reads the word as signed: add 2^32 when it came out negative
        ins("LDFU", "0.0,R1");
        ins("LDFLT", "@" + pool(hex32(c30::encode_single(4294967296.0).word)) + ",R1");
        ins("ADDF", "R1," + d);
      }
      commit(i.d, d, Cls::kFloat);
      return;
    }
    case Op::kFtoI: {
      // C truncates toward zero; FIX rounds toward minus infinity (TI-UG 13-111):
      // x >= 0 ? fix(x) : -fix(-x). -fix(-x) is formed as ~fix(-x - 1), since
      // fix(y - 1) = fix(y) - 1 and -n = ~(n - 1): the plain -fix(-x) saturated
      // for x = -2^31 (fix(2^31) = 0x7FFFFFFF, negated 0x80000001). -x - 1 is
      // exact in extended precision, or floored to a grid that holds every
      // integer, so its fix is still fix(-x) - 1.
      const std::string a = in_reg(i.a, Cls::kFloat, kR0);
      ins("NEGF", a + ",R1");
      ins("SUBF", "1.0,R1");
      ins("FIX", "R1,R1");
      ins("NOT", "R1,R1");
      ins("FIX", a + ",R0");
      ins("LDILT", "R1,R0");
      const int r = phys(i.d);
      if (r >= 0) ins("LDI", std::string("R0,") + reg_name(r));
      else commit(i.d, "R0", Cls::kInt);
      return;
    }
    case Op::kDb: {
      // DBU: ARn -= 1 (24 bits), branch while ARn >= 0; schedule() makes it DBD
      const int r = phys(i.a);
      const std::string l = label_name(i.label);
      if (r >= kAR0 && r <= kAR7) {
        ins("DB", std::string(reg_name(r)) + "," + l);
      } else {
        // no AR was free: the count in its frame slot (it stays below 2^23, so the
        // 32-bit SUBI and BGE agree with DB's 24-bit test)
        const std::string sl = r >= 0 ? reg_name(r) : slot(spill_obj(i.a.reg));
        if (r >= 0) {
          ins("SUBI", "1," + sl);
        } else {
          ins("LDI", sl + ",R0");
          ins("SUBI", "1,R0");
          ins("STI", "R0," + sl);
          ins("CMPI", "0,R0");
        }
        ins("BGE", l);
      }
      return;
    }
    case Op::kBr: {
      compare(i);
      ins(std::string("B") + cond_name(static_cast<Cond>(i.sub)), label_name(i.label));
      return;
    }
    case Op::kSetCC: {
      compare(i);
      const std::string d = dst(i.d, kR0);
      ins("LDIU", "0," + d);
      ins(std::string("LDI") + cond_name(static_cast<Cond>(i.sub)), "1," + d);
      commit(i.d, d, Cls::kInt);
      return;
    }
    case Op::kArg: {
      const std::string a = in_reg(i.a, i.cls, kR0);
      ins(i.cls == Cls::kFloat ? "PUSHF" : "PUSH", a);
      return;
    }
    case Op::kCall: {
      if (!i.text.empty()) { ins("CALL", i.text); refs_.insert(i.text); }
      else ins("CALLU", in_reg(i.a, Cls::kInt, kR0));
      if (i.nargs > 0) ins("SUBI", std::to_string(i.nargs) + ",SP");
      if (i.d.kind == Opnd::kReg) result_from_r0(i.d, i.cls);
      return;
    }
    case Op::kRet: {
      if (i.a.kind != Opnd::kNone) {
        const int r = phys(i.a);
        if (r != kR0) {
          const std::string a = src(i.a, ImmKind::kSigned, i.cls, kR0);
          if (a != "R0") ins(i.cls == Cls::kFloat ? "LDF" : "LDI", a + ",R0");
        }
      }
      if (last) epilogue();
      return;
    }
  }
}

void Emitter::result_from_r0(const Opnd& d, Cls c) {
  const int r = phys(d);
  if (r >= 0) ins(c == Cls::kFloat ? "LDF" : "LDI", std::string("R0,") + reg_name(r));
  else commit(d, "R0", c);
}

void Emitter::compare(const Inst& i) {
  const Cls c = i.fcmp ? Cls::kFloat : Cls::kInt;
  const std::string a = in_reg(i.a, c, kR0);
  const std::string b = src(i.b, ImmKind::kSigned, c);
  ins(i.fcmp ? "CMPF" : "CMPI", b + "," + a);
}

void Emitter::mov(const Inst& i) {
  const Cls c = cls(i.d);
  const int r = phys(i.d);
  if (r >= 0) {
    if (i.a.kind == Opnd::kReg && phys(i.a) == r) return;
    const std::string a = src(i.a, ImmKind::kSigned, c, r);
    if (a != reg_name(r)) ins(c == Cls::kFloat ? "LDF" : "LDI", a + "," + reg_name(r));
    return;
  }
  const std::string a = in_reg(i.a, c, kR0);
  commit(i.d, a, c);
}

// The pool word holding the address of global operand m (sym + offset).
std::string Emitter::global_address_word(const Opnd& m) {
  std::string v = m.sym;
  refs_.insert(m.sym);
  if (m.imm > 0) v += "+" + std::to_string(m.imm);
  else if (m.imm < 0) v += std::to_string(m.imm);
  return "@" + pool(v);
}

// The kLea that defines spilled vreg v, if v is rematerialised (regalloc.cpp).
const Inst* Emitter::remat_lea(int v) const {
  if (v < 0 || al_->remat.empty()) return nullptr;
  const int k = al_->remat[static_cast<size_t>(v)];
  return k < 0 ? nullptr : &f_->code[static_cast<size_t>(k)];
}

void Emitter::lea(const Inst& i) {
  const std::string d = dst(i.d, kR0);
  const Opnd& m = i.a;
  if (m.kind == Opnd::kGlobal) {
    if (i.d.kind == Opnd::kReg && remat_lea(i.d.reg)) return;  // its uses read the pool word
    ins("LDI", global_address_word(m) + "," + d);
  } else {
    std::string base;
    int64_t k = m.imm;
    if (m.kind == Opnd::kFrame) {
      base = "AR3";
      k += f_->frame[static_cast<size_t>(m.obj)].offset;
    } else {
      Opnd b;
      b.kind = Opnd::kReg;
      b.reg = m.reg;
      base = src(b, ImmKind::kSigned, Cls::kInt);
    }
    if (base != d) ins("LDI", base + "," + d);
    if (k != 0) ins("ADDI", imm_text(k, ImmKind::kSigned) + "," + d);
  }
  commit(i.d, d, Cls::kInt);
}

void Emitter::binop(const Inst& i) {
  const Bin op = static_cast<Bin>(i.sub);
  const Cls c = cls(i.d);
  if (is_helper(op)) {
    const char* name = op == Bin::kMul ? "__mpyi" : op == Bin::kDiv ? "__divi" : op == Bin::kMod ? "__modi"
                     : op == Bin::kDivU ? "__divu" : op == Bin::kModU ? "__modu" : "__divf";
    const char* ld = c == Cls::kFloat ? "LDF" : "LDI";
    const std::string a = src(i.a, ImmKind::kSigned, c);
    if (a != "R0") ins(ld, a + ",R0");
    ins(ld, src(i.b, ImmKind::kSigned, c) + ",R1");
    ins("CALL", name);
    refs_.insert(name);
    result_from_r0(i.d, c);
    return;
  }
  const char* mn = nullptr;
  ImmKind k = ImmKind::kSigned;
  switch (op) {
    case Bin::kAdd: mn = "ADDI"; break;
    case Bin::kSub: mn = "SUBI"; break;
    case Bin::kMul24: mn = "MPYI"; break;
    case Bin::kAnd: mn = "AND"; k = ImmKind::kUnsigned; break;
    case Bin::kOr: mn = "OR"; k = ImmKind::kUnsigned; break;
    case Bin::kXor: mn = "XOR"; k = ImmKind::kUnsigned; break;
    case Bin::kShl: mn = "LSH"; break;
    case Bin::kSar: mn = "ASH"; break;
    case Bin::kShr: mn = "LSH"; break;
    case Bin::kAddF: mn = "ADDF"; k = ImmKind::kFloat; break;
    case Bin::kSubF: mn = "SUBF"; k = ImmKind::kFloat; break;
    case Bin::kMulF: mn = "MPYF"; k = ImmKind::kFloat; break;
    default: mn = "?"; break;
  }
  const char* ld = c == Cls::kFloat ? "LDF" : "LDI";
  if (i.a.is_mem() && (op == Bin::kSub || op == Bin::kSubF)) {
    // d = mem - b: SUBRF mem,d when d holds b, else load d first (b must not read d)
    const std::string d = dst(i.d, kR0);
    std::string b = src(i.b, k, c);
    if (mentions(b, "AR0") && i.a.kind != Opnd::kGlobal) {  // a's address may need AR0 too
      ins(ld, b + ",R1");
      b = "R1";
    }
    if (b == d) {
      ins(op == Bin::kSub ? "SUBRI" : "SUBRF", mem(i.a) + "," + d);
      commit(i.d, d, c);
      return;
    }
    if (!mentions(b, d)) {
      ins(ld, mem(i.a) + "," + d);
      ins(mn, b + "," + d);
      commit(i.d, d, c);
      return;
    }
  }
  const std::string a = in_reg(i.a, c, kR0);
  std::string b;
  const bool right = op == Bin::kSar || op == Bin::kShr;
  // A constant count as the instruction reads it (its 7 LSBs, c30_shift_count):
  // the same shift a register count gives (it was masked to 0..31 to the right).
  const bool shift = right || op == Bin::kShl;
  if (shift && i.b.kind == Opnd::kImm) b = std::to_string(c30_shift_count(right ? -i.b.imm : i.b.imm));
  else if (right) {
    ins("NEGI", src(i.b, ImmKind::kSigned, Cls::kInt) + ",R1");
    b = "R1";
  } else {
    b = src(i.b, k, c);
  }
  const std::string d = dst(i.d, kR0);
  if (d == a) ins(mn, b + "," + d);
  else if (is_register_text(b)) ins(std::string(mn) + "3", b + "," + a + "," + d);
  else if (mentions(b, d)) {
    ins(ld, a + ",R0");
    ins(mn, b + ",R0");
    ins(ld, "R0," + d);
  } else if (is_three_operand_indirect(b) && !mentions(b, a)) {
    // d = a op *ARn: one word, not a load and the op. (Not when a is that ARn:
    // the decode stage's update of *ARn++ would come before the register read.)
    ins(std::string(mn) + "3", b + "," + a + "," + d);
  } else {
    ins(ld, a + "," + d);
    ins(mn, b + "," + d);
  }
  commit(i.d, d, c);
}

}  // namespace c30::cc::emitter
