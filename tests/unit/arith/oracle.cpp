// Reference model of the C30 arithmetic: exact rationals in, definitions out.
// See oracle.hpp for the method. Nothing here is taken from emu/arith/*.cpp.
#include "oracle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace c30::oracle {
namespace {

// A 128-bit signed integer: wide enough for every exact intermediate value
// below (the largest is a 63-bit left shift of a 32-bit word).
__extension__ typedef __int128 Wide;

constexpr Wide pow2(int n) { return Wide{1} << n; }  // 0 <= n <= 125

constexpr uint32_t kNZVUF = flag::kN | flag::kZ | flag::kV | flag::kUF;
constexpr uint32_t kNZVUFC = kNZVUF | flag::kC;

// floor(n / 2^s) for s >= 0, by the definition of floor (quotient rounded
// toward -infinity), not by a shift. Every |n| used here is far below 2^120.
Wide floor_div_pow2(Wide n, int s) {
  if (s == 0) return n;
  if (s > 120) return n < 0 ? -1 : 0;
  const Wide d = pow2(s);
  Wide q = n / d;  // C++ division truncates toward zero
  if (q * d != n && n < 0) q -= 1;
  return q;
}

// n mod 2 in {0, 1}, also for negative n.
bool odd(Wide n) { return n % 2 != 0; }

// Number of binary digits of m >= 0 (0 for 0).
int bit_length(Wide m) {
  int n = 0;
  while (m > 0) {
    m /= 2;
    ++n;
  }
  return n;
}

// The smallest c with 2^c >= m, for m >= 1.
int ceil_log2(Wide m) { return bit_length(m - 1); }

// An exact dyadic rational: num * 2^scale.
struct Dyadic {
  Wide num = 0;
  int scale = 0;
};

bool is_zero_operand(Extended x) { return x.exponent == -128; }  // UG 5-5, F1

// UG 5-5: the significand of a non-zero extended value, in units of 2^-31.
//   s = 0: 1 + f/2^31  ->  2^31 + f        s = 1: -2 + f/2^31  ->  -2^32 + f
Wide significand31(Extended x) {
  const bool s = (x.mantissa >> 31) != 0;
  const Wide f = x.mantissa & 0x7FFFFFFFu;
  return s ? f - pow2(32) : pow2(31) + f;
}

// UG 5-5 / F1: the exact value of an extended operand (exponent -128 is 0,
// whatever the mantissa bits).
Dyadic value_of(Extended x) {
  if (is_zero_operand(x)) return {0, 0};
  return {significand31(x), x.exponent - 31};
}

// M1 (UG 5-27..5-31): MPYF takes 24-bit mantissas: the significand floored to
// 23 fraction bits (the 8 LSBs of the extended mantissa are ignored).
Dyadic value_of_24bit(Extended x) {
  if (is_zero_operand(x)) return {0, 0};
  return {floor_div_pow2(significand31(x), 8), x.exponent - 23};
}

// An exact value mapped back to the extended format.
struct Rounded {
  Extended value;
  bool zero = false;       // the exact value is 0
  bool negative = false;   // the exact value is < 0
  bool overflow = false;   // exponent > 127: saturated (A5, UG 5-33)
  bool underflow = false;  // exponent <= -128: flushed to 0 (A4, UG 13-29)
};

// The extended-format definition applied to an exact value v (UG 5-5):
// exponent e such that v / 2^e is in [1, 2) or [-2, -1); the significand
// floored to 31 fraction bits (every flowchart of UG 5-27..5-40 discards the
// surplus low bits); zero -> 80:00000000 (A3, UG 5-32 step 8); e > 127 ->
// 7F:7FFFFFFF / 7F:80000000 (A5); e <= -128 -> 80:00000000 (A4).
Rounded to_extended(Dyadic v) {
  Rounded r;
  if (v.num == 0) {
    r.zero = true;
    r.value = {-128, 0};
    return r;
  }
  r.negative = v.num < 0;
  // v > 0: 2^e <= v < 2^(e+1).   v < 0: -2^(e+1) <= v < -2^e.
  const int e = r.negative ? v.scale + ceil_log2(-v.num) - 1 : v.scale + bit_length(v.num) - 1;
  if (e > 127) {
    r.overflow = true;
    r.value = r.negative ? Extended{127, 0x80000000u} : Extended{127, 0x7FFFFFFFu};
    return r;
  }
  if (e < -127) {
    r.underflow = true;
    r.value = {-128, 0};
    return r;
  }
  // The significand in units of 2^(e - 31), floored.
  const int shift = v.scale - (e - 31);
  const Wide sig = shift >= 0 ? v.num * pow2(shift) : floor_div_pow2(v.num, -shift);
  const bool s = sig < 0;
  const Wide f = s ? sig + pow2(32) : sig - pow2(31);
  if (f < 0 || f >= pow2(31)) throw std::logic_error("oracle: significand out of range");
  r.value = {static_cast<int8_t>(e), (s ? 0x80000000u : 0u) | static_cast<uint32_t>(f)};
  return r;
}

// UG 13-29: replace the flags in `mask` by `flags`; V latches into LV and UF
// into LUF (sticky: never cleared by an instruction); other bits untouched.
uint32_t update(uint32_t st, uint32_t mask, uint32_t flags) {
  flags &= mask;
  st = (st & ~mask) | flags;
  if (flags & flag::kV) st |= flag::kLV;
  if (flags & flag::kUF) st |= flag::kLUF;
  return st;
}

// UG 13-28 with A3/A4/A5: N and Z describe the exact result (so an
// underflowed or saturated result has Z = 0 and N = the exact sign);
// V on overflow, UF on underflow; an exact zero is not an underflow.
uint32_t float_flags(const Rounded& r) {
  uint32_t f = 0;
  if (r.negative) f |= flag::kN;
  if (r.zero) f |= flag::kZ;
  if (r.overflow) f |= flag::kV;
  if (r.underflow) f |= flag::kUF;
  return f;
}

FloatResult finish(const Rounded& r, uint32_t st) {
  return {r.value, update(st, kNZVUF, float_flags(r))};
}

// A1, A6 (UG 5-32, Fig. 5-17 step 3): the two operands of an addition or
// subtraction as the ALU takes them: both on the grid 2^(emax - 31) of the
// larger exponent, the smaller-exponent operand floored onto that grid (its
// surplus LSBs discarded from the two's-complement value, i.e. toward -inf),
// each operand as it is (a subtrahend is aligned before it is negated).
// A zero operand (F1) is an exact 0 and takes no part in the alignment.
struct Aligned {
  Wide a = 0;  // first operand, in units of 2^scale
  Wide b = 0;  // second operand, in units of 2^scale
  int scale = 0;
};

Aligned align(Extended x, Extended y) {
  if (is_zero_operand(x) && is_zero_operand(y)) return {};
  if (is_zero_operand(x)) return {0, significand31(y), y.exponent - 31};
  if (is_zero_operand(y)) return {significand31(x), 0, x.exponent - 31};
  const int emax = std::max<int>(x.exponent, y.exponent);
  return {floor_div_pow2(significand31(x), emax - x.exponent),
          floor_div_pow2(significand31(y), emax - y.exponent), emax - 31};
}

// Exact sum / difference of the aligned operands, mapped back (A2: an overflow
// of the sum shifts right by 1 discarding the LSB = floor; a cancellation
// shifts left exactly).
Rounded add_aligned(Extended x, Extended y) {
  const Aligned al = align(x, y);
  return to_extended({al.a + al.b, al.scale});
}
Rounded sub_aligned(Extended minuend, Extended subtrahend) {
  const Aligned al = align(minuend, subtrahend);
  return to_extended({al.a - al.b, al.scale});
}

// --- integers ---

int64_t signed_word(uint32_t w) { return static_cast<int32_t>(w); }  // two's complement
uint64_t unsigned_word(uint32_t w) { return w; }
bool fits_int32(int64_t v) { return v >= INT32_MIN && v <= INT32_MAX; }
uint32_t low32(Wide v) { return static_cast<uint32_t>(static_cast<uint64_t>(v)); }  // v mod 2^32

// The low 24 bits of a word as a signed number (UG MPYI: sext24).
int64_t signed_24(uint32_t w) {
  const int64_t v = w & 0xFFFFFFu;
  return v >= (int64_t{1} << 23) ? v - (int64_t{1} << 24) : v;
}

bool carry_in(uint32_t st) { return (st & flag::kC) != 0; }

// UG 13-28/29, I1, I2: an integer arithmetic result from its exact value:
// V = the exact value does not fit in 32 bits; N, Z from the exact value;
// the stored word wraps, or with OVM = 1 an overflow saturates to
// 0x7FFFFFFF / 0x80000000 by the exact sign. UF = 0. C (when in `mask`) is
// the carry/borrow given by the caller.
IntResult integer_result(int64_t exact, bool carry, uint32_t st, uint32_t mask) {
  const bool v = !fits_int32(exact);
  uint32_t value = low32(exact);
  if (v && (st & flag::kOVM)) value = exact > 0 ? 0x7FFFFFFFu : 0x80000000u;
  uint32_t f = 0;
  if (exact < 0) f |= flag::kN;
  if (exact == 0) f |= flag::kZ;
  if (v) f |= flag::kV;
  if (carry) f |= flag::kC;
  return {value, update(st, mask, f)};
}

// UG 13-28: addition a + b + cin; C = carry out of bit 31 = the unsigned sum
// is >= 2^32.
IntResult add_op(uint32_t a, uint32_t b, bool cin, uint32_t st) {
  const int64_t exact = signed_word(a) + signed_word(b) + (cin ? 1 : 0);
  const bool carry = unsigned_word(a) + unsigned_word(b) + (cin ? 1u : 0u) >= (uint64_t{1} << 32);
  return integer_result(exact, carry, st, kNZVUFC);
}

// UG 13-28: subtraction a - b - bin; C = borrow = the unsigned difference is < 0.
IntResult sub_op(uint32_t a, uint32_t b, bool bin, uint32_t st) {
  const int64_t exact = signed_word(a) - signed_word(b) - (bin ? 1 : 0);
  const int64_t unsigned_diff = static_cast<int64_t>(unsigned_word(a)) -
                                static_cast<int64_t>(unsigned_word(b)) - (bin ? 1 : 0);
  return integer_result(exact, unsigned_diff < 0, st, kNZVUFC);
}

// UG 13-29, I3: logical results: N, Z from the 32-bit word, V = 0, UF = 0,
// C unchanged.
IntResult logical_result(uint32_t value, uint32_t st) {
  uint32_t f = 0;
  if (signed_word(value) < 0) f |= flag::kN;
  if (value == 0) f |= flag::kZ;
  return {value, update(st, kNZVUF, f)};
}

// Shift/rotate results: N, Z from the 32-bit word, C given, V = 0, UF = 0.
IntResult shift_result(uint32_t value, bool carry, uint32_t st) {
  uint32_t f = 0;
  if (signed_word(value) < 0) f |= flag::kN;
  if (value == 0) f |= flag::kZ;
  if (carry) f |= flag::kC;
  return {value, update(st, kNZVUFC, f)};
}

// I5: the shift count is the low 7 bits of the count operand as a two's-
// complement number, -64..+63.
int shift_count(uint32_t count) {
  const int c = static_cast<int>(count % 128);
  return c >= 64 ? c - 128 : c;
}

// A left shift by n >= 1 of a 32-bit word x (as an unsigned number): the word
// is (x * 2^n) mod 2^32; the last bit shifted out is bit 32 of x * 2^n.
IntResult shift_left(uint32_t x, int n, uint32_t st) {
  const Wide shifted = static_cast<Wide>(unsigned_word(x)) * pow2(n);
  return shift_result(low32(shifted), odd(floor_div_pow2(shifted, 32)), st);
}

}  // namespace

