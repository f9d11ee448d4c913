// What every on-chip peripheral shares: catch-up synchronisation and an
// interrupt sink (docs/peripherals.md, "Synchronisation").
//
// Time is the CPU cycle count. A peripheral keeps its own time and runs its
// state machine forward only when asked: advance_to(c) performs every event
// scheduled at a cycle <= c, so a register access at cycle c sees the state
// after the peripheral's own cycle-c update. next_event_cycle() is the
// earliest cycle at which something observable may happen (an interrupt, a
// DMA bus access, a serial word arriving); it is never late and may be early
// (the caller then simply asks again). kNever when nothing is scheduled.
#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include "core/bus.hpp"

namespace c30::periph {

inline constexpr uint64_t kNever = UINT64_MAX;

// Receives an interrupt event: `bit` is the IF bit (core::InterruptBit),
// `cycle` the CPU cycle at which the peripheral raised it. The lead wires this
// to Cpu::raise_interrupt (and Peripherals also forwards it to the DMA).
using InterruptSink = std::function<void(unsigned bit, uint64_t cycle)>;

// Called by a register access before it touches state. Default: advance this
// peripheral only. Peripherals installs a hook that advances all of them in
// time order, so that cross-peripheral effects (a DMA read of a timer, a
// timer interrupt synchronising the DMA) happen in cycle order.
using SyncHook = std::function<void(uint64_t cycle)>;

class Peripheral : public core::Device {
 public:
  virtual void reset() = 0;
  virtual void advance_to(uint64_t cycle) = 0;
  virtual uint64_t next_event_cycle() const = 0;

  void set_interrupt_sink(InterruptSink sink) { sink_ = std::move(sink); }
  void set_sync_hook(SyncHook hook) { sync_hook_ = std::move(hook); }

 protected:
  void sync(uint64_t cycle) {
    if (sync_hook_) {
      sync_hook_(cycle);
    } else {
      advance_to(cycle);
    }
  }
  void raise(unsigned bit, uint64_t cycle) {
    if (sink_) sink_(bit, cycle);
  }

 private:
  InterruptSink sink_;
  SyncHook sync_hook_;
};

}  // namespace c30::periph
