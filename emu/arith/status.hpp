// Status-register (ST) bits of the TMS320C30 (TI-UG 13-29, Figure 13-6).
// The arithmetic library reads C and OVM from ST and writes the condition flags;
// the CPU core decides whether an instruction's flags reach the real ST (only
// for R0-R7 destinations and compares, TI-UG 13-28).
#pragma once

#include <cstdint>

namespace c30::st {

inline constexpr uint32_t kC = 1u << 0;    // carry / borrow
inline constexpr uint32_t kV = 1u << 1;    // overflow
inline constexpr uint32_t kZ = 1u << 2;    // zero
inline constexpr uint32_t kN = 1u << 3;    // negative
inline constexpr uint32_t kUF = 1u << 4;   // floating-point underflow
inline constexpr uint32_t kLV = 1u << 5;   // latched overflow (sticky)
inline constexpr uint32_t kLUF = 1u << 6;  // latched underflow (sticky)
inline constexpr uint32_t kOVM = 1u << 7;  // integer overflow mode: saturate
inline constexpr uint32_t kRM = 1u << 8;   // repeat mode
inline constexpr uint32_t kCF = 1u << 10;  // cache freeze
inline constexpr uint32_t kCE = 1u << 11;  // cache enable
inline constexpr uint32_t kCC = 1u << 12;  // cache clear (reads as 0)
inline constexpr uint32_t kGIE = 1u << 13; // global interrupt enable

// The four "current" condition flags every arithmetic instruction rewrites.
inline constexpr uint32_t kNZVUF = kN | kZ | kV | kUF;

// Replaces the flags in `mask` by `flags`, and latches V into LV and UF into LUF
// (LV/LUF are only ever set by an instruction, never cleared: TI-UG 13-29).
// The latches are the written V and UF bits moved up to LV and LUF (no branch).
static_assert(kLV == kV << 4 && kLUF == kUF << 2, "update() moves V to LV and UF to LUF by shifts");
constexpr uint32_t update(uint32_t st, uint32_t mask, uint32_t flags) {
  const uint32_t written = flags & mask;
  return (st & ~mask) | written | ((written & kV) << 4) | ((written & kUF) << 2);
}

}  // namespace c30::st
