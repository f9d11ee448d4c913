// Address generation of the decode stage (c30-facts.md §4.2; TI-UG ch. 6):
// direct addresses from DP, the 26 indirect modes incl. circular (§4.2.1) and
// bit-reversed (§4.2.2) updates. AR arithmetic is 24-bit: bits 31-24 of ARn
// are kept (docs/fidelity.md G1).
#pragma once

#include <cstdint>

#include "core/cpu_state.hpp"
#include "isa/operands.hpp"

namespace c30::core {

struct IndirectResult {
  uint32_t address;   // the 24-bit address used
  bool updates;       // ARn is modified
  unsigned ar;        // which ARn
  uint32_t new_value; // its new value
};

// Every field is set.
IndirectResult indirect_address(const CpuState& s, const isa::Operand& op);

constexpr uint32_t direct_address(const CpuState& s, const isa::Operand& op) {
  return ((s.dp & 0xFFu) << 16) | (op.value & 0xFFFFu);
}

// ARn +/- step within a circular buffer of length BK (§4.2.1).
uint32_t circular_update(uint32_t ar, int64_t step, uint32_t bk);
// ARn + IR0 with the carry propagating from bit 23 toward bit 0 (§4.2.2).
uint32_t bit_reversed_add(uint32_t ar, uint32_t ir0);

}  // namespace c30::core
