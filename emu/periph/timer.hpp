// Timers 0 and 1 (c30-facts.md §3.4; TI-UG 12-6 for C/P, CLKSRC, INV, TSTAT).
//
// Registers (base 0x808020 for timer 0, 0x808030 for timer 1):
//   base + 0  global control   FUNC(0) I/O(1) DATOUT(2) DATIN(3, RO) GO(6, reads 0)
//                              HLD(7) C/P(8) CLKSRC(9) INV(10) TSTAT(11, RO)
//   base + 4  counter (32 bits, read/write)
//   base + 8  period  (32 bits, read/write)
// The other addresses of the block are reserved and not attached (the bus
// reports them as faults). Reset: control 0 (held, TCLK a general-purpose
// input), counter 0, period 0.
//
// Counting rules: see timer_core.hpp. Assumptions this file adds (guesses,
// listed in docs/peripherals.md T5-T9):
//  * GO acts only when the same write has HLD = 1; it sets counter and TSTAT
//    to 0 and restarts the H1/2 prescaler (first tick 2 cycles later).
//  * HLD 0 -> 1 without GO resumes from the current counter, first tick 2
//    cycles later. Clearing HLD freezes counter and output.
//  * TSTAT is the uninverted output; the TCLK pin drives TSTAT xor INV when
//    FUNC = 1 and CLKSRC = 1.
//  * External clock (FUNC = 1, CLKSRC = 0, HLD = 1): each rising edge of
//    (TCLK xor INV), given through set_tclk(), is one tick, counted at the
//    cycle of the call (no synchroniser delay).
//  * DATIN always reads the level on the pin: the driven level when the pin is
//    an output, the host's input level otherwise.
//  * TINTx is raised at every event, whatever FUNC/INV are.
#pragma once

#include <cstdint>

#include "periph/peripheral.hpp"
#include "periph/timer_core.hpp"

namespace c30::periph {

class Timer final : public Peripheral {
 public:
  static constexpr uint32_t kBase0 = 0x808020;
  static constexpr uint32_t kBase1 = 0x808030;
  static constexpr uint32_t kControl = 0, kCounter = 4, kPeriod = 8;  // offsets

  static constexpr uint32_t kFunc = 1u << 0;
  static constexpr uint32_t kIo = 1u << 1;
  static constexpr uint32_t kDatout = 1u << 2;
  static constexpr uint32_t kDatin = 1u << 3;
  static constexpr uint32_t kGo = 1u << 6;
  static constexpr uint32_t kHld = 1u << 7;
  static constexpr uint32_t kClockMode = 1u << 8;  // C/P
  static constexpr uint32_t kClksrc = 1u << 9;     // 1 = internal
  static constexpr uint32_t kInv = 1u << 10;
  static constexpr uint32_t kTstat = 1u << 11;

  explicit Timer(unsigned index, TimerMatch match = TimerMatch::kResetOnNextIncrement);

  // Attaches the three registers to `bus`.
  void attach(core::Bus& bus);

  uint32_t read(uint32_t address, uint64_t cycle) override;
  void write(uint32_t address, uint32_t value, uint64_t cycle) override;

  void reset() override;
  void advance_to(uint64_t cycle) override;
  uint64_t next_event_cycle() const override { return core_.next_event_cycle(); }

  // Host side of the TCLK pin: the level an external circuit drives on it
  // from `cycle` on (ignored by the timer when the chip drives the pin).
  void set_tclk(bool level, uint64_t cycle);
  // The level on TCLK at `cycle` (after advancing): driven or input.
  bool tclk_pin(uint64_t cycle);
  bool tclk_is_output() const;

  unsigned index() const { return index_; }
  uint32_t base() const { return index_ == 0 ? kBase0 : kBase1; }
  unsigned interrupt_bit() const;  // core::kTint0 / kTint1
  uint64_t time() const { return time_; }

 private:
  bool pin_level(uint64_t cycle) const;
  void on_event(uint64_t cycle);

  unsigned index_;
  TimerCore core_;
  uint32_t control_ = 0;  // writable bits only
  bool tclk_in_ = false;
  uint64_t time_ = 0;
};

}  // namespace c30::periph