// UG 5-5 / F1: value = significand x 2^(e-31); exponent -128 is 0. A 33-bit
// significand is exact in a double.
double to_double(Extended x) {
  const Dyadic v = value_of(x);
  return std::ldexp(static_cast<double>(v.num), v.scale);
}

// UG 5-13: single -> extended: exponent byte kept, sign bit 23 -> bit 31,
// fraction bits 22-0 -> bits 30-8, 8 zero LSBs.
Extended from_single(uint32_t word) {
  const auto exponent = static_cast<int8_t>(static_cast<uint8_t>(word >> 24));
  const uint32_t sign = (word >> 23) & 1u;
  const uint32_t fraction = word & 0x7FFFFFu;
  return {exponent, (sign << 31) | (fraction << 8)};
}

// --- Floating point ---

// ADDF (UG ADDF page in chapter 13, 5-32 Fig. 5-17; A1, A2, A3, A4, A5): the exact sum
// of the aligned operands, normalised, LSBs beyond 31 fraction bits floored.
// Flags N Z V UF; C unchanged.
FloatResult addf(Extended dst, Extended src, uint32_t st) { return finish(add_aligned(dst, src), st); }

// SUBF (UG 5-32; A6): dst - src, the smaller-exponent operand aligned as it is.
FloatResult subf(Extended dst, Extended src, uint32_t st) { return finish(sub_aligned(dst, src), st); }

