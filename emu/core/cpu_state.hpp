// The TMS320C30 register file (c30-facts.md §1; TI-UG 13-28/29).
#pragma once

#include <array>
#include <cstdint>

#include "arith/formats.hpp"
#include "isa/registers.hpp"

namespace c30::core {

struct CpuState {
  std::array<Extended, 8> r{};      // R0-R7: exponent byte + 32-bit mantissa/integer word
  std::array<uint32_t, 8> ar{};     // AR0-AR7
  uint32_t dp = 0, ir0 = 0, ir1 = 0, bk = 0, sp = 0;
  uint32_t st = 0, ie = 0, if_ = 0, iof = 0;
  uint32_t rs = 0, re = 0, rc = 0;
  uint32_t pc = 0;

  // The 32-bit view every integer instruction uses (bits 31-0 of R0-R7).
  uint32_t get(unsigned reg) const;
  // Integer write: R0-R7 keep their exponent byte (TI-UG 5-2 note).
  // Special registers are written raw here; side effects are the CPU's job.
  void set(unsigned reg, uint32_t value);

  friend bool operator==(const CpuState&, const CpuState&) = default;
};

inline uint32_t CpuState::get(unsigned reg) const {
  using namespace isa::reg;
  if (reg < kAR0) return r[reg].mantissa;
  if (reg < kDP) return ar[reg - kAR0];
  switch (reg) {
    case kDP: return dp;
    case kIR0: return ir0;
    case kIR1: return ir1;
    case kBK: return bk;
    case kSP: return sp;
    case kST: return st;
    case kIE: return ie;
    case kIF: return if_;
    case kIOF: return iof;
    case kRS: return rs;
    case kRE: return re;
    case kRC: return rc;
    default: return 0;
  }
}

inline void CpuState::set(unsigned reg, uint32_t value) {
  using namespace isa::reg;
  if (reg < kAR0) {
    r[reg].mantissa = value;
    return;
  }
  if (reg < kDP) {
    ar[reg - kAR0] = value;
    return;
  }
  switch (reg) {
    case kDP: dp = value; break;
    case kIR0: ir0 = value; break;
    case kIR1: ir1 = value; break;
    case kBK: bk = value; break;
    case kSP: sp = value; break;
    case kST: st = value; break;
    case kIE: ie = value; break;
    case kIF: if_ = value; break;
    case kIOF: iof = value; break;
    case kRS: rs = value; break;
    case kRE: re = value; break;
    case kRC: rc = value; break;
    default: break;
  }
}

}  // namespace c30::core
