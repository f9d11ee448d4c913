#include "arith/float_ops.hpp"

#include "arith/significand.hpp"

namespace c30 {

using detail::floor_shift;
using detail::normalise;
using detail::significand;

namespace {

constexpr uint32_t kFloatFlags = st::kNZVUF;

}  // namespace

// NEGF: the exact negation; powers of two move their exponent (fidelity N1, N2).
// A zero operand gives the zero result with Z.
Extended negf(Extended src, uint32_t& st) {
  return detail::normalise_unless(is_zero(src), -significand(src), src.exponent, st);
}

// ABSF: the exact magnitude; -2 * 2^127 saturates with V (fidelity N2, N3).
Extended absf(Extended src, uint32_t& st) {
  const int64_t s = significand(src);
  return detail::normalise_unless(is_zero(src), s < 0 ? -s : s, src.exponent, st);
}

// FLOAT: every 32-bit integer is exact in the 32-bit mantissa.
Extended float_(uint32_t src, uint32_t& st) {
  const auto v = static_cast<int64_t>(static_cast<int32_t>(src));
  return normalise(v, 31, st);
}

// FIX: floor(value), saturating outside the 32-bit range with V (fidelity X1).
uint32_t fix(Extended src, uint32_t& st) {
  if (is_zero(src)) {
    st = st::update(st, kFloatFlags, st::kZ);
    return 0;
  }
  const int64_t s = significand(src);
  // value = s * 2^(e - 31); the integer part needs e <= 30 (or the single case -2^31).
  const int shift = 31 - src.exponent;
  if (shift <= 0) {
    const bool negative = s < 0;
    st = st::update(st, kFloatFlags, st::kV | (negative ? st::kN : 0u));
    return negative ? 0x80000000u : 0x7FFFFFFFu;
  }
  const int64_t v = floor_shift(s, shift);  // |s| < 2^32, so v fits 32 bits when shift >= 1
  const uint32_t result = static_cast<uint32_t>(v);
  st = st::update(st, kFloatFlags, (v < 0 ? st::kN : 0u) | (v == 0 ? st::kZ : 0u));
  return result;
}

// NORM (TI-UG 5-38, Figure 5-18): the mantissa word is a plain two's-complement
// fraction; shift out the non-significant sign bits and make the leading
// non-sign bit the implied bit (fidelity Z1).
Extended norm(Extended src, uint32_t& st) {
  const auto frac = static_cast<int64_t>(static_cast<int32_t>(src.mantissa));
  // V is cleared, never set: NORM only lowers the exponent.
  return normalise(frac, src.exponent, st);
}

// RND (TI-UG 5-39, 13-202): add half an LSB of single precision (bit 7) and
// truncate the 8 LSBs; saturation is to the largest single-precision values.
// Z is unaffected; UF is set for an underflow or a zero operand (fidelity R1, R2).
Extended rnd(Extended src, uint32_t& st) {
  constexpr uint32_t kMask = st::kN | st::kV | st::kUF;
  if (is_zero(src)) {
    st = st::update(st, kMask, st::kUF);
    return kZero;
  }
  const int64_t s = significand(src);
  const int64_t rounded = (s + 0x80) & ~int64_t{0xFF};
  return normalise(rounded, src.exponent, st, kMask, detail::Saturation::kSingle);
}

Extended lde(Extended dst, Extended src) {
  if (is_zero(src)) return kZero;  // fidelity L1
  return Extended{src.exponent, dst.mantissa};
}

Extended ldm(Extended dst, Extended src) { return Extended{dst.exponent, src.mantissa}; }

Extended ldf(Extended src, uint32_t& st) {
  // Z for a zero (fidelity L2), else N from the sign bit.
  const uint32_t flags = is_zero(src) ? st::kZ : (src.mantissa >> 31) * st::kN;
  st = st::update(st, kFloatFlags, flags);
  return src;
}

uint32_t stf(Extended src) { return to_single(src); }

}  // namespace c30
