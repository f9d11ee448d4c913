// Integer, logical and shift instructions at the 32-bit boundaries, with OVM off
// and on. Expected values worked by hand from TI's definitions (UG 13-28/29 and
// the instruction pages) and docs/fidelity.md I1-I7.
#include "arith/int_ops.hpp"
#include "arith_test_util.hpp"

using c30::test::flags;
namespace st = c30::st;

TEST_CASE("ADDI and ADDC", "[int]") {
  uint32_t s = 0;
  CHECK(c30::addi(1, 1, s) == 2u);
  CHECK(flags(s) == "");
  CHECK(c30::addi(0xFFFFFFFF, 1, s) == 0u);  // -1 + 1: carry out, no overflow
  CHECK(flags(s) == "Z C");
  s = 0;
  CHECK(c30::addi(0x7FFFFFFF, 1, s) == 0x80000000u);  // exact +2^31: N = 0 (fidelity I1)
  CHECK(flags(s) == "V LV");
  s = st::kOVM;
  CHECK(c30::addi(0x7FFFFFFF, 1, s) == 0x7FFFFFFFu);
  CHECK(flags(s) == "V LV OVM");
  s = 0;
  CHECK(c30::addi(0x80000000, 0x80000000, s) == 0u);  // exact -2^32: Z = 0, N = 1
  CHECK(flags(s) == "N V C LV");
  s = st::kOVM;
  CHECK(c30::addi(0x80000000, 0x80000000, s) == 0x80000000u);
  s = st::kC;
  CHECK(c30::addc(0xFFFFFFFF, 0, s) == 0u);
  CHECK(flags(s) == "Z C");
  s = st::kC;
  CHECK(c30::addc(2, 3, s) == 6u);
  CHECK(flags(s) == "");
}

TEST_CASE("SUBI, SUBB, SUBRI, SUBRB", "[int]") {
  uint32_t s = 0;
  CHECK(c30::subi(0, 1, s) == 0xFFFFFFFFu);  // borrow
  CHECK(flags(s) == "N C");
  s = 0;
  CHECK(c30::subi(0x80000000, 1, s) == 0x7FFFFFFFu);  // exact -2^31 - 1
  CHECK(flags(s) == "N V LV");
  s = st::kOVM;
  CHECK(c30::subi(0x80000000, 1, s) == 0x80000000u);
  // UG SUBB example: 250 - 199 - 1 = 50, no borrow.
  s = st::kC;
  CHECK(c30::subb(0xFA, 0xC7, s) == 0x32u);
  CHECK(flags(s) == "");
  s = st::kC;
  CHECK(c30::subb(5, 5, s) == 0xFFFFFFFFu);  // 5 - 5 - 1: borrow
  CHECK(flags(s) == "N C");
  s = 0;
  CHECK(c30::subri(5, 3, s) == 0xFFFFFFFEu);  // src - dst = 3 - 5
  CHECK(flags(s) == "N C");
  s = st::kC;
  CHECK(c30::subrb(5, 3, s) == 0xFFFFFFFDu);  // 3 - 5 - 1
  s = st::kC;
  CHECK(c30::subrb(3, 5, s) == 1u);  // 5 - 3 - 1
  CHECK(flags(s) == "");
}

TEST_CASE("NEGI, NEGB, ABSI", "[int]") {
  uint32_t s = 0;
  CHECK(c30::negi(1, s) == 0xFFFFFFFFu);
  CHECK(flags(s) == "N C");
  CHECK(c30::negi(0, s) == 0u);
  CHECK(flags(s) == "Z");
  CHECK(c30::negi(0x80000000, s) == 0x80000000u);  // exact +2^31
  CHECK(flags(s) == "V C LV");
  s = st::kOVM;
  CHECK(c30::negi(0x80000000, s) == 0x7FFFFFFFu);
  s = st::kC;
  CHECK(c30::negb(0, s) == 0xFFFFFFFFu);
  CHECK(flags(s) == "N C");
  s = st::kC;
  CHECK(c30::absi(0xFFFFFFFB, s) == 5u);  // C unchanged
  CHECK(flags(s) == "C");
  s = 0;
  CHECK(c30::absi(0x80000000, s) == 0x80000000u);  // fidelity I7
  CHECK(flags(s) == "V LV");
  s = st::kOVM;
  CHECK(c30::absi(0x80000000, s) == 0x7FFFFFFFu);
}

