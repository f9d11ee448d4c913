// Helpers shared by the ISA tests: a deterministic generator and an oracle.
#pragma once

#include <cstdint>

#include "isa/instruction_table.hpp"

namespace c30::isa::test {

// SplitMix64: small, fast, and the same sequence on every platform.
struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  uint32_t next32() { return static_cast<uint32_t>(next() >> 32); }
};

// The oracle for the dispatch table: the row found by scanning every row.
inline const InstructionRow* linear_find_row(uint32_t word) {
  for (const auto& row : instruction_table()) {
    if (row.matches(word)) return &row;
  }
  return nullptr;
}

// The bits of `word` that a slot's operand occupies (for coverage checks).
inline uint32_t slot_bits(const OperandSlot& slot) {
  uint32_t bits = slot.field.mask();
  if (slot.kind == SlotKind::kGeneralSource) bits |= 0x3u << 21;          // the G field
  if (slot.kind == SlotKind::kRegisterOrIndirect) bits |= 1u << slot.selector_bit;
  return bits;
}

// Counts heap allocations (allocation_counter.cpp replaces operator new).
uint64_t allocation_count();

}  // namespace c30::isa::test
