// The C30 as c30cc sees it: type sizes, registers, calling convention. Data,
// not code (lcc/QBE style); docs/c-subset.md explains each choice.
#pragma once

#include <array>
#include <cstdint>

namespace c30::cc {

// Physical registers: R0-R7 = 0..7, AR0-AR7 = 8..15.
enum Reg : int { kR0 = 0, kR1, kR2, kR3, kR4, kR5, kR6, kR7, kAR0, kAR1, kAR2, kAR3, kAR4, kAR5, kAR6, kAR7, kNumRegs };

inline const char* reg_name(int r) {
  static const char* const kNames[] = {"R0", "R1", "R2", "R3", "R4", "R5", "R6", "R7",
                                       "AR0", "AR1", "AR2", "AR3", "AR4", "AR5", "AR6", "AR7"};
  return r >= 0 && r < kNumRegs ? kNames[r] : "?";
}
inline bool is_ext_reg(int r) { return r >= kR0 && r <= kR7; }  // may hold floats

struct Target {
  static constexpr int kWordBits = 32;           // every scalar type
  static constexpr int kAddressBits = 24;        // pointers are word addresses
  static constexpr int kFramePointer = kAR3;     // AR3 points at the saved AR3
  // Scratch registers the emitter uses inside one IR instruction; never allocated.
  // R0 also returns values; R0/R1 carry runtime-helper arguments.
  static constexpr std::array<int, 3> kScratch = {kR0, kR1, kAR0};
  // Allocation order. Caller-saved first (free across no call), then callee-saved.
  static constexpr std::array<int, 4> kCallerInt = {kR2, kR3, kAR1, kAR2};
  static constexpr std::array<int, 2> kCallerAr = {kAR1, kAR2};   // pointers: ARs first
  static constexpr std::array<int, 4> kCalleeAr = {kAR4, kAR5, kAR6, kAR7};
  static constexpr std::array<int, 2> kCallerExt = {kR2, kR3};
  static constexpr std::array<int, 4> kCalleeExt = {kR4, kR5, kR6, kR7};
  static constexpr std::array<int, 2> kCallerFloat = {kR2, kR3};
  static constexpr std::array<int, 8> kCalleeInt = {kR4, kR5, kR6, kR7, kAR4, kAR5, kAR6, kAR7};
  static constexpr std::array<int, 4> kCalleeFloat = {kR4, kR5, kR6, kR7};
  static constexpr bool is_callee_saved(int r) { return (r >= kR4 && r <= kR7) || (r >= kAR4 && r <= kAR7) || r == kAR3; }
  static constexpr int kMaxDisplacement = 255;   // *+ARn(d), G format
  static constexpr uint32_t kGieBit = 0x2000;    // ST bit 13 (TI-UG 3-6)
};

}  // namespace c30::cc
