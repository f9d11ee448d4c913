// The chip's number formats: worked encodings of c30-facts.md §2.2 (single and
// short words checked against GNU's assembler there) and the rounding,
// saturation and zero rules of docs/fidelity.md F1-F5.
#include <cmath>

#include "arith/formats.hpp"
#include "arith/number_text.hpp"
#include "arith_test_util.hpp"

using c30::test::ext;

namespace {

struct Worked {
  double value;
  uint32_t single;
  uint16_t short_word;  // 0 where the value has no short form
  uint8_t ext_exponent;
  uint32_t ext_mantissa;
};

// c30-facts.md §2.2 (value, single, short, extended).
const Worked kWorked[] = {
    {1.0, 0x00000000, 0x0000, 0x00, 0x00000000},   {-1.0, 0xFF800000, 0xF800, 0xFF, 0x80000000},
    {0.5, 0xFF000000, 0xF000, 0xFF, 0x00000000},   {-0.5, 0xFE800000, 0xE800, 0xFE, 0x80000000},
    {2.0, 0x01000000, 0x1000, 0x01, 0x00000000},   {-2.0, 0x00800000, 0x0800, 0x00, 0x80000000},
    {3.0, 0x01400000, 0x1400, 0x01, 0x40000000},   {-3.0, 0x01C00000, 0x1C00, 0x01, 0xC0000000},
    {1.5, 0x00400000, 0x0400, 0x00, 0x40000000},   {0.25, 0xFE000000, 0xE000, 0xFE, 0x00000000},
    {-4.0, 0x01800000, 0x1800, 0x01, 0x80000000},  {10.0, 0x03200000, 0x3200, 0x03, 0x20000000},
    {100.0, 0x06480000, 0x6480, 0x06, 0x48000000}, {0.1, 0xFC4CCCCD, 0xC4CD, 0xFC, 0x4CCCCCCD},
    {-0.1, 0xFCB33333, 0xCB33, 0xFC, 0xB3333333},  {0.001, 0xF603126F, 0, 0xF6, 0x03126E98},
    {M_PI, 0x01490FDB, 0x1491, 0x01, 0x490FDAA2},
};

}  // namespace

TEST_CASE("worked encodings of c30-facts 2.2", "[formats]") {
  for (const Worked& w : kWorked) {
    CAPTURE(w.value);
    CHECK(c30::encode_single(w.value).word == w.single);
    CHECK(c30::encode_extended(w.value).value == ext(w.ext_exponent, w.ext_mantissa));
    if (w.short_word != 0 || w.value == 1.0) CHECK(c30::encode_short(w.value).word == w.short_word);
  }
  CHECK(c30::encode_single(0.0).word == 0x80000000u);
  CHECK(c30::encode_short(0.0).word == 0x8000u);
  CHECK(c30::encode_extended(0.0).value == c30::kZero);
}

TEST_CASE("limits of each format", "[formats]") {
  // Most positive, least positive, most negative (c30-facts.md §2.1 table).
  CHECK(c30::single_to_double(0x7F7FFFFF) == std::ldexp(2.0 - std::ldexp(1.0, -23), 127));
  CHECK(c30::single_to_double(0x81000000) == std::ldexp(1.0, -127));
  CHECK(c30::single_to_double(0x81FFFFFF) == -std::ldexp(1.0 + std::ldexp(1.0, -23), -127));
  CHECK(c30::single_to_double(0x7F800000) == -std::ldexp(1.0, 128));
  CHECK(c30::short_to_double(0x77FF) == 255.9375);
  CHECK(c30::short_to_double(0x9000) == 0.0078125);
  CHECK(c30::short_to_double(0x7800) == -256.0);
  CHECK(c30::to_double(c30::kMostPositive) == std::ldexp(2.0 - std::ldexp(1.0, -31), 127));
  CHECK(c30::to_double(ext(0x81, 0xFFFFFFFF)) == -std::ldexp(1.0 + std::ldexp(1.0, -31), -127));
}

