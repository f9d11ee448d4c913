// Internal: extended values as (significand, exponent) pairs, and the one
// normalise-and-pack step every float instruction ends with.
//
// The significand is the mantissa as a two's-complement fixed-point number
// with 31 fraction bits: bits `s, ~s . f`, so a normalised value lies in
// [2^31, 2^32) (positive) or [-2^32, -2^31) (negative), and
//   value = significand * 2^(exponent - 31).
//
// These run once or twice per emulated float instruction, on data whose signs
// and exponent differences a branch predictor may not guess, so the common
// path is written without data-dependent branches (shifts, masks and
// selects); only the rare results (zero, exponent over- and underflow) take a
// branch, to a function of their own.
#pragma once

#include <bit>
#include <cstdint>

#include "arith/formats.hpp"
#include "arith/status.hpp"

namespace c30::detail {

inline constexpr int64_t kOne = int64_t{1} << 31;  // 1.0 in significand units

// The significand of a non-zero extended value: restore the implied bit.
// Sign-extending the mantissa word gives `s, s . f`; flipping bit 31 makes it
// `s, ~s . f` (for s = 1: frac - 2^31 becomes frac - 2^32).
constexpr int64_t significand(Extended x) {
  return static_cast<int64_t>(static_cast<int32_t>(x.mantissa)) ^ kOne;
}

// The significand, or 0 for a zero operand (exponent -128), which is an exact 0
// whatever its mantissa bits (fidelity F1). Masked, not selected, so that no
// compiler makes it a branch: exponent + 127 is negative only for -128.
constexpr int64_t significand_or_zero(Extended x) {
  const int64_t zero_mask = (int64_t{x.exponent} + 127) >> 63;  // all ones for a zero, else 0
  return significand(x) & ~zero_mask;
}

// Packs a normalised significand: the implied bit is replaced by the sign.
constexpr uint32_t pack_mantissa(int64_t sig) {
  return static_cast<uint32_t>(sig) ^ 0x80000000u;
}

// Arithmetic right shift that discards bits (floor), for any count >= 0: a
// count of 63 already leaves only copies of the sign (0 or -1).
constexpr int64_t floor_shift(int64_t v, int count) { return v >> (count < 63 ? count : 63); }

// Flags of a result whose exact value is non-zero with the given sign (over-
// and underflow cases take N and Z from the infinitely precise result, UG 13-28).
constexpr uint32_t sign_flag(bool negative) { return negative ? st::kN : 0u; }

// Where normalise() saturates: to the largest extended values, or (RND) to
// the largest *single* values.
enum class Saturation { kExtended, kSingle };

// The results normalise() leaves its common path for: an exact zero (Z), and
// a normalised exponent outside -127..127 (saturation with V, or zero with UF).
[[gnu::cold, gnu::noinline]] inline Extended normalise_edge(bool zero, bool negative, int exp, uint32_t& st,
                                                            uint32_t mask, Saturation sat) {
  if (zero) {
    st = st::update(st, mask, st::kZ);
    return kZero;
  }
  if (exp > 127) {
    st = st::update(st, mask, st::kV | sign_flag(negative));
    if (negative) return kMostNegative;  // the same in both formats
    return sat == Saturation::kSingle ? Extended{127, 0x7FFFFF00u} : kMostPositive;
  }
  st = st::update(st, mask, st::kUF | sign_flag(negative));
  return kZero;
}

// Normalises `sig * 2^(exp - 31)`, applies the exponent range (TI-UG 5-32..33)
// and writes the result's flags into the `mask` bits of `st` (st::update):
// an over-wide significand shifts right (discarding bits, i.e. floor), a short one
// shifts left until normalised; exponent > 127 saturates with V, exponent <= -128
// becomes zero with UF; `zero` says the exact result is 0 (`sig` is then ignored).
[[gnu::always_inline]] inline Extended normalise_as(bool zero, int64_t sig, int exp, uint32_t& st,
                                                    uint32_t mask, Saturation sat) {
  const bool negative = sig < 0;
  // The sign bits are the leading bits equal to bit 63; lz counts them
  // (>= 1; 64 for 0 and -1). The first non-sign bit must end at bit 31. In
  // both directions at once: shift it to bit 62, which is exact (only copies of
  // the sign leave at the top), then arithmetically right by 31, which discards
  // the bits below (floor) when the value was over-wide; that keeps a value
  // inside the normalised interval because its bounds are powers of two.
  // `up` = lz - 1 is counted on the bits moved up by one with a 1 below, which
  // never is 0: no special case for a zero count input.
  const auto bits = static_cast<uint64_t>(sig ^ (sig >> 63));
  const int up = std::countl_zero((bits << 1) | 1u);
  const int64_t normalised = static_cast<int64_t>(static_cast<uint64_t>(sig) << up) >> 31;
  exp -= up - 31;
  // One test for the rare cases: zero, exp > 127, exp <= -128.
  if (zero | (static_cast<unsigned>(exp + 127) > 254u)) [[unlikely]] {
    return normalise_edge(zero, negative, exp, st, mask, sat);
  }
  st = st::update(st, mask, sign_flag(negative));
  return Extended{static_cast<int8_t>(exp), pack_mantissa(normalised)};
}

// The result is 0 exactly when the significand is.
[[gnu::always_inline]] inline Extended normalise(int64_t sig, int exp, uint32_t& st,
                                                 uint32_t mask = st::kNZVUF,
                                                 Saturation sat = Saturation::kExtended) {
  return normalise_as(sig == 0, sig, exp, st, mask, sat);
}

// For operations whose significand is non-zero for every non-zero operand
// (MPYF, NEGF, ABSF): the result is 0 exactly when an operand is, whatever
// the significand computed from its mantissa bits.
[[gnu::always_inline]] inline Extended normalise_unless(bool zero_operand, int64_t sig, int exp,
                                                        uint32_t& st) {
  return normalise_as(zero_operand, sig, exp, st, st::kNZVUF, Saturation::kExtended);
}

// ADDF/SUBF core (TI-UG 5-32, Figure 5-17): align the operand with the smaller
// exponent by an arithmetic right shift (discarding LSBs), add, normalise.
// `kNegateB` selects a - b; b is aligned before it is subtracted (fidelity A6).
// Without branches: both operands are shifted, each by the larger exponent
// minus its own (so the one with the larger exponent by 0). A zero operand is
// an exact 0 (fidelity F1): its significand is taken as 0, and its exponent
// -128 is below every other, so it never sets the result exponent; the sum is
// then the other operand, exactly, or its negation.
template <bool kNegateB>
[[gnu::always_inline]] inline Extended add_core(Extended a, Extended b, uint32_t& st) {
  const int ea = a.exponent;
  const int eb = b.exponent;
  const int exp = ea > eb ? ea : eb;
  const int64_t sa = floor_shift(significand_or_zero(a), exp - ea);
  const int64_t sb = floor_shift(significand_or_zero(b), exp - eb);
  return normalise(kNegateB ? sa - sb : sa + sb, exp, st);
}

// MPYF (TI-UG 5-27..5-31, Figure 5-16): 24-bit mantissas (the 8 LSBs of an
// extended operand do not take part), a 50-bit product with 46 fraction bits,
// extra bits discarded, then at most a 2-bit right shift to normalise. A zero
// operand makes the result zero with Z, whatever its mantissa bits.
[[gnu::always_inline]] inline Extended mpy_core(Extended dst, Extended src, uint32_t& st) {
  const int64_t a = significand(dst) >> 8;  // 25-bit: sign, implied, 23 fraction
  const int64_t b = significand(src) >> 8;
  const int64_t product = (a * b) >> 15;  // back to 31 fraction bits (floor)
  return normalise_unless(is_zero(dst) | is_zero(src), product, dst.exponent + src.exponent, st);
}

}  // namespace c30::detail
