// The emitter's state, shared by its two passes (private to firmware/cc):
//   select.cpp: instruction selection: each IR instruction with its allocated
//               operands becomes C30 instructions (2- or 3-operand forms,
//               G-format sources folded in, scratch registers for spills);
//   emit.cpp:   the function around them: frame layout, prologue/epilogue,
//               RPTB/RPTS and MAC rewrites of the selected lines, the
//               constant pool, -g directives, printing (after schedule.cpp).
// Both write into one line buffer per function (`buf_`).
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cc/ir.hpp"
#include "cc/target.hpp"

namespace c30::cc::emitter {

enum class ImmKind { kSigned, kUnsigned, kFloat };

// A word as the assembler's hex constant (0XXXXXXXXh: the leading 0 makes it a number).
inline std::string hex32(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0%08Xh", v);
  return b;
}

class Emitter {
 public:
  Emitter(std::ostringstream& out, const EmitOptions& options) : out_(out), opt_(options) {}

  void function(const IrFunc& f, Allocation& al);

  void finish(const IrUnit& u);
 private:

  // ------------------------------------------------------------ output
  // A function's lines are buffered (buf_) so later steps can edit them (RPTB's end label);
  // finish() writes the unit's data straight to out_.
  void line(const std::string& s);
  void ins(const std::string& mnemonic, const std::string& ops = "");
  // A C source line: "file:N: text" (lower.cpp) as a comment and, with -g, as
  // .file/.line directives (docs/asm.md), which the loop rewrites below step over.
  void source_line(const std::string& text);
  static bool is_line_info(const std::string& l);
  // Labels the last instruction emitted so far (RPTB's RE is the block's last instruction).
  void label_last_instruction(const std::string& label);
  // The end of a RPTB block: label its last instruction (RE), unless the block is
  //  - one instruction: RPTS n-1 repeats it (no RS/RE, no label);
  //  - the multiply-accumulate LDF *ARa++,Rp; MPYF *ARb++,Rp; ADDF Rp,Rs (Rs = R2/R3):
  //    software-pipelined into the C30's single-cycle MAC, the product in R0:
  //      MPYF3 *ARa++,*ARb++,R0; RPTS n-2; MPYF3 *ARa++,*ARb++,R0 || ADDF3 R0,Rs,Rs; ADDF R0,Rs
  //    (the sums are added in the same order, so the result is the same to the bit).
  void finish_repeat(const std::string& end);
  // Is the product (register preg) of the current RPTB block read outside the
  // block [kRptb, cur_]? Its temporary usually dies inside.
  bool product_live_after(int preg) const;
  static bool mac_pattern(const std::vector<std::string>& body, std::string& a, std::string& b, std::string& p, std::string& sum);
  std::string pool(const std::string& value);
  static std::string label_name(int l);

  // ------------------------------------------------------------ frame
  void layout();

  // A callee-saved register the finished body never names (the MAC's product
  // moved to R0) needs no PUSH/POP.
  void drop_unneeded_saves();

  void save(int r);
  void restore(int r);

  void prologue(bool isr);
  void add_sp(int n, const char* op);

  void epilogue();

  // ------------------------------------------------------------ operands
  int phys(const Opnd& o) const;
  int spill_obj(int v) const;

  // *+ARn(k) for any k (large k through AR0)
  std::string disp(int ar, int64_t k);
  std::string slot(int obj, int64_t off = 0);

  std::string mem(const Opnd& m);

  std::string imm_text(int64_t v, ImmKind k);
  std::string fimm_text(double v);

  // A spilled float holds 40 bits in two words: the single (exponent, sign,
  // 23 fraction bits) and the mantissa word; LDF then LDI brings all back.
  bool spilled_float(const Opnd& o) const;
  const Inst* remat_lea(int v) const;
  std::string global_address_word(const Opnd& m);
  std::string reload(const Opnd& o, int r);

  // A G-format source: register, immediate, direct or indirect. A spilled
  // float is no memory operand (STF kept only 32 of its 40 bits): it is
  // reloaded into `scratch`.
  std::string src(const Opnd& o, ImmKind k, Cls c, int scratch = kR1);
  // Does operand text s name register r (as a whole word: AR3 does not name R3)?
  static bool mentions(const std::string& s, const std::string& r);
  static bool is_register_text(const std::string& s);
  static bool is_three_operand_indirect(const std::string& s);

  std::string in_reg(const Opnd& o, Cls c, int scratch, ImmKind k = ImmKind::kSigned);
  // destination register (scratch when spilled) and its write-back
  std::string dst(const Opnd& d, int scratch);
  void commit(const Opnd& d, const std::string& reg_text, Cls c);
  Cls cls(const Opnd& d) const;

  // ------------------------------------------------------------ instructions
  void inst(const Inst& i, bool last);
  void inst_body(const Inst& i, bool last);

  void result_from_r0(const Opnd& d, Cls c);

  void compare(const Inst& i);

  void mov(const Inst& i);

  void lea(const Inst& i);

  void binop(const Inst& i);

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

}  // namespace c30::cc::emitter
