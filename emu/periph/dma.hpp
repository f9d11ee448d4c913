// The DMA controller (c30-facts.md §3.6; START/STAT from c30-timing.md §1.7,
// verified on TI-UG 12-54).
//
// Registers:
//   0x808000 global control  START(1-0) STAT(3-2, RO) INCSRC(4) DECSRC(5) INCDST(6)
//                            DECDST(7) SYNC(9-8) TC(10) TCINT(11); 31-12 read 0
//   0x808004 source address       (24 bits)
//   0x808006 destination address  (24 bits)
//   0x808008 transfer counter     (24 bits)
// Bits 4-11 and the register widths are [MEM] (docs/peripherals.md D1-D10).
//
// Behaviour:
//  * A transfer is one read (source) then one write (destination), each a real
//    Bus::read/Bus::write at a definite cycle, so wait states and devices apply.
//    An access at cycle t with w wait states occupies t .. t+w; the next access
//    starts at t+1+w: at most one word per 2 cycles with zero-wait memory.
//  * START = 11 written at cycle c: the first access is at c+1 (or later).
//    The DMA runs while START = 11 and (counter != 0 or TC = 0) (UG 12-54).
//  * The counter decrements at the start of each write [MEM]; when it becomes 0
//    and TCINT = 1, DINT is raised in the cycle of that write. With TC = 1 the
//    DMA then stops (STAT = 00, START stays 11).
//  * INCSRC/DECSRC change the source after the read, INCDST/DECDST the
//    destination after the write; both bits set = no change (guess).
//  * START = 01: stop at once (the access in progress, if any, already happened
//    in this model); STAT = 01 if stopped after a read, 00 after a write.
//    START = 10: if a read has happened, its write still happens, then stop.
//    START = 00: abort; a word already read is discarded, the next start begins
//    with a read; addresses and counter keep their current values.
//    START = 11: run, or resume where it stopped.
//  * STAT (read): 11 while running or waiting for synchronisation, else 01
//    between a read and its write, else 00.
//  * SYNC: 01 = each read waits for a synchronisation event, 10 = each write
//    waits, 11 = both (each consumes its own event). An event is an interrupt
//    (notify_interrupt) whose DMA enable (IE bit 16 + n) is 1 at the time; it is
//    latched by the DMA and consumed by the next access that waits; the access
//    happens at the earliest one cycle after the event. Several latched events
//    of one interrupt count once (like an IF bit). START = 00 clears the latch.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/bus.hpp"
#include "periph/peripheral.hpp"

namespace c30::periph {

struct DmaAccess {
  uint64_t cycle = 0;  // first cycle of the access
  uint32_t address = 0;
  uint32_t value = 0;
  bool write = false;
  core::Access where{};  // resource and wait states reported by the bus
};

class Dma final : public Peripheral {
 public:
  static constexpr uint32_t kControlAddress = 0x808000;
  static constexpr uint32_t kSourceAddress = 0x808004;
  static constexpr uint32_t kDestinationAddress = 0x808006;
  static constexpr uint32_t kCounterAddress = 0x808008;

  static constexpr uint32_t kStartMask = 3u;  // START values:
  static constexpr uint32_t kStartAbort = 0u, kStartHaltAfterAccess = 1u, kStartHaltAfterTransfer = 2u,
                            kStartRun = 3u;
  static constexpr unsigned kStatShift = 2;
  static constexpr uint32_t kIncsrc = 1u << 4;
  static constexpr uint32_t kDecsrc = 1u << 5;
  static constexpr uint32_t kIncdst = 1u << 6;
  static constexpr uint32_t kDecdst = 1u << 7;
  static constexpr unsigned kSyncShift = 8;  // SYNC values 0 none, 1 source, 2 destination, 3 both
  static constexpr uint32_t kTc = 1u << 10;
  static constexpr uint32_t kTcint = 1u << 11;
  static constexpr uint32_t sync_mode(unsigned mode) { return (mode & 3u) << kSyncShift; }

  static constexpr unsigned kDmaEnableShift = 16;  // IE bit 16 + n enables interrupt n for the DMA

  explicit Dma(core::Bus& bus);

  void attach();  // attaches the four registers to the bus given to the constructor

  uint32_t read(uint32_t address, uint64_t cycle) override;
  void write(uint32_t address, uint32_t value, uint64_t cycle) override;