TEST_CASE("CMPI infinite precision flags", "[int]") {
  uint32_t s = 0;
  c30::cmpi(0x80000000, 1, s);  // -2^31 - 1: less than, and overflowed
  CHECK(flags(s) == "N V LV");
  s = 0;
  c30::cmpi(5, 5, s);
  CHECK(flags(s) == "Z");
  c30::cmpi(1, 2, s);
  CHECK(flags(s) == "N C");
  c30::cmpi(0x7FFFFFFF, 0xFFFFFFFF, s);  // 2^31 - 1 - (-1) = 2^31
  CHECK(flags(s) == "V C LV");
}

TEST_CASE("MPYI", "[int]") {
  uint32_t s = st::kC;
  CHECK(c30::mpyi(0x00FFFFFF, 2, s) == 0xFFFFFFFEu);  // -1 * 2 (24-bit operands)
  CHECK(flags(s) == "N C");
  CHECK(c30::mpyi(0x12000003, 0xAB000005, s) == 15u);  // bits 31-24 ignored
  s = 0;
  // (2^23 - 1)^2 = 2^46 - 2^24 + 1: too wide; low 32 bits 0xFF000001.
  CHECK(c30::mpyi(0x7FFFFF, 0x7FFFFF, s) == 0xFF000001u);
  CHECK(flags(s) == "V LV");
  s = st::kOVM;
  CHECK(c30::mpyi(0x7FFFFF, 0x7FFFFF, s) == 0x7FFFFFFFu);
  s = st::kOVM;
  CHECK(c30::mpyi(0x800000, 0x7FFFFF, s) == 0x80000000u);  // -2^23 * (2^23 - 1)
}

TEST_CASE("logical flags", "[int]") {
  uint32_t s = st::kV | st::kC | st::kUF;
  CHECK(c30::and_(0xF0F0, 0xFF00, s) == 0xF000u);
  CHECK(flags(s) == "C");  // V and UF cleared, C kept
  CHECK(c30::andn(0xF0F0, 0xFF00, s) == 0x00F0u);
  CHECK(c30::or_(0x80000000, 1, s) == 0x80000001u);
  CHECK(flags(s) == "N C");
  CHECK(c30::xor_(0x1234, 0x1234, s) == 0u);
  CHECK(flags(s) == "Z C");
  CHECK(c30::not_(0, s) == 0xFFFFFFFFu);
  CHECK(flags(s) == "N C");
  c30::tstb(1, 2, s);
  CHECK(flags(s) == "Z C");
}

