// Helpers shared by the arithmetic unit tests: build operands from the
// notation of TI's examples and compare flag sets readably.
#pragma once

#include <catch2/catch.hpp>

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

}  // namespace c30::test

namespace Catch {
template <>
struct StringMaker<c30::Extended> {
  static std::string convert(const c30::Extended& x) { return c30::format_extended(x); }
};
}  // namespace Catch
