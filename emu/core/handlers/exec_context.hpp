// What an instruction handler sees: the decoded instruction, the addresses the
// decode stage generated for its memory operands, and typed operand access.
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
#include "core/cpu.hpp"
#include "isa/decoder.hpp"

namespace c30::core {

class ExecContext {
 public:
  ExecContext(Cpu& cpu, const isa::DecodedInstruction& d);

  Cpu& cpu;
  CpuState& s;
  const isa::DecodedInstruction& d;

  const isa::Operand& op(size_t slot) const { return d.operands.list[slot]; }
  const isa::OperandSlot& slot(size_t i) const { return d.row->operands.slots[i]; }
  size_t count() const { return d.operands.count; }
  size_t first_half() const { return d.row->operands.first_half; }
  uint8_t reg(size_t slot) const { return op(slot).reg; }
  bool is_memory(size_t slot) const;
  uint32_t address(size_t slot) const { return address_[slot]; }

  // Source values: register, memory (direct/indirect), or immediate.
  uint32_t read_int(size_t slot);
  Extended read_float(size_t slot);  // memory words are singles; immediates short floats

  // Destination writes with the row's flag rule (TI-UG 13-28: flags change only
  // for R0-R7 destinations and for compares). `st_after` is ST as the
  // arithmetic library left it.
  void write_int(size_t slot, uint32_t value, uint32_t st_after);
  void write_float(size_t slot, Extended value, uint32_t st_after);
  void commit_flags(unsigned dst_reg, uint32_t st_after);

 private:
  std::array<uint32_t, isa::kMaxOperands> address_;  // valid for memory operands only
};

using Handler = void (*)(ExecContext&);

// One handler per semantics key (handler_table.cpp; a test checks coverage).
Handler handler_for(isa::Semantics key);
// How many bindings name `key` (the coverage test wants exactly 1 for each).
size_t handler_binding_count(isa::Semantics key);

}  // namespace c30::core
