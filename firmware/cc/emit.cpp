// Instruction selection and emission: IR + allocation -> C30 assembly.
// Each IR instruction becomes the shortest C30 sequence for its operands:
// the 2-operand form when the destination is the first source, the 3-operand
// form for two registers, G-format sources (immediate, direct @global,
// indirect *+ARn(d)) folded in where the instruction allows them. Constants
// that do not fit an immediate field go to a per-unit constant pool in .data
// and are read by direct addressing (small memory model: DP is the data page).
// Scratch registers R0, R1, AR0 (target.hpp) carry spilled values and
// addresses within one instruction.
//
// At -O2 a function's buffered lines then go through schedule.cpp (reordering,
// parallel pairs, delayed branches) before they are printed.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "arith/formats.hpp"
#include "cc/ir.hpp"
#include "cc/target.hpp"

namespace c30::cc {
namespace {

enum class ImmKind { kSigned, kUnsigned, kFloat };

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

std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0%08Xh", v);
  return b;
}

class Emitter {
 public:
  Emitter(std::ostringstream& out, const EmitOptions& options) : out_(out), opt_(options) {}

  void function(const IrFunc& f, Allocation& al) {
    f_ = &f;
    al_ = &al;
    layout();
    const bool isr = f.is_interrupt;
    line("");
    if (f.is_global) line("\t.global\t" + f.name);
    if (f.vector >= 0) {
      line("\t.global\t__c30_vector_" + std::to_string(f.vector));
      line("__c30_vector_" + std::to_string(f.vector) + ":");
    }
    if (opt_.line_info) line("\t.func\t" + f.name);
    line(f.name + ":");
    prologue(isr);
    for (size_t i = 0; i < f.code.size(); ++i) {
      cur_ = i;
      inst(f.code[i], i + 1 == f.code.size());
    }
    drop_unneeded_saves();
    if (f.schedule) schedule(buf_);
    if (opt_.line_info) line("\t.endfunc");
    for (const auto& l : buf_) out_ << l << "\n";
    buf_.clear();
  }

  void finish(const IrUnit& u) {
    f_ = nullptr;
    for (const auto& d : u.data) line(d);
    std::string text = out_.str();
    for (const auto& r : refs_)
      if (text.find("\n" + r + ":") == std::string::npos) line("\t.ref\t" + r);
    if (!pool_.empty()) {
      line("\t.data");
      for (const auto& [value, label] : pool_order_) line(label + ":\t.word\t" + value);
    }
  }

