#include "arith/formats.hpp"

#include <cmath>

#include "arith/significand.hpp"

namespace c30 {

Extended from_short(uint16_t word) {
  const auto exponent = static_cast<int8_t>(static_cast<int16_t>(word) >> 12);
  if (exponent == -8) return kZero;  // fidelity.md F2
  return Extended{exponent, static_cast<uint32_t>(word & 0x0FFFu) << 20};
}

Extended from_single(uint32_t word) {
  return Extended{static_cast<int8_t>(word >> 24), word << 8};
}

uint32_t to_single(Extended x) {
  return (static_cast<uint32_t>(static_cast<uint8_t>(x.exponent)) << 24) | (x.mantissa >> 8);
}

double to_double(Extended x) {
  if (is_zero(x)) return 0.0;
  return std::ldexp(static_cast<double>(detail::significand(x)), x.exponent - 31);
}

double single_to_double(uint32_t word) { return to_double(from_single(word)); }
double short_to_double(uint16_t word) { return to_double(from_short(word)); }

namespace {

// A format described by its fraction width and exponent range (zero = min_exp - 1),
// with the doubles round_to() needs of it (exact: powers of two and their
// neighbours), so that a conversion calls no ldexp for them.
struct FormatSpec {
  int fraction_bits;
  int min_exp;  // least exponent of a non-zero value
  int max_exp;
  double least_positive;  // 2^min_exp
  double least_negative;  // the magnitude of the negative value nearest 0: (1 + 2^-fraction_bits) * 2^min_exp
  double fraction_scale;  // 2^(fraction_bits + 1)
};

// 2^e, exactly (every step is a power of two well inside the double range).
constexpr double pow2(int e) {
  double r = 1.0;
  for (; e > 0; --e) r *= 2.0;
  for (; e < 0; ++e) r /= 2.0;
  return r;
}

constexpr FormatSpec spec(int fraction_bits, int min_exp, int max_exp) {
  return {fraction_bits, min_exp, max_exp, pow2(min_exp), (1.0 + pow2(-fraction_bits)) * pow2(min_exp),
          pow2(fraction_bits + 1)};
}

constexpr FormatSpec kShortSpec = spec(11, -7, 7);
constexpr FormatSpec kSingleSpec = spec(23, -127, 127);
constexpr FormatSpec kExtendedSpec = spec(31, -127, 127);
static_assert(kSingleSpec.least_positive == 0x1p-127 && kSingleSpec.least_negative == 0x1.000002p-127 &&
              kShortSpec.fraction_scale == 0x1p12);

// The value as an extended register value with the format's fraction width
// (the low 31 - fraction_bits mantissa bits are zero).
struct Rounded {
  Extended value;
  bool inexact, overflow, underflow, nan;
};

Extended make(int exponent, bool negative, uint32_t fraction, int fraction_bits) {
  const uint32_t word = (negative ? 0x80000000u : 0u) | (fraction << (31 - fraction_bits));
  return Extended{static_cast<int8_t>(exponent), word};
}

Extended most_positive(const FormatSpec& f) {
  return make(f.max_exp, false, (1u << f.fraction_bits) - 1, f.fraction_bits);
}
Extended most_negative(const FormatSpec& f) { return make(f.max_exp, true, 0, f.fraction_bits); }

Rounded round_to(double v, const FormatSpec& f) {
  if (std::isnan(v)) return {kZero, false, false, false, true};
  if (v == 0.0) return {kZero, false, false, false, false};
  const bool negative = std::signbit(v);
  if (std::isinf(v)) return {negative ? most_negative(f) : most_positive(f), true, true, false, false};

  // Below the least magnitude of its sign (2^min_exp for a positive value;
  // (1 + 2^-nf) * 2^min_exp for a negative one, since -2^min_exp would need
  // exponent min_exp - 1) the nearest value is that least one or zero; a tie
  // goes away from zero, as everywhere.
  const auto one = static_cast<uint64_t>(1) << f.fraction_bits;
  const double least = negative ? f.least_negative : f.least_positive;
  if (std::fabs(v) < least) {
    if (std::fabs(v) < least / 2) return {kZero, true, false, true, false};
    return {negative ? make(f.min_exp, true, static_cast<uint32_t>(one - 1), f.fraction_bits)
                     : make(f.min_exp, false, 0, f.fraction_bits),
            true, false, false, false};
  }

  // |v| = m * 2^e with m in [1, 2); q = m * 2^fraction_bits rounded half-up.
  int e2 = 0;
  const double fr = std::frexp(std::fabs(v), &e2);  // fr in [0.5, 1)
  int e = e2 - 1;
  const double scaled = fr * f.fraction_scale;  // exact: a power-of-two scaling
  double q = std::floor(scaled);
  const bool inexact = q != scaled;
  if (scaled - q >= 0.5) q += 1.0;
  auto mag = static_cast<uint64_t>(q);
  if (mag == 2 * one) {  // rounding carried into the next binade
    mag = one;
    ++e;
  }
  uint32_t fraction = 0;
  if (!negative) {
    fraction = static_cast<uint32_t>(mag - one);
  } else if (mag == one) {
    // -(1.0 * 2^e) is written -2.0 * 2^(e-1).
    --e;
  } else {
    fraction = static_cast<uint32_t>(2 * one - mag);  // -m = -2 + fraction / 2^nf
  }
  if (e > f.max_exp) return {negative ? most_negative(f) : most_positive(f), true, true, false, false};
  if (e < f.min_exp) return {kZero, true, false, true, false};
  return {make(e, negative, fraction, f.fraction_bits), inexact, false, false, false};
}

Encoded to_encoded(const Rounded& r, uint32_t word) {
  Encoded out;
  out.value = r.value;
  out.word = word;
  out.inexact = r.inexact;
  out.overflow = r.overflow;
  out.underflow = r.underflow;
  out.nan = r.nan;
  return out;
}

}  // namespace

Encoded encode_short(double v) {
  const Rounded r = round_to(v, kShortSpec);
  uint32_t word = 0x8000;
  if (!is_zero(r.value)) {
    const auto exp4 = static_cast<uint32_t>(r.value.exponent) & 0xFu;
    word = (exp4 << 12) | (r.value.mantissa >> 20);
  }
  return to_encoded(r, word);
}

Encoded encode_single(double v) {
  const Rounded r = round_to(v, kSingleSpec);
  return to_encoded(r, to_single(r.value));
}

Encoded encode_extended(double v) {
  const Rounded r = round_to(v, kExtendedSpec);
  return to_encoded(r, r.value.mantissa);
}

}  // namespace c30
