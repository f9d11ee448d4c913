// Property tests: the arithmetic library against the independent oracle
// (oracle.hpp), bit for bit (result and the complete ST), on millions of
// random operands biased toward the edges of every rule in docs/fidelity.md.
//
// The oracle itself is pinned first by hand-worked vectors (c30-facts.md 2.2
// and 2.4.1, TI's examples, the fidelity rows), with the flags that
// docs/fidelity.md prescribes where they differ from MAME's.
//
// Iterations per operation: C30_PROPERTY_ITERATIONS (default 1,000,000).
// Base seed: C30_PROPERTY_SEED (default kBaseSeed); each operation derives its
// own fixed seed from it and prints it on a mismatch.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <random>
#include <string>
#include <utility>

#include "arith/float_ops.hpp"
#include "arith/formats.hpp"
#include "arith/int_ops.hpp"
#include "arith_test_util.hpp"
#include "oracle.hpp"

namespace {

using c30::Extended;
using c30::test::hex32;
using c30::test::text;
namespace orc = c30::oracle;
namespace fl = c30::oracle::flag;

Extended ext(int exponent, uint32_t mantissa) { return {static_cast<int8_t>(exponent), mantissa}; }

// --- Text for failure messages ---


std::string hex64(uint64_t w) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llX", static_cast<unsigned long long>(w));
  return buf;
}

// "0x0000002A [N V LV]"
std::string st_text(uint32_t st) {
  static const std::pair<uint32_t, const char*> kNames[] = {
      {fl::kN, "N"}, {fl::kZ, "Z"}, {fl::kV, "V"}, {fl::kC, "C"},
      {fl::kUF, "UF"}, {fl::kLV, "LV"}, {fl::kLUF, "LUF"}, {fl::kOVM, "OVM"}};
  std::string s = hex32(st) + " [";
  bool first = true;
  for (const auto& [bit, name] : kNames) {
    if (st & bit) {
      if (!first) s += ' ';
      s += name;
      first = false;
    }
  }
  return s + "]";
}

std::string value_text(Extended x) {
  char buf[48];
  std::snprintf(buf, sizeof buf, " (%.17g)", orc::to_double(x));
  return text(x) + buf;
}

}  // namespace

// (Catch prints Extended values as c30::format_extended does: arith_test_util.hpp.)

