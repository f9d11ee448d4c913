#include "periph/timer.hpp"

#include "core/cpu.hpp"

namespace c30::periph {

namespace {
constexpr uint32_t kWritable =
    Timer::kFunc | Timer::kIo | Timer::kDatout | Timer::kHld | Timer::kClockMode | Timer::kClksrc | Timer::kInv;
}

Timer::Timer(unsigned index, TimerMatch match) : index_(index), core_(0xFFFFFFFFu, match) { reset(); }

unsigned Timer::interrupt_bit() const { return index_ == 0 ? core::kTint0 : core::kTint1; }

void Timer::attach(core::Bus& bus) {
  for (uint32_t off : {kControl, kCounter, kPeriod}) bus.attach({base() + off, base() + off}, this);
}

void Timer::reset() {
  core_.reset();
  control_ = 0;
  time_ = 0;  // the CPU's cycle count restarts at 0 on reset
}

void Timer::on_event(uint64_t cycle) { raise(interrupt_bit(), cycle); }

void Timer::advance_to(uint64_t cycle) {
  if (cycle <= time_) return;
  core_.advance_to(cycle, [this](uint64_t c, bool) { on_event(c); });
  time_ = cycle;
}

bool Timer::tclk_is_output() const {
  if (control_ & kFunc) return (control_ & kClksrc) != 0;
  return (control_ & kIo) != 0;
}

bool Timer::pin_level(uint64_t cycle) const {
  if (!tclk_is_output()) return tclk_in_;
  if (control_ & kFunc) return core_.output(cycle) != ((control_ & kInv) != 0);
  return (control_ & kDatout) != 0;
}

bool Timer::tclk_pin(uint64_t cycle) {
  sync(cycle);
  return pin_level(cycle);
}

uint32_t Timer::read(uint32_t address, uint64_t cycle) {
  sync(cycle);
  switch (address - base()) {
    case kControl:
      return control_ | (pin_level(cycle) ? kDatin : 0u) | (core_.output(cycle) ? kTstat : 0u);
    case kCounter: return core_.counter();
    case kPeriod: return core_.period();
    default: return 0;
  }
}

void Timer::write(uint32_t address, uint32_t value, uint64_t cycle) {
  sync(cycle);
  switch (address - base()) {
    case kControl: {
      control_ = value & kWritable;
      const bool run = (control_ & kHld) != 0;
      core_.configure(run, (control_ & kClksrc) != 0, (control_ & kClockMode) == 0, cycle);
      if ((value & kGo) && run) core_.go(cycle);
      break;
    }
    case kCounter: core_.set_counter(value); break;
    case kPeriod: core_.set_period(value); break;
    default: break;
  }
}

void Timer::set_tclk(bool level, uint64_t cycle) {
  sync(cycle);
  const bool inv = (control_ & kInv) != 0;
  const bool rising = !(tclk_in_ != inv) && (level != inv);
  tclk_in_ = level;
  if (rising && (control_ & kFunc) && !(control_ & kClksrc)) {
    core_.external_tick(cycle, [this](uint64_t c, bool) { on_event(c); });
  }
}

}  // namespace c30::periph
