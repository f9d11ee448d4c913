// Floating-point instructions, expected values worked by hand from TI's
// definitions (TI-UG ch. 5 and 13) and docs/fidelity.md; each case says how.
#include <cmath>

#include "arith/float_ops.hpp"
#include "arith_test_util.hpp"

using c30::Extended;
using c30::test::ext;
using c30::test::flags;
namespace st = c30::st;

namespace {

const Extended kOneF = ext(0x00, 0x00000000);       // 1.0
const Extended kMinusOne = ext(0xFF, 0x80000000);   // -1.0 = -2 * 2^-1
const Extended kTwo = ext(0x01, 0x00000000);        // 2.0
const Extended kMinusTwo = ext(0x00, 0x80000000);   // -2.0
const Extended kThree = ext(0x01, 0x40000000);      // 1.5 * 2
const Extended kHalf = ext(0xFF, 0x00000000);       // 0.5
const Extended kOneAndHalf = ext(0x00, 0x40000000); // 1.5
const Extended kMinPositive = ext(0x81, 0x00000000); // 2^-127

}  // namespace

TEST_CASE("ADDF worked cases", "[float][addf]") {
  uint32_t s = 0;
  CHECK(c30::addf(kOneF, kOneF, s) == kTwo);
  CHECK(flags(s) == "");
  // 3.0 + 0.5 = 3.5 = 1.75 * 2^1: fraction .11 -> 0x60000000.
  CHECK(c30::addf(kThree, kHalf, s) == ext(0x01, 0x60000000));
  // 0.1 + 0.1 from singles: the significand doubles, exponent + 1.
  CHECK(c30::addf(ext(0xFC, 0x4CCCCD00), ext(0xFC, 0x4CCCCD00), s) == ext(0xFD, 0x4CCCCD00));
  // 1.0 + (-2.0): sig 2^31 - 2^32 = -2^31 -> normalise once: -2^32 at exponent -1 = -1.0.
  CHECK(c30::addf(kOneF, kMinusTwo, s) == kMinusOne);
  CHECK(flags(s) == "N");
}

TEST_CASE("exact cancellation gives Z without UF", "[float][addf]") {
  uint32_t s = 0;
  CHECK(c30::addf(kOneF, kMinusOne, s) == c30::kZero);
  CHECK(flags(s) == "Z");  // fidelity A3: not an underflow (MAME sets UF)
  CHECK(c30::subf(kThree, kThree, s) == c30::kZero);
  CHECK(flags(s) == "Z");
  // UG example 5-14: (1 + 2^-31) - 1 = 2^-31: a left shift of 31.
  CHECK(c30::subf(ext(0x00, 0x00000001), kOneF, s) == ext(0xE1, 0x00000000));
  CHECK(flags(s) == "");
}

TEST_CASE("UG example 5-15: a 32-bit normalising shift", "[float][addf]") {
  // (2 - 2^-31) * 2^127 + (-2 * 2^127) = -2^-31 * 2^127 = -2 * 2^95.
  uint32_t s = 0;
  CHECK(c30::addf(c30::kMostPositive, c30::kMostNegative, s) == ext(0x5F, 0x80000000));
  CHECK(flags(s) == "N");
}

TEST_CASE("zero operands", "[float]") {
  uint32_t s = 0;
  const Extended garbage_zero = ext(0x80, 0xDEADBEEF);
  CHECK(c30::addf(kThree, garbage_zero, s) == kThree);
  CHECK(c30::addf(garbage_zero, kMinusOne, s) == kMinusOne);
  CHECK(flags(s) == "N");
  CHECK(c30::subf(garbage_zero, kThree, s) == ext(0x01, 0xC0000000));  // 0 - 3 = -3
  CHECK(c30::addf(garbage_zero, c30::kZero, s) == c30::kZero);
  CHECK(flags(s) == "Z");
  CHECK(c30::mpyf(kThree, garbage_zero, s) == c30::kZero);  // UG example 5-12
  CHECK(flags(s) == "Z");
  CHECK(c30::negf(garbage_zero, s) == c30::kZero);
  CHECK(c30::absf(garbage_zero, s) == c30::kZero);
  CHECK(flags(s) == "Z");
}

