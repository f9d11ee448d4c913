// The library's float code (emu/arith: significand.hpp, float_ops, st::update)
// against a straightforward reference of the same rules, bit for bit (result
// and the complete ST).
//
// The reference (`straight::` below) is the library's code as of commit
// 1a63af7: it compares exponents to choose the operand to align, returns early
// for zero operands, and normalises by a left or a right shift chosen by the
// sign of the count. The library is written without such data-dependent
// branches for speed (branch-light: shifts, masks, selects) and must still
// agree with it everywhere. The systematic sweeps also ask the exact oracle
// (oracle.hpp, 128-bit integer arithmetic), so the two references check each
// other too.
//
// Sweeps: every exponent difference -70..70 (and far ones up to 255) on edge
// mantissas at exponents from -128 (zero) to 127, zero operands, the most
// negative mantissa, cancellation to zero, over- and underflowing sums and
// products; then iterations() random operands (C30_PROPERTY_ITERATIONS, default
// 1,000,000) of every operation.
#include <catch2/catch.hpp>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "arith/float_ops.hpp"
#include "arith/formats.hpp"
#include "arith/status.hpp"
#include "arith_test_util.hpp"
#include "oracle.hpp"

namespace {

using c30::Extended;
using c30::test::text;
constexpr auto hex = c30::test::hex32;

// ===========================================================================
// The straightforward reference
// ===========================================================================

namespace straight {

constexpr uint32_t kN = 1u << 3, kZ = 1u << 2, kV = 1u << 1, kUF = 1u << 4, kLV = 1u << 5, kLUF = 1u << 6;
constexpr uint32_t kFloatFlags = kN | kZ | kV | kUF;
constexpr int64_t kOne = int64_t{1} << 31;
constexpr Extended kZero{-128, 0};
constexpr Extended kMostPositive{127, 0x7FFFFFFFu};
constexpr Extended kMostNegative{127, 0x80000000u};

bool zero_operand(Extended x) { return x.exponent == -128; }

uint32_t update(uint32_t st, uint32_t mask, uint32_t flags) {
  st = (st & ~mask) | (flags & mask);
  if (flags & mask & kV) st |= kLV;
  if (flags & mask & kUF) st |= kLUF;
  return st;
}

int64_t significand(Extended x) {
  const int64_t frac = x.mantissa & 0x7FFFFFFFu;
  return (x.mantissa & 0x80000000u) ? frac - 2 * kOne : frac + kOne;
}

int64_t floor_shift(int64_t v, int count) {
  if (count >= 63) return v < 0 ? -1 : 0;
  return v >> count;
}

struct Packed {
  Extended value;
  uint32_t flags;
};

Packed normalise(int64_t sig, int exp, Extended max_pos = kMostPositive, Extended max_neg = kMostNegative) {
  if (sig == 0) return {kZero, kZ};
  const bool negative = sig < 0;
  const uint64_t bits = static_cast<uint64_t>(negative ? ~sig : sig);
  const int shift = std::countl_zero(bits) - 32;
  if (shift >= 0) {
    sig = static_cast<int64_t>(static_cast<uint64_t>(sig) << shift);
  } else {
    sig >>= -shift;
  }
  exp -= shift;
  const uint32_t n = negative ? kN : 0u;
  if (exp > 127) return {negative ? max_neg : max_pos, kV | n};
  if (exp <= -128) return {kZero, kUF | n};
  return {Extended{static_cast<int8_t>(exp), static_cast<uint32_t>(sig) ^ 0x80000000u}, n};
}

Extended commit(const Packed& p, uint32_t& st, uint32_t mask = kFloatFlags) {
  st = update(st, mask, p.flags);
  return p.value;
}

Packed add_core(Extended a, Extended b, bool negate_b) {
  if (zero_operand(a) && zero_operand(b)) return {kZero, kZ};
  if (zero_operand(b)) return normalise(significand(a), a.exponent);
  if (zero_operand(a)) {
    const int64_t sb = significand(b);
    return normalise(negate_b ? -sb : sb, b.exponent);
  }
  int64_t sa = significand(a);
  int64_t sb = significand(b);
  int exp = a.exponent;
  if (a.exponent >= b.exponent) {
    sb = floor_shift(sb, a.exponent - b.exponent);
  } else {
    sa = floor_shift(sa, b.exponent - a.exponent);
    exp = b.exponent;
  }
  return normalise(negate_b ? sa - sb : sa + sb, exp);
}

Extended addf(Extended dst, Extended src, uint32_t& st) { return commit(add_core(dst, src, false), st); }
Extended subf(Extended dst, Extended src, uint32_t& st) { return commit(add_core(dst, src, true), st); }
Extended subrf(Extended dst, Extended src, uint32_t& st) { return commit(add_core(src, dst, true), st); }
void cmpf(Extended dst, Extended src, uint32_t& st) { commit(add_core(dst, src, true), st); }

Extended mpyf(Extended dst, Extended src, uint32_t& st) {
  if (zero_operand(dst) || zero_operand(src)) return commit({kZero, kZ}, st);
  const int64_t a = floor_shift(significand(dst), 8);
  const int64_t b = floor_shift(significand(src), 8);
  return commit(normalise(floor_shift(a * b, 15), dst.exponent + src.exponent), st);
}

Extended negf(Extended src, uint32_t& st) {
  if (zero_operand(src)) return commit({kZero, kZ}, st);
  return commit(normalise(-significand(src), src.exponent), st);
}

Extended absf(Extended src, uint32_t& st) {
  if (zero_operand(src)) return commit({kZero, kZ}, st);
  const int64_t s = significand(src);
  return commit(normalise(s < 0 ? -s : s, src.exponent), st);
}

Extended float_(uint32_t src, uint32_t& st) {
  return commit(normalise(static_cast<int64_t>(static_cast<int32_t>(src)), 31), st);
}

uint32_t fix(Extended src, uint32_t& st) {
  if (zero_operand(src)) {
    st = update(st, kFloatFlags, kZ);
    return 0;
  }
  const int64_t s = significand(src);
  const int shift = 31 - src.exponent;
  if (shift <= 0) {
    const bool negative = s < 0;
    st = update(st, kFloatFlags, kV | (negative ? kN : 0u));
    return negative ? 0x80000000u : 0x7FFFFFFFu;
  }
  const int64_t v = floor_shift(s, shift);
  st = update(st, kFloatFlags, (v < 0 ? kN : 0u) | (v == 0 ? kZ : 0u));
  return static_cast<uint32_t>(v);
}

Extended norm(Extended src, uint32_t& st) {
  return commit(normalise(static_cast<int64_t>(static_cast<int32_t>(src.mantissa)), src.exponent), st);
}

Extended rnd(Extended src, uint32_t& st) {
  constexpr uint32_t kMask = kN | kV | kUF;
  if (zero_operand(src)) return commit({kZero, kUF}, st, kMask);
  const int64_t rounded = (significand(src) + 0x80) & ~int64_t{0xFF};
  return commit(normalise(rounded, src.exponent, Extended{127, 0x7FFFFF00u}, kMostNegative), st, kMask);
}

Extended ldf(Extended src, uint32_t& st) {
  uint32_t flags = 0;
  if (zero_operand(src)) {
    flags = kZ;
  } else if (src.mantissa & 0x80000000u) {
    flags = kN;
  }
  st = update(st, kFloatFlags, flags);
  return src;
}

uint32_t stf(Extended src) {
  return (static_cast<uint32_t>(static_cast<uint8_t>(src.exponent)) << 24) | (src.mantissa >> 8);
}

}  // namespace straight

// ===========================================================================
// Harness
// ===========================================================================


Extended ext(int exponent, uint32_t mantissa) { return {static_cast<int8_t>(exponent), mantissa}; }

uint64_t iterations() {
  const char* s = std::getenv("C30_PROPERTY_ITERATIONS");
  if (s == nullptr || *s == '\0') return 1'000'000;
  return std::strtoull(s, nullptr, 0);
}

// Mantissas at the rules' edges: +1 and -2 (the most negative mantissa), the
// largest and smallest significands of each sign, single-precision rounding
// edges, halves, alternating bits.
const std::vector<uint32_t> kEdgeMantissas = {
    0x00000000, 0x80000000, 0x7FFFFFFF, 0xFFFFFFFF, 0x00000001, 0x80000001, 0x7FFFFF80, 0xFFFFFF80,
    0x7FFFFF7F, 0xFFFFFF7F, 0x40000000, 0xC0000000, 0x3FFFFFFF, 0xBFFFFFFF, 0x00000100, 0x800000FF,
    0x7FFFFF00, 0xFFFFFF00, 0x55555555, 0xAAAAAAAA, 0x12345678, 0xEDCBA987};

const std::vector<int> kEdgeExponents = {-128, -127, -126, -125, -100, -64, -33, -1, 0,
                                         1,    31,   32,   63,   100,  125, 126, 127};

// ST inputs: none, every flag and latch, and C/OVM with garbage above.
const uint32_t kStIn[] = {0x00000000u, 0x000000FFu, 0x00000081u, 0xFFFFFF00u};

using BinaryOp = Extended (*)(Extended, Extended, uint32_t&);

// "" when the library, the reference and (if given) the oracle agree.
std::string compare_binary(const char* name, BinaryOp lib, BinaryOp ref,
                           c30::oracle::FloatResult (*oracle)(Extended, Extended, uint32_t), Extended a,
                           Extended b, uint32_t st) {
  uint32_t st_lib = st, st_ref = st;
  const Extended got = lib(a, b, st_lib);
  Extended want = ref(a, b, st_ref);
  std::string why;
  if (got != want || st_lib != st_ref) why = "reference";
  if (why.empty() && oracle != nullptr) {
    const c30::oracle::FloatResult o = oracle(a, b, st);
    if (o.value != got || o.st != st_lib) {
      why = "oracle";
      want = o.value;
      st_ref = o.st;
    }
  }
  if (why.empty()) return {};
  return std::string(name) + " " + text(a) + ", " + text(b) + ", st in " + hex(st) + ": library " + text(got) +
         " st " + hex(st_lib) + ", " + why + " " + text(want) + " st " + hex(st_ref);
}

#define REQUIRE_AGREE(expr)                  \
  do {                                       \
    const std::string why_ = (expr);         \
    if (!why_.empty()) FAIL(why_);           \
  } while (0)

// CMPF has no result: compared through its ST alone.
Extended cmpf_lib(Extended a, Extended b, uint32_t& st) {
  c30::cmpf(a, b, st);
  return c30::kZero;
}
Extended cmpf_ref(Extended a, Extended b, uint32_t& st) {
  straight::cmpf(a, b, st);
  return c30::kZero;
}
c30::oracle::FloatResult cmpf_oracle(Extended a, Extended b, uint32_t st) {
  return {c30::kZero, c30::oracle::cmpf(a, b, st)};
}

struct Binary {
  const char* name;
  BinaryOp lib, ref;
  c30::oracle::FloatResult (*oracle)(Extended, Extended, uint32_t);
};

const Binary kAdditive[] = {
    {"ADDF", c30::addf, straight::addf, c30::oracle::addf},
    {"SUBF", c30::subf, straight::subf, c30::oracle::subf},
    {"SUBRF", c30::subrf, straight::subrf, c30::oracle::subrf},
    {"CMPF", cmpf_lib, cmpf_ref, cmpf_oracle},
};

// ===========================================================================
// Systematic sweeps
// ===========================================================================

TEST_CASE("branch-light: ADDF/SUBF/SUBRF/CMPF over every exponent difference -70..70 and far ones",
          "[property][branch-light]") {
  std::vector<int> diffs;
  for (int d = -70; d <= 70; ++d) diffs.push_back(d);
  for (int d : {100, 127, 128, 200, 254, 255}) {
    diffs.push_back(d);
    diffs.push_back(-d);
  }
  uint64_t cases = 0;
  for (const int ea : kEdgeExponents) {
    for (const int d : diffs) {
      const int eb = ea - d;
      if (eb < -128 || eb > 127) continue;
      for (const uint32_t ma : kEdgeMantissas) {
        for (const uint32_t mb : kEdgeMantissas) {
          const uint32_t st = kStIn[(cases >> 3) & 3];
          for (const Binary& op : kAdditive) {
            REQUIRE_AGREE(compare_binary(op.name, op.lib, op.ref, op.oracle, ext(ea, ma), ext(eb, mb), st));
          }
          ++cases;
        }
      }
    }
  }
  SUCCEED(cases << " operand pairs agree");
}

TEST_CASE("branch-light: zero operands and cancellation to zero", "[property][branch-light]") {
  std::mt19937_64 rng(0xB4A2C4);
  for (int e = -128; e <= 127; ++e) {
    for (const uint32_t m : kEdgeMantissas) {
      const Extended a = ext(e, m);
      // Zero operands, with garbage in the mantissa word (still an exact zero, fidelity F1).
      for (const Extended z : {c30::kZero, ext(-128, m), ext(-128, static_cast<uint32_t>(rng()))}) {
        for (const Binary& op : kAdditive) {
          REQUIRE_AGREE(compare_binary(op.name, op.lib, op.ref, op.oracle, a, z, 0));
          REQUIRE_AGREE(compare_binary(op.name, op.lib, op.ref, op.oracle, z, a, 0xFFu));
        }
        REQUIRE_AGREE(compare_binary("MPYF", c30::mpyf, straight::mpyf, c30::oracle::mpyf, a, z, 0));
        REQUIRE_AGREE(compare_binary("MPYF", c30::mpyf, straight::mpyf, c30::oracle::mpyf, z, a, 0xFFu));
      }
      if (e == -128) continue;
      // a + (-a) and a - a cancel exactly: Z, the canonical zero (when -a is
      // exact: the negations of 81:00000000 and 7F:80000000 under- and overflow).
      uint32_t st = 0;
      const Extended neg = straight::negf(a, st);
      REQUIRE_AGREE(compare_binary("ADDF", c30::addf, straight::addf, c30::oracle::addf, a, neg, 0));
      REQUIRE_AGREE(compare_binary("SUBF", c30::subf, straight::subf, c30::oracle::subf, a, a, 0));
      uint32_t st_lib = 0;
      INFO(text(a) << " + " << text(neg));
      CHECK(c30::subf(a, a, st_lib) == c30::kZero);
      CHECK(st_lib == c30::st::kZ);
      if ((st & (straight::kV | straight::kUF)) != 0) continue;
      st_lib = 0;
      CHECK(c30::addf(a, neg, st_lib) == c30::kZero);
      CHECK(st_lib == c30::st::kZ);
    }
  }
}

TEST_CASE("branch-light: MPYF across the exponent range, over- and underflow", "[property][branch-light]") {
  uint64_t cases = 0;
  for (int ea = -128; ea <= 127; ++ea) {
    // Partners whose exponent sum lands on the edges (-131..-124, 123..129),
    // near zero, and a few fixed ones.
    std::vector<int> partners = {-128, -127, -1, 0, 1, 127};
    for (int s = -131; s <= -124; ++s) partners.push_back(s - ea);
    for (int s = 123; s <= 129; ++s) partners.push_back(s - ea);
    for (const int eb : partners) {
      if (eb < -128 || eb > 127) continue;
      for (const uint32_t ma : kEdgeMantissas) {
        for (const uint32_t mb : kEdgeMantissas) {
          REQUIRE_AGREE(compare_binary("MPYF", c30::mpyf, straight::mpyf, c30::oracle::mpyf, ext(ea, ma),
                                       ext(eb, mb), kStIn[cases & 3]));
          ++cases;
        }
      }
    }
  }
  SUCCEED(cases << " operand pairs agree");
}

using UnaryOp = Extended (*)(Extended, uint32_t&);

std::string compare_unary(const char* name, UnaryOp lib, UnaryOp ref, Extended a, uint32_t st) {
  uint32_t st_lib = st, st_ref = st;
  const Extended got = lib(a, st_lib);
  const Extended want = ref(a, st_ref);
  if (got == want && st_lib == st_ref) return {};
  return std::string(name) + " " + text(a) + ", st in " + hex(st) + ": library " + text(got) + " st " +
         hex(st_lib) + ", reference " + text(want) + " st " + hex(st_ref);
}

std::string compare_fix(Extended a, uint32_t st) {
  uint32_t st_lib = st, st_ref = st;
  const uint32_t got = c30::fix(a, st_lib);
  const uint32_t want = straight::fix(a, st_ref);
  if (got == want && st_lib == st_ref) return {};
  return "FIX " + text(a) + ": library " + hex(got) + " st " + hex(st_lib) + ", reference " + hex(want) + " st " +
         hex(st_ref);
}

std::string compare_float(uint32_t w, uint32_t st) {
  uint32_t st_lib = st, st_ref = st;
  const Extended got = c30::float_(w, st_lib);
  const Extended want = straight::float_(w, st_ref);
  if (got == want && st_lib == st_ref) return {};
  return "FLOAT " + hex(w) + ": library " + text(got) + " st " + hex(st_lib) + ", reference " + text(want) +
         " st " + hex(st_ref);
}

std::string compare_stf(Extended a) {
  const uint32_t got = c30::stf(a), want = straight::stf(a);
  if (got == want) return {};
  return "STF " + text(a) + ": library " + hex(got) + ", reference " + hex(want);
}

struct Unary {
  const char* name;
  UnaryOp lib, ref;
};

const Unary kUnary[] = {
    {"NEGF", c30::negf, straight::negf}, {"ABSF", c30::absf, straight::absf}, {"NORM", c30::norm, straight::norm},
    {"RND", c30::rnd, straight::rnd},    {"LDF", c30::ldf, straight::ldf},
};

TEST_CASE("branch-light: NEGF, ABSF, NORM, RND, LDF, FIX, STF at every exponent", "[property][branch-light]") {
  for (int e = -128; e <= 127; ++e) {
    for (const uint32_t m : kEdgeMantissas) {
      for (const uint32_t st : kStIn) {
        for (const Unary& op : kUnary) REQUIRE_AGREE(compare_unary(op.name, op.lib, op.ref, ext(e, m), st));
        REQUIRE_AGREE(compare_fix(ext(e, m), st));
      }
      REQUIRE_AGREE(compare_stf(ext(e, m)));
    }
  }
}

TEST_CASE("branch-light: FLOAT of edge integers", "[property][branch-light]") {
  for (int k = 0; k < 32; ++k) {
    for (const uint32_t w : {1u << k, ~(1u << k), 0u - (1u << k), (1u << k) - 1u, 0xFFFFFFFFu >> k,
                             ~(0xFFFFFFFFu >> k), 0x80000000u >> k}) {
      REQUIRE_AGREE(compare_float(w, 0));
      REQUIRE_AGREE(compare_float(w + 1, 0xFFu));
      REQUIRE_AGREE(compare_float(w - 1, 0x81u));
    }
  }
  REQUIRE_AGREE(compare_float(0, 0));
}

// ===========================================================================
// Random operands
// ===========================================================================

struct Draw {
  std::mt19937_64 rng;
  explicit Draw(uint64_t seed) : rng(seed) {}
  uint32_t word() { return static_cast<uint32_t>(rng()); }
  uint32_t below(uint32_t n) { return static_cast<uint32_t>(rng() % n); }
  int exponent() {
    switch (below(4)) {
      case 0: return static_cast<int>(below(256)) - 128;   // anywhere, zero included
      case 1: return kEdgeExponents[below(static_cast<uint32_t>(kEdgeExponents.size()))];
      default: return static_cast<int>(below(41)) - 20;    // the range real programs use
    }
  }
  uint32_t mantissa() {
    if (below(4) == 0) return kEdgeMantissas[below(static_cast<uint32_t>(kEdgeMantissas.size()))];
    return word();
  }
  Extended value() { return ext(exponent(), mantissa()); }
  // A partner for an additive op: any value, or one 0..70 exponents away.
  Extended partner(Extended a) {
    if (below(2) == 0) return value();
    int e = a.exponent + static_cast<int>(below(141)) - 70;
    e = e < -128 ? -128 : (e > 127 ? 127 : e);
    return ext(e, mantissa());
  }
  uint32_t st() { return below(2) == 0 ? 0u : word(); }
};

TEST_CASE("branch-light: random operands of every float operation", "[property][branch-light]") {
  Draw g(0xC30B4A2C'11F7E5ull);
  const uint64_t n = iterations();
  for (uint64_t i = 0; i < n; ++i) {
    const Extended a = g.value();
    const Extended b = g.partner(a);
    const uint32_t st = g.st();
    for (const Binary& op : kAdditive) REQUIRE_AGREE(compare_binary(op.name, op.lib, op.ref, nullptr, a, b, st));
    REQUIRE_AGREE(compare_binary("MPYF", c30::mpyf, straight::mpyf, nullptr, a, g.value(), st));
    for (const Unary& op : kUnary) REQUIRE_AGREE(compare_unary(op.name, op.lib, op.ref, a, st));
    REQUIRE_AGREE(compare_fix(a, st));
    REQUIRE_AGREE(compare_float(g.word(), st));
    REQUIRE_AGREE(compare_stf(a));
  }
  SUCCEED(n << " random cases agree");
}

TEST_CASE("branch-light: st::update latches as the branchy rule did", "[property][branch-light]") {
  Draw g(0x57A7E);
  const uint32_t masks[] = {straight::kFloatFlags, straight::kN | straight::kV | straight::kUF, 0u, 0xFFFFFFFFu,
                            straight::kV, straight::kUF};
  for (int i = 0; i < 200'000; ++i) {
    const uint32_t st = g.word(), flags = g.word();
    const uint32_t mask = (i & 1) ? masks[g.below(6)] : g.word();
    const uint32_t got = c30::st::update(st, mask, flags);
    const uint32_t want = straight::update(st, mask, flags);
    if (got != want) FAIL("update(" << hex(st) << ", " << hex(mask) << ", " << hex(flags) << "): " << hex(got)
                                    << " vs " << hex(want));
  }
}

}  // namespace
