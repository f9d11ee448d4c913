// Serial ports 0 and 1 (c30-facts.md §3.5), a register-level model for
// firmware. Only GCR bits 1 (XRDY) and 3 (XSREMPTY) are corroborated; every
// other bit position is the digest's [MEM] table, used as written.
//
// Registers (base 0x808040 for port 0, 0x808050 for port 1):
//   +0x0 global control (GCR)     RRDY(0) XRDY(1) XSREMPTY(3) RSRFULL(4) read-only,
//                                 XCLKSRCE(6) XLEN(19-18) RLEN(21-20) XTINT(22) XINT(23)
//                                 RTINT(24) RINT(25) XRESET(26) RRESET(27); the rest stored
//   +0x2 FSX/DX/CLKX port control  stored (DATIN bits 3, 7, 11 read 0: pins not modelled)
//   +0x3 FSR/DR/CLKR port control  stored (same)
//   +0x4 R/X timer control         transmit XGO(0) XHLD(1) XC/P(2) XCLKSRC(3) XTSTAT(5, RO),
//                                  receive the same at bits 6-11
//   +0x5 R/X timer counter         transmit 15-0, receive 31-16
//   +0x6 R/X timer period          transmit 15-0, receive 31-16
//   +0x8 DXR (data transmit)
//   +0xC DRR (data receive)
// Unlisted addresses of the block are not attached (bus faults).
//
// Timing model (guesses; docs/peripherals.md S1-S10):
//  * Bit clock. With XCLKSRCE = 1 the transmit bit clock comes from the
//    transmit timer (a TimerCore with 16-bit registers, H1/2 ticks): one bit per
//    timer event in pulse mode, one bit per rising output edge (every other
//    event) in clock mode. So with transmit period P a bit takes 2(P+1) cycles
//    (pulse) or 4(P+1) cycles (clock). The timer must be started (XHLD = 1,
//    XCLKSRC = 1, usually with XGO). With XCLKSRCE = 0 the clock is external:
//    set_external_clock(n) gives a bit edge at every cycle that is a multiple
//    of n; n = 0 (default) means no clock, and transmission waits.
//  * Transmit. Writing DXR (XRESET = 1) clears XRDY. At the next bit edge, if
//    the shifter is empty, DXR moves to the shifter: XRDY = 1 (XINTx raised if
//    GCR.XINT = 1), XSREMPTY = 0. The XLEN bits shift out on the following XLEN
//    edges; at the last one the word (DXR masked to XLEN bits) is delivered and
//    the shifter is empty (XSREMPTY = 1) unless DXR is full, in which case the
//    next word is loaded on that same edge (back-to-back frames). A word
//    written to an idle port is delivered XLEN + 1 edges after the write.
//  * XINTx is raised on XRDY 0 -> 1 only (not when XRESET is released).
//  * Receive. A delivered word (loopback or host_send) arrives whole, masked to
//    RLEN bits. If RRDY = 0 it goes to DRR: RRDY = 1, RINTx raised if GCR.RINT
//    = 1. Else it waits in the receive shifter (RSRFULL = 1); a further word is
//    lost (counted in overruns()). Reading DRR clears RRDY; a waiting word then
//    moves to DRR in the same cycle (RRDY = 1 again, RINTx raised).
//  * XRESET = 0: DXR and shifter emptied (XRDY = 1, XSREMPTY = 1), no edges
//    processed; a DXR write is stored but not transmitted. RRESET = 0: RRDY
//    and RSRFULL cleared, arriving words dropped (counted as overruns).
//  * Serial-timer interrupts: a transmit-timer event with XTINT = 1 raises XINTx,
//    a receive-timer event with RTINT = 1 raises RINTx. The receive timer has
//    no other effect (words arrive whole).
//  * FSX/FSR, handshake, polarities, variable/continuous frame sync: stored only.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include "periph/peripheral.hpp"
#include "periph/timer_core.hpp"

namespace c30::periph {

struct SerialWord {
  uint32_t value = 0;
  uint64_t cycle = 0;  // cycle at which the last bit was shifted out
};

class SerialPort final : public Peripheral {
 public:
  static constexpr uint32_t kBase0 = 0x808040;
  static constexpr uint32_t kBase1 = 0x808050;
  static constexpr uint32_t kGlobalControl = 0x0, kTransmitPortControl = 0x2, kReceivePortControl = 0x3;
  static constexpr uint32_t kTimerControl = 0x4, kTimerCounter = 0x5, kTimerPeriod = 0x6;
  static constexpr uint32_t kDxr = 0x8, kDrr = 0xC;  // offsets

