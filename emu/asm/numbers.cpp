#include "asm/numbers.hpp"

#include <cstdlib>
#include <limits>

namespace c30::as {
namespace {

int digit_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return 99;
}

bool parse_radix(std::string_view digits, unsigned radix, std::string_view whole, std::string_view radix_name,
                 Number& out, std::string& error) {
  if (digits.empty()) {
    error = "missing digits in " + std::string(radix_name) + " number '" + std::string(whole) + "'";
    return false;
  }
  uint64_t value = 0;
  for (char c : digits) {
    if (c == '_') continue;
    const int d = digit_value(c);
    if (d >= static_cast<int>(radix)) {
      error = "invalid digit '" + std::string(1, c) + "' in " + std::string(radix_name) + " number '" +
              std::string(whole) + "'";
      return false;
    }
    value = value * radix + static_cast<uint64_t>(d);
    if (value > 0xFFFFFFFFull) {
      error = "number '" + std::string(whole) + "' does not fit in 32 bits";
      return false;
    }
  }
  out = {false, value, 0.0};
  return true;
}

}  // namespace

bool parse_number(std::string_view text, Number& out, std::string& error) {
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    return parse_radix(text.substr(2), 16, text, "hexadecimal", out, error);
  }
  if (text == "0x" || text == "0X") return parse_radix({}, 16, text, "hexadecimal", out, error);
  const char last = text.back();
  if (last == 'h' || last == 'H') return parse_radix(text.substr(0, text.size() - 1), 16, text, "hexadecimal", out, error);
  if (last == 'q' || last == 'Q') return parse_radix(text.substr(0, text.size() - 1), 8, text, "octal", out, error);
  if (last == 'b' || last == 'B') return parse_radix(text.substr(0, text.size() - 1), 2, text, "binary", out, error);
  bool is_float = false;
  for (char c : text) is_float = is_float || c == '.' || c == 'e' || c == 'E';
  if (!is_float) return parse_radix(text, 10, text, "decimal", out, error);
  // Decimal float: digits [. digits] [e [+-] digits].
  std::size_t i = 0, mantissa_digits = 0;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i, ++mantissa_digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i, ++mantissa_digits;
  }
  bool ok = mantissa_digits > 0;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i, ++exponent_digits;
    ok = exponent_digits > 0;
  }
  if (!ok || i != text.size()) {
    error = "invalid number '" + std::string(text) + "'";
    return false;
  }
  const std::string copy(text);
  double value = std::strtod(copy.c_str(), nullptr);
  // Below even a double's range (1e-400) strtod gives 0: keep it a non-zero
  // value, which every C30 format underflows, so that the caller warns as for 1e-46.
  const bool nonzero_digit = text.substr(0, text.find_first_of("eE")).find_first_of("123456789") != std::string_view::npos;
  if (value == 0.0 && nonzero_digit) value = std::numeric_limits<double>::denorm_min();
  out = {true, 0, value};
  return true;
}

}  // namespace c30::as
