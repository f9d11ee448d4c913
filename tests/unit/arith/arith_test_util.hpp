// Helpers shared by the arithmetic unit tests: build operands from the
// notation of TI's examples and compare flag sets readably.
#pragma once

#include <catch2/catch.hpp>

#include <cstdio>
#include <sstream>
#include <string>

#include "arith/formats.hpp"
#include "arith/number_text.hpp"
#include "arith/status.hpp"

namespace c30::test {

// ee:mmmmmmmm as TI prints register values.
inline Extended ext(uint8_t exponent, uint32_t mantissa) {
  return Extended{static_cast<int8_t>(exponent), mantissa};
}

// The named flags present in an ST value, e.g. "N V LV".
inline std::string flags(uint32_t st) {
  std::string s;
  const std::pair<uint32_t, const char*> names[] = {{st::kN, "N"},   {st::kZ, "Z"},     {st::kV, "V"},
                                                   {st::kUF, "UF"}, {st::kC, "C"},     {st::kLV, "LV"},
                                                   {st::kLUF, "LUF"}, {st::kOVM, "OVM"}};
  for (const auto& [bit, name] : names) {
    if (st & bit) s += s.empty() ? name : std::string(" ") + name;
  }
  return s;
}

// For failure messages: ee:mmmmmmmm of a value, 0xXXXXXXXX of a word.
inline std::string text(Extended x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%02X:%08X", static_cast<unsigned>(static_cast<uint8_t>(x.exponent)),
                static_cast<unsigned>(x.mantissa));
  return buf;
}

inline std::string hex32(uint32_t w) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "0x%08X", static_cast<unsigned>(w));
  return buf;
}

}  // namespace c30::test

namespace Catch {
template <>
struct StringMaker<c30::Extended> {
  static std::string convert(const c30::Extended& x) { return c30::format_extended(x); }
};
}  // namespace Catch