TEST_CASE("conversions between formats", "[formats]") {
  // Short -> extended: 4-bit exponent sign-extended, 20 zero LSBs (UG 5-12).
  CHECK(c30::from_short(0xC4CD) == ext(0xFC, 0x4CD00000));
  CHECK(c30::short_to_double(0xC4CD) == 3277.0 / 32768.0);  // (1 + 1229/2048) * 2^-4
  CHECK(c30::from_short(0x7800) == ext(0x07, 0x80000000));
  // Single -> extended: 8 zero LSBs.
  CHECK(c30::from_single(0xFC4CCCCD) == ext(0xFC, 0x4CCCCD00));
  // Extended -> single truncates the 8 LSBs (STF, UG 5-13), no rounding.
  CHECK(c30::to_single(ext(0x01, 0x490FDAA2)) == 0x01490FDAu);
  CHECK(c30::to_single(ext(0x00, 0x000000FF)) == 0x00000000u);
  CHECK(c30::to_single(ext(0x00, 0xFFFFFFFF)) == 0x00FFFFFFu);
  CHECK(c30::to_single(c30::kZero) == 0x80000000u);
}

TEST_CASE("short zero: every exponent -8 pattern reads as zero", "[formats]") {
  CHECK(c30::from_short(0x8000) == c30::kZero);
  CHECK(c30::from_short(0x8001) == c30::kZero);
  CHECK(c30::from_short(0x8FFF) == c30::kZero);
  CHECK(c30::short_to_double(0x8800) == 0.0);
}

TEST_CASE("any exponent -128 value is zero", "[formats]") {
  CHECK(c30::is_zero(ext(0x80, 0x12345678)));
  CHECK(c30::to_double(ext(0x80, 0xFFFFFFFF)) == 0.0);
  CHECK(c30::single_to_double(0x80800000) == 0.0);
}

TEST_CASE("encode ties go away from zero", "[formats]") {
  // 1 + 2^-24 lies halfway between 1.0 and 1 + 2^-23.
  CHECK(c30::encode_single(1.0 + std::ldexp(1.0, -24)).word == 0x00000001u);
  // Its negative: magnitude 1 + 2^-23, i.e. -2 + (2^23 - 1) / 2^23 with exponent 0.
  CHECK(c30::encode_single(-(1.0 + std::ldexp(1.0, -24))).word == 0x00FFFFFFu);
  CHECK(c30::encode_short(1.0 + std::ldexp(1.0, -12)).word == 0x0001u);
  // Just below the tie rounds down, and is reported inexact.
  const auto below = c30::encode_single(1.0 + std::ldexp(1.0, -24) - std::ldexp(1.0, -40));
  CHECK(below.word == 0x00000000u);
  CHECK(below.inexact);
  CHECK_FALSE(c30::encode_single(1.5).inexact);
  // Rounding up into the next binade: (2 - 2^-25) -> 2.0.
  CHECK(c30::encode_single(2.0 - std::ldexp(1.0, -25)).word == 0x01000000u);
  // GNU as examples (c30-facts.md §4.10): 255.9 -> 255.875, 0.0078125 exact.
  CHECK(c30::encode_short(255.9).word == 0x77FEu);
  CHECK(c30::encode_short(0.0078125).word == 0x9000u);
}

