// Program control: branches, calls, returns, traps, repeats (c30-facts.md
// §4.7, §4.8; TI-UG 7-9, 13-79 ff.). Conditions test ST as the previous
// instruction left it; the delay slots of a delayed branch cannot change the
// decision (UG 7-9).
#include "core/handlers/handlers.hpp"
#include "arith/status.hpp"
#include "isa/conditions.hpp"

namespace c30::core::handlers {

namespace {

constexpr uint32_t kLow24 = 0x00FFFFFFu;

bool condition_true(const ExecContext& x) { return x.condition_true(); }

// The branch target of operand `i`: a register's low 24 bits, a PC-relative
// displacement, or an absolute address.
uint32_t target(const ExecContext& x, size_t i) {
  const isa::Operand& o = x.op(i);
  switch (o.type) {
    case isa::OperandType::kRegister: return x.s().get(o.reg) & kLow24;
    case isa::OperandType::kPcRelative: return isa::pc_relative_target(x.slot(i), o, x.cpu.pc());
    default: return o.value & kLow24;
  }
}

// DBcond: ARn is decremented in its low 24 bits by the auxiliary-register
// arithmetic unit (a decode-stage use and update, like indirect addressing);
// the branch needs the condition and ARn >= 0 as a 24-bit number (UG 13-95).
bool decrement_and_test(ExecContext& x) {
  const unsigned reg = x.reg(0);
  const unsigned n = reg - isa::reg::kAR0;
  const uint32_t ar = x.s().ar[n];
  const uint32_t low = (ar - 1) & kLow24;
  const bool cond = condition_true(x);  // flags before this instruction
  x.s().ar[n] = (ar & ~kLow24) | low;
  x.cpu.note_address_registers(1u << reg);
  x.cpu.note_decode_write(reg);
  return cond && (low & 0x800000u) == 0;
}

}  // namespace

void br(ExecContext& x) { x.cpu.jump(target(x, 0)); }
void brd(ExecContext& x) { x.cpu.delayed_jump(target(x, 0), true); }

void call(ExecContext& x) {
  x.cpu.push_named_sp(x.cpu.pc() + 1);
  x.cpu.jump(target(x, 0));
}

// RPTB: RS = PC + 1, RE = the block's last address, RM = 1; RC was loaded before.
void rptb(ExecContext& x) { x.cpu.start_repeat_block(target(x, 0)); }

// RPTS: RC = src, the next instruction runs RC + 1 times.
void rpts(ExecContext& x) { x.cpu.start_repeat_single(x.read_int(0)); }

void swi(ExecContext& x) { x.cpu.software_break(); }

void bcond(ExecContext& x) {
  if (condition_true(x)) x.cpu.jump(target(x, 0));
}

void bcond_delayed(ExecContext& x) { x.cpu.delayed_jump(target(x, 0), condition_true(x)); }

void dbcond(ExecContext& x) {
  if (decrement_and_test(x)) x.cpu.jump(target(x, 1));
}

void dbcond_delayed(ExecContext& x) {
  const bool taken = decrement_and_test(x);
  x.cpu.delayed_jump(target(x, 1), taken);
}

void callcond(ExecContext& x) {
  if (!condition_true(x)) return;
  x.cpu.push(x.cpu.pc() + 1);
  x.cpu.jump(target(x, 0));
}

// TRAPcond N: GIE = 0, push PC + 1, PC = mem[0x20 + N] (UG 13-243).
void trapcond(ExecContext& x) {
  if (condition_true(x)) x.cpu.trap(0x20 + (x.op(0).value & 0x1Fu));
}

void reticond(ExecContext& x) {
  if (!condition_true(x)) return;
  x.cpu.jump(x.cpu.pop() & kLow24);
  x.cpu.write_register(isa::reg::kST, x.s().st | st::kGIE);
}

void retscond(ExecContext& x) {
  if (condition_true(x)) x.cpu.jump(x.cpu.pop() & kLow24);
}

}  // namespace c30::core::handlers
