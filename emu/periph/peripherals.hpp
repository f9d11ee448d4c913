// All on-chip peripherals of the C30 together: timers 0/1, serial ports 0/1
// and the DMA, attached to one Bus, advanced in cycle order.
//
// Wiring (for sim::Machine):
//   periph::Peripherals p(bus);                      // attaches every register
//   p.set_interrupt_sink([&](unsigned bit, uint64_t) { cpu.raise_interrupt(bit); });
//   p.set_ie_source([&] { return cpu.state().ie; }); // DMA enables, IE bits 16-26
//   after each CPU step:  p.advance_to(cpu.cycle());  (cheap when nothing is due)
//   IDLE fast-forward:    jump the CPU to min(limit, p.next_event_cycle()), advance_to it
//   external INTn / IF writes that should synchronise the DMA: p.notify_interrupt(bit, cycle)
//   cycle model:          p.dma().take_accesses() lists the DMA's bus accesses
//
// Every register access (from the CPU or the DMA) first brings all the
// peripherals to the access cycle, in time order: events of different
// peripherals at cycles <= c are processed cycle by cycle, timers and serial
// ports before the DMA within a cycle. Interrupts raised by a peripheral go to
// the sink and to the DMA (for synchronisation).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "core/bus.hpp"
#include "periph/dma.hpp"
#include "periph/peripheral.hpp"
#include "periph/serial_port.hpp"
#include "periph/timer.hpp"

namespace c30::periph {

struct PeripheralsConfig {
  TimerMatch timer_match = TimerMatch::kResetOnNextIncrement;
};

class Peripherals {
 public:
  explicit Peripherals(core::Bus& bus, PeripheralsConfig config = {});
  Peripherals(const Peripherals&) = delete;
  Peripherals& operator=(const Peripherals&) = delete;

  void reset();  // all peripherals to their reset state, time 0
  void advance_to(uint64_t cycle);
  uint64_t next_event_cycle() const;

  void set_interrupt_sink(InterruptSink sink) { sink_ = std::move(sink); }
  void set_ie_source(std::function<uint32_t()> source) { dma_.set_ie_source(std::move(source)); }
  // An interrupt not raised by these peripherals (INT0-3, IF written by software).
  void notify_interrupt(unsigned bit, uint64_t cycle);
  void connect_loopback(unsigned port, bool on = true) { serial(port).set_loopback(on); }

  Timer& timer(unsigned n) { return n == 0 ? timer0_ : timer1_; }
  SerialPort& serial(unsigned n) { return n == 0 ? serial0_ : serial1_; }
  Dma& dma() { return dma_; }

 private:
  void on_interrupt(unsigned bit, uint64_t cycle);
  uint64_t next_ordered_event() const;
  void sync_from(Peripheral& p, uint64_t cycle);

  Timer timer0_;
  Timer timer1_;
  SerialPort serial0_;
  SerialPort serial1_;
  Dma dma_;
  std::array<Peripheral*, 5> all_;  // event sources first, the DMA last
  InterruptSink sink_;
  bool busy_ = false;
};

}  // namespace c30::periph
