// An independent reference model ("oracle") of the TMS320C30 arithmetic, for
// property tests of emu/arith. It is written from the definitions, not from the
// library's code:
//
//   * every C30 value is taken as the exact dyadic rational it denotes
//     (significand x 2^exponent, TI-UG 5-5);
//   * the operation is done exactly on those rationals, with the operands taken
//     as the spec says (MPYF: significands floored to 23 fraction bits; ADDF /
//     SUBF: the smaller-exponent operand floored to the other's grid);
//   * the exact result is mapped back to the format by its definition (find the
//     exponent that puts the significand in [1, 2) or [-2, -1), floor to the
//     fraction bits available, apply the range rules), and the flags are derived
//     from the exact result.
//
// Rules cited as "UG p-q" are pages of TI's TMS320C3x User's Guide (SPRU031);
// rows like "A4" are rows of docs/fidelity.md, which wins where it overrides a
// MAME behaviour listed in the reference digest.
//
// Every function takes the input ST by value and returns the result together
// with the complete new ST: the flags the instruction affects are set or
// cleared, V latches into LV and UF into LUF, every other bit is left alone.
#pragma once

#include <cstdint>

#include "arith/formats.hpp"  // c30::Extended, the register-value type under test

namespace c30::oracle {

// ST bit positions (UG 13-29, Figure 13-6); written out here on purpose rather
// than taken from the library's status.hpp.
namespace flag {
inline constexpr uint32_t kC = 1u << 0;
inline constexpr uint32_t kV = 1u << 1;
inline constexpr uint32_t kZ = 1u << 2;
inline constexpr uint32_t kN = 1u << 3;
inline constexpr uint32_t kUF = 1u << 4;
inline constexpr uint32_t kLV = 1u << 5;
inline constexpr uint32_t kLUF = 1u << 6;
inline constexpr uint32_t kOVM = 1u << 7;
}  // namespace flag

struct FloatResult {
  Extended value;
  uint32_t st = 0;
};

struct IntResult {
  uint32_t value = 0;
  uint32_t st = 0;
};

// --- Values ---

// The exact value of an extended register (UG 5-5; F1: exponent -128 is 0).
double to_double(Extended x);
// A single-precision word as an extended register value (UG 5-13: the 24
// sign+fraction bits move to the top of the mantissa word, 8 zero LSBs).
Extended from_single(uint32_t word);

// --- Floating point (UG 5-27..5-40, chapter 13; docs/fidelity.md A*, M*, N*, R*, Z*, X*, L*) ---

FloatResult addf(Extended dst, Extended src, uint32_t st);   // dst + src
FloatResult subf(Extended dst, Extended src, uint32_t st);   // dst - src
FloatResult subrf(Extended dst, Extended src, uint32_t st);  // src - dst
FloatResult mpyf(Extended dst, Extended src, uint32_t st);   // dst * src
FloatResult negf(Extended src, uint32_t st);
FloatResult absf(Extended src, uint32_t st);
uint32_t cmpf(Extended dst, Extended src, uint32_t st);      // the new ST only
FloatResult float_(uint32_t src, uint32_t st);
IntResult fix(Extended src, uint32_t st);
FloatResult norm(Extended src, uint32_t st);
FloatResult rnd(Extended src, uint32_t st);
FloatResult ldf(Extended src, uint32_t st);

// --- Integer, logical, shifts (UG 13-28/29, chapter 13; docs/fidelity.md I*) ---

IntResult addi(uint32_t dst, uint32_t src, uint32_t st);
IntResult addc(uint32_t dst, uint32_t src, uint32_t st);
IntResult subi(uint32_t dst, uint32_t src, uint32_t st);
IntResult subb(uint32_t dst, uint32_t src, uint32_t st);
IntResult subri(uint32_t dst, uint32_t src, uint32_t st);
IntResult subrb(uint32_t dst, uint32_t src, uint32_t st);
IntResult negi(uint32_t src, uint32_t st);
IntResult negb(uint32_t src, uint32_t st);
IntResult absi(uint32_t src, uint32_t st);
uint32_t cmpi(uint32_t dst, uint32_t src, uint32_t st);  // the new ST only
IntResult mpyi(uint32_t dst, uint32_t src, uint32_t st);

IntResult and_(uint32_t dst, uint32_t src, uint32_t st);
IntResult andn(uint32_t dst, uint32_t src, uint32_t st);
IntResult or_(uint32_t dst, uint32_t src, uint32_t st);
IntResult xor_(uint32_t dst, uint32_t src, uint32_t st);
IntResult not_(uint32_t src, uint32_t st);
uint32_t tstb(uint32_t dst, uint32_t src, uint32_t st);  // the new ST only

IntResult ash(uint32_t dst, uint32_t count, uint32_t st);
IntResult lsh(uint32_t dst, uint32_t count, uint32_t st);
IntResult rol(uint32_t dst, uint32_t st);
IntResult rolc(uint32_t dst, uint32_t st);
IntResult ror(uint32_t dst, uint32_t st);
IntResult rorc(uint32_t dst, uint32_t st);
uint32_t subc(uint32_t dst, uint32_t src);  // no flags

}  // namespace c30::oracle