TEST_CASE("alignment shifts 0..40", "[float][addf]") {
  // 1.0 + 2^-d: exact for d <= 31 (mantissa bit 31 - d set); for d >= 32 the
  // aligned operand is shifted out entirely and the result is 1.0.
  for (int d = 0; d <= 40; ++d) {
    CAPTURE(d);
    uint32_t s = 0;
    const Extended small{static_cast<int8_t>(-d), 0};
    const Extended want = d == 0 ? kTwo : ext(0x00, d <= 31 ? 1u << (31 - d) : 0u);
    CHECK(c30::addf(kOneF, small, s) == want);
    CHECK(c30::addf(small, kOneF, s) == want);  // commutative
  }
  // A negative operand aligned by 41: floor(-2^32 / 2^41) = -1 LSB of 2^-31
  // (fidelity A1): 1.0 - 2^-40 becomes 1 - 2^-31 = FF:7FFFFFFE.
  uint32_t s = 0;
  CHECK(c30::addf(kOneF, ext(0xD7, 0x80000000), s) == ext(0xFF, 0x7FFFFFFE));
  // The subtrahend is aligned before subtracting: 1.0 - 2^-40 the same way.
  CHECK(c30::subf(kOneF, ext(0xD8, 0x00000000), s) == ext(0x00, 0x00000000));
  // (positive 2^-40 floors to 0 on the 2^-31 grid, so 1.0 - 0 = 1.0)
}

TEST_CASE("overflow saturation", "[float]") {
  uint32_t s = 0;
  CHECK(c30::addf(c30::kMostPositive, c30::kMostPositive, s) == c30::kMostPositive);
  CHECK(flags(s) == "V LV");
  s = 0;
  CHECK(c30::addf(c30::kMostNegative, c30::kMostNegative, s) == c30::kMostNegative);
  CHECK(flags(s) == "N V LV");
  s = 0;
  CHECK(c30::mpyf(c30::kMostPositive, kTwo, s) == c30::kMostPositive);
  CHECK(flags(s) == "V LV");
  s = 0;
  CHECK(c30::mpyf(c30::kMostNegative, kTwo, s) == c30::kMostNegative);
  CHECK(flags(s) == "N V LV");
}

TEST_CASE("underflow: zero result, UF, flags of the exact value", "[float]") {
  uint32_t s = 0;
  // 2^-127 - 1.5 * 2^-127 = -2^-128: exponent -128 (fidelity A4).
  CHECK(c30::subf(kMinPositive, ext(0x81, 0x40000000), s) == c30::kZero);
  CHECK(flags(s) == "N UF LUF");
  s = 0;
  // 2^-127 * 0.5 = 2^-128.
  CHECK(c30::mpyf(kMinPositive, kHalf, s) == c30::kZero);
  CHECK(flags(s) == "UF LUF");
  // LUF stays latched after a normal operation; UF is cleared.
  CHECK(c30::addf(kOneF, kOneF, s) == kTwo);
  CHECK(flags(s) == "LUF");
}

TEST_CASE("MPYF worked cases", "[float][mpyf]") {
  uint32_t s = 0;
  CHECK(c30::mpyf(kThree, kHalf, s) == kOneAndHalf);
  // (-2) * (-2) = 4: the 2-bit normalising shift (UG example 5-8).
  CHECK(c30::mpyf(kMinusTwo, kMinusTwo, s) == ext(0x02, 0x00000000));
  CHECK(c30::mpyf(kMinusOne, kMinusOne, s) == kOneF);
  // 0.1 * 10 from singles: 24-bit significands 0xCCCCCD and 0xA00000, product
  // 2^47 + 2^21; >> 15 = 2^32 + 2^6; one right shift: 2^31 + 2^5 at exponent 0.
  CHECK(c30::mpyf(ext(0xFC, 0x4CCCCD00), ext(0x03, 0x20000000), s) == ext(0x00, 0x00000020));
  // The 8 LSBs of an extended operand do not take part (UG 5-27).
  CHECK(c30::mpyf(ext(0x00, 0x000000FF), kOneF, s) == kOneF);
  // 1.5 * -1.5 = -2.25 = -(1.125 * 2): -2 + 0.875 -> 01:F0000000.
  CHECK(c30::mpyf(kOneAndHalf, ext(0x00, 0xC0000000), s) == ext(0x01, 0xF0000000));
  CHECK(flags(s) == "N");
}

