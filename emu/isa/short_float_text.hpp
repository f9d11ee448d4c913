// Decimal text of 16-bit short-float immediates (format: c30-facts.md §2.1;
// conversions from c30_arith).
#pragma once

#include <cstdint>
#include <string>

namespace c30::isa {

enum class FloatStyle : uint8_t {
  kShortestRoundTrip,  // fewest decimals whose nearest short float is this one ("255.9" for 0x77FE)
  kExact,              // every digit of the value ("255.875" for 0x77FE)
};

// Always contains a '.', so it reads as a float literal; "0.0" for zero (every
// exponent -8 pattern reads as zero, docs/fidelity.md F2).
std::string format_short_float(uint16_t bits, FloatStyle style);

}  // namespace c30::isa