 private:
  // ------------------------------------------------------------ output
  // A function's lines are buffered (buf_) so later steps can edit them (RPTB's end label);
  // finish() writes the unit's data straight to out_.
  void line(const std::string& s) {
    if (f_) buf_.push_back(s);
    else out_ << s << "\n";
  }
  void ins(const std::string& mnemonic, const std::string& ops = "") {
    std::string l = "\t" + mnemonic;
    if (!ops.empty()) l += "\t" + ops;
    line(l);
  }
  // A C source line: "file:N: text" (lower.cpp) as a comment and, with -g, as
  // .file/.line directives (docs/asm.md), which the loop rewrites below step over.
  void source_line(const std::string& text) {
    const size_t colon = text.find(':');
    const unsigned long n = colon == std::string::npos ? 0 : std::strtoul(text.c_str() + colon + 1, nullptr, 10);
    const std::string file = colon == std::string::npos ? "" : text.substr(0, colon);
    if (opt_.line_info && n > 0 && !file.empty() && file.find('"') == std::string::npos) {
      if (file != file_) line("\t.file\t\"" + file + "\"");
      file_ = file;
      line("\t.line\t" + std::to_string(n));
    }
    if (opt_.source_comments) line("; " + text);
  }
  static bool is_line_info(const std::string& l) { return l.rfind("\t.line\t", 0) == 0 || l.rfind("\t.file\t", 0) == 0; }
  // Labels the last instruction emitted so far (RPTB's RE is the block's last instruction).
  void label_last_instruction(const std::string& label) {
    for (size_t k = buf_.size(); k-- > 0;) {
      const std::string& l = buf_[k];
      if (l.size() > 1 && l[0] == '\t' && l[1] != '.') {
        buf_.insert(buf_.begin() + static_cast<std::ptrdiff_t>(k), label + ":");
        return;
      }
    }
  }
  // The end of a RPTB block: label its last instruction (RE), unless the block is
  //  - one instruction: RPTS n-1 repeats it (no RS/RE, no label);
  //  - the multiply-accumulate LDF *ARa++,Rp; MPYF *ARb++,Rp; ADDF Rp,Rs (Rs = R2/R3):
  //    software-pipelined into the C30's single-cycle MAC, the product in R0:
  //      MPYF3 *ARa++,*ARb++,R0; RPTS n-2; MPYF3 *ARa++,*ARb++,R0 || ADDF3 R0,Rs,Rs; ADDF R0,Rs
  //    (the sums are added in the same order, so the result is the same to the bit).
  void finish_repeat(const std::string& end) {
    size_t at = buf_.size();
    while (at-- > 0) if (buf_[at] == "\tRPTB\t" + end) break;
    if (at == static_cast<size_t>(-1) || at == 0 || buf_[at - 1].rfind("\tLDI\t", 0) != 0 || buf_[at - 1].find(",RC") == std::string::npos) {
      label_last_instruction(end);
      return;
    }
    const std::string count_text = buf_[at - 1].substr(5, buf_[at - 1].size() - 5 - 3);
    char* e = nullptr;
    const long rc = std::strtol(count_text.c_str(), &e, 10);
    std::vector<std::string> body;
    bool plain = e && *e == '\0';
    for (size_t k = at + 1; k < buf_.size(); ++k) {
      const std::string& l = buf_[k];
      if (l.empty() || l[0] == ';' || is_line_info(l)) continue;
      if (l[0] != '\t') continue;  // a label (no branch inside: nothing jumps to it)
      if (l[1] == '.' || l.find("\tB") == 0 || l.find("\tDB") == 0 || l.find("CALL") != std::string::npos ||
          l.find("RPT") != std::string::npos || l.find("RET") != std::string::npos)
        plain = false;
      body.push_back(l);
    }
    if (body.empty()) {  // nothing to repeat (`x = x` in the same register): no RPTB labelling itself
      buf_.erase(buf_.begin() + static_cast<std::ptrdiff_t>(at - 1), buf_.begin() + static_cast<std::ptrdiff_t>(at + 1));
      return;
    }
    if (plain && body.size() == 1 && rc >= 0 && rc <= 65535) {
      buf_[at - 1] = "\tRPTS\t" + std::to_string(rc);
      buf_.erase(buf_.begin() + static_cast<std::ptrdiff_t>(at));
      return;
    }
    // the block may not end with a branch (TI-UG 7-6): a loop's test, once the counter went
    const std::string& tail = body.back();
    if (tail.find("\tB") == 0 || tail.find("\tDB") == 0 || tail.find("CALL") != std::string::npos ||
        tail.find("RET") != std::string::npos || tail.find("RPT") != std::string::npos) {
      ins("NOP");
      label_last_instruction(end);
      return;
    }
    std::string a, b, p, sum;
    if (plain && body.size() == 3 && rc >= 1 && rc <= 65536 && mac_pattern(body, a, b, p, sum)) {
      buf_.resize(at - 1);
      ins("MPYF3", a + "," + b + ",R0");
      // RPTS costs 4 cycles once: up to 3 steps are cheaper written out
      const long steps = rc;
      if (steps > 3) ins("RPTS", std::to_string(rc - 1));
      for (long k = 0; k < (steps > 3 ? 1 : steps); ++k) {
        ins("MPYF3", a + "," + b + ",R0");
        line("||\tADDF3\tR0," + sum + "," + sum);
      }
      ins("ADDF", "R0," + sum);
      if (product_live_after(p[1] - '0')) ins("LDF", "R0," + p);  // the product register as the loop left it
      return;
    }
    label_last_instruction(end);
  }
  // Is the product (register preg) of the current RPTB block read outside the
  // block [kRptb, cur_]? Its temporary usually dies inside.
  bool product_live_after(int preg) const {
    const auto& code = f_->code;
    size_t rb = cur_;
    while (rb > 0 && code[rb].op != Op::kRptb) --rb;
    std::vector<int> inside;
    for (size_t k = rb + 1; k < cur_; ++k)
      if (code[k].d.kind == Opnd::kReg && phys(code[k].d) == preg) inside.push_back(code[k].d.reg);
    for (size_t k = 0; k < code.size(); ++k) {
      if (k > rb && k < cur_) continue;
      const Inst& x = code[k];
      for (const Opnd* o : {&x.a, &x.b, &x.d})
        if (o->kind == Opnd::kReg || o->kind == Opnd::kInd)
          for (int v : inside) if (v == o->reg) return true;
    }
    return false;
  }
  static bool mac_pattern(const std::vector<std::string>& body, std::string& a, std::string& b, std::string& p, std::string& sum) {
    auto split = [](const std::string& l, const char* mn, std::string& x, std::string& y) {
      const std::string head = std::string("\t") + mn + "\t";
      if (l.rfind(head, 0) != 0) return false;
      const std::string ops = l.substr(head.size());
      const size_t c = ops.find(',');
      if (c == std::string::npos || ops.find(',', c + 1) != std::string::npos) return false;
      x = ops.substr(0, c);
      y = ops.substr(c + 1);
      return true;
    };
    auto post_ar = [](const std::string& o) { return o.size() == 6 && o.rfind("*AR", 0) == 0 && o.substr(4) == "++" && o[3] >= '1' && o[3] <= '7'; };
    std::string p1, p2, s1;
    if (!split(body[0], "LDF", a, p) || !split(body[1], "MPYF", b, p1) || !split(body[2], "ADDF", p2, s1)) return false;
    if (!post_ar(a) || !post_ar(b) || a == b || p != p1 || p != p2 || (s1 != "R2" && s1 != "R3") || p == s1) return false;
    if (p.size() != 2 || p[0] != 'R' || p[1] < '2' || p[1] > '7') return false;
    sum = s1;
    return true;
  }
  std::string pool(const std::string& value) {
    auto it = pool_.find(value);
    if (it != pool_.end()) return it->second;
    const std::string label = "LC" + std::to_string(pool_.size());
    pool_[value] = label;
    pool_order_.push_back({value, label});
    return label;
  }
  static std::string label_name(int l) { return "L" + std::to_string(l); }