// SUBRF (UG 5-32; A6): src - dst.
FloatResult subrf(Extended dst, Extended src, uint32_t st) { return finish(sub_aligned(src, dst), st); }

// MPYF (UG 5-27..5-31; M1, M2, A4, A5): the exact product of the two
// significands floored to 23 fraction bits, normalised (a right shift of 1, or
// 2 for (-2) x (-2)), floored to 31 fraction bits. A zero operand gives an
// exact 0: Z = 1, UF = 0.
FloatResult mpyf(Extended dst, Extended src, uint32_t st) {
  const Dyadic a = value_of_24bit(dst);
  const Dyadic b = value_of_24bit(src);
  return finish(to_extended({a.num * b.num, a.scale + b.scale}), st);
}

// NEGF (UG NEGF page; N1, N2): the exact -src. -(1 x 2^-127) underflows
// (UF = 1, N = 1); -(-2 x 2^127) saturates to 7F:7FFFFFFF with V = 1.
FloatResult negf(Extended src, uint32_t st) {
  const Dyadic v = value_of(src);
  return finish(to_extended({-v.num, v.scale}), st);
}

// ABSF (UG ABSF page; N2, N3): the exact |src|; N = 0, UF = 0 follow from the
// exact value (|src| >= 2^-127 never underflows); |-2 x 2^127| saturates, V = 1.
FloatResult absf(Extended src, uint32_t st) {
  const Dyadic v = value_of(src);
  return finish(to_extended({v.num < 0 ? -v.num : v.num, v.scale}), st);
}

