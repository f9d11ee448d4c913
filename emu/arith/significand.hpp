// Internal: extended values as (significand, exponent) pairs, and the one
// normalise-and-pack step every float instruction ends with.
//
// The significand is the mantissa as a two's-complement fixed-point number
// with 31 fraction bits: bits `s, ~s . f`, so a normalised value lies in
// [2^31, 2^32) (positive) or [-2^32, -2^31) (negative), and
//   value = significand * 2^(exponent - 31).
#pragma once

#include <bit>
#include <cstdint>

#include "arith/formats.hpp"
#include "arith/status.hpp"

namespace c30::detail {

inline constexpr int64_t kOne = int64_t{1} << 31;  // 1.0 in significand units

// The significand of a non-zero extended value: restore the implied bit.
constexpr int64_t significand(Extended x) {
  const int64_t frac = x.mantissa & 0x7FFFFFFFu;
  return (x.mantissa & 0x80000000u) ? frac - 2 * kOne : frac + kOne;
}

// Packs a normalised significand: the implied bit is replaced by the sign.
constexpr uint32_t pack_mantissa(int64_t sig) {
  return static_cast<uint32_t>(sig) ^ 0x80000000u;
}

// Arithmetic right shift that discards bits (floor), for any count >= 0.
constexpr int64_t floor_shift(int64_t v, int count) {
  if (count >= 63) return v < 0 ? -1 : 0;
  return v >> count;
}

// Flags of a result whose exact value is non-zero with the given sign (over-
// and underflow cases take N and Z from the infinitely precise result, UG 13-28).
constexpr uint32_t sign_flag(bool negative) { return negative ? st::kN : 0u; }

struct Packed {
  Extended value;
  uint32_t flags;  // N, Z, V, UF of the result
};

// Normalises `sig * 2^(exp - 31)` and applies the exponent range (TI-UG 5-32..33):
// an over-wide significand shifts right (discarding bits, i.e. floor), a short one
// shifts left until normalised; exponent > 127 saturates with V, exponent <= -128
// becomes zero with UF. `max_*` are the saturation values (RND saturates to the
// largest *single* value instead of the largest extended one).
[[gnu::always_inline]] constexpr Packed normalise(int64_t sig, int exp, Extended max_pos = kMostPositive,
                           Extended max_neg = kMostNegative) {
  if (sig == 0) return {kZero, st::kZ};
  const bool negative = sig < 0;
  // The first non-sign bit must end at bit 31: a positive shift count moves it
  // left (exact), a negative one right, discarding bits (floor), which keeps a
  // value inside the normalised interval because its bounds are powers of two.
  const uint64_t bits = static_cast<uint64_t>(negative ? ~sig : sig);
  const int shift = std::countl_zero(bits) - 32;
  if (shift >= 0) {
    sig = static_cast<int64_t>(static_cast<uint64_t>(sig) << shift);
  } else {
    sig >>= -shift;
  }
  exp -= shift;
  if (exp > 127) return {negative ? max_neg : max_pos, st::kV | sign_flag(negative)};
  if (exp <= -128) return {kZero, st::kUF | sign_flag(negative)};
  return {Extended{static_cast<int8_t>(exp), pack_mantissa(sig)}, sign_flag(negative)};
}

}  // namespace c30::detail
