// Stage 3: the value of a number token (docs/asm.md "Numbers").
//   decimal 123          hex 0x7B, 0X7B, 07Bh, 7BH (an h-suffixed hex must start with a digit)
//   binary 1111011b      octal 173q / 173Q       float 1.5, .5, 1e-3, 2.5E+4, 3. (decimal only)
// Integers may not exceed 32 bits (0xFFFFFFFF).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace c30::as {

struct Number {
  bool is_float = false;
  uint64_t integer = 0;
  double real = 0.0;
};

// Returns false with `error` set ("invalid digit '9' in octal number '19q'").
bool parse_number(std::string_view text, Number& out, std::string& error);

}  // namespace c30::as
