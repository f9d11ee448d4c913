// The TMS320C30's three floating-point formats (TI-UG 5-5..5-13) and exact
// conversions between them and IEEE-754 double.
//
// Every format is "two's-complement exponent, sign bit, fraction with an implied
// bit that is the complement of the sign":
//   s = 0: value = (1 + f / 2^nf) * 2^e      s = 1: value = (-2 + f / 2^nf) * 2^e
// and any number whose exponent is the most negative one is zero.
//
//   short    (16 bit): e = bits 15-12, s = bit 11, f = bits 10-0   (immediates)
//   single   (32 bit): e = bits 31-24, s = bit 23, f = bits 22-0   (memory)
//   extended (40 bit): e = exponent byte, s = bit 31 of the mantissa word,
//                      f = bits 30-0 of the mantissa word          (R0-R7)
//
// Every C30 value (of any format) is exactly representable as a double, so
// to_double() is exact. The opposite direction rounds (see encode_*).
#pragma once

#include <cstdint>

namespace c30 {

// A 40-bit extended-precision register value: the exponent byte (bits 39-32)
// and the 32-bit mantissa word (bits 31-0) that integer instructions also use.
struct Extended {
  int8_t exponent = -128;
  uint32_t mantissa = 0;
  friend constexpr bool operator==(const Extended&, const Extended&) = default;
};

// The canonical zero 80:00000000 (TI-UG 5-5).
inline constexpr Extended kZero{-128, 0};
inline constexpr Extended kMostPositive{127, 0x7FFFFFFFu};  // (2 - 2^-31) * 2^127
inline constexpr Extended kMostNegative{127, 0x80000000u};  // -2 * 2^127

inline constexpr int8_t kZeroExponent = -128;

constexpr bool is_zero(Extended x) { return x.exponent == kZeroExponent; }

// --- Conversions between the chip's formats (what loads, stores and immediates do) ---

// Short immediate -> extended (TI-UG 5-12): the 4-bit exponent is sign-extended,
// sign and fraction move to the top of the mantissa word, 20 zero LSBs.
// Every short with exponent -8 is taken as zero (see docs/fidelity.md).
Extended from_short(uint16_t word);

// Single -> extended (LDF, memory operands, POPF): 8 zero LSBs appended.
Extended from_single(uint32_t word);

// Extended -> single (STF, PUSHF): the 8 mantissa LSBs are truncated, no rounding.
uint32_t to_single(Extended x);

// The exact value of a C30 number.
double to_double(Extended x);
double single_to_double(uint32_t word);
double short_to_double(uint16_t word);

// --- IEEE double -> C30 (what an assembler does for .float and float immediates) ---
//
// Rounding: to the nearest representable value; a tie goes away from zero (the
// magnitude is rounded half-up, as GNU's tic4x assembler does).
// Out of range: magnitudes above the most positive value saturate to the most
// positive / most negative value (overflow = true; +-inf too). Below the least
// magnitude of its sign (2^-127 for a positive single, (1 + 2^-23) * 2^-127 for
// a negative one; 2^-7 and (1 + 2^-11) * 2^-7 for a short) a value becomes that
// least value from half of it up, else zero (underflow = true).
// The C30 has no NaN: a NaN becomes zero with nan = true.
struct Encoded {
  Extended value;         // the result as an extended register value
  uint32_t word = 0;      // the same value in the requested format's bits
  bool inexact = false;   // the value was rounded
  bool overflow = false;  // saturated
  bool underflow = false; // flushed to zero
  bool nan = false;       // input was NaN
};

Encoded encode_short(double v);
Encoded encode_single(double v);
Encoded encode_extended(double v);

}  // namespace c30
