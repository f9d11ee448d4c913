#include "arith/float_ops.hpp"

#include "arith/significand.hpp"

namespace c30 {

using detail::floor_shift;
using detail::kOne;
using detail::normalise;
using detail::Packed;
using detail::significand;

namespace {

constexpr uint32_t kFloatFlags = st::kNZVUF;

Extended commit(const Packed& p, uint32_t& st, uint32_t mask = kFloatFlags) {
  st = st::update(st, mask, p.flags);
  return p.value;
}

// ADDF/SUBF core (TI-UG 5-32, Figure 5-17): align the operand with the smaller
// exponent by an arithmetic right shift (discarding LSBs), add, normalise.
// `negate_b` selects a - b; b is aligned before it is subtracted (fidelity A6).
Packed add_core(Extended a, Extended b, bool negate_b) {
  const bool a_zero = is_zero(a);
  const bool b_zero = is_zero(b);
  if (a_zero && b_zero) return {kZero, st::kZ};
  // A zero operand is an exact 0 (fidelity F1): the other operand, exactly
  // (it is already normalised), or its exact negation.
  if (b_zero) return normalise(significand(a), a.exponent);
  if (a_zero) {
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
  const int64_t sum = negate_b ? sa - sb : sa + sb;
  return normalise(sum, exp);
}

}  // namespace

Extended addf(Extended dst, Extended src, uint32_t& st) { return commit(add_core(dst, src, false), st); }
Extended subf(Extended dst, Extended src, uint32_t& st) { return commit(add_core(dst, src, true), st); }
Extended subrf(Extended dst, Extended src, uint32_t& st) { return commit(add_core(src, dst, true), st); }

void cmpf(Extended dst, Extended src, uint32_t& st) { commit(add_core(dst, src, true), st); }

// MPYF (TI-UG 5-27..5-31, Figure 5-16): 24-bit mantissas (the 8 LSBs of an
// extended operand do not take part), a 50-bit product with 46 fraction bits,
// extra bits discarded, then at most a 2-bit right shift to normalise.
Extended mpyf(Extended dst, Extended src, uint32_t& st) {
  if (is_zero(dst) || is_zero(src)) return commit({kZero, st::kZ}, st);
  const int64_t a = floor_shift(significand(dst), 8);  // 25-bit: sign, implied, 23 fraction
  const int64_t b = floor_shift(significand(src), 8);
  const int64_t product = floor_shift(a * b, 15);  // back to 31 fraction bits
  return commit(normalise(product, dst.exponent + src.exponent), st);
}

// NEGF: the exact negation; powers of two move their exponent (fidelity N1, N2).
Extended negf(Extended src, uint32_t& st) {
  if (is_zero(src)) return commit({kZero, st::kZ}, st);
  return commit(normalise(-significand(src), src.exponent), st);
}

// ABSF: the exact magnitude; -2 * 2^127 saturates with V (fidelity N2, N3).
Extended absf(Extended src, uint32_t& st) {
  if (is_zero(src)) return commit({kZero, st::kZ}, st);
  const int64_t s = significand(src);
  return commit(normalise(s < 0 ? -s : s, src.exponent), st);
}

// FLOAT: every 32-bit integer is exact in the 32-bit mantissa.
Extended float_(uint32_t src, uint32_t& st) {
  const auto v = static_cast<int64_t>(static_cast<int32_t>(src));
  return commit(normalise(v, 31), st);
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
  return commit(normalise(frac, src.exponent), st);
}

// RND (TI-UG 5-39, 13-202): add half an LSB of single precision (bit 7) and
// truncate the 8 LSBs; saturation is to the largest single-precision values.
// Z is unaffected; UF is set for an underflow or a zero operand (fidelity R1, R2).
Extended rnd(Extended src, uint32_t& st) {
  constexpr uint32_t kMask = st::kN | st::kV | st::kUF;
  if (is_zero(src)) return commit({kZero, st::kUF}, st, kMask);
  const int64_t s = significand(src);
  const int64_t rounded = (s + 0x80) & ~int64_t{0xFF};
  return commit(normalise(rounded, src.exponent, Extended{127, 0x7FFFFF00u}, kMostNegative), st,
                kMask);
}

Extended lde(Extended dst, Extended src) {
  if (is_zero(src)) return kZero;  // fidelity L1
  return Extended{src.exponent, dst.mantissa};
}

Extended ldm(Extended dst, Extended src) { return Extended{dst.exponent, src.mantissa}; }

Extended ldf(Extended src, uint32_t& st) {
  uint32_t flags = 0;
  if (is_zero(src)) {
    flags = st::kZ;  // fidelity L2
  } else if (src.mantissa & 0x80000000u) {
    flags = st::kN;
  }
  st = st::update(st, kFloatFlags, flags);
  return src;
}

uint32_t stf(Extended src) { return to_single(src); }

}  // namespace c30