  // ------------------------------------------------------------ frame
  void layout() {
    int next = 1;
    auto& fr = const_cast<IrFunc*>(f_)->frame;
    for (int pass = 0; pass < 2; ++pass) {
      for (auto& o : fr) {
        if (o.fixed || (pass == 0) != (o.size == 1)) continue;
        o.offset = next;
        next += o.size;
      }
    }
    locals_ = next - 1;
    need_fp_ = !fr.empty();
    saved_.clear();
    if (f_->is_interrupt) {
      // everything this handler (or what it calls) may touch
      std::vector<bool> s = al_->used;
      s[kR0] = s[kR1] = s[kAR0] = true;
      if (f_->has_call) for (int r : {kR0, kR1, kR2, kR3, kAR0, kAR1, kAR2}) s[static_cast<size_t>(r)] = true;
      for (int r = 0; r < kNumRegs; ++r) if (s[static_cast<size_t>(r)] && r != kAR3) saved_.push_back(r);
    } else {
      for (int r = 0; r < kNumRegs; ++r) if (al_->used[static_cast<size_t>(r)] && Target::is_callee_saved(r) && r != kAR3) saved_.push_back(r);
    }
  }

  // A callee-saved register the finished body never names (the MAC's product
  // moved to R0) needs no PUSH/POP.
  void drop_unneeded_saves() {
    if (f_->is_interrupt) return;
    for (int r : saved_) {
      const std::string name = reg_name(r);
      bool named = false;
      for (const auto& l : buf_) {
        if (l == "\tPUSH\t" + name || l == "\tPUSHF\t" + name || l == "\tPOP\t" + name || l == "\tPOPF\t" + name) continue;
        if (!l.empty() && l[0] != ';' && mentions(l, name)) { named = true; break; }
      }
      if (named) continue;
      std::vector<std::string> out;
      for (auto& l : buf_)
        if (!(l == "\tPUSH\t" + name || l == "\tPUSHF\t" + name || l == "\tPOP\t" + name || l == "\tPOPF\t" + name))
          out.push_back(std::move(l));
      buf_ = std::move(out);
    }
  }

  void save(int r) {
    ins("PUSH", reg_name(r));
    if (is_ext_reg(r) && (f_->is_interrupt || al_->used_float[static_cast<size_t>(r)])) ins("PUSHF", reg_name(r));
  }
  void restore(int r) {
    if (is_ext_reg(r) && (f_->is_interrupt || al_->used_float[static_cast<size_t>(r)])) ins("POPF", reg_name(r));
    ins("POP", reg_name(r));
  }