TEST_CASE("SUBRF and CMPF", "[float]") {
  uint32_t s = 0;
  CHECK(c30::subrf(kOneF, kThree, s) == kTwo);  // src - dst = 3 - 1
  c30::cmpf(kOneF, kTwo, s);                      // 1 - 2 < 0
  CHECK(flags(s) == "N");
  c30::cmpf(kThree, kThree, s);
  CHECK(flags(s) == "Z");
  c30::cmpf(c30::kMostPositive, c30::kMostNegative, s);  // overflows: V, sign of exact result
  CHECK(flags(s) == "V LV");
}

TEST_CASE("NEGF edges", "[float][negf]") {
  uint32_t s = 0;
  CHECK(c30::negf(kOneF, s) == kMinusOne);
  CHECK(flags(s) == "N");
  CHECK(c30::negf(kMinusOne, s) == kOneF);
  CHECK(c30::negf(kOneAndHalf, s) == ext(0x00, 0xC0000000));  // -1.5 = -2 + 0.5
  CHECK(c30::negf(kMinusTwo, s) == kTwo);
  // -(2^-127) needs exponent -128: underflow (fidelity N1).
  s = 0;
  CHECK(c30::negf(kMinPositive, s) == c30::kZero);
  CHECK(flags(s) == "N UF LUF");
  // -(-2 * 2^127) = 2^128 overflows (fidelity N2).
  s = 0;
  CHECK(c30::negf(c30::kMostNegative, s) == c30::kMostPositive);
  CHECK(flags(s) == "V LV");
}

TEST_CASE("ABSF", "[float][absf]") {
  uint32_t s = st::kN;
  CHECK(c30::absf(ext(0x00, 0xC0000000), s) == kOneAndHalf);
  CHECK(flags(s) == "");
  CHECK(c30::absf(kMinusOne, s) == kOneF);
  CHECK(c30::absf(kThree, s) == kThree);
  s = 0;
  CHECK(c30::absf(c30::kMostNegative, s) == c30::kMostPositive);
  CHECK(flags(s) == "V LV");
}

TEST_CASE("FLOAT", "[float][float_]") {
  uint32_t s = 0;
  CHECK(c30::float_(0, s) == c30::kZero);
  CHECK(flags(s) == "Z");
  CHECK(c30::float_(1, s) == kOneF);
  CHECK(c30::float_(0xFFFFFFFF, s) == kMinusOne);
  CHECK(flags(s) == "N");
  CHECK(c30::float_(0xFFFFFFFE, s) == kMinusTwo);
  CHECK(c30::float_(0xFFFFFFFD, s) == ext(0x01, 0xC0000000));  // -3
  CHECK(c30::float_(0x7FFFFFFF, s) == ext(0x1E, 0x7FFFFFFE));  // (2 - 2^-30) * 2^30
  CHECK(c30::float_(0x80000000, s) == ext(0x1E, 0x80000000));  // -2 * 2^30
  CHECK(c30::float_(100, s) == ext(0x06, 0x48000000));
}

TEST_CASE("FIX saturation and floor rounding", "[float][fix]") {
  uint32_t s = 0;
  CHECK(c30::fix(kOneAndHalf, s) == 1u);
  CHECK(c30::fix(ext(0x00, 0xC0000000), s) == 0xFFFFFFFEu);  // floor(-1.5) = -2
  CHECK(flags(s) == "N");
  CHECK(c30::fix(kHalf, s) == 0u);
  CHECK(flags(s) == "Z");
  CHECK(c30::fix(ext(0xFE, 0x80000000), s) == 0xFFFFFFFFu);  // floor(-0.5) = -1
  CHECK(c30::fix(ext(0x81, 0x80000000), s) == 0xFFFFFFFFu);  // floor(-2^-126) = -1
  CHECK(c30::fix(c30::kZero, s) == 0u);
  CHECK(c30::fix(ext(0x1E, 0x7FFFFFFE), s) == 0x7FFFFFFFu);
  CHECK(flags(s) == "");
  CHECK(c30::fix(ext(0x1E, 0x80000000), s) == 0x80000000u);  // -2^31 fits
  CHECK(flags(s) == "N");
  s = 0;
  CHECK(c30::fix(ext(0x1F, 0x00000000), s) == 0x7FFFFFFFu);  // 2^31 does not
  CHECK(flags(s) == "V LV");
  s = 0;
  CHECK(c30::fix(ext(0x1F, 0x80000000), s) == 0x80000000u);  // -2^32
  CHECK(flags(s) == "N V LV");
  CHECK(c30::fix(c30::kMostPositive, s) == 0x7FFFFFFFu);
}