  // GCR bits
  static constexpr uint32_t kRrdy = 1u << 0;
  static constexpr uint32_t kXrdy = 1u << 1;
  static constexpr uint32_t kFsxout = 1u << 2;
  static constexpr uint32_t kXsrempty = 1u << 3;
  static constexpr uint32_t kRsrfull = 1u << 4;
  static constexpr uint32_t kXclksrce = 1u << 6;
  static constexpr uint32_t kRclksrce = 1u << 7;
  static constexpr unsigned kXlenShift = 18;
  static constexpr unsigned kRlenShift = 20;
  static constexpr uint32_t kXtint = 1u << 22;
  static constexpr uint32_t kXint = 1u << 23;
  static constexpr uint32_t kRtint = 1u << 24;
  static constexpr uint32_t kRint = 1u << 25;
  static constexpr uint32_t kXreset = 1u << 26;
  static constexpr uint32_t kRreset = 1u << 27;
  // Length codes for XLEN/RLEN: 0 = 8, 1 = 16, 2 = 24, 3 = 32 bits.
  static constexpr uint32_t xlen(unsigned code) { return (code & 3u) << kXlenShift; }
  static constexpr uint32_t rlen(unsigned code) { return (code & 3u) << kRlenShift; }

  // Serial timer control bits (transmit half; the receive half is << 6).
  static constexpr uint32_t kTimerGo = 1u << 0;
  static constexpr uint32_t kTimerHld = 1u << 1;
  static constexpr uint32_t kTimerClockMode = 1u << 2;  // C/P
  static constexpr uint32_t kTimerClksrc = 1u << 3;     // 1 = internal
  static constexpr uint32_t kTimerTstat = 1u << 5;
  static constexpr unsigned kReceiveTimerShift = 6;

  explicit SerialPort(unsigned index, TimerMatch match = TimerMatch::kResetOnNextIncrement);

  void attach(core::Bus& bus);

  uint32_t read(uint32_t address, uint64_t cycle) override;
  void write(uint32_t address, uint32_t value, uint64_t cycle) override;

  void reset() override;
  void advance_to(uint64_t cycle) override;
  uint64_t next_event_cycle() const override;

  // Transmitted words come back into this port's own receiver.
  void set_loopback(bool on) { loopback_ = on; }
  bool loopback() const { return loopback_; }
  // A word from the outside world whose last bit arrives at `cycle`.
  void host_send(uint32_t word, uint64_t cycle);
  // Oldest transmitted word not looped back, if any.
  std::optional<SerialWord> host_receive();
  size_t host_pending() const { return host_out_.size(); }
  // External bit clock (XCLKSRCE = 0): an edge every `cycles_per_bit` cycles; 0 = none.
  void set_external_clock(uint64_t cycles_per_bit) { external_period_ = cycles_per_bit; }
  uint64_t overruns() const { return overruns_; }

  unsigned index() const { return index_; }
  uint32_t base() const { return index_ == 0 ? kBase0 : kBase1; }
  unsigned transmit_interrupt_bit() const;  // core::kXint0 / kXint1
  unsigned receive_interrupt_bit() const;   // core::kRint0 / kRint1
  uint64_t time() const { return time_; }

 private:
  uint32_t global_control() const;
  void write_timer_control(uint32_t value, uint64_t cycle);
  uint32_t read_timer_control(uint64_t cycle) const;
  bool shifting_work() const;  // something waits for a transmit bit edge
  uint64_t next_external_edge() const;
  void transmit_edge(uint64_t cycle);
  void deliver(uint32_t word, uint64_t cycle);
  void receive(uint32_t word, uint64_t cycle);
  uint32_t read_drr(uint64_t cycle);

  unsigned index_;
  TimerCore tx_timer_;
  TimerCore rx_timer_;
  uint32_t gcr_ = 0;  // writable bits only
  uint32_t port_control_[2] = {0, 0};
  uint32_t timer_control_ = 0;  // writable bits only
  uint32_t dxr_ = 0;
  bool dxr_full_ = false;
  uint32_t xsr_ = 0;
  unsigned xsr_bits_left_ = 0;  // 0 = shifter empty
  uint32_t drr_ = 0;
  bool rrdy_ = false;
  uint32_t rsr_ = 0;
  bool rsr_full_ = false;
  bool loopback_ = false;
  uint64_t external_period_ = 0;
  uint64_t overruns_ = 0;
  std::deque<SerialWord> host_out_;
  uint64_t time_ = 0;
};

}  // namespace c30::periph
