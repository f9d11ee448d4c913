// Timing classes for the cycle model: the base cost of an instruction with no
// pipeline conflicts and zero-wait memory (c30-facts.md §5.3, TI instruction
// pages 13-79, 13-85, 13-95, 13-97, 13-243). Conflicts (§5.4) are the cycle
// model's business; these classes only say which rule family applies.
#pragma once

#include <cstdint>
#include <string_view>

namespace c30::isa {

enum class TimingClass : uint8_t {
  kSingleCycle,        // loads, stores, ALU, 3-operand, parallel, NOP, PUSH/POP, IACK, LOPOWER/MAXSPEED
  kStandardBranch,     // BR, Bcond, CALL, CALLcond, DBcond, RETIcond, RETScond: 4 (3 fetches flushed)
  kDelayedBranch,      // BRD, BcondD, DBcondD: 1; the next 3 instructions run first
  kTrap,               // TRAPcond: 5 (TI-UG 13-243)
  kRepeatSetup,        // RPTS, RPTB: 4 cycles of set-up (§4.8)
  kSoftwareInterruptEntry,  // SWI: 4 [MEM in c30-facts.md — not re-read from TI]
  kIdle,               // IDLE, IDLE2: 1, then the CPU waits for an interrupt
  kInterlockedLoad,    // LDFI, LDII: 1 + cycles spent waiting for XF1 low (§4.9)
  kInterlockedStore,   // STFI, STII: 1, then XF0 goes high (§4.9)
  kInterlockedSignal,  // SIGI: 1 + handshake wait (§4.9)
};

// Cycles with no conflict, no wait state and (for the interlocked/idle
// classes) no waiting: what TI's instruction pages list.
constexpr unsigned base_cycles(TimingClass timing) {
  switch (timing) {
    case TimingClass::kSingleCycle: return 1;
    case TimingClass::kStandardBranch: return 4;
    case TimingClass::kDelayedBranch: return 1;
    case TimingClass::kTrap: return 5;
    case TimingClass::kRepeatSetup: return 4;
    case TimingClass::kSoftwareInterruptEntry: return 4;
    case TimingClass::kIdle: return 1;
    case TimingClass::kInterlockedLoad: return 1;
    case TimingClass::kInterlockedStore: return 1;
    case TimingClass::kInterlockedSignal: return 1;
  }
  return 1;
}

std::string_view timing_class_name(TimingClass timing);

}  // namespace c30::isa
