#include "core/addressing.hpp"

#include <bit>

#include "isa/indirect_modes.hpp"

namespace c30::core {

namespace {

constexpr uint32_t kLow24 = 0x00FFFFFFu;

uint32_t with_low24(uint32_t ar, uint32_t low) { return (ar & ~kLow24) | (low & kLow24); }

uint32_t reverse24(uint32_t v) {
  uint32_t r = 0;
  for (int i = 0; i < 24; ++i) r |= ((v >> i) & 1u) << (23 - i);
  return r;
}

}  // namespace

uint32_t circular_update(uint32_t ar, int64_t step, uint32_t bk) {
  const uint32_t length = bk & kLow24;
  if (length == 0) return ar;  // no buffer: TI leaves BK = 0 undefined; we keep ARn
  // The buffer starts at a multiple of the smallest power of two greater than BK.
  const uint32_t mask = std::bit_ceil(length + 1) - 1;
  int64_t index = static_cast<int64_t>(ar & mask) + step;
  if (index >= static_cast<int64_t>(length)) index -= length;
  if (index < 0) index += length;
  return (ar & ~mask) | (static_cast<uint32_t>(index) & mask);
}

uint32_t bit_reversed_add(uint32_t ar, uint32_t ir0) {
  const uint32_t sum = reverse24(ar & kLow24) + reverse24(ir0 & kLow24);
  return with_low24(ar, reverse24(sum & kLow24));
}

IndirectResult indirect_address(const CpuState& s, const isa::Operand& op) {
  return indirect_address(s, op, isa::find_indirect_mode(op.mod));
}

}  // namespace c30::core
