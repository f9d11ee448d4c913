#include "periph/serial_port.hpp"

#include <algorithm>

#include "core/cpu.hpp"

namespace c30::periph {

namespace {
constexpr uint32_t kGcrWritable = 0x0FFFFFE4u;      // all but RRDY, XRDY, XSREMPTY, RSRFULL and 31-28
constexpr uint32_t kTimerWritable = 0x0000038Eu;    // XHLD, XC/P, XCLKSRC and the receive copies
constexpr uint32_t kPortWritable = 0x00000777u;     // FUNC, I/O, DATOUT of CLK, D, FS (DATIN read-only)

unsigned length_bits(uint32_t code) { return 8u * ((code & 3u) + 1u); }
uint32_t length_mask(unsigned bits) { return bits >= 32 ? 0xFFFFFFFFu : (1u << bits) - 1u; }
}  // namespace

SerialPort::SerialPort(unsigned index, TimerMatch match)
    : index_(index), tx_timer_(0xFFFFu, match), rx_timer_(0xFFFFu, match) {
  reset();
}

unsigned SerialPort::transmit_interrupt_bit() const { return index_ == 0 ? core::kXint0 : core::kXint1; }
unsigned SerialPort::receive_interrupt_bit() const { return index_ == 0 ? core::kRint0 : core::kRint1; }

void SerialPort::attach(core::Bus& bus) {
  for (uint32_t off : {kGlobalControl, kTransmitPortControl, kReceivePortControl, kTimerControl, kTimerCounter,
                       kTimerPeriod, kDxr, kDrr}) {
    bus.attach({base() + off, base() + off}, this);
  }
}

void SerialPort::reset() {
  tx_timer_.reset();
  rx_timer_.reset();
  gcr_ = 0;
  port_control_[0] = port_control_[1] = 0;
  timer_control_ = 0;
  dxr_ = 0;
  dxr_full_ = false;
  xsr_ = 0;
  xsr_bits_left_ = 0;
  drr_ = 0;
  rrdy_ = false;
  rsr_ = 0;
  rsr_full_ = false;
  overruns_ = 0;
  time_ = 0;  // the CPU's cycle count restarts at 0 on reset
  // loopback_, external_period_ and host_out_ describe the outside world: kept.
}

bool SerialPort::shifting_work() const { return xsr_bits_left_ > 0 || dxr_full_; }

uint64_t SerialPort::next_external_edge() const {
  if (external_period_ == 0 || (gcr_ & kXclksrce) || !(gcr_ & kXreset) || !shifting_work()) return kNever;
  return (time_ / external_period_ + 1) * external_period_;
}

uint64_t SerialPort::next_event_cycle() const {
  uint64_t next = next_external_edge();
  const bool internal_shift = (gcr_ & kXclksrce) && (gcr_ & kXreset) && shifting_work();
  if ((gcr_ & kXtint) || internal_shift) next = std::min(next, tx_timer_.next_event_cycle());
  if (gcr_ & kRtint) next = std::min(next, rx_timer_.next_event_cycle());
  return next;
}

void SerialPort::advance_to(uint64_t cycle) {
  if (cycle <= time_) return;
  auto on_tx = [this](uint64_t c, bool output) {
    if (gcr_ & kXtint) raise(transmit_interrupt_bit(), c);
    if ((gcr_ & kXclksrce) && (tx_timer_.pulse_mode() || output)) transmit_edge(c);
  };
  auto on_rx = [this](uint64_t c, bool) {
    if (gcr_ & kRtint) raise(receive_interrupt_bit(), c);
  };
  for (;;) {
    const uint64_t external = next_external_edge();
    const uint64_t t = std::min({tx_timer_.next_event_cycle(), rx_timer_.next_event_cycle(), external});
    if (t > cycle) break;
    tx_timer_.advance_to(t, on_tx);
    rx_timer_.advance_to(t, on_rx);
    if (external == t) transmit_edge(t);
    time_ = t;
  }
  tx_timer_.advance_to(cycle, on_tx);  // no events left up to `cycle`: counters only
  rx_timer_.advance_to(cycle, on_rx);
  time_ = cycle;
}

void SerialPort::transmit_edge(uint64_t cycle) {
  if (!(gcr_ & kXreset)) return;
  if (xsr_bits_left_ > 0 && --xsr_bits_left_ == 0) deliver(xsr_, cycle);
  if (xsr_bits_left_ == 0 && dxr_full_) {
    const unsigned bits = length_bits(gcr_ >> kXlenShift);
    xsr_ = dxr_ & length_mask(bits);
    xsr_bits_left_ = bits;
    dxr_full_ = false;  // XRDY 0 -> 1
    if (gcr_ & kXint) raise(transmit_interrupt_bit(), cycle);
  }
}

void SerialPort::deliver(uint32_t word, uint64_t cycle) {
  if (loopback_) {
    receive(word, cycle);
  } else {
    host_out_.push_back({word, cycle});
  }
}

void SerialPort::receive(uint32_t word, uint64_t cycle) {
  if (!(gcr_ & kRreset)) {
    ++overruns_;
    return;
  }
  word &= length_mask(length_bits(gcr_ >> kRlenShift));
  if (!rrdy_) {
    drr_ = word;
    rrdy_ = true;
    if (gcr_ & kRint) raise(receive_interrupt_bit(), cycle);
  } else if (!rsr_full_) {
    rsr_ = word;
    rsr_full_ = true;
  } else {
    ++overruns_;
  }
}

uint32_t SerialPort::read_drr(uint64_t cycle) {
  const uint32_t value = drr_;
  if (rrdy_) {
    rrdy_ = false;
    if (rsr_full_) {
      rsr_full_ = false;
      drr_ = rsr_;
      rrdy_ = true;
      if (gcr_ & kRint) raise(receive_interrupt_bit(), cycle);
    }
  }
  return value;
}

void SerialPort::host_send(uint32_t word, uint64_t cycle) {
  sync(cycle);
  receive(word, std::max(cycle, time_));
}

std::optional<SerialWord> SerialPort::host_receive() {
  if (host_out_.empty()) return std::nullopt;
  const SerialWord w = host_out_.front();
  host_out_.pop_front();
  return w;
}

uint32_t SerialPort::global_control() const {
  return gcr_ | (rrdy_ ? kRrdy : 0u) | (dxr_full_ ? 0u : kXrdy) | (xsr_bits_left_ == 0 ? kXsrempty : 0u) |
         (rsr_full_ ? kRsrfull : 0u);
}

uint32_t SerialPort::read_timer_control(uint64_t cycle) const {
  return timer_control_ | (tx_timer_.output(cycle) ? kTimerTstat : 0u) |
         (rx_timer_.output(cycle) ? kTimerTstat << kReceiveTimerShift : 0u);
}

void SerialPort::write_timer_control(uint32_t value, uint64_t cycle) {
  timer_control_ = value & kTimerWritable;
  TimerCore* timers[2] = {&tx_timer_, &rx_timer_};
  for (unsigned half = 0; half < 2; ++half) {
    const uint32_t bits = value >> (half * kReceiveTimerShift);
    const bool run = (bits & kTimerHld) != 0;
    timers[half]->configure(run, (bits & kTimerClksrc) != 0, (bits & kTimerClockMode) == 0, cycle);
    if ((bits & kTimerGo) && run) timers[half]->go(cycle);
  }
}

uint32_t SerialPort::read(uint32_t address, uint64_t cycle) {
  sync(cycle);
  switch (address - base()) {
    case kGlobalControl: return global_control();
    case kTransmitPortControl: return port_control_[0];
    case kReceivePortControl: return port_control_[1];
    case kTimerControl: return read_timer_control(cycle);
    case kTimerCounter: return tx_timer_.counter() | (rx_timer_.counter() << 16);
    case kTimerPeriod: return tx_timer_.period() | (rx_timer_.period() << 16);
    case kDxr: return dxr_;
    case kDrr: return read_drr(cycle);
    default: return 0;
  }
}

void SerialPort::write(uint32_t address, uint32_t value, uint64_t cycle) {
  sync(cycle);
  switch (address - base()) {
    case kGlobalControl: {
      const uint32_t old = gcr_;
      gcr_ = value & kGcrWritable;
      if ((old & kXreset) && !(gcr_ & kXreset)) {
        dxr_full_ = false;
        xsr_bits_left_ = 0;
      }
      if ((old & kRreset) && !(gcr_ & kRreset)) {
        rrdy_ = false;
        rsr_full_ = false;
      }
      break;
    }
    case kTransmitPortControl: port_control_[0] = value & kPortWritable; break;
    case kReceivePortControl: port_control_[1] = value & kPortWritable; break;
    case kTimerControl: write_timer_control(value, cycle); break;
    case kTimerCounter:
      tx_timer_.set_counter(value & 0xFFFFu);
      rx_timer_.set_counter(value >> 16);
      break;
    case kTimerPeriod:
      tx_timer_.set_period(value & 0xFFFFu);
      rx_timer_.set_period(value >> 16);
      break;
    case kDxr:
      dxr_ = value;
      if (gcr_ & kXreset) dxr_full_ = true;  // XRDY 1 -> 0 (an unsent word is overwritten)
      break;
    case kDrr: drr_ = value; break;
    default: break;
  }
}

}  // namespace c30::periph