  void prologue(bool isr) {
    if (isr) {
      ins("PUSH", "ST");
      ins("PUSH", "DP");
      ins("LDP", "__c30_exit_code");  // the data page (small model)
      refs_.insert("__c30_exit_code");  // crt0 defines it: declared with .ref, no assembler warning
      if (f_->has_call) for (const char* r : {"IR0", "IR1", "BK", "RS", "RE", "RC"}) ins("PUSH", r);
    }
    if (need_fp_) {
      ins("PUSH", "AR3");
      ins("LDI", "SP,AR3");
      if (locals_ > 0) add_sp(locals_, "ADDI");
    }
    for (int r : saved_) save(r);
  }
  void add_sp(int n, const char* op) {
    if (n <= 32767) ins(op, std::to_string(n) + ",SP");
    else ins(op, "@" + pool(hex32(static_cast<uint32_t>(n))) + ",SP");
  }

  void epilogue() {
    for (size_t i = saved_.size(); i-- > 0;) restore(saved_[i]);
    if (need_fp_) {
      if (locals_ > 0) ins("LDI", "AR3,SP");
      ins("POP", "AR3");
    }
    if (f_->is_interrupt) {
      if (f_->has_call) for (const char* r : {"RC", "RE", "RS", "BK", "IR1", "IR0"}) ins("POP", r);
      ins("POP", "DP");
      ins("POP", "ST");
      ins("RETI");
    } else {
      ins("RETS");
    }
  }

  // ------------------------------------------------------------ operands
  int phys(const Opnd& o) const { return o.kind == Opnd::kReg ? al_->reg[static_cast<size_t>(o.reg)] : -1; }
  int spill_obj(int v) const { return al_->spill[static_cast<size_t>(v)]; }

  // *+ARn(k) for any k (large k through AR0)
  std::string disp(int ar, int64_t k) {
    if (k == 0) return std::string("*") + reg_name(ar);
    if (k > 0 && k <= Target::kMaxDisplacement) return std::string("*+") + reg_name(ar) + "(" + std::to_string(k) + ")";
    if (k < 0 && -k <= Target::kMaxDisplacement) return std::string("*-") + reg_name(ar) + "(" + std::to_string(-k) + ")";
    if (ar != kAR0) ins("LDI", std::string(reg_name(ar)) + ",AR0");
    ins("ADDI", imm_text(k, ImmKind::kSigned) + ",AR0");
    return "*AR0";
  }
  std::string slot(int obj, int64_t off = 0) { return disp(kAR3, f_->frame[static_cast<size_t>(obj)].offset + off); }

