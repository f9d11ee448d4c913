// Address generation of the decode stage (c30-facts.md §4.2; TI-UG ch. 6):
// direct addresses from DP, the 26 indirect modes incl. circular (§4.2.1) and
// bit-reversed (§4.2.2) updates. AR arithmetic is 24-bit: bits 31-24 of ARn
// are kept (docs/fidelity.md G1).
#pragma once

#include <cstdint>

#include "core/cpu_state.hpp"
#include "isa/indirect_modes.hpp"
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

// indirect_address() with the operand's mode row already looked up
// (find_indirect_mode(op.mod), nullptr for the illegal codes).
inline IndirectResult indirect_address(const CpuState& s, const isa::Operand& op, const isa::IndirectModeRow* mode) {
  using isa::IndexSource;
  using isa::Modify;
  constexpr uint32_t kLow24 = 0x00FFFFFFu;
  const uint32_t ar = s.ar[op.ar & 7u];
  IndirectResult r{ar & kLow24, false, op.ar & 7u, ar};
  if (!mode || mode->index == IndexSource::kNone) return r;  // *ARn (0x1A-0x1F never decode)
  int64_t index = 0;
  switch (mode->index) {
    case IndexSource::kNone: break;
    case IndexSource::kDisplacement: index = op.displacement; break;
    case IndexSource::kIR0: index = static_cast<int32_t>(s.ir0); break;
    case IndexSource::kIR1: index = static_cast<int32_t>(s.ir1); break;
  }
  if (mode->subtract) index = -index;
  // ARn arithmetic is 24-bit: bits 31-24 are kept (docs/fidelity.md G1).
  const uint32_t moved = (ar & ~kLow24) | (static_cast<uint32_t>(static_cast<int64_t>(ar) + index) & kLow24);
  switch (mode->modify) {
    case Modify::kUnchanged:
      r.address = moved & kLow24;
      break;
    case Modify::kPre:
      r.address = moved & kLow24;
      r.updates = true;
      r.new_value = moved;
      break;
    case Modify::kPost:
      r.updates = true;
      r.new_value = moved;
      break;
    case Modify::kPostCircular:
      r.updates = true;
      r.new_value = circular_update(ar, index, s.bk);
      break;
    case Modify::kPostBitReversed:
      r.updates = true;
      r.new_value = bit_reversed_add(ar, s.ir0);
      break;
  }
  return r;
}

}  // namespace c30::core
