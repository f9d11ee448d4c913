#include "arith/number_text.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace c30 {

namespace {

Encoded encode_in(double v, FloatFormat format) {
  switch (format) {
    case FloatFormat::Short: return encode_short(v);
    case FloatFormat::Single: return encode_single(v);
    case FloatFormat::Extended: break;
  }
  return encode_extended(v);
}

bool is_hex_digit(char c) {
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F');
}

std::optional<uint64_t> parse_hex_digits(std::string_view digits, int max_digits) {
  if (digits.empty() || static_cast<int>(digits.size()) > max_digits) return std::nullopt;
  uint64_t v = 0;
  for (char c : digits) {
    if (!is_hex_digit(c)) return std::nullopt;
    const int d = c <= '9' ? c - '0' : (c | 0x20) - 'a' + 10;
    v = (v << 4) | static_cast<uint64_t>(d);
  }
  return v;
}

// "inf", "infinity" and "nan" with an optional sign, any case (an IEEE value a
// script may hand over; encode saturates or zeroes it and says so, fidelity.md F4).
std::optional<double> parse_non_finite(std::string_view text) {
  bool negative = false;
  if (!text.empty() && (text[0] == '+' || text[0] == '-')) {
    negative = text[0] == '-';
    text.remove_prefix(1);
  }
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "inf" || lower == "infinity") return negative ? -HUGE_VAL : HUGE_VAL;
  if (lower == "nan") return std::nan("");
  return std::nullopt;
}

}  // namespace

std::string format_extended(Extended x) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02x:%08x", static_cast<unsigned>(static_cast<uint8_t>(x.exponent)),
                static_cast<unsigned>(x.mantissa));
  return buf;
}

std::string format_word(uint32_t word, int hex_digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%0*x", hex_digits, static_cast<unsigned>(word));
  return buf;
}

std::string shortest_decimal(Extended x, FloatFormat format) {
  if (is_zero(x)) return "0";
  const double v = to_double(x);
  const Encoded want = encode_in(v, format);
  char buf[64];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    const Encoded back = encode_in(std::strtod(buf, nullptr), format);
    if (!back.overflow && !back.underflow && back.word == want.word && back.value == want.value) {
      return buf;
    }
  }
  return buf;  // 17 digits always round-trip a double, and every C30 value is one
}

std::string exact_decimal(Extended x) {
  if (is_zero(x)) return "0";
  // glibc prints the exact binary value when asked for enough digits; a C30
  // value needs at most 31 + 127 + 1 fraction digits.
  char buf[512];
  std::snprintf(buf, sizeof buf, "%.200f", to_double(x));
  std::string s = buf;
  const auto dot = s.find('.');
  if (dot != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s;
}

std::optional<Extended> parse_extended(std::string_view text) {
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) return std::nullopt;
  const auto e = parse_hex_digits(text.substr(0, colon), 2);
  const auto m = parse_hex_digits(text.substr(colon + 1), 8);
  if (!e || !m) return std::nullopt;
  return Extended{static_cast<int8_t>(static_cast<uint8_t>(*e)), static_cast<uint32_t>(*m)};
}

std::optional<uint32_t> parse_hex_word(std::string_view text, int max_digits, bool require_prefix) {
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text.remove_prefix(2);
  } else if (require_prefix) {
    return std::nullopt;
  }
  const auto v = parse_hex_digits(text, max_digits);
  if (!v) return std::nullopt;
  return static_cast<uint32_t>(*v);
}

std::optional<double> parse_decimal(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (auto v = parse_non_finite(text)) return v;
  const std::string s(text);
  // Hex floats and strtod's other spellings ("nan(...)", "0x1p3") are not decimal numbers here.
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-')) {
      return std::nullopt;
    }
  }
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;  // overflow to +-inf is kept: encode saturates it and says so
}

std::optional<uint32_t> parse_int_word(std::string_view text) {
  int64_t v = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc{} || ptr != last || first == last) return std::nullopt;
  if (v < INT32_MIN || v > int64_t{UINT32_MAX}) return std::nullopt;
  return static_cast<uint32_t>(v);
}

}  // namespace c30
