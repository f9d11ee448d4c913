// Bit-field helpers for the 32-bit instruction word (bit 0 = LSB, c30-facts.md §0).
// Every field in the ISA code is named by its lowest bit and its width, so a
// field is read and written by the same pair of numbers.
#pragma once

#include <cstdint>

namespace c30::isa {

// A contiguous field of `width` bits whose lowest bit is `lsb`.
struct BitField {
  uint8_t lsb = 0;
  uint8_t width = 0;

  constexpr uint32_t max_value() const {
    return width >= 32 ? 0xFFFFFFFFu : (1u << width) - 1u;
  }
  constexpr uint32_t mask() const { return max_value() << lsb; }
  constexpr uint32_t extract(uint32_t word) const { return (word >> lsb) & max_value(); }
  // `value` must fit (callers range-check first); excess bits are dropped.
  constexpr uint32_t insert(uint32_t word, uint32_t value) const {
    return (word & ~mask()) | ((value & max_value()) << lsb);
  }
};

// Two's-complement value of the low `bits` bits of `value`.
constexpr int32_t sign_extend(uint32_t value, unsigned bits) {
  const uint32_t sign = 1u << (bits - 1);
  const uint32_t low = value & ((sign << 1) - 1u);
  return static_cast<int32_t>(low ^ sign) - static_cast<int32_t>(sign);
}

}  // namespace c30::isa