  std::string mem(const Opnd& m) {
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

  std::string imm_text(int64_t v, ImmKind k) {
    const int32_t s = static_cast<int32_t>(static_cast<uint32_t>(v & 0xFFFFFFFF));
    if (k == ImmKind::kSigned && s >= -32768 && s <= 32767) return std::to_string(s);
    if (k == ImmKind::kUnsigned && s >= 0 && s <= 65535) return std::to_string(s);
    return "@" + pool(hex32(static_cast<uint32_t>(s)));
  }
  std::string fimm_text(double v) {
    std::string t;
    if (short_float_ok(v, t)) return t;
    return "@" + pool(hex32(c30::encode_single(v).word));
  }

  // A spilled float holds 40 bits in two words: the single (exponent, sign,
  // 23 fraction bits) and the mantissa word; LDF then LDI brings all back.
  bool spilled_float(const Opnd& o) const {
    return o.kind == Opnd::kReg && phys(o) < 0 && f_->vregs[static_cast<size_t>(o.reg)].cls == Cls::kFloat;
  }
  std::string reload(const Opnd& o, int r) {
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
  std::string src(const Opnd& o, ImmKind k, Cls c, int scratch = kR1) {
    switch (o.kind) {
      case Opnd::kReg: {
        const int r = phys(o);
        if (r >= 0) return reg_name(r);
        if (spilled_float(o)) return reload(o, scratch);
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
  static bool mentions(const std::string& s, const std::string& r) {
    for (size_t p = s.find(r); p != std::string::npos; p = s.find(r, p + 1)) {
      const bool left = p == 0 || !std::isalnum(static_cast<unsigned char>(s[p - 1]));
      const size_t e = p + r.size();
      const bool right = e >= s.size() || !std::isalnum(static_cast<unsigned char>(s[e]));
      if (left && right) return true;
    }
    return false;
  }
  static bool is_register_text(const std::string& s) { return !s.empty() && s[0] != '*' && s[0] != '@' && (s[0] == 'R' || s[0] == 'A'); }

  std::string in_reg(const Opnd& o, Cls c, int scratch, ImmKind k = ImmKind::kSigned) {
    const int r = phys(o);
    if (r >= 0) return reg_name(r);
    if (spilled_float(o)) return reload(o, scratch);
    ins(c == Cls::kFloat ? "LDF" : "LDI", src(o, k, c) + "," + reg_name(scratch));
    return reg_name(scratch);
  }
  // destination register (scratch when spilled) and its write-back
  std::string dst(const Opnd& d, int scratch) {
    const int r = phys(d);
    return r >= 0 ? reg_name(r) : reg_name(scratch);
  }
  void commit(const Opnd& d, const std::string& reg_text, Cls c) {
    if (phys(d) >= 0) return;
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
  Cls cls(const Opnd& d) const { return d.kind == Opnd::kReg ? f_->vregs[static_cast<size_t>(d.reg)].cls : Cls::kInt; }

  // ------------------------------------------------------------ instructions
  void inst(const Inst& i, bool last) {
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
  void inst_body(const Inst& i, bool last) {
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
        ins(u == Un::kNeg ? "NEGI" : u == Un::kNot ? "NOT" : "NEGF", a + "," + d);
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
        // x >= 0 ? fix(x) : -fix(-x)
        const std::string a = in_reg(i.a, Cls::kFloat, kR0);
        ins("NEGF", a + ",R1");
        ins("FIX", "R1,R1");
        ins("NEGI", "R1,R1");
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

  void result_from_r0(const Opnd& d, Cls c) {
    const int r = phys(d);
    if (r >= 0) ins(c == Cls::kFloat ? "LDF" : "LDI", std::string("R0,") + reg_name(r));
    else commit(d, "R0", c);
  }

  void compare(const Inst& i) {
    const Cls c = i.fcmp ? Cls::kFloat : Cls::kInt;
    const std::string a = in_reg(i.a, c, kR0);
    const std::string b = src(i.b, ImmKind::kSigned, c);
    ins(i.fcmp ? "CMPF" : "CMPI", b + "," + a);
  }

  void mov(const Inst& i) {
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

  void lea(const Inst& i) {
    const std::string d = dst(i.d, kR0);
    const Opnd& m = i.a;
    if (m.kind == Opnd::kGlobal) {
      std::string v = m.sym;
      refs_.insert(m.sym);
      if (m.imm > 0) v += "+" + std::to_string(m.imm);
      else if (m.imm < 0) v += std::to_string(m.imm);
      ins("LDI", "@" + pool(v) + "," + d);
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

  void binop(const Inst& i) {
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
    if (right && i.b.kind == Opnd::kImm) b = std::to_string(-(i.b.imm & 31));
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
    } else {
      ins(ld, a + "," + d);
      ins(mn, b + "," + d);
    }
    commit(i.d, d, c);
  }

  std::ostringstream& out_;
  const IrFunc* f_ = nullptr;
  Allocation* al_ = nullptr;
  int locals_ = 0;
  bool need_fp_ = false;
  std::vector<int> saved_;
  size_t cur_ = 0;  // index of the IR instruction being emitted
  std::vector<Opnd> post_;  // post-increments still to emit after the current instruction
  std::vector<std::string> buf_;
  const EmitOptions& opt_;
  std::string file_;  // of the last .file
  std::map<std::string, std::string> pool_;
  std::set<std::string> refs_;
  std::vector<std::pair<std::string, std::string>> pool_order_;
};

}  // namespace

std::string emit(const IrUnit& unit, std::vector<Allocation>& allocs, const EmitOptions& options) {
  std::ostringstream out;
  out << "; generated by c30cc (docs/c-subset.md)\n\t.text\n";
  Emitter e(out, options);
  for (size_t i = 0; i < unit.funcs.size(); ++i) {
    out << "\t.text\n";
    e.function(unit.funcs[i], allocs[i]);
  }
  e.finish(unit);
  return out.str();
}

}  // namespace c30::cc
