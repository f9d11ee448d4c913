#include "isa/short_float_text.hpp"

#include <cstdio>
#include <cstdlib>

#include "arith/formats.hpp"

namespace c30::isa {
namespace {

// Short floats are multiples of 2^-18 (exponent >= -7, 11 fraction bits), so
// 18 decimals print any of them exactly.
constexpr int kMaxDecimals = 18;

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string trim_zeros(std::string text) {
  while (text.size() > 1 && text.back() == '0' && text[text.size() - 2] != '.') text.pop_back();
  return text;
}

}  // namespace

std::string format_short_float(uint16_t bits, FloatStyle style) {
  const double value = c30::to_double(c30::from_short(bits));
  if (value == 0.0) return "0.0";
  if (style == FloatStyle::kExact) return trim_zeros(fixed(value, kMaxDecimals));
  for (int decimals = 1; decimals <= kMaxDecimals; ++decimals) {
    std::string text = fixed(value, decimals);
    if (c30::encode_short(std::strtod(text.c_str(), nullptr)).word == bits) return text;
  }
  return trim_zeros(fixed(value, kMaxDecimals));  // unreachable: 18 decimals are exact
}

}  // namespace c30::isa