TEST_CASE("encode range: saturation, underflow, NaN", "[formats]") {
  auto big = c30::encode_single(1e39);
  CHECK(big.word == 0x7F7FFFFFu);
  CHECK(big.overflow);
  CHECK(c30::encode_single(-1e39).word == 0x7F800000u);
  CHECK(c30::encode_single(-std::ldexp(1.0, 128)).word == 0x7F800000u);  // exactly representable
  CHECK_FALSE(c30::encode_single(-std::ldexp(1.0, 128)).overflow);
  CHECK(c30::encode_single(INFINITY).word == 0x7F7FFFFFu);
  CHECK(c30::encode_single(-INFINITY).word == 0x7F800000u);
  auto tiny = c30::encode_single(1e-39);
  CHECK(tiny.word == 0x80000000u);
  CHECK(tiny.underflow);
  // Just below the least positive value rounds up to it.
  CHECK(c30::encode_single(std::ldexp(1.0 - std::ldexp(1.0, -30), -127)).word == 0x81000000u);
  // -2^-127 would need exponent -128: the nearest single is -(1 + 2^-23) * 2^-127
  // (2^-150 away), not 0 (2^-127 away). Found by review: it was flushed to 0.
  CHECK(c30::encode_single(-std::ldexp(1.0, -127)).word == 0x81FFFFFFu);
  CHECK_FALSE(c30::encode_single(-std::ldexp(1.0, -127)).underflow);
  // Between 0 and the least value of each sign: half of it and up rounds to it
  // (a tie away from zero), below that to zero.
  CHECK(c30::encode_single(5e-39).word == 0x81000000u);                      // 2^-127 = 5.88e-39 is nearer
  CHECK(c30::encode_single(std::ldexp(1.0, -128)).word == 0x81000000u);      // the tie
  CHECK(c30::encode_single(std::nextafter(std::ldexp(1.0, -128), 0.0)).underflow);
  CHECK(c30::encode_single(-std::ldexp(1.0 + std::ldexp(1.0, -23), -128)).word == 0x81FFFFFFu);  // the tie
  CHECK(c30::encode_single(-std::ldexp(1.0, -128)).underflow);
  CHECK(c30::encode_short(-0.0078125).word == 0x9FFFu);   // -2^-7: -(1 + 2^-11) * 2^-7 is nearer
  CHECK(c30::encode_short(0.005859375).word == 0x9000u);  // 0.75 * 2^-7
  CHECK(c30::encode_short(0.00390625).word == 0x9000u);   // 2^-8: the tie, away from zero
  CHECK(c30::encode_short(0.0038).underflow);
  CHECK(c30::encode_extended(-std::ldexp(1.0, -127)).value == c30::Extended{-127, 0xFFFFFFFFu});
  auto nan = c30::encode_single(NAN);
  CHECK(nan.word == 0x80000000u);
  CHECK(nan.nan);
  CHECK(c30::encode_short(300.0).word == 0x77FFu);
  CHECK(c30::encode_short(300.0).overflow);
  CHECK(c30::encode_short(-256.0).word == 0x7800u);
  CHECK(c30::encode_short(0.001).underflow);
  CHECK(c30::encode_extended(1e39).value == c30::kMostPositive);
}

TEST_CASE("parse_decimal reads the IEEE non-finite spellings encode handles (F4)", "[formats]") {
  for (const char* t : {"inf", "INF", "+Inf", "infinity", "Infinity"}) {
    const auto v = c30::parse_decimal(t);
    REQUIRE(v);
    CHECK((std::isinf(*v) && *v > 0));
  }
  for (const char* t : {"-inf", "-INFINITY"}) {
    const auto v = c30::parse_decimal(t);
    REQUIRE(v);
    CHECK((std::isinf(*v) && *v < 0));
  }
  for (const char* t : {"nan", "NaN", "-nan", "+NAN"}) {
    const auto v = c30::parse_decimal(t);
    REQUIRE(v);
    CHECK(std::isnan(*v));
  }
  // strtod's other spellings are still refused: they are not decimal numbers.
  for (const char* t : {"0x1p3", "nan(1)", "infx", "in", "--inf", "", "+"}) CHECK_FALSE(c30::parse_decimal(t));
  CHECK(c30::parse_decimal("-1e39") == -1e39);
  CHECK(std::isinf(*c30::parse_decimal("1e999")));  // overflow is kept: encode saturates it
}

TEST_CASE("to_double is exact", "[formats]") {
  // 00:00000001 = 1 + 2^-31; FF:7FFFFFFF = (2 - 2^-31) / 2.
  CHECK(c30::to_double(ext(0x00, 0x00000001)) == 1.0 + std::ldexp(1.0, -31));
  CHECK(c30::to_double(ext(0xFF, 0x7FFFFFFF)) == 1.0 - std::ldexp(1.0, -32));
  CHECK(c30::to_double(ext(0x00, 0xFFFFFFFF)) == -1.0 - std::ldexp(1.0, -31));
}