// CMPF (UG CMPF page, 2.4 of the digest): the flags SUBF dst - src would set
// (N Z V UF, LV/LUF latched); nothing stored.
uint32_t cmpf(Extended dst, Extended src, uint32_t st) { return finish(sub_aligned(dst, src), st).st; }

// FLOAT (UG FLOAT page; X2): the exact value of the signed 32-bit integer
// (always representable); N, Z; V = UF = 0.
FloatResult float_(uint32_t src, uint32_t st) { return finish(to_extended({signed_word(src), 0}), st); }

// FIX (UG FIX page; X1): floor of the exact value; outside [-2^31, 2^31 - 1]
// saturate to 0x7FFFFFFF / 0x80000000 with V = 1. N, Z from the result (the
// saturated word has the exact sign, never 0); UF = 0.
IntResult fix(Extended src, uint32_t st) {
  const Dyadic v = value_of(src);
  Wide q = 0;  // floor(v)
  if (v.scale < 0) {
    q = floor_div_pow2(v.num, -v.scale);
  } else if (v.scale <= 64) {
    q = v.num * pow2(v.scale);
  } else {
    q = v.num < 0 ? -pow2(100) : pow2(100);  // |v| > 2^95: only the sign matters
  }
  uint32_t value = low32(q);
  uint32_t f = 0;
  if (q > INT32_MAX) {
    value = 0x7FFFFFFFu;
    f |= flag::kV;
  } else if (q < INT32_MIN) {
    value = 0x80000000u;
    f |= flag::kV;
  }
  if (q < 0) f |= flag::kN;
  if (q == 0) f |= flag::kZ;
  return {value, update(st, kNZVUF, f)};
}

// NORM (UG 5-38, 13-182; Z1): the mantissa word is a plain two's-complement
// fraction s.fff (binary point after bit 31), so the operand's value is
// int32(mantissa) x 2^(e - 31); the result is that exact value in normalised
// form (TI example 00:00001001 -> ED:00080000). A zero mantissa gives
// 80:00000000 with Z = 1; a result exponent <= -128 gives 0 with UF = 1 (N, Z
// as A4). V = 0.
// Reading of Z1 over F1: NORM's operand is a raw fraction, not a value in the
// float format, so an exponent of -128 is not taken as "zero": a non-zero
// mantissa there underflows by Z1's rule (e - k <= -129). fidelity.md does not
// state this case explicitly.
FloatResult norm(Extended src, uint32_t st) {
  return finish(to_extended({signed_word(src.mantissa), src.exponent - 31}), st);
}