  void reset() override;
  void advance_to(uint64_t cycle) override;
  uint64_t next_event_cycle() const override;

  // An interrupt event (IF bit `bit` set at `cycle`) that may synchronise the
  // DMA. Events must be given in cycle order; one given for a cycle the DMA has
  // already passed counts as happening at the DMA's current time.
  void notify_interrupt(unsigned bit, uint64_t cycle);
  // Where the DMA reads IE from (wire to cpu.state().ie); default set_ie().
  void set_ie_source(std::function<uint32_t()> source) { ie_source_ = std::move(source); }
  void set_ie(uint32_t ie) { ie_ = ie; }
  // Optional: told when the DMA consumes an event (the DMA acknowledge clears
  // the IF bit, TI-UG 7-32); wire to clear the CPU's IF bit if wanted.
  void set_acknowledge(std::function<void(unsigned bit, uint64_t cycle)> ack) { acknowledge_ = std::move(ack); }

  // Bus accesses made since the last call, in cycle order (for the cycle
  // model's conflict accounting; the DMA has the lowest priority, UG 8-3).
  std::vector<DmaAccess> take_accesses();
  const std::vector<DmaAccess>& accesses() const { return accesses_; }
  // Recording is off by default (a Machine running for hours would keep every
  // access otherwise); tests and tools that call take_accesses() switch it on.
  void set_access_recording(bool on) { record_ = on; }

  // The CPU's use of the memory resources (docs/fidelity.md T8): given a
  // resource, a cycle t and an access length, the first cycle >= t at which
  // the CPU leaves the resource room for the DMA's access, or kCpuUseUnknown
  // while the CPU may still reserve those cycles (its later instructions have
  // not been timed yet): the access then waits for a later advance_to(). The
  // DMA has the lowest priority (UG 8-3), so it waits; the CPU never does.
  // Unset (the default, and functional mode): the DMA never waits.
  static constexpr uint64_t kCpuUseUnknown = kNever - 1;
  using CpuResourceUse = std::function<uint64_t(core::Resource, uint64_t cycle, uint32_t length)>;
  void set_cpu_resource_use(CpuResourceUse use) { cpu_use_ = std::move(use); }
  // Called at each register write, before it takes effect: any write may start
  // the DMA, whose questions about the CPU's use may reach back to cycles
  // before the current instruction (a synchronisation event latched at its
  // own cycle), so the cycle model must keep its reservations from then on.
  void set_before_write(std::function<void()> notice) { before_write_ = std::move(notice); }
  // The next access is due but the CPU's use of its cycles is not known yet.
  bool waiting_for_cpu() const;
  // Cycles the DMA's accesses waited for the CPU since reset.
  uint64_t conflict_cycles() const { return conflict_cycles_; }

  // Inspection (no catch-up).
  uint32_t control() const;  // as read, STAT included
  uint32_t source() const { return source_; }
  uint32_t destination() const { return destination_; }
  uint32_t counter() const { return counter_; }
  uint64_t time() const { return time_; }

 private:
  enum class Phase : uint8_t { kRead, kWrite };

  uint32_t start() const { return control_ & kStartMask; }
  bool runnable() const;
  bool needs_sync(Phase phase) const;
  uint64_t sync_ready_cycle() const;  // earliest cycle a waiting access may use a latched event
  void consume_sync(uint64_t cycle);
  uint64_t next_access_cycle() const;
  bool do_access(uint64_t cycle);  // false: it must wait for the CPU's timing to be known
  uint32_t ie() const { return ie_source_ ? ie_source_() : ie_; }

  core::Bus& bus_;
  uint32_t control_ = 0;  // START and bits 4-11
  uint32_t source_ = 0, destination_ = 0, counter_ = 0;
  Phase phase_ = Phase::kRead;
  uint32_t data_ = 0;
  uint64_t next_access_ = 0;  // earliest cycle of the next access
  std::array<uint64_t, 11> sync_event_{};  // latched event cycle per interrupt, kNever = none
  uint64_t time_ = 0;
  bool in_advance_ = false;
  std::function<uint32_t()> ie_source_;
  uint32_t ie_ = 0;
  std::function<void(unsigned, uint64_t)> acknowledge_;
  CpuResourceUse cpu_use_;
  std::function<void()> before_write_;
  uint64_t conflict_cycles_ = 0;
  std::vector<DmaAccess> accesses_;
  bool record_ = false;
};

}  // namespace c30::periph
