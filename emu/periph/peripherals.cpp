#include "periph/peripherals.hpp"

#include <algorithm>

namespace c30::periph {

Peripherals::Peripherals(core::Bus& bus, PeripheralsConfig config)
    : timer0_(0, config.timer_match),
      timer1_(1, config.timer_match),
      serial0_(0, config.timer_match),
      serial1_(1, config.timer_match),
      dma_(bus),
      all_{&timer0_, &timer1_, &serial0_, &serial1_, &dma_} {
  timer0_.attach(bus);
  timer1_.attach(bus);
  serial0_.attach(bus);
  serial1_.attach(bus);
  dma_.attach();
  for (Peripheral* p : all_) {
    p->set_interrupt_sink([this](unsigned bit, uint64_t cycle) { on_interrupt(bit, cycle); });
    p->set_sync_hook([this, p](uint64_t cycle) { sync_from(*p, cycle); });
  }
}

void Peripherals::reset() {
  for (Peripheral* p : all_) p->reset();
}

void Peripherals::on_interrupt(unsigned bit, uint64_t cycle) {
  if (sink_) sink_(bit, cycle);
  dma_.notify_interrupt(bit, cycle);
}

void Peripherals::notify_interrupt(unsigned bit, uint64_t cycle) {
  advance_to(cycle);
  dma_.notify_interrupt(bit, cycle);
}

void Peripherals::sync_from(Peripheral& p, uint64_t cycle) {
  if (busy_) {
    p.advance_to(cycle);  // inside our own loop: everything else is already in order
  } else {
    advance_to(cycle);
  }
}

uint64_t Peripherals::next_event_cycle() const {
  uint64_t next = kNever;
  for (const Peripheral* p : all_) next = std::min(next, p->next_event_cycle());
  return next;
}

// The events to process in time order; a DMA access that waits until the
// CPU's timing of its cycle is known (docs/fidelity.md T8) cannot happen in
// this call and is left out (it stays in next_event_cycle(), so the caller
// comes back).
uint64_t Peripherals::next_ordered_event() const {
  uint64_t next = kNever;
  for (const Peripheral* p : all_) {
    if (p == &dma_ && dma_.waiting_for_cpu()) continue;
    next = std::min(next, p->next_event_cycle());
  }
  return next;
}

void Peripherals::advance_to(uint64_t cycle) {
  if (busy_) return;
  busy_ = true;
  for (uint64_t t = next_ordered_event(); t <= cycle; t = next_ordered_event()) {
    for (Peripheral* p : all_) p->advance_to(t);
  }
  for (Peripheral* p : all_) p->advance_to(cycle);
  busy_ = false;
}

}  // namespace c30::periph