// RND (UG 5-39, 13-202; R1, R2): the significand (units 2^-31) plus 0x80,
// floored to a multiple of 0x100 (ties toward +inf), then normalised exactly
// (so -1 x 2^e becomes -2 x 2^(e-1), which underflows for e = -127).
// Exponent overflow saturates to the most positive / negative *single* value
// 7F:7FFFFF00 / 7F:80000000 with V. Flags N, V, UF; Z is not affected; a zero
// operand gives 80:00000000 with UF = 1.
FloatResult rnd(Extended src, uint32_t st) {
  constexpr uint32_t kMask = flag::kN | flag::kV | flag::kUF;
  if (is_zero_operand(src)) return {{-128, 0}, update(st, kMask, flag::kUF)};
  const Wide rounded = floor_div_pow2(significand31(src) + 0x80, 8);  // units of 2^-23
  Rounded r = to_extended({rounded, src.exponent - 23});
  if (r.overflow) r.value = r.negative ? Extended{127, 0x80000000u} : Extended{127, 0x7FFFFF00u};
  return {r.value, update(st, kMask, float_flags(r))};
}

// LDF (UG LDF page, 5-13; L2): dst = src, a transfer: the 40 bits are copied
// (nothing in TI's text or fidelity.md canonicalises a load; UG 5-13's
// single -> extended conversion only appends zero LSBs). Flags N, Z from the
// value: an exponent -128 operand is zero (F1), so Z = 1, N = 0. V = UF = 0.
FloatResult ldf(Extended src, uint32_t st) {
  const Rounded r = to_extended(value_of(src));
  if (r.value != src && !is_zero_operand(src)) throw std::logic_error("oracle: LDF operand not normalised");
  return {src, update(st, kNZVUF, float_flags(r))};
}

// --- Integer arithmetic (UG 13-28/29; I1, I2) ---

// ADDI: dst + src; N Z V C, UF = 0.
IntResult addi(uint32_t dst, uint32_t src, uint32_t st) { return add_op(dst, src, false, st); }
// ADDC: dst + src + C.
IntResult addc(uint32_t dst, uint32_t src, uint32_t st) { return add_op(dst, src, carry_in(st), st); }
// SUBI: dst - src; C = borrow.
IntResult subi(uint32_t dst, uint32_t src, uint32_t st) { return sub_op(dst, src, false, st); }
// SUBB: dst - src - C.
IntResult subb(uint32_t dst, uint32_t src, uint32_t st) { return sub_op(dst, src, carry_in(st), st); }
// SUBRI: src - dst.
IntResult subri(uint32_t dst, uint32_t src, uint32_t st) { return sub_op(src, dst, false, st); }
// SUBRB: src - dst - C.
IntResult subrb(uint32_t dst, uint32_t src, uint32_t st) { return sub_op(src, dst, carry_in(st), st); }
// NEGI: 0 - src (a subtraction from 0: C = borrow = src != 0).
IntResult negi(uint32_t src, uint32_t st) { return sub_op(0, src, false, st); }
// NEGB: 0 - src - C.
IntResult negb(uint32_t src, uint32_t st) { return sub_op(0, src, carry_in(st), st); }

// ABSI (UG ABSI page; I7): the exact |src|; |-2^31| = 2^31 overflows: V = 1,
// N = 0, word 0x80000000 (0x7FFFFFFF with OVM). C unchanged.
IntResult absi(uint32_t src, uint32_t st) {
  const int64_t s = signed_word(src);
  return integer_result(s < 0 ? -s : s, false, st, kNZVUF);
}

// CMPI (UG 13-28; I1): the flags of dst - src (N, Z from the exact difference).
uint32_t cmpi(uint32_t dst, uint32_t src, uint32_t st) { return sub_op(dst, src, false, st).st; }

// MPYI (UG MPYI page; I4): sext24(dst) x sext24(src) exactly; V when it does
// not fit in 32 bits; stored: its low 32 bits, or with OVM the saturation by
// the product's sign; N, Z from the exact product (I1); C unchanged.
IntResult mpyi(uint32_t dst, uint32_t src, uint32_t st) {
  return integer_result(signed_24(dst) * signed_24(src), false, st, kNZVUF);
}

// --- Logical (UG 13-29; I3: V = 0) ---

