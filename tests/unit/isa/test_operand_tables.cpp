// The small tables the instruction table refers to: registers, conditions,
// indirect modes, and the text of short-float immediates.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <set>
#include <string>

#include "arith/formats.hpp"
#include "arith/status.hpp"
#include "isa/conditions.hpp"
#include "isa/indirect_modes.hpp"
#include "isa/registers.hpp"
#include "isa/short_float_text.hpp"

using namespace c30::isa;

TEST_CASE("register names and numbers (§1.1)", "[registers]") {
  CHECK(register_name(0x00) == "R0");
  CHECK(register_name(0x0F) == "AR7");
  CHECK(register_name(0x10) == "DP");
  CHECK(register_name(0x15) == "ST");
  CHECK(register_name(0x18) == "IOF");
  CHECK(register_name(0x1B) == "RC");
  CHECK(register_name(0x1C) == "?");
  for (unsigned n = 0; n < reg::kCount; ++n) CHECK(register_from_name(register_name(n)) == n);
  CHECK(register_from_name("ar3") == uint8_t{0x0B});
  CHECK(register_from_name("F7") == uint8_t{7});
  CHECK_FALSE(register_from_name("R8").has_value());
  CHECK_FALSE(register_from_name("IVTP").has_value());
}

TEST_CASE("condition table (§4.3)", "[conditions]") {
  CHECK(condition_table().size() == 20);
  std::set<unsigned> codes;
  for (const auto& row : condition_table()) codes.insert(row.code);
  for (unsigned c = 0; c < 32; ++c) {
    const bool reserved = c == 0x0B || c >= 0x15;
    CHECK((codes.count(c) == 0) == reserved);
    CHECK((find_condition(c) == nullptr) == reserved);
  }
  const std::pair<const char*, uint8_t> names[] = {
      {"U", 0x00},  {"LO", 0x01}, {"C", 0x01},  {"LS", 0x02}, {"HI", 0x03},  {"HS", 0x04}, {"NC", 0x04},
      {"EQ", 0x05}, {"Z", 0x05},  {"NE", 0x06}, {"NZ", 0x06}, {"LT", 0x07},  {"N", 0x07},  {"LE", 0x08},
      {"GT", 0x09}, {"P", 0x09},  {"GE", 0x0A}, {"NN", 0x0A}, {"NV", 0x0C},  {"V", 0x0D},  {"NUF", 0x0E},
      {"UF", 0x0F}, {"NLV", 0x10}, {"LV", 0x11}, {"NLUF", 0x12}, {"LUF", 0x13}, {"ZUF", 0x14}, {"zuf", 0x14},
  };
  for (const auto& [name, code] : names) CHECK(condition_from_name(name) == code);
  CHECK_FALSE(condition_from_name("").has_value());
  CHECK_FALSE(condition_from_name("XX").has_value());
}

TEST_CASE("condition tests against ST", "[conditions]") {
  using namespace c30::st;
  const auto holds = [](const char* name, uint32_t st) { return condition_holds(*find_condition(*condition_from_name(name)), st); };
  CHECK(holds("U", 0));
  CHECK(holds("U", 0xFFFF));
  CHECK(holds("LO", kC));
  CHECK_FALSE(holds("LO", 0));
  CHECK(holds("LS", kZ));
  CHECK(holds("LS", kC));
  CHECK_FALSE(holds("HI", kZ));
  CHECK(holds("HI", kN));
  CHECK(holds("HS", kZ));
  CHECK(holds("LE", kN));
  CHECK(holds("GT", 0));
  CHECK_FALSE(holds("GT", kZ));
  CHECK(holds("GE", kZ));
  CHECK_FALSE(holds("GE", kN));
  CHECK(holds("ZUF", kUF));
  CHECK(holds("ZUF", kZ));
  CHECK_FALSE(holds("ZUF", kLUF));
  CHECK(holds("NLUF", kUF));
  CHECK(holds("LV", kLV | kV));
}

TEST_CASE("indirect mode table: 26 modes (§4.2)", "[indirect]") {
  CHECK(indirect_mode_table().size() == 26);
  std::set<std::string_view> syntaxes;
  for (const auto& mode : indirect_mode_table()) syntaxes.insert(mode.syntax);
  CHECK(syntaxes.size() == 26);
  for (unsigned code = 0x1A; code < 0x20; ++code) CHECK(find_indirect_mode(code) == nullptr);
  CHECK(find_indirect_mode(0x06)->modify == Modify::kPostCircular);
  CHECK(find_indirect_mode(0x0E)->index == IndexSource::kIR0);
  CHECK(find_indirect_mode(0x17)->index == IndexSource::kIR1);
  CHECK(find_indirect_mode(0x17)->subtract);
  CHECK(find_indirect_mode(0x19)->modify == Modify::kPostBitReversed);
  CHECK(find_indirect_mode(0x18)->index == IndexSource::kNone);
  int circular = 0;
  for (const auto& mode : indirect_mode_table()) circular += mode.modify == Modify::kPostCircular ? 1 : 0;
  CHECK(circular == 6);  // 06, 07, 0E, 0F, 16, 17 (§4.2.1)
}

TEST_CASE("short-float text round-trips for all 65536 patterns", "[short-float]") {
  for (uint32_t bits = 0; bits <= 0xFFFF; ++bits) {
    const auto word = static_cast<uint16_t>(bits);
    const double value = c30::to_double(c30::from_short(word));
    const std::string shortest = format_short_float(word, FloatStyle::kShortestRoundTrip);
    const std::string exact = format_short_float(word, FloatStyle::kExact);
    INFO(std::hex << bits << " " << shortest << " " << exact);
    CHECK(shortest.find('.') != std::string::npos);
    CHECK(std::strtod(exact.c_str(), nullptr) == value);
    if ((word >> 12) == 0x8) {  // exponent -8: zero, whatever the other bits
      CHECK(shortest == "0.0");
      continue;
    }
    CHECK(c30::encode_short(std::strtod(shortest.c_str(), nullptr)).word == word);
    // shortest: one decimal fewer would not round-trip
    const auto dot = shortest.find('.');
    const int decimals = static_cast<int>(shortest.size() - dot - 1);
    if (decimals > 1) {
      char fewer[64];
      std::snprintf(fewer, sizeof fewer, "%.*f", decimals - 1, value);
      CHECK(c30::encode_short(std::strtod(fewer, nullptr)).word != word);
    }
  }
  CHECK(format_short_float(0x0000, FloatStyle::kShortestRoundTrip) == "1.0");
  CHECK(format_short_float(0x0400, FloatStyle::kShortestRoundTrip) == "1.5");
  CHECK(format_short_float(0x77FE, FloatStyle::kExact) == "255.875");       // §4.10 ✔ addf 255.9
  CHECK(format_short_float(0x77FE, FloatStyle::kShortestRoundTrip) == "255.9");
  CHECK(format_short_float(0x9000, FloatStyle::kExact) == "0.0078125");     // §4.10 ✔ 2^-7
  CHECK(format_short_float(0x8000, FloatStyle::kExact) == "0.0");
}