TEST_CASE("NORM", "[float][norm]") {
  uint32_t s = 0;
  // TI example (UG 13-182): 0x00001001 has 19 non-significant sign bits.
  CHECK(c30::norm(ext(0x00, 0x00001001), s) == ext(0xED, 0x00080000));
  CHECK(flags(s) == "");
  // -4096 * 2^-31 = -2^-19 = -2 * 2^-20.
  CHECK(c30::norm(ext(0x00, 0xFFFFF000), s) == ext(0xEC, 0x80000000));
  CHECK(flags(s) == "N");
  // 0x40000000 = 0.5: one shift, the leading one becomes the implied bit.
  CHECK(c30::norm(ext(0x05, 0x40000000), s) == ext(0x04, 0x00000000));
  // 0x80000000 = -1.0 as a fraction: -2 * 2^(e-1).
  CHECK(c30::norm(ext(0x05, 0x80000000), s) == ext(0x04, 0x80000000));
  CHECK(c30::norm(ext(0x05, 0x00000000), s) == c30::kZero);
  CHECK(flags(s) == "Z");
  s = 0;
  CHECK(c30::norm(ext(0x81, 0x00001001), s) == c30::kZero);  // -127 - 19 underflows
  CHECK(flags(s) == "UF LUF");
}

TEST_CASE("RND carry into the exponent and ties", "[float][rnd]") {
  uint32_t s = 0;
  CHECK(c30::rnd(ext(0x07, 0x33C16EEF), s) == ext(0x07, 0x33C16F00));  // UG 13-203
  CHECK(flags(s) == "");
  CHECK(c30::rnd(ext(0x00, 0x00000080), s) == ext(0x00, 0x00000100));  // tie: toward +inf
  CHECK(c30::rnd(ext(0x00, 0x0000007F), s) == ext(0x00, 0x00000000));
  CHECK(c30::rnd(ext(0x00, 0x80000080), s) == ext(0x00, 0x80000100));  // negative tie: more positive
  // 1.11..1 (24 ones) + half an LSB = 2.0: the exponent moves.
  CHECK(c30::rnd(ext(0x00, 0x7FFFFF80), s) == ext(0x01, 0x00000000));
  // -1 - 2^-24 rounds (tie, toward +inf) to -1.0 = -2 * 2^-1.
  CHECK(c30::rnd(ext(0x00, 0xFFFFFF80), s) == kMinusOne);
  CHECK(flags(s) == "N");
  s = 0;
  CHECK(c30::rnd(c30::kMostPositive, s) == ext(0x7F, 0x7FFFFF00));  // largest single
  CHECK(flags(s) == "V LV");
}

TEST_CASE("RND of zero sets UF and leaves Z alone", "[float][rnd]") {
  uint32_t s = st::kZ | st::kN;
  CHECK(c30::rnd(ext(0x80, 0x12345678), s) == c30::kZero);
  CHECK(flags(s) == "Z UF LUF");  // N cleared, Z untouched (UG 13-202)
  s = 0;
  CHECK(c30::rnd(c30::kZero, s) == c30::kZero);
  CHECK(flags(s) == "UF LUF");
}

TEST_CASE("LDE/LDM", "[float]") {
  CHECK(c30::lde(kOneAndHalf, ext(0x05, 0x12345678)) == ext(0x05, 0x40000000));
  CHECK(c30::lde(kOneAndHalf, ext(0x80, 0x12345678)) == c30::kZero);  // fidelity L1
  CHECK(c30::ldm(ext(0x05, 0), kOneAndHalf) == ext(0x05, 0x40000000));
}

TEST_CASE("LDF flags", "[float]") {
  uint32_t s = st::kLV | st::kV | st::kC | st::kOVM;
  CHECK(c30::ldf(kMinusOne, s) == kMinusOne);
  CHECK(flags(s) == "N C LV OVM");  // V cleared, LV and C kept
  c30::ldf(ext(0x80, 0x80000000), s);  // a zero with the sign bit set is not negative
  CHECK(flags(s) == "Z C LV OVM");
  c30::ldf(kThree, s);
  CHECK(flags(s) == "C LV OVM");
  CHECK(c30::stf(ext(0x01, 0x490FDAA2)) == 0x01490FDAu);
}

TEST_CASE("float ops leave non-flag ST bits alone", "[float]") {
  const uint32_t other = st::kC | st::kOVM | st::kRM | st::kCE | st::kGIE;
  uint32_t s = other;
  c30::mpyf(kThree, kThree, s);
  CHECK(s == other);
}
