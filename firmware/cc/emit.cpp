// Emission (the emitter's second half, emitter.hpp): the function around the
// selected instructions (select.cpp): frame layout, prologue and epilogue, the
// RPTB/RPTS and multiply-accumulate rewrites of the selected lines, callee
// saves nothing uses, -g's .func/.file/.line directives, the constant pool,
// and the printed unit. At -O2 a function's buffered lines go through
// schedule.cpp (reordering, parallel pairs, delayed branches) before they are
// printed.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include "arith/formats.hpp"
#include "cc/ir.hpp"
#include "cc/emitter.hpp"
#include "cc/target.hpp"

namespace c30::cc::emitter {

void Emitter::function(const IrFunc& f, Allocation& al) {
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

void Emitter::finish(const IrUnit& u) {
  f_ = nullptr;
  for (const auto& d : u.data) line(d);
  refs_.insert(u.data_refs.begin(), u.data_refs.end());  // `int (*fp)(void) = f;` with f in another file
  std::string text = out_.str();
  for (const auto& r : refs_)
    if (text.find("\n" + r + ":") == std::string::npos) line("\t.ref\t" + r);
  if (!pool_.empty()) {
    line("\t.data");
    for (const auto& [value, label] : pool_order_) line(label + ":\t.word\t" + value);
  }
}

// ------------------------------------------------------------ output
// A function's lines are buffered (buf_) so later steps can edit them (RPTB's end label);
// finish() writes the unit's data straight to out_.
void Emitter::line(const std::string& s) {
  if (f_) buf_.push_back(s);
  else out_ << s << "\n";
}

void Emitter::ins(const std::string& mnemonic, const std::string& ops) {
  std::string l = "\t" + mnemonic;
  if (!ops.empty()) l += "\t" + ops;
  line(l);
}

// A C source line: "file:N: text" (lower.cpp) as a comment and, with -g, as
// .file/.line directives (docs/asm.md), which the loop rewrites below step over.
void Emitter::source_line(const std::string& text) {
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

bool Emitter::is_line_info(const std::string& l) { return l.rfind("\t.line\t", 0) == 0 || l.rfind("\t.file\t", 0) == 0; }

// Labels the last instruction emitted so far (RPTB's RE is the block's last instruction).
void Emitter::label_last_instruction(const std::string& label) {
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
void Emitter::finish_repeat(const std::string& end) {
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
  // A label after the block's last instruction that a branch inside the block
  // goes to is a join (an if/else, a continue, a switch's break, once the
  // counter's step went): RE must be an instruction there, or that branch
  // leaves the loop. (Labels nothing branches to are dropped later.)
  for (size_t k = buf_.size(); k-- > at + 1;) {
    const std::string& l = buf_[k];
    if (l.empty() || l[0] == ';' || is_line_info(l)) continue;
    if (l[0] == '\t') break;  // the last instruction: no label after it
    const std::string name = l.substr(0, l.find(':'));
    for (size_t j = at + 1; j < k; ++j) {
      const std::string& x = buf_[j];
      const size_t n = x.size(), m = name.size();
      const bool branch = x.rfind("\tB", 0) == 0 || x.rfind("\tDB", 0) == 0;
      if (branch && n > m && x.compare(n - m, m, name) == 0 && (x[n - m - 1] == '\t' || x[n - m - 1] == ',')) {
        ins("NOP");
        label_last_instruction(end);
        return;
      }
    }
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
bool Emitter::product_live_after(int preg) const {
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

bool Emitter::mac_pattern(const std::vector<std::string>& body, std::string& a, std::string& b, std::string& p, std::string& sum) {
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

std::string Emitter::pool(const std::string& value) {
  auto it = pool_.find(value);
  if (it != pool_.end()) return it->second;
  const std::string label = "LC" + std::to_string(pool_.size());
  pool_[value] = label;
  pool_order_.push_back({value, label});
  return label;
}

std::string Emitter::label_name(int l) { return "L" + std::to_string(l); }

// ------------------------------------------------------------ frame
void Emitter::layout() {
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
  // AR3 for the parameters and the frame's words (a rematerialised spill has none)
  need_fp_ = std::any_of(fr.begin(), fr.end(), [](const FrameObj& o) { return o.fixed || o.size > 0; });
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
void Emitter::drop_unneeded_saves() {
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

void Emitter::save(int r) {
  ins("PUSH", reg_name(r));
  if (is_ext_reg(r) && (f_->is_interrupt || al_->used_float[static_cast<size_t>(r)])) ins("PUSHF", reg_name(r));
}

void Emitter::restore(int r) {
  if (is_ext_reg(r) && (f_->is_interrupt || al_->used_float[static_cast<size_t>(r)])) ins("POPF", reg_name(r));
  ins("POP", reg_name(r));
}

void Emitter::prologue(bool isr) {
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

void Emitter::add_sp(int n, const char* op) {
  if (n <= 32767) ins(op, std::to_string(n) + ",SP");
  else ins(op, "@" + pool(hex32(static_cast<uint32_t>(n))) + ",SP");
}

void Emitter::epilogue() {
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

}  // namespace c30::cc::emitter

namespace c30::cc {

std::string emit(const IrUnit& unit, std::vector<Allocation>& allocs, const EmitOptions& options) {
  std::ostringstream out;
  out << "; generated by c30cc (docs/c-subset.md)\n\t.text\n";
  emitter::Emitter e(out, options);
  for (size_t i = 0; i < unit.funcs.size(); ++i) {
    out << "\t.text\n";
    e.function(unit.funcs[i], allocs[i]);
  }
  e.finish(unit);
  return out.str();
}

}  // namespace c30::cc