TEST_CASE("shift counts", "[int]") {
  uint32_t s = 0;
  CHECK(c30::ash(1, 3, s) == 8u);
  CHECK(flags(s) == "");
  CHECK(c30::ash(0x80000001, 1, s) == 2u);  // the sign changes: overflow
  CHECK(flags(s) == "V C LV");
  s = 0;
  CHECK(c30::ash(0x80000000, 0x7F, s) == 0xC0000000u);  // count -1
  CHECK(flags(s) == "N");
  CHECK(c30::ash(3, static_cast<uint32_t>(-1), s) == 1u);
  CHECK(flags(s) == "C");
  CHECK(c30::ash(5, 0, s) == 5u);  // count 0: C = 0
  CHECK(flags(s) == "");
  CHECK(c30::ash(0x3, 32, s) == 0u);  // C = old bit 0; 3 x 2^32 overflows
  CHECK(flags(s) == "Z V C LV");
  s = 0;
  CHECK(c30::ash(0xFFFFFFFF, 33, s) == 0u);
  CHECK(flags(s) == "Z V LV");
  s = 0;
  CHECK(c30::ash(0xFFFFFFFF, 31, s) == 0x80000000u);  // -1 x 2^31 = -2^31 fits
  CHECK(flags(s) == "N C");
  CHECK(c30::ash(0xC0000000, 1, s) == 0x80000000u);  // -2^30 x 2 fits
  CHECK(flags(s) == "N C");
  CHECK(c30::ash(0x40000000, 1, s) == 0x80000000u);  // 2^30 x 2 does not
  CHECK(flags(s) == "N V LV");
  s = st::kOVM;
  CHECK(c30::ash(0x40000000, 1, s) == 0x80000000u);  // OVM does not saturate a shift
  CHECK((s & (st::kV | st::kLV)) == (st::kV | st::kLV));
  s = 0;
  CHECK(c30::ash(0, 40, s) == 0u);  // zero never overflows
  CHECK(flags(s) == "Z");
  CHECK(c30::ash(0x80000000, static_cast<uint32_t>(-32), s) == 0xFFFFFFFFu);
  CHECK(flags(s) == "N C");
  CHECK(c30::ash(0x80000000, 0x40, s) == 0xFFFFFFFFu);  // 0x40 = -64
  CHECK(c30::ash(0x7FFFFFFF, 0x40, s) == 0u);
  CHECK(flags(s) == "Z");
  CHECK(c30::ash(1, 0xFFFFFF83, s) == 8u);  // only bits 6-0 count: +3
  CHECK(c30::ash(1, 0x3F, s) == 0u);        // +63
  CHECK(flags(s) == "Z V LV");
  s = 0;
  CHECK(c30::lsh(0x80000000, 0x7F, s) == 0x40000000u);
  CHECK(flags(s) == "");
  CHECK(c30::lsh(0x80000000, static_cast<uint32_t>(-32), s) == 0u);
  CHECK(flags(s) == "Z C");
  CHECK(c30::lsh(0x80000000, static_cast<uint32_t>(-33), s) == 0u);
  CHECK(flags(s) == "Z");
  CHECK(c30::lsh(0x40000001, 1, s) == 0x80000002u);
  CHECK(flags(s) == "N");
  s = st::kV | st::kUF;
  c30::lsh(1, 1, s);
  CHECK(flags(s) == "");  // V = UF = 0
}

TEST_CASE("rotates", "[int]") {
  uint32_t s = 0;
  CHECK(c30::rol(0x80000001, s) == 3u);
  CHECK(flags(s) == "C");
  s = 0;
  CHECK(c30::rolc(0x80000000, s) == 0u);
  CHECK(flags(s) == "Z C");
  CHECK(c30::rolc(0, s) == 1u);  // the old C comes in
  CHECK(flags(s) == "");
  CHECK(c30::ror(1, s) == 0x80000000u);
  CHECK(flags(s) == "N C");
  s = st::kC;
  CHECK(c30::rorc(2, s) == 0x80000001u);
  CHECK(flags(s) == "N");
}

TEST_CASE("SUBC", "[int]") {
  CHECK(c30::subc(10, 3) == 15u);  // (10 - 3) << 1 | 1
  CHECK(c30::subc(2, 3) == 4u);
  CHECK(c30::subc(0x80000000, 1) == 0xFFFFFFFFu);  // unsigned compare (fidelity I6)
  // 33 / 5 with the divisor aligned by 4: five steps leave quotient 6 in the low
  // 5 bits and remainder 3 above them (UG: SUBC is one step of a division).
  uint32_t d = 33;
  for (int i = 0; i < 5; ++i) d = c30::subc(d, 5u << 4);
  CHECK((d & 0x1F) == 6u);
  CHECK((d >> 5) == 3u);
}

TEST_CASE("integer ops leave non-flag ST bits alone", "[int]") {
  const uint32_t other = st::kRM | st::kCE | st::kGIE | st::kCF;
  uint32_t s = other;
  c30::addi(1, 2, s);
  CHECK(s == other);
}