namespace {

// ===========================================================================
// Hand-worked vectors for the oracle itself
// ===========================================================================

#define EXPECT_FLOAT(call, exponent, mantissa, st_want)       \
  do {                                                        \
    INFO(#call);                                              \
    const orc::FloatResult r_ = (call);                       \
    CHECK(r_.value == ext((exponent), (mantissa)));           \
    CHECK(st_text(r_.st) == st_text(st_want));                \
  } while (0)

#define EXPECT_INT(call, value_want, st_want)                 \
  do {                                                        \
    INFO(#call);                                              \
    const orc::IntResult r_ = (call);                         \
    CHECK(hex32(r_.value) == hex32(value_want));              \
    CHECK(st_text(r_.st) == st_text(st_want));                \
  } while (0)

#define EXPECT_ST(call, st_want)                              \
  do {                                                        \
    INFO(#call);                                              \
    CHECK(st_text(call) == st_text(st_want));                 \
  } while (0)

constexpr uint32_t N = fl::kN, Z = fl::kZ, V = fl::kV, C = fl::kC, UF = fl::kUF, LV = fl::kLV,
                   LUF = fl::kLUF, OVM = fl::kOVM;

TEST_CASE("oracle: values of the worked encodings (c30-facts 2.2)", "[property][oracle]") {
  CHECK(orc::to_double(ext(0x00, 0x00000000)) == 1.0);
  CHECK(orc::to_double(ext(-1, 0x80000000)) == -1.0);
  CHECK(orc::to_double(ext(-1, 0x00000000)) == 0.5);
  CHECK(orc::to_double(ext(-2, 0x80000000)) == -0.5);
  CHECK(orc::to_double(ext(-128, 0x00000000)) == 0.0);
  CHECK(orc::to_double(ext(-128, 0xDEADBEEF)) == 0.0);  // F1
  CHECK(orc::to_double(ext(1, 0x00000000)) == 2.0);
  CHECK(orc::to_double(ext(0, 0x80000000)) == -2.0);
  CHECK(orc::to_double(ext(1, 0x40000000)) == 3.0);
  CHECK(orc::to_double(ext(1, 0xC0000000)) == -3.0);
  CHECK(orc::to_double(ext(0, 0x40000000)) == 1.5);
  CHECK(orc::to_double(ext(-2, 0x00000000)) == 0.25);
  CHECK(orc::to_double(ext(1, 0x80000000)) == -4.0);
  CHECK(orc::to_double(ext(3, 0x20000000)) == 10.0);
  CHECK(orc::to_double(ext(6, 0x48000000)) == 100.0);
  CHECK(orc::to_double(ext(-4, 0x4CCCCCCD)) == Approx(0.1).epsilon(1e-9));
  CHECK(orc::to_double(ext(-4, 0xB3333333)) == Approx(-0.1).epsilon(1e-9));
  CHECK(orc::to_double(ext(127, 0x7FFFFFFF)) == std::ldexp(2.0 - std::ldexp(1.0, -31), 127));
  CHECK(orc::to_double(ext(-127, 0x00000000)) == std::ldexp(1.0, -127));
  CHECK(orc::to_double(ext(-127, 0xFFFFFFFF)) == std::ldexp(-1.0 - std::ldexp(1.0, -31), -127));
  CHECK(orc::to_double(ext(127, 0x80000000)) == -std::ldexp(1.0, 128));

  CHECK(orc::from_single(0x00000000) == ext(0, 0x00000000));
  CHECK(orc::from_single(0xFF800000) == ext(-1, 0x80000000));
  CHECK(orc::from_single(0xFC4CCCCD) == ext(-4, 0x4CCCCD00));
  CHECK(orc::from_single(0x7F7FFFFF) == ext(127, 0x7FFFFF00));
  CHECK(orc::from_single(0x81000000) == ext(-127, 0x00000000));
  CHECK(orc::to_double(orc::from_single(0x01490FDB)) == static_cast<double>(3.14159265358979323846f));
  CHECK(orc::to_double(orc::from_single(0xF603126F)) == Approx(0.001).epsilon(1e-7));
}

TEST_CASE("oracle: float vectors of c30-facts 2.4.1, flags per docs/fidelity.md", "[property][oracle]") {
  const auto s = orc::from_single;
  EXPECT_FLOAT(orc::addf(s(0x00000000), s(0x00000000), 0), 1, 0x00000000, 0);
  EXPECT_FLOAT(orc::addf(s(0x00000000), s(0xFF800000), 0), -128, 0, Z);  // A3: no UF
  EXPECT_FLOAT(orc::subf(s(0x00000000), s(0x00000000), 0), -128, 0, Z);  // A3
  EXPECT_FLOAT(orc::addf(s(0x01400000), s(0xFF000000), 0), 1, 0x60000000, 0);
  EXPECT_FLOAT(orc::addf(s(0xFC4CCCCD), s(0xFC4CCCCD), 0), -3, 0x4CCCCD00, 0);
  EXPECT_FLOAT(orc::addf(s(0x7F7FFFFF), s(0x7F7FFFFF), 0), 127, 0x7FFFFFFF, V | LV);
  // 2^-127 - 1.5 x 2^-127 = -2^-128: A4: 0, UF, N from the exact result, Z = 0.
  EXPECT_FLOAT(orc::subf(s(0x81000000), s(0x81400000), 0), -128, 0, N | UF | LUF);
  EXPECT_FLOAT(orc::addf(s(0x00000000), s(0x80000000), 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::mpyf(s(0x01400000), s(0xFF000000), 0), 0, 0x40000000, 0);
  EXPECT_FLOAT(orc::mpyf(s(0x00800000), s(0x00800000), 0), 2, 0x00000000, 0);
  EXPECT_FLOAT(orc::mpyf(s(0xFF800000), s(0xFF800000), 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::mpyf(s(0xFC4CCCCD), s(0x03200000), 0), 0, 0x00000020, 0);
  EXPECT_FLOAT(orc::mpyf(s(0x7F7FFFFF), s(0x01000000), 0), 127, 0x7FFFFFFF, V | LV);
  EXPECT_FLOAT(orc::mpyf(s(0x7F800000), s(0x01000000), 0), 127, 0x80000000, N | V | LV);
  EXPECT_FLOAT(orc::mpyf(s(0x81000000), s(0xFF000000), 0), -128, 0, UF | LUF);  // A4: Z = 0
  EXPECT_FLOAT(orc::mpyf(s(0x01400000), s(0x80000000), 0), -128, 0, Z);         // M2
}

TEST_CASE("oracle: conversions (TI examples, c30-facts 2.4.1)", "[property][oracle]") {
  EXPECT_INT(orc::fix(ext(0, 0x40000000), 0), 1u, 0);             // FIX 1.5
  EXPECT_INT(orc::fix(ext(0, 0xC0000000), 0), 0xFFFFFFFEu, N);     // FIX -1.5 = -2 (floor)
  EXPECT_INT(orc::fix(ext(31, 0x00000000), 0), 0x7FFFFFFFu, V | LV);  // 2^31 saturates
  EXPECT_INT(orc::fix(ext(30, 0x80000000), 0), 0x80000000u, N);       // -2^31: no V (X1)
  EXPECT_INT(orc::fix(ext(30, 0x7FFFFFFF), 0), 0x7FFFFFFFu, 0);       // 2^31 - 0.5
  EXPECT_INT(orc::fix(ext(31, 0x80000000), 0), 0x80000000u, N | V | LV);
  EXPECT_INT(orc::fix(ext(-16, 0x80000000), 0), 0xFFFFFFFFu, N);      // floor(-2^-15) = -1
  EXPECT_INT(orc::fix(ext(-16, 0x00000000), 0), 0u, Z);
  EXPECT_INT(orc::fix(ext(-128, 0xFFFFFFFF), UF | V), 0u, Z);          // F1; V, UF cleared

  EXPECT_FLOAT(orc::float_(0, 0), -128, 0, Z);
  EXPECT_FLOAT(orc::float_(0xFFFFFFFF, 0), -1, 0x80000000, N);
  EXPECT_FLOAT(orc::float_(1, 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::float_(0xFFFFFFFE, 0), 0, 0x80000000, N);
  EXPECT_FLOAT(orc::float_(0xFFFFFFFD, 0), 1, 0xC0000000, N);
  EXPECT_FLOAT(orc::float_(0x7FFFFFFF, 0), 30, 0x7FFFFFFE, 0);
  EXPECT_FLOAT(orc::float_(0x80000000, 0), 30, 0x80000000, N);

  EXPECT_FLOAT(orc::rnd(ext(7, 0x33C16EEF), 0), 7, 0x33C16F00, 0);   // TI example
  EXPECT_FLOAT(orc::norm(ext(0, 0x00001001), 0), -19, 0x00080000, 0); // TI example (0xED = -19)

  EXPECT_FLOAT(orc::ldf(ext(-128, 0x80000000), N), -128, 0x80000000, Z);  // L2; bits copied
  EXPECT_FLOAT(orc::ldf(ext(-1, 0x80000000), V | UF), -1, 0x80000000, N);
}

TEST_CASE("oracle: ADDF/SUBF rows A1-A6, F1", "[property][oracle]") {
  // A1: a negative operand aligned by >= 33 still leaves -1 LSB; a positive one 0.
  EXPECT_FLOAT(orc::addf(ext(0, 0), ext(-33, 0x80000000), 0), -1, 0x7FFFFFFE, 0);
  EXPECT_FLOAT(orc::addf(ext(-100, 0xFFFFFFFF), ext(0, 0), 0), -1, 0x7FFFFFFE, 0);
  EXPECT_FLOAT(orc::addf(ext(0, 0), ext(-40, 0x7FFFFFFF), 0), 0, 0x00000000, 0);
  // A6: the subtrahend is aligned as it is: 1 - (+tiny) = 1, 1 - (-tiny) = 1 + 2^-31.
  EXPECT_FLOAT(orc::subf(ext(0, 0), ext(-40, 0x00000000), 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::subf(ext(0, 0), ext(-40, 0x80000000), 0), 0, 0x00000001, 0);
  EXPECT_FLOAT(orc::subrf(ext(-40, 0x80000000), ext(0, 0), 0), 0, 0x00000001, 0);
  // A2: a sum >= 2 is shifted right, its LSB discarded (floor).
  EXPECT_FLOAT(orc::addf(ext(0, 0x7FFFFFFF), ext(0, 0x7FFFFFFF), 0), 1, 0x7FFFFFFF, 0);
  EXPECT_FLOAT(orc::addf(ext(0, 0x7FFFFFFF), ext(0, 0x00000000), 0), 1, 0x3FFFFFFF, 0);
  EXPECT_FLOAT(orc::addf(ext(0, 0x80000001), ext(0, 0x80000000), 0), 1, 0x80000000, N);
  // Cancellation: 1.5 - 1.25 = 0.25; (1 + 2^-31) 2^5 - 2 x 2^5 = (-1 + 2^-31) 2^5; (1 + 2^-31) 2^5 - 2 x 2^4 = 2^-26.
  EXPECT_FLOAT(orc::subf(ext(0, 0x40000000), ext(0, 0x20000000), 0), -2, 0x00000000, 0);
  EXPECT_FLOAT(orc::addf(ext(5, 0x00000001), ext(5, 0x80000000), 0), 4, 0x80000002, N);
  EXPECT_FLOAT(orc::addf(ext(5, 0x00000001), ext(4, 0x80000000), 0), -26, 0x00000000, 0);  // 2^-26
  // A1: (-2 + 2^-31) x 2^5 aligned to 2^6's grid loses its LSB: + 2^6 is exactly 0.
  EXPECT_FLOAT(orc::addf(ext(5, 0x80000001), ext(6, 0x00000000), 0), -128, 0, Z);
  // A5: overflow saturates by the exact sign.
  EXPECT_FLOAT(orc::addf(ext(127, 0x80000000), ext(127, 0x80000000), 0), 127, 0x80000000, N | V | LV);
  EXPECT_FLOAT(orc::subf(ext(127, 0x80000000), ext(127, 0x7FFFFFFF), C), 127, 0x80000000, C | N | V | LV);
  // A4: underflow of a difference.
  EXPECT_FLOAT(orc::subf(ext(-127, 0x00000001), ext(-127, 0x00000000), 0), -128, 0, UF | LUF);
  // F1: exponent -128 is exact 0 whatever the mantissa.
  EXPECT_FLOAT(orc::addf(ext(-128, 0xFFFFFFFF), ext(3, 0x12345678), 0), 3, 0x12345678, 0);
  EXPECT_FLOAT(orc::addf(ext(-128, 0x12345678), ext(-128, 0x9ABCDEF0), N), -128, 0, Z);
  EXPECT_FLOAT(orc::subf(ext(-128, 0x12345678), ext(-127, 0x00000000), 0), -128, 0, N | UF | LUF);
  EXPECT_FLOAT(orc::subf(ext(-128, 0x12345678), ext(127, 0x80000000), 0), 127, 0x7FFFFFFF, V | LV);
}

TEST_CASE("oracle: MPYF rows M1, M2", "[property][oracle]") {
  // M1: the 8 LSBs of MPYF operands are ignored; floored significands.
  EXPECT_FLOAT(orc::mpyf(ext(0, 0x000000FF), ext(0, 0x000000FF), 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::mpyf(ext(0, 0x800000FF), ext(0, 0x00000000), 0), 0, 0x80000000, N);
  // (1 + 2^-23)^2 = 1 + 2^-22 + 2^-46: the 2^-46 is floored away.
  EXPECT_FLOAT(orc::mpyf(ext(0, 0x00000100), ext(0, 0x00000100), 0), 0, 0x00000200, 0);
  // (-1 - 2^-23) x (1 + 2^-23) = -1 - 2^-22 - 2^-46: floored -> one more LSB down.
  EXPECT_FLOAT(orc::mpyf(ext(-1, 0xFFFFFF00), ext(0, 0x00000100), 0), -1, 0xFFFFFDFF, N);
  EXPECT_FLOAT(orc::mpyf(ext(100, 0), ext(-100, 0x80000000), 0), 0, 0x80000000, N);
  EXPECT_FLOAT(orc::mpyf(ext(-64, 0), ext(-64, 0), 0), -128, 0, UF | LUF);  // 2^-128
  EXPECT_FLOAT(orc::mpyf(ext(-64, 0), ext(-63, 0), 0), -127, 0, 0);
  EXPECT_FLOAT(orc::mpyf(ext(64, 0x80000000), ext(63, 0x80000000), 0), 127, 0x7FFFFFFF, V | LV);  // 2^129
  EXPECT_FLOAT(orc::mpyf(ext(63, 0x80000000), ext(63, 0x80000000), 0), 127, 0x7FFFFFFF, V | LV);  // 2^128
  EXPECT_FLOAT(orc::mpyf(ext(63, 0x80000000), ext(63, 0x00000000), 0), 126, 0x80000000, N);       // -2^127
  EXPECT_FLOAT(orc::mpyf(ext(64, 0x80000000), ext(63, 0x00000000), 0), 127, 0x80000000, N);       // -2^128 fits
}

TEST_CASE("oracle: NEGF/ABSF rows N1-N3", "[property][oracle]") {
  EXPECT_FLOAT(orc::negf(ext(-127, 0x00000000), 0), -128, 0, N | UF | LUF);
  EXPECT_FLOAT(orc::negf(ext(127, 0x80000000), 0), 127, 0x7FFFFFFF, V | LV);
  EXPECT_FLOAT(orc::absf(ext(127, 0x80000000), 0), 127, 0x7FFFFFFF, V | LV);
  EXPECT_FLOAT(orc::negf(ext(0, 0x00000000), 0), -1, 0x80000000, N);
  EXPECT_FLOAT(orc::negf(ext(-1, 0x80000000), 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::negf(ext(0, 0x40000000), 0), 0, 0xC0000000, N);
  EXPECT_FLOAT(orc::negf(ext(-128, 0x40000000), N), -128, 0, Z);
  EXPECT_FLOAT(orc::absf(ext(0, 0xC0000000), N | UF), 0, 0x40000000, 0);
  EXPECT_FLOAT(orc::absf(ext(-1, 0x80000000), 0), 0, 0x00000000, 0);
  EXPECT_FLOAT(orc::absf(ext(-127, 0xFFFFFFFF), 0), -127, 0x00000001, 0);
}

TEST_CASE("oracle: RND rows R1, R2", "[property][oracle]") {
  EXPECT_FLOAT(orc::rnd(ext(5, 0xFFFFFF80), 0), 4, 0x80000000, N);   // -1 x 2^5 -> -2 x 2^4
  EXPECT_FLOAT(orc::rnd(ext(0, 0x00000080), 0), 0, 0x00000100, 0);   // tie -> +inf
  EXPECT_FLOAT(orc::rnd(ext(0, 0x80000080), 0), 0, 0x80000100, N);   // tie -> +inf
  EXPECT_FLOAT(orc::rnd(ext(0, 0x8000007F), 0), 0, 0x80000000, N);
  EXPECT_FLOAT(orc::rnd(ext(3, 0x7FFFFF80), 0), 4, 0x00000000, 0);   // carry into the exponent
  EXPECT_FLOAT(orc::rnd(ext(127, 0x7FFFFF80), 0), 127, 0x7FFFFF00, V | LV);
  EXPECT_FLOAT(orc::rnd(ext(-128, 0x12345678), Z), -128, 0, Z | UF | LUF);  // Z unaffected
  EXPECT_FLOAT(orc::rnd(ext(-128, 0x12345678), 0), -128, 0, UF | LUF);
  EXPECT_FLOAT(orc::rnd(ext(-127, 0xFFFFFF80), Z), -128, 0, Z | N | UF | LUF);
  EXPECT_FLOAT(orc::rnd(ext(2, 0x12345678), Z | V), 2, 0x12345600, Z);
  EXPECT_FLOAT(orc::rnd(ext(2, 0x123456F8), 0), 2, 0x12345700, 0);
}

TEST_CASE("oracle: NORM row Z1, CMPF, sticky bits", "[property][oracle]") {
  EXPECT_FLOAT(orc::norm(ext(0, 0x00000000), V), -128, 0, Z);
  EXPECT_FLOAT(orc::norm(ext(5, 0x80000000), 0), 4, 0x80000000, N);
  EXPECT_FLOAT(orc::norm(ext(0, 0xFFFFFFFF), 0), -32, 0x80000000, N);
  EXPECT_FLOAT(orc::norm(ext(0, 0x40000000), 0), -1, 0x00000000, 0);
  EXPECT_FLOAT(orc::norm(ext(0, 0x7FFFFFFF), 0), -1, 0x7FFFFFFE, 0);
  EXPECT_FLOAT(orc::norm(ext(0, 0xC0000001), 0), -2, 0x80000004, N);  // k = 2
  EXPECT_FLOAT(orc::norm(ext(-127, 0x00000001), 0), -128, 0, UF | LUF);
  // Exponent -128: the mantissa is still a raw fraction; e - k <= -129 underflows (Z1).
  EXPECT_FLOAT(orc::norm(ext(-128, 0xFFFFE1E1), 0), -128, 0, N | UF | LUF);
  EXPECT_FLOAT(orc::norm(ext(-128, 0x00000000), 0), -128, 0, Z);
  EXPECT_FLOAT(orc::norm(ext(-97, 0x00000001), 0), -128, 0, UF | LUF);  // 2^-128
  EXPECT_FLOAT(orc::norm(ext(-96, 0x00000001), 0), -127, 0, 0);
  EXPECT_FLOAT(orc::norm(ext(127, 0x7FFFFFFF), 0), 126, 0x7FFFFFFE, 0);
  // CMPF: flags only, as SUBF.
  EXPECT_ST(orc::cmpf(ext(0, 0), ext(0, 0), N | C), Z | C);
  EXPECT_ST(orc::cmpf(ext(0, 0), ext(1, 0), 0), N);
  EXPECT_ST(orc::cmpf(ext(127, 0x80000000), ext(127, 0x7FFFFFFF), 0), N | V | LV);
  // Sticky bits and untouched bits.
  EXPECT_FLOAT(orc::addf(ext(0, 0), ext(0, 0), 0xFFFFFF00u | LV | LUF | OVM | C | V | N | UF), 1, 0,
               0xFFFFFF00u | LV | LUF | OVM | C);
}

TEST_CASE("oracle: integer vectors (fidelity.md I1-I7)", "[property][oracle]") {
  // I1: N, Z from the exact result.
  EXPECT_ST(orc::cmpi(0x80000000, 1, 0), N | V | LV);
  EXPECT_INT(orc::addi(0x80000000, 0x80000000, 0), 0u, N | V | C | LV);
  EXPECT_INT(orc::addi(0x80000000, 0x80000000, OVM), 0x80000000u, OVM | N | V | C | LV);
  EXPECT_INT(orc::addi(0x7FFFFFFF, 1, 0), 0x80000000u, V | LV);
  EXPECT_INT(orc::addi(0x7FFFFFFF, 1, OVM), 0x7FFFFFFFu, OVM | V | LV);
  EXPECT_INT(orc::addi(0xFFFFFFFF, 1, N | V | UF), 0u, Z | C);
  EXPECT_INT(orc::addc(0xFFFFFFFF, 0, C), 0u, Z | C);
  EXPECT_INT(orc::addc(0x7FFFFFFF, 0, C), 0x80000000u, V | LV);
  EXPECT_INT(orc::subi(1, 2, 0), 0xFFFFFFFFu, N | C);
  EXPECT_INT(orc::subi(0x80000000, 1, 0), 0x7FFFFFFFu, N | V | LV);  // exact -2^31 - 1
  EXPECT_INT(orc::subb(0, 0, C), 0xFFFFFFFFu, N | C);
  EXPECT_INT(orc::subb(5, 3, C), 1u, 0);
  EXPECT_INT(orc::subri(2, 1, 0), 0xFFFFFFFFu, N | C);
  EXPECT_INT(orc::subrb(2, 3, C), 0u, Z);
  EXPECT_INT(orc::negi(0x80000000, 0), 0x80000000u, V | C | LV);  // exact +2^31
  EXPECT_INT(orc::negi(0, C), 0u, Z);
  EXPECT_INT(orc::negi(1, 0), 0xFFFFFFFFu, N | C);
  EXPECT_INT(orc::negb(0, C), 0xFFFFFFFFu, N | C);
  // I7, ABSI leaves C alone.
  EXPECT_INT(orc::absi(0x80000000, C), 0x80000000u, C | V | LV);
  EXPECT_INT(orc::absi(0x80000000, OVM), 0x7FFFFFFFu, OVM | V | LV);
  EXPECT_INT(orc::absi(0xFFFFFFFF, N), 1u, 0);
  // I4: MPYI.
  EXPECT_INT(orc::mpyi(0x00800000, 0x00800000, 0), 0u, V | LV);  // 2^46
  EXPECT_INT(orc::mpyi(0x00800000, 0x00800000, OVM), 0x7FFFFFFFu, OVM | V | LV);
  EXPECT_INT(orc::mpyi(0x00800000, 0x00000001, C), 0xFF800000u, C | N);
  EXPECT_INT(orc::mpyi(0xFF000002, 0xAB000003, 0), 6u, 0);  // bits 31-24 ignored
  EXPECT_INT(orc::mpyi(0x00008000, 0x00010000, 0), 0x80000000u, V | LV);  // +2^31
  EXPECT_INT(orc::mpyi(0x00008000, 0x00FF0000, 0), 0x80000000u, N);       // -2^31 fits
  // I3: logical.
  EXPECT_INT(orc::and_(0xF0F0F0F0, 0x0F0F0F0F, V | C), 0u, Z | C);
  EXPECT_INT(orc::or_(0xF0F0F0F0, 0x0F0F0F0F, 0), 0xFFFFFFFFu, N);
  EXPECT_INT(orc::andn(0xFFFFFFFF, 0x0000FFFF, 0), 0xFFFF0000u, N);
  EXPECT_INT(orc::xor_(0x12345678, 0x12345678, 0), 0u, Z);
  EXPECT_INT(orc::not_(0x7FFFFFFF, 0), 0x80000000u, N);
  EXPECT_ST(orc::tstb(0x80000000, 0x7FFFFFFF, V), Z);
  // I5: shift counts.
  EXPECT_INT(orc::ash(0x00000001, 32, 0), 0u, Z | V | C | LV);  // 2^32 overflows (UG 13-72)
  EXPECT_INT(orc::ash(0x00000001, 33, 0), 0u, Z | V | LV);
  EXPECT_INT(orc::ash(0x00000003, 31, 0), 0x80000000u, N | V | C | LV);
  EXPECT_INT(orc::ash(0xFFFFFFFF, 31, 0), 0x80000000u, N | C);  // -2^31 fits
  EXPECT_INT(orc::ash(0x000AE000, 16, 0), 0xE0000000u, N | V | LV);  // TI-UG 13-72, example 1
  EXPECT_INT(orc::ash(0x000002B0, 16, 0), 0x02B00000u, 0);           // TI-UG 13-74, example 1 (ASH3)
  EXPECT_INT(orc::ash(0x40000000, 1, OVM), 0x80000000u, OVM | N | V | LV);  // no saturation
  EXPECT_INT(orc::ash(0x80000000, 0x58, 0), 0xFFFFFFFFu, N | C);          // -40
  EXPECT_INT(orc::ash(0x80000001, 0x7F, 0), 0xC0000000u, N | C);          // -1
  EXPECT_INT(orc::ash(0x12345678, 0xFFFFFF80, C), 0x12345678u, 0);        // count 0
  EXPECT_INT(orc::ash(0x7FFFFFFF, 0x40, 0), 0u, Z);                       // -64
  EXPECT_INT(orc::ash(0x40000000, 0x61, 0), 0x00000000u, Z | C);          // -31: C = bit 30
  EXPECT_INT(orc::lsh(0x80000000, 0x60, 0), 0u, Z | C);                   // -32
  EXPECT_INT(orc::lsh(0x80000000, 0x5F, 0), 0u, Z);                       // -33
  EXPECT_INT(orc::lsh(0x80000001, 0xABCDEF7F, 0), 0x40000000u, C);        // -1, garbage above
  EXPECT_INT(orc::lsh(0xFFFFFFFF, 0x3F, 0), 0u, Z);                       // +63
  EXPECT_INT(orc::lsh(0x00000001, 31, 0), 0x80000000u, N);
  // Rotates.
  EXPECT_INT(orc::rol(0x80000001, 0), 0x00000003u, C);
  EXPECT_INT(orc::rolc(0x80000000, 0), 0u, Z | C);
  EXPECT_INT(orc::rolc(0x00000000, C), 1u, 0);
  EXPECT_INT(orc::ror(0x00000001, 0), 0x80000000u, N | C);
  EXPECT_INT(orc::rorc(0x00000001, C), 0x80000000u, N | C);
  EXPECT_INT(orc::rorc(0x00000001, 0), 0u, Z | C);
  // I6: SUBC.
  CHECK(hex32(orc::subc(10, 3)) == hex32(15));
  CHECK(hex32(orc::subc(3, 10)) == hex32(6));
  CHECK(hex32(orc::subc(0x80000000, 1)) == hex32(0xFFFFFFFF));
  CHECK(hex32(orc::subc(5, 5)) == hex32(1));
}

// ===========================================================================
// Random operands
// ===========================================================================

class Gen {
 public:
  explicit Gen(uint64_t seed) : rng_(seed) {}

  uint32_t word32() { return static_cast<uint32_t>(rng_() >> 32); }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(rng_() % n); }
  int range(int lo, int hi) { return lo + static_cast<int>(below(static_cast<uint32_t>(hi - lo + 1))); }
  bool coin() { return (rng_() >> 63) != 0; }
  template <class T>
  T pick(std::initializer_list<T> items) {
    return *(items.begin() + below(static_cast<uint32_t>(items.size())));
  }
  // A small nonzero or zero offset: -3..3 or +-2^k.
  int32_t delta() {
    if (coin()) return range(-3, 3);
    const int32_t d = int32_t{1} << below(20);
    return coin() ? d : -d;
  }

  // --- floats ---

  int exponent() {
    switch (below(10)) {
      case 0: case 1: case 2: return range(-128, 127);  // uniform, including zero
      case 3: return range(-128, -124);                  // bottom edge
      case 4: return range(123, 127);                    // top edge
      case 5: return range(-3, 3);
      case 6: return pick({-128, -127, -126, -1, 0, 1, 29, 30, 31, 32, 126, 127});
      default: return range(-40, 40);
    }
  }

  uint32_t mantissa() {
    switch (below(16)) {
      case 0: case 1: case 2: case 3: case 4: return word32();  // uniform
      case 5: return special_mantissa();
      case 6: return special_mantissa() + static_cast<uint32_t>(delta());
      case 7: return 1u << below(32);                   // powers of two
      case 8: return 0x80000000u | (1u << below(31));
      case 9: return ~(1u << below(32));
      case 10: return word32() & 0xFFFFFF00u;           // a single-precision operand
      case 11: return (word32() & 0xFFFFFF00u) | pick<uint32_t>({0x7F, 0x80, 0x81, 0x00, 0xFF});
      case 12: return word32() & word32() & word32();   // few ones
      case 13: return word32() | word32() | word32();   // few zeros
      case 14: return word32() >> below(32);            // long run of leading zeros (NORM)
      default: return ~(word32() >> below(32));         // long run of leading ones
    }
  }

  uint32_t special_mantissa() {
    return pick<uint32_t>({0x00000000, 0x80000000, 0x7FFFFFFF, 0xFFFFFFFF, 0x00000001, 0x80000001,
                           0x7FFFFF80, 0xFFFFFF80, 0x7FFFFF7F, 0xFFFFFF7F, 0x40000000, 0xC0000000,
                           0x00000100, 0x800000FF, 0x7FFFFF00, 0xFFFFFF00});
  }

  Extended extended() { return ext(exponent(), mantissa()); }

  static int clamp(int e, int lo = -127) { return e < lo ? lo : (e > 127 ? 127 : e); }

  // Operand pairs for ADDF / SUBF / SUBRF / CMPF.
  std::pair<Extended, Extended> add_pair() {
    Extended a = extended();
    Extended b;
    switch (below(10)) {
      case 0: case 1: b = extended(); break;
      case 2: b = ext(a.exponent, mantissa()); break;                          // equal exponents
      case 3: b = ext(clamp(a.exponent - range(0, 40)), mantissa()); break;    // d = 0..40
      case 4: b = ext(clamp(a.exponent - range(28, 255)), mantissa()); break;  // d ~ 32 and far beyond
      case 5:  // near cancellation of a sum: b ~ -a at the same exponent
        b = ext(a.exponent, 0u - a.mantissa + static_cast<uint32_t>(delta()));
        break;
      case 6:  // near cancellation of a difference: b ~ a
        b = ext(a.exponent, a.mantissa + static_cast<uint32_t>(delta()));
        break;
      case 7:  // cancellation across a one-exponent step: ~1 x 2^e against ~-2 x 2^(e-1), etc.
        a = ext(clamp(exponent(), -126), pick<uint32_t>({0x00000000, 0x7FFFFFFF}) + static_cast<uint32_t>(delta()));
        b = ext(a.exponent - 1, pick<uint32_t>({0x80000000, 0x00000000, 0xFFFFFFFF}) + static_cast<uint32_t>(delta()));
        break;
      case 8:  // both near the exponent edges
        a = ext(pick({-128, -127, -126, 126, 127}), mantissa());
        b = ext(pick({-128, -127, -126, 126, 127}), mantissa());
        break;
      default:  // identical, or the same value's negation
        b = coin() ? a : ext(a.exponent, 0u - a.mantissa);
        break;
    }
    if (coin()) std::swap(a, b);
    return {a, b};
  }

  // Operand pairs for MPYF.
  std::pair<Extended, Extended> mul_pair() {
    Extended a = extended();
    Extended b;
    switch (below(6)) {
      case 0: case 1: b = extended(); break;
      case 2: b = ext(clamp(range(124, 129) - a.exponent), mantissa()); break;     // top of the range
      case 3: b = ext(clamp(range(-131, -125) - a.exponent), mantissa()); break;   // bottom
      case 4:  // significands at the normalisation edges (+-1, -2, 2 - ulp, ...)
        a = ext(exponent(), special_mantissa() + (coin() ? 0u : static_cast<uint32_t>(delta())));
        b = ext(exponent(), special_mantissa() + (coin() ? 0u : static_cast<uint32_t>(delta())));
        break;
      default:  // both edge-valued and exponents summing to about +-127
        a = ext(range(-127, 127), special_mantissa());
        b = ext(clamp(pick({-128, -127, 127, 128}) - a.exponent + range(-1, 1)), special_mantissa());
        break;
    }
    if (coin()) std::swap(a, b);
    return {a, b};
  }

  // An input ST: random flags, OVM, C, LV, LUF, and sometimes junk elsewhere.
  uint32_t st() {
    switch (below(4)) {
      case 0: return word32();
      case 1: return word32() & 0x3FFFu;
      case 2: return word32() & (fl::kC | fl::kOVM | fl::kLV | fl::kLUF);
      default: return word32() & 0xFFu;
    }
  }

  // --- integers ---

  uint32_t special_word() {
    return pick<uint32_t>({0x00000000, 0x00000001, 0x00000002, 0xFFFFFFFF, 0xFFFFFFFE, 0x7FFFFFFF,
                           0x7FFFFFFE, 0x80000000, 0x80000001, 0x40000000, 0xC0000000, 0x0000FFFF,
                           0xFFFF0000});
  }

  uint32_t word() {
    switch (below(10)) {
      case 0: case 1: case 2: return word32();
      case 3: return special_word();
      case 4: return special_word() + static_cast<uint32_t>(range(-4, 4));
      case 5: return pick({1u << below(32), ~(1u << below(32)), 0u - (1u << below(32))});
      case 6: return static_cast<uint32_t>(range(-300, 300));
      case 7:  // 24-bit edges (MPYI) under a garbage top byte
        return (coin() ? word32() & 0xFF000000u : 0u) |
               ((pick<uint32_t>({0x7FFFFF, 0x800000, 0xFFFFFF, 0x000001, 0x000000, 0x400000, 0xC00000,
                                 0x008000, 0xFF8000}) + static_cast<uint32_t>(range(-2, 2))) & 0xFFFFFFu);
      case 8: return word32() >> below(32);
      default: return ~(word32() >> below(32));
    }
  }

  // Pairs for the additive ops: sums and differences on both overflow edges.
  std::pair<uint32_t, uint32_t> int_pair() {
    uint32_t a = word();
    uint32_t b;
    const auto d = static_cast<uint32_t>(range(-2, 2));
    switch (below(7)) {
      case 0: case 1: b = word(); break;
      case 2: b = 0x7FFFFFFFu - a + d; break;  // a + b ~ 2^31 - 1
      case 3: b = 0x80000000u - a + d; break;  // a + b ~ -2^31 (mod 2^32)
      case 4: b = a + d; break;                // a - b ~ 0
      case 5: b = a - 0x80000000u + d; break;  // a - b ~ +-2^31
      default: b = 0u - a + d; break;          // a + b ~ 0 (carry edge)
    }
    if (coin()) std::swap(a, b);
    return {a, b};
  }

  // Pairs for MPYI: products of the sign-extended 24-bit fields near +-2^31.
  std::pair<uint32_t, uint32_t> mpyi_pair() {
    if (below(3) == 0) return {word(), word()};
    const int64_t a24 = (coin() ? 1 : -1) * static_cast<int64_t>(range(256, (1 << 23) - 1));
    const int64_t target = coin() ? (int64_t{1} << 31) : -(int64_t{1} << 31);
    const int64_t b24 = target / a24 + range(-1, 1);
    const uint32_t top_a = coin() ? word32() & 0xFF000000u : 0u;
    const uint32_t top_b = coin() ? word32() & 0xFF000000u : 0u;
    return {top_a | (static_cast<uint32_t>(a24) & 0xFFFFFFu), top_b | (static_cast<uint32_t>(b24) & 0xFFFFFFu)};
  }

  // A shift-count operand: -64..63 (biased to 0, +-1, +-31..33, the ends) in
  // the low 7 bits, garbage or a proper sign extension above.
  uint32_t count() {
    const int n = coin() ? range(-64, 63) : pick({-64, -63, -33, -32, -31, -30, -2, -1, 0, 1, 2, 30, 31, 32, 33, 62, 63});
    const uint32_t low7 = static_cast<uint32_t>(n) & 0x7Fu;
    switch (below(3)) {
      case 0: return low7;
      case 1: return static_cast<uint32_t>(n);
      default: return (word32() & ~0x7Fu) | low7;
    }
  }

 private:
  std::mt19937_64 rng_;
};

// ===========================================================================
// Property harness
// ===========================================================================

constexpr uint64_t kBaseSeed = 0xC30C30C3'0DEADBEEull;

uint64_t env_number(const char* name, uint64_t fallback) {
  const char* s = std::getenv(name);
  if (s == nullptr || *s == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(s, &end, 0);
  return (end != nullptr && *end == '\0') ? static_cast<uint64_t>(v) : fallback;
}

uint64_t iterations() { return env_number("C30_PROPERTY_ITERATIONS", 1'000'000); }

// A fixed seed per operation: the base seed mixed with the name (FNV-1a).
uint64_t seed_for(const char* op) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (const char* p = op; *p != '\0'; ++p) {
    h ^= static_cast<unsigned char>(*p);
    h *= 0x100000001B3ull;
  }
  return env_number("C30_PROPERTY_SEED", kBaseSeed) ^ h;
}

// Runs the case generator `one` iterations() times; `one` returns "" when the
// library and the oracle agree, else a description of the disagreement. Stops
// at the first mismatch.
template <class OneCase>
void property(const char* op, OneCase one) {
  const uint64_t seed = seed_for(op);
  const uint64_t n = iterations();
  Gen gen(seed);
  for (uint64_t i = 0; i < n; ++i) {
    const std::string mismatch = one(gen);
    if (!mismatch.empty()) {
      INFO(op << ": std::mt19937_64 seed " << hex64(seed) << ", case " << i << " of " << n);
      INFO(mismatch);
      FAIL(op << ": library differs from the oracle (stopped at the first mismatch)");
    }
  }
  SUCCEED(op << ": " << n << " random cases agree with the oracle (seed " << hex64(seed) << ")");
}

std::string float_mismatch(const std::string& operands, uint32_t st_in, Extended got, uint32_t got_st,
                           const orc::FloatResult& want) {
  return operands + ", st in " + st_text(st_in) + "\n  oracle:  " + value_text(want.value) + "  st " +
         st_text(want.st) + "\n  library: " + value_text(got) + "  st " + st_text(got_st) +
         "\n  ST bits differing: " + hex32(want.st ^ got_st);
}

std::string int_mismatch(const std::string& operands, uint32_t st_in, uint32_t got, uint32_t got_st,
                         const orc::IntResult& want) {
  return operands + ", st in " + st_text(st_in) + "\n  oracle:  " + hex32(want.value) + "  st " +
         st_text(want.st) + "\n  library: " + hex32(got) + "  st " + st_text(got_st) +
         "\n  ST bits differing: " + hex32(want.st ^ got_st);
}

using FloatBinaryLib = Extended (*)(Extended, Extended, uint32_t&);
using FloatBinaryOrc = orc::FloatResult (*)(Extended, Extended, uint32_t);
using FloatUnaryLib = Extended (*)(Extended, uint32_t&);
using FloatUnaryOrc = orc::FloatResult (*)(Extended, uint32_t);
using IntBinaryLib = uint32_t (*)(uint32_t, uint32_t, uint32_t&);
using IntBinaryOrc = orc::IntResult (*)(uint32_t, uint32_t, uint32_t);
using IntUnaryLib = uint32_t (*)(uint32_t, uint32_t&);
using IntUnaryOrc = orc::IntResult (*)(uint32_t, uint32_t);
using PairDraw = std::pair<Extended, Extended> (Gen::*)();
using IntPairDraw = std::pair<uint32_t, uint32_t> (Gen::*)();

void float_binary(const char* op, FloatBinaryLib lib, FloatBinaryOrc oracle, PairDraw draw) {
  property(op, [&](Gen& g) -> std::string {
    const auto [dst, src] = (g.*draw)();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const Extended got = lib(dst, src, lib_st);
    const orc::FloatResult want = oracle(dst, src, st);
    if (got == want.value && lib_st == want.st) return {};
    return float_mismatch("dst " + value_text(dst) + ", src " + value_text(src), st, got, lib_st, want);
  });
}

void float_unary(const char* op, FloatUnaryLib lib, FloatUnaryOrc oracle) {
  property(op, [&](Gen& g) -> std::string {
    const Extended src = g.extended();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const Extended got = lib(src, lib_st);
    const orc::FloatResult want = oracle(src, st);
    if (got == want.value && lib_st == want.st) return {};
    return float_mismatch("src " + value_text(src), st, got, lib_st, want);
  });
}

void int_binary(const char* op, IntBinaryLib lib, IntBinaryOrc oracle, IntPairDraw draw) {
  property(op, [&](Gen& g) -> std::string {
    const auto [dst, src] = (g.*draw)();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const uint32_t got = lib(dst, src, lib_st);
    const orc::IntResult want = oracle(dst, src, st);
    if (got == want.value && lib_st == want.st) return {};
    return int_mismatch("dst " + hex32(dst) + ", src " + hex32(src), st, got, lib_st, want);
  });
}

void int_shift(const char* op, IntBinaryLib lib, IntBinaryOrc oracle) {
  property(op, [&](Gen& g) -> std::string {
    const uint32_t dst = g.word();
    const uint32_t count = g.count();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const uint32_t got = lib(dst, count, lib_st);
    const orc::IntResult want = oracle(dst, count, st);
    if (got == want.value && lib_st == want.st) return {};
    return int_mismatch("dst " + hex32(dst) + ", count " + hex32(count), st, got, lib_st, want);
  });
}

void int_unary(const char* op, IntUnaryLib lib, IntUnaryOrc oracle) {
  property(op, [&](Gen& g) -> std::string {
    const uint32_t src = g.word();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const uint32_t got = lib(src, lib_st);
    const orc::IntResult want = oracle(src, st);
    if (got == want.value && lib_st == want.st) return {};
    return int_mismatch("src " + hex32(src), st, got, lib_st, want);
  });
}

// ===========================================================================
// Float properties
// ===========================================================================

TEST_CASE("property: ADDF", "[property]") { float_binary("ADDF", c30::addf, orc::addf, &Gen::add_pair); }
TEST_CASE("property: SUBF", "[property]") { float_binary("SUBF", c30::subf, orc::subf, &Gen::add_pair); }
TEST_CASE("property: SUBRF", "[property]") { float_binary("SUBRF", c30::subrf, orc::subrf, &Gen::add_pair); }
TEST_CASE("property: MPYF", "[property]") { float_binary("MPYF", c30::mpyf, orc::mpyf, &Gen::mul_pair); }
TEST_CASE("property: NEGF", "[property]") { float_unary("NEGF", c30::negf, orc::negf); }
TEST_CASE("property: ABSF", "[property]") { float_unary("ABSF", c30::absf, orc::absf); }
TEST_CASE("property: NORM", "[property]") { float_unary("NORM", c30::norm, orc::norm); }
TEST_CASE("property: RND", "[property]") { float_unary("RND", c30::rnd, orc::rnd); }
TEST_CASE("property: LDF", "[property]") { float_unary("LDF", c30::ldf, orc::ldf); }

TEST_CASE("property: CMPF", "[property]") {
  property("CMPF", [](Gen& g) -> std::string {
    const auto [dst, src] = g.add_pair();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    c30::cmpf(dst, src, lib_st);
    const uint32_t want = orc::cmpf(dst, src, st);
    if (lib_st == want) return {};
    return "dst " + value_text(dst) + ", src " + value_text(src) + ", st in " + st_text(st) +
           "\n  oracle st:  " + st_text(want) + "\n  library st: " + st_text(lib_st);
  });
}

TEST_CASE("property: FLOAT", "[property]") {
  property("FLOAT", [](Gen& g) -> std::string {
    const uint32_t src = g.word();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const Extended got = c30::float_(src, lib_st);
    const orc::FloatResult want = orc::float_(src, st);
    if (got == want.value && lib_st == want.st) return {};
    return float_mismatch("src " + hex32(src), st, got, lib_st, want);
  });
}

TEST_CASE("property: FIX", "[property]") {
  property("FIX", [](Gen& g) -> std::string {
    // Bias the exponent toward the saturation edge (30, 31) and the floor of tiny values.
    Extended src = g.extended();
    if (g.below(3) == 0) src.exponent = static_cast<int8_t>(g.range(-2, 33));
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    const uint32_t got = c30::fix(src, lib_st);
    const orc::IntResult want = orc::fix(src, st);
    if (got == want.value && lib_st == want.st) return {};
    return int_mismatch("src " + value_text(src), st, got, lib_st, want);
  });
}

TEST_CASE("property: to_double", "[property]") {
  property("to_double", [](Gen& g) -> std::string {
    const Extended x = g.extended();
    const double got = c30::to_double(x);
    const double want = orc::to_double(x);
    if (got == want) return {};
    char buf[96];
    std::snprintf(buf, sizeof buf, ": oracle %.17g, library %.17g", want, got);
    return text(x) + buf;
  });
}

// ===========================================================================
// Integer properties
// ===========================================================================

TEST_CASE("property: ADDI", "[property]") { int_binary("ADDI", c30::addi, orc::addi, &Gen::int_pair); }
TEST_CASE("property: ADDC", "[property]") { int_binary("ADDC", c30::addc, orc::addc, &Gen::int_pair); }
TEST_CASE("property: SUBI", "[property]") { int_binary("SUBI", c30::subi, orc::subi, &Gen::int_pair); }
TEST_CASE("property: SUBB", "[property]") { int_binary("SUBB", c30::subb, orc::subb, &Gen::int_pair); }
TEST_CASE("property: SUBRI", "[property]") { int_binary("SUBRI", c30::subri, orc::subri, &Gen::int_pair); }
TEST_CASE("property: SUBRB", "[property]") { int_binary("SUBRB", c30::subrb, orc::subrb, &Gen::int_pair); }
TEST_CASE("property: MPYI", "[property]") { int_binary("MPYI", c30::mpyi, orc::mpyi, &Gen::mpyi_pair); }
TEST_CASE("property: AND", "[property]") { int_binary("AND", c30::and_, orc::and_, &Gen::int_pair); }
TEST_CASE("property: ANDN", "[property]") { int_binary("ANDN", c30::andn, orc::andn, &Gen::int_pair); }
TEST_CASE("property: OR", "[property]") { int_binary("OR", c30::or_, orc::or_, &Gen::int_pair); }
TEST_CASE("property: XOR", "[property]") { int_binary("XOR", c30::xor_, orc::xor_, &Gen::int_pair); }
TEST_CASE("property: ASH", "[property]") { int_shift("ASH", c30::ash, orc::ash); }
TEST_CASE("property: LSH", "[property]") { int_shift("LSH", c30::lsh, orc::lsh); }
TEST_CASE("property: NEGI", "[property]") { int_unary("NEGI", c30::negi, orc::negi); }
TEST_CASE("property: NEGB", "[property]") { int_unary("NEGB", c30::negb, orc::negb); }
TEST_CASE("property: ABSI", "[property]") { int_unary("ABSI", c30::absi, orc::absi); }
TEST_CASE("property: NOT", "[property]") { int_unary("NOT", c30::not_, orc::not_); }
TEST_CASE("property: ROL", "[property]") { int_unary("ROL", c30::rol, orc::rol); }
TEST_CASE("property: ROLC", "[property]") { int_unary("ROLC", c30::rolc, orc::rolc); }
TEST_CASE("property: ROR", "[property]") { int_unary("ROR", c30::ror, orc::ror); }
TEST_CASE("property: RORC", "[property]") { int_unary("RORC", c30::rorc, orc::rorc); }

TEST_CASE("property: CMPI", "[property]") {
  property("CMPI", [](Gen& g) -> std::string {
    const auto [dst, src] = g.int_pair();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    c30::cmpi(dst, src, lib_st);
    const uint32_t want = orc::cmpi(dst, src, st);
    if (lib_st == want) return {};
    return "dst " + hex32(dst) + ", src " + hex32(src) + ", st in " + st_text(st) + "\n  oracle st:  " +
           st_text(want) + "\n  library st: " + st_text(lib_st);
  });
}

TEST_CASE("property: TSTB", "[property]") {
  property("TSTB", [](Gen& g) -> std::string {
    const auto [dst, src] = g.int_pair();
    const uint32_t st = g.st();
    uint32_t lib_st = st;
    c30::tstb(dst, src, lib_st);
    const uint32_t want = orc::tstb(dst, src, st);
    if (lib_st == want) return {};
    return "dst " + hex32(dst) + ", src " + hex32(src) + ", st in " + st_text(st) + "\n  oracle st:  " +
           st_text(want) + "\n  library st: " + st_text(lib_st);
  });
}

TEST_CASE("property: SUBC", "[property]") {
  property("SUBC", [](Gen& g) -> std::string {
    const auto [dst, src] = g.int_pair();
    const uint32_t got = c30::subc(dst, src);
    const uint32_t want = orc::subc(dst, src);
    if (got == want) return {};
    return "dst " + hex32(dst) + ", src " + hex32(src) + ": oracle " + hex32(want) + ", library " + hex32(got);
  });
}

// ===========================================================================
// The oracle against plain double arithmetic (a second, independent path)
// ===========================================================================

// floor(v / 2^(e-31)) * 2^(e-31) with e the normalised exponent of v, in doubles
// (exact as long as v carries at most 53 significant bits).
double floor_to_extended_grid(double v) {
  int e2 = 0;
  const double m = std::frexp(v, &e2);  // v = m * 2^e2, |m| in [0.5, 1)
  // C30 exponent: v in [1,2) * 2^e or [-2,-1) * 2^e; -2^k belongs to exponent k-1.
  int e = e2 - 1;
  if (m == -0.5) e -= 1;
  return std::ldexp(std::floor(std::ldexp(v, 31 - e)), e - 31);
}

// Whether a nonzero v has a C30 exponent in -127..127: v >= 2^-127 or v < -2^-127
// (-2^-127 itself is -2 x 2^-128), and v below 2^128 / not below -2^128.
bool in_extended_range(double v) {
  const double lo = std::ldexp(1.0, -127);
  const double hi = std::ldexp(1.0, 128);
  return v > 0 ? (v >= lo && v < hi) : (v < -lo && v >= -hi);
}

TEST_CASE("oracle: MPYF, ADDF, FIX, FLOAT agree with double arithmetic", "[property][oracle]") {
  Gen g(seed_for("oracle-vs-double"));
  const uint64_t n = iterations() / 10 + 1;
  for (uint64_t i = 0; i < n; ++i) {
    const auto [a, b] = g.mul_pair();
    {  // MPYF: the product of two 24-bit significands is exact in a double.
      const double pa = c30::is_zero(a) ? 0.0 : orc::to_double(ext(a.exponent, a.mantissa & 0xFFFFFF00u));
      const double pb = c30::is_zero(b) ? 0.0 : orc::to_double(ext(b.exponent, b.mantissa & 0xFFFFFF00u));
      const double p = pa * pb;  // may leave the double range only far outside the C30 range
      const orc::FloatResult r = orc::mpyf(a, b, 0);
      if (p != 0.0 && std::isfinite(p) && in_extended_range(p)) {
        if (orc::to_double(r.value) != floor_to_extended_grid(p)) {
          INFO("MPYF " << text(a) << " x " << text(b) << " -> " << text(r.value));
          FAIL("oracle MPYF disagrees with double arithmetic");
        }
      }
    }
    {  // ADDF with exponents at most 20 apart and the smaller operand already on the
       // larger one's grid (alignment loses nothing): the exact sum fits a double.
      const Extended c = ext(a.exponent, a.mantissa);
      const int e_d = Gen::clamp(a.exponent - g.range(0, 20));
      const int lost = c.exponent - e_d;  // 0..20 when c is not zero
      const Extended d = ext(e_d, lost > 0 ? b.mantissa & ~((1u << lost) - 1u) : b.mantissa);
      if (!c30::is_zero(c)) {
        const double s = orc::to_double(c) + orc::to_double(d);
        const orc::FloatResult r = orc::addf(c, d, 0);
        const bool in_range = s == 0.0 || in_extended_range(s);
        const double want = s == 0.0 ? 0.0 : floor_to_extended_grid(s);
        if (in_range && orc::to_double(r.value) != want) {
          INFO("ADDF " << text(c) << " + " << text(d) << " -> " << text(r.value));
          FAIL("oracle ADDF disagrees with double arithmetic");
        }
      }
    }
    {  // FIX = floor, FLOAT exact.
      const orc::IntResult f = orc::fix(a, 0);
      const double fl_a = std::floor(orc::to_double(a));
      if (fl_a >= -2147483648.0 && fl_a <= 2147483647.0 &&
          static_cast<double>(static_cast<int32_t>(f.value)) != fl_a) {
        INFO("FIX " << text(a) << " -> " << hex32(f.value));
        FAIL("oracle FIX disagrees with floor()");
      }
      const uint32_t w = g.word();
      if (orc::to_double(orc::float_(w, 0).value) != static_cast<double>(static_cast<int32_t>(w))) {
        INFO("FLOAT " << hex32(w));
        FAIL("oracle FLOAT is not exact");
      }
    }
  }
  SUCCEED("oracle agrees with double arithmetic on " << n << " cases");
}

}  // namespace
