// The counter/period engine shared by the two timers (c30-facts.md §3.4) and
// the serial-port transmit/receive timers (§3.5). Header-only.
//
// Rules (all [MEM] in the digest; see docs/peripherals.md T1-T5):
//  * With the internal clock, the counter advances once per timer tick, one
//    tick every 2 CPU cycles (H1/2). The first tick comes 2 cycles after the
//    timer starts (GO, or HLD 0 -> 1): the prescaler restarts then (guess).
//  * kResetOnNextIncrement (default, the digest's wording): the counter counts
//    0, 1, ..., period, and the tick after it equals the period sets it to 0
//    instead of incrementing; that tick is the "event" (TSTAT changes, TINT).
//    An event every period + 1 ticks = 2 * (period + 1) cycles.
//  * kResetOnMatch (the digest's frequency formula f(H1)/(2 * period)): the
//    tick that would make the counter equal the period sets it to 0 and is the
//    event; an event every `period` ticks.
//  * Period 0: an event on every tick in both rules.
//  * Clock mode: the output toggles at each event. Pulse mode: the output is 1
//    during the event cycle only (a one-H1-wide pulse).
#pragma once

#include <cstdint>

namespace c30::periph {

enum class TimerMatch : uint8_t { kResetOnNextIncrement, kResetOnMatch };

class TimerCore {
 public:
  static constexpr uint64_t kNoTick = UINT64_MAX;

  explicit TimerCore(uint32_t counter_mask = 0xFFFFFFFFu, TimerMatch match = TimerMatch::kResetOnNextIncrement)
      : mask_(counter_mask), match_(match) {}

  void reset() {
    counter_ = 0;
    period_ = 0;
    running_ = false;
    internal_ = false;
    pulse_ = true;
    level_ = false;
    last_pulse_ = kNoTick;
    next_tick_ = kNoTick;
  }

  // run = HLD, internal_clock = CLKSRC, pulse_mode = !C/P, applied at `cycle`
  // (the caller has advanced to `cycle` first).
  void configure(bool run, bool internal_clock, bool pulse_mode, uint64_t cycle) {
    const bool was_ticking = ticking();
    running_ = run;
    internal_ = internal_clock;
    pulse_ = pulse_mode;
    if (!ticking()) {
      next_tick_ = kNoTick;
    } else if (!was_ticking) {
      next_tick_ = cycle + 2;
    }
  }

  // GO: counter and output to 0, prescaler restarted.
  void go(uint64_t cycle) {
    counter_ = 0;
    level_ = false;
    last_pulse_ = kNoTick;
    if (ticking()) next_tick_ = cycle + 2;
  }

  uint32_t counter() const { return counter_; }
  uint32_t period() const { return period_; }
  void set_counter(uint32_t v) { counter_ = v & mask_; }
  void set_period(uint32_t v) { period_ = v & mask_; }
  bool running() const { return running_; }
  bool pulse_mode() const { return pulse_; }

  // TSTAT: the (uninverted) timer output at `cycle`.
  bool output(uint64_t cycle) const { return pulse_ ? last_pulse_ == cycle : level_; }

  uint64_t next_event_cycle() const {
    return ticking() ? next_tick_ + 2 * (ticks_to_event() - 1) : kNoTick;
  }

  // Runs the internal clock up to `cycle`; on_event(event_cycle, output_after)
  // is called for every event.
  template <class F>
  void advance_to(uint64_t cycle, F&& on_event) {
    if (!ticking()) return;
    while (next_tick_ <= cycle) {
      const uint64_t event = next_tick_ + 2 * (ticks_to_event() - 1);
      if (event <= cycle) {
        counter_ = 0;
        next_tick_ = event + 2;
        fire(event, on_event);
      } else {
        const uint64_t n = (cycle - next_tick_) / 2 + 1;
        counter_ = static_cast<uint32_t>((counter_ + n) & mask_);
        next_tick_ += 2 * n;
      }
    }
  }

  // One tick of an external clock (a counted TCLK edge) at `cycle`.
  template <class F>
  void external_tick(uint64_t cycle, F&& on_event) {
    if (!running_ || internal_) return;
    if (ticks_to_event() == 1) {
      counter_ = 0;
      fire(cycle, on_event);
    } else {
      counter_ = (counter_ + 1) & mask_;
    }
  }

 private:
  bool ticking() const { return running_ && internal_; }

  // Ticks from now until (and including) the next event tick; >= 1.
  uint64_t ticks_to_event() const {
    if (period_ == 0) return 1;
    if (match_ == TimerMatch::kResetOnNextIncrement) {
      return static_cast<uint64_t>((period_ - counter_) & mask_) + 1;
    }
    return static_cast<uint64_t>((period_ - counter_ - 1u) & mask_) + 1;
  }

  template <class F>
  void fire(uint64_t event, F&& on_event) {
    if (pulse_) {
      last_pulse_ = event;
    } else {
      level_ = !level_;
    }
    on_event(event, pulse_ ? true : level_);
  }

  uint32_t mask_;
  TimerMatch match_;
  uint32_t counter_ = 0;
  uint32_t period_ = 0;
  bool running_ = false;
  bool internal_ = false;
  bool pulse_ = true;
  bool level_ = false;
  uint64_t last_pulse_ = kNoTick;
  uint64_t next_tick_ = kNoTick;
};

}  // namespace c30::periph
