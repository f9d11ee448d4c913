// What an instruction handler sees: the decoded instruction (with its
// predecoded record, core/predecode.hpp), the addresses the decode stage
// generated for its memory operands, and typed operand access.
//
// Order of effects (TI-UG 8-2; c30-facts.md §4.6): the decode stage forms every
// operand address from the ARs as they were and then writes the AR updates
// (when two operands update one ARn, the later operand in written order wins:
// docs/fidelity.md G2); the handler then reads every source before it writes
// any result ("read every source, then commit every write").
#pragma once

#include <array>
#include <cstdint>

#include "arith/formats.hpp"
#include "core/addressing.hpp"
#include "core/cpu.hpp"
#include "isa/decoder.hpp"

namespace c30::core {

class ExecContext {
 public:
  // Inline at every call site (the run loops): out of line it cost a call per instruction.
  // `note_registers`: add the record's address registers and decode-stage
  // writes to the step's info (a batch that wrote them with the step's other
  // fields, or needs none, passes false).
  [[gnu::always_inline]] ExecContext(Cpu& c, const Predecoded& record, bool note_registers = true) : cpu(c), p(record) {
    if (p.has_memory) decode_stage();
    if (note_registers) {
      cpu.note_address_registers(p.address_registers);
      cpu.note_decode_writes(p.decode_write_mask);
    }
  }

  Cpu& cpu;
  const Predecoded& p;
  // The registers and the decoded instruction: found from the two above
  // (not kept, so that building a context per instruction stores less).
  CpuState& s() const { return cpu.state(); }
  const isa::DecodedInstruction& d() const { return p.decoded; }

  const isa::Operand& op(size_t slot) const { return d().operands.list[slot]; }
  const isa::OperandSlot& slot(size_t i) const { return d().row->operands.slots[i]; }
  size_t count() const { return d().operands.count; }
  size_t first_half() const { return d().row->operands.first_half; }
  uint8_t reg(size_t slot) const { return op(slot).reg; }
  bool is_memory(size_t slot) const;
  uint32_t address(size_t slot) const { return address_[slot]; }

  // The instruction's condition holds for ST as the previous instruction left it.
  bool condition_true() const { return p.condition && isa::condition_holds(*p.condition, s().st); }

  // Source values: register, memory (direct/indirect), or immediate.
  // (The operand accessors are always inline: the link-time inliner left
  // write_int out of line, a call for every integer result.)
  [[gnu::always_inline]] uint32_t read_int(size_t slot) {
    if (const uint32_t* v = p.int_source[slot]) return *v;
    return cpu.read_data(address_[slot]);
  }
  // Memory words are singles; immediates short floats.
  [[gnu::always_inline]] Extended read_float(size_t slot) {
    if (const Extended* v = p.float_source[slot]) return *v;
    return from_single(cpu.read_data(address_[slot]));
  }

  // Destination writes with the row's flag rule (TI-UG 13-28: flags change only
  // for R0-R7 destinations and for compares). `st_after` is ST as the
  // arithmetic library left it.
  [[gnu::always_inline]] void write_int(size_t slot, uint32_t value, uint32_t st_after) {
    const unsigned r = reg(slot);
    commit_flags(r, st_after);
    cpu.write_register(r, value);  // after the flags: a write to ST itself wins
  }
  [[gnu::always_inline]] void write_float(size_t slot, Extended value, uint32_t st_after) {
    const unsigned r = reg(slot) & 7u;
    commit_flags(r, st_after);
    cpu.write_float_register(r, value);
  }
  [[gnu::always_inline]] void commit_flags(unsigned dst_reg, uint32_t st_after) {
    switch (p.flag_rule) {
      case isa::FlagRule::kNever: return;
      case isa::FlagRule::kWhenDstExtended:
        if (dst_reg > 7) return;
        break;
      case isa::FlagRule::kAlways: break;
    }
    s().st = st_after;
  }

 private:
  // Decode stage: every address from the old ARs, then the AR updates (in the
  // record's order when one ARn is involved twice: decode_stage_ordered()).
  // AR arithmetic is 24-bit: bits 31-24 of ARn are kept (docs/fidelity.md G1).
  [[gnu::always_inline]] void decode_stage() {
    if (!p.independent_updates) return decode_stage_ordered();
    form_address(p.memory[0]);  // at most two memory operands (parallel and three-operand forms)
    if (p.memory_count > 1) form_address(p.memory[1]);
  }
  [[gnu::always_inline]] void form_address(const Predecoded::MemoryOperand& m) {
    using F = Predecoded::AddressForm;
    constexpr uint32_t kLow24 = 0x00FFFFFFu;
    if (m.form == F::kDirect) {
      address_[m.slot] = direct_address(s(), op(m.slot));
    } else if (m.form != F::kGeneral) {  // the displacement forms: no branch on which
      uint32_t& ar = s().ar[m.ar];
      address_[m.slot] = (ar + m.address_step) & kLow24;
      ar = (ar & ~kLow24) | ((ar + m.ar_step) & kLow24);
    } else {
      form_general_address(m);
    }
  }
  // Index-register, circular and bit-reversed modes: out of line, so the run loops stay small.
  [[gnu::noinline]] void form_general_address(const Predecoded::MemoryOperand& m);
  void decode_stage_ordered();

  std::array<uint32_t, isa::kMaxOperands> address_;  // valid for memory operands only
};

// The registers the decode stage uses to form the address of operand `o`
// (DP; ARn and the IR0/IR1/BK its mode reads), for the register-conflict rule.
uint32_t address_registers_of(const isa::Operand& o);

// One handler per semantics key (handler_table.cpp; a test checks coverage).
Handler handler_for(isa::Semantics key);
// How many bindings name `key` (the coverage test wants exactly 1 for each).
size_t handler_binding_count(isa::Semantics key);

}  // namespace c30::core