IntResult and_(uint32_t dst, uint32_t src, uint32_t st) { return logical_result(dst & src, st); }
IntResult andn(uint32_t dst, uint32_t src, uint32_t st) { return logical_result(dst & ~src, st); }
IntResult or_(uint32_t dst, uint32_t src, uint32_t st) { return logical_result(dst | src, st); }
IntResult xor_(uint32_t dst, uint32_t src, uint32_t st) { return logical_result(dst ^ src, st); }
IntResult not_(uint32_t src, uint32_t st) { return logical_result(~src, st); }
// TSTB: the flags of dst AND src.
uint32_t tstb(uint32_t dst, uint32_t src, uint32_t st) { return logical_result(dst & src, st).st; }

// --- Shifts and rotates (UG ASH/LSH/ROL/ROLC/ROR/RORC pages; I5) ---

// ASH: count n = sext(low 7 bits). n > 0: dst x 2^n mod 2^32, C = bit 32 of
// the exact product (left by 32: C = old bit 0; beyond: 0); V = 1 and LV = 1
// if int32(dst) x 2^n is not a 32-bit signed integer (UG 13-72, 13-74: "an
// integer overflow"; OVM has no effect). n < 0, m = -n: floor(int32(dst) /
// 2^m), C = bit m-1 of the sign-extended dst (m >= 32: all sign bits, C =
// sign). n = 0: dst, C = 0. N, Z from the word; UF = 0; V = 0 but on overflow.
IntResult ash(uint32_t dst, uint32_t count, uint32_t st) {
  const int n = shift_count(count);
  if (n == 0) return shift_result(dst, false, st);
  if (n > 0) {
    IntResult r = shift_left(dst, n, st);
    const Wide exact = signed_word(dst) * pow2(n);
    if (exact < -pow2(31) || exact >= pow2(31)) r.st |= flag::kV | flag::kLV;
    return r;
  }
  const Wide x = signed_word(dst);
  const int m = -n;
  return shift_result(low32(floor_div_pow2(x, m)), odd(floor_div_pow2(x, m - 1)), st);
}

// LSH: as ASH but dst is unsigned for right shifts (zeros in): right by 32:
// 0, C = old bit 31; beyond: 0, C = 0.
IntResult lsh(uint32_t dst, uint32_t count, uint32_t st) {
  const int n = shift_count(count);
  if (n == 0) return shift_result(dst, false, st);
  if (n > 0) return shift_left(dst, n, st);
  const Wide x = static_cast<Wide>(unsigned_word(dst));
  const int m = -n;
  return shift_result(low32(floor_div_pow2(x, m)), odd(floor_div_pow2(x, m - 1)), st);
}

// ROL: rotate left by 1; the bit rotated out of bit 31 enters bit 0 and C.
IntResult rol(uint32_t dst, uint32_t st) {
  const bool out = (dst >> 31) != 0;
  return shift_result(low32(Wide{dst} * 2) | (out ? 1u : 0u), out, st);
}
// ROLC: 33-bit rotate left through C: old C enters bit 0, bit 31 goes to C.
IntResult rolc(uint32_t dst, uint32_t st) {
  const bool out = (dst >> 31) != 0;
  return shift_result(low32(Wide{dst} * 2) | (carry_in(st) ? 1u : 0u), out, st);
}
// ROR: rotate right by 1; bit 0 enters bit 31 and C.
IntResult ror(uint32_t dst, uint32_t st) {
  const bool out = (dst & 1u) != 0;
  return shift_result((dst / 2) | (out ? 0x80000000u : 0u), out, st);
}
// RORC: 33-bit rotate right through C: old C enters bit 31, bit 0 goes to C.
IntResult rorc(uint32_t dst, uint32_t st) {
  const bool out = (dst & 1u) != 0;
  return shift_result((dst / 2) | (carry_in(st) ? 0x80000000u : 0u), out, st);
}

// SUBC (UG 13-226; I6): if dst - src >= 0 with both unsigned, the result is
// 2 (dst - src) + 1, else 2 dst (mod 2^32). No flags.
uint32_t subc(uint32_t dst, uint32_t src) {
  const int64_t diff = static_cast<int64_t>(unsigned_word(dst)) - static_cast<int64_t>(unsigned_word(src));
  if (diff >= 0) return low32(Wide{diff} * 2 + 1);
  return low32(Wide{dst} * 2);
}

}  // namespace c30::oracle
