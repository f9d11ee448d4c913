// The DMA controller: START/STAT as TI-UG 12-54 (c30-timing.md §1.7), the
// [MEM] bits 4-11, and the timing of emu/periph/dma.hpp: START = 11 written at
// cycle c -> read at c+1, write at c+2, read at c+3, ... (zero-wait RAM); the
// counter decrements at each write; DINT in the cycle of the write reaching 0.
#include <catch2/catch.hpp>

#include "core/bus.hpp"
#include "core/cpu.hpp"
#include "periph/dma.hpp"
#include "periph/peripherals.hpp"
#include "periph_test.hpp"

using c30::periph::Dma;
using c30::test::Irq;

namespace {

constexpr uint32_t kSrc = 0x809800;  // RAM block 0
constexpr uint32_t kDst = 0x809C00;  // RAM block 1
constexpr uint32_t kCopy = Dma::kStartRun | Dma::kIncsrc | Dma::kIncdst | Dma::kTc | Dma::kTcint;

struct Rig {
  c30::core::Bus bus;
  Dma dma{bus};
  c30::test::IrqLog log;
  Rig() {
    dma.attach();
    dma.set_access_recording(true);
    dma.set_interrupt_sink(log.sink());
    for (uint32_t i = 0; i < 8; ++i) bus.poke(kSrc + i, 11 * (i + 1));  // 11, 22, 33, ...
  }
  void setup(uint32_t src, uint32_t dst, uint32_t count) {
    bus.write(Dma::kSourceAddress, src, 0);
    bus.write(Dma::kDestinationAddress, dst, 0);
    bus.write(Dma::kCounterAddress, count, 0);
  }
  uint32_t control(uint64_t c) { return bus.read(Dma::kControlAddress, c); }
  uint32_t stat(uint64_t c) { return (control(c) >> Dma::kStatShift) & 3u; }
  // "R101" / "W102" for each access, to compare with hand-written lists.
  std::vector<std::string> trace() {
    std::vector<std::string> out;
    for (const auto& a : dma.take_accesses()) out.push_back((a.write ? "W" : "R") + std::to_string(a.cycle));
    return out;
  }
};

using Trace = std::vector<std::string>;

}  // namespace

TEST_CASE("DMA reset state and register widths", "[periph][dma]") {
  Rig r;
  CHECK(r.control(0) == 0);
  CHECK(r.dma.next_event_cycle() == c30::periph::kNever);
  r.bus.write(Dma::kSourceAddress, 0xFF123456, 1);
  r.bus.write(Dma::kCounterAddress, 0xFFFFFFFF, 1);
  CHECK(r.bus.read(Dma::kSourceAddress, 2) == 0x123456);
  CHECK(r.bus.read(Dma::kCounterAddress, 2) == 0xFFFFFF);
  r.bus.write(Dma::kControlAddress, 0xFFFFFFFC, 3);  // every bit but START; STAT is read-only
  CHECK(r.control(4) == 0xFF0);
  CHECK_FALSE(r.bus.has_faults());
  r.bus.read(0x808001, 5);
  r.bus.write(0x808005, 0, 5);
  CHECK(r.bus.take_faults().size() == 2);
}

TEST_CASE("DMA block copy RAM0 -> RAM1 with increments, TC stop and TCINT -> DINT", "[periph][dma]") {
  Rig r;
  r.setup(kSrc, kDst, 4);
  r.bus.write(Dma::kControlAddress, kCopy, 100);
  CHECK(r.dma.next_event_cycle() == 101);
  CHECK(r.bus.read(Dma::kCounterAddress, 101) == 4);
  CHECK(r.bus.read(Dma::kCounterAddress, 102) == 3);
  CHECK(r.stat(105) == 3);
  r.dma.advance_to(200);
  CHECK(r.trace() == Trace{"R101", "W102", "R103", "W104", "R105", "W106", "R107", "W108"});
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kDint, 108}});
  for (uint32_t i = 0; i < 4; ++i) CHECK(r.bus.peek(kDst + i) == 11 * (i + 1));
  CHECK(r.bus.peek(kDst + 4) == 0);
  CHECK(r.control(200) == kCopy);  // STAT 00, START stays 11
  CHECK(r.bus.read(Dma::kSourceAddress, 200) == kSrc + 4);
  CHECK(r.bus.read(Dma::kDestinationAddress, 200) == kDst + 4);
  CHECK(r.bus.read(Dma::kCounterAddress, 200) == 0);
  CHECK(r.dma.next_event_cycle() == c30::periph::kNever);

  // Writing a non-zero counter restarts it (START = 11, UG 12-54).
  r.bus.write(Dma::kCounterAddress, 1, 300);
  r.dma.advance_to(400);
  CHECK(r.trace() == Trace{"R301", "W302"});
  CHECK(r.bus.peek(kDst + 4) == 55);
}

TEST_CASE("DMA decrements: reverse and descending copies", "[periph][dma]") {
  SECTION("INCSRC + DECDST reverses a block") {
    Rig r;
    r.setup(kSrc, kDst + 3, 4);
    r.bus.write(Dma::kControlAddress, Dma::kStartRun | Dma::kIncsrc | Dma::kDecdst | Dma::kTc, 0);
    r.dma.advance_to(20);
    CHECK(r.bus.peek(kDst + 0) == 44);
    CHECK(r.bus.peek(kDst + 1) == 33);
    CHECK(r.bus.peek(kDst + 2) == 22);
    CHECK(r.bus.peek(kDst + 3) == 11);
    CHECK(r.bus.read(Dma::kDestinationAddress, 20) == kDst - 1);
    CHECK(r.log.events.empty());  // TCINT = 0
  }
  SECTION("DECSRC + DECDST copies downwards") {
    Rig r;
    r.setup(kSrc + 3, kDst + 0x10, 4);
    r.bus.write(Dma::kControlAddress, Dma::kStartRun | Dma::kDecsrc | Dma::kDecdst | Dma::kTc, 0);
    r.dma.advance_to(20);
    CHECK(r.bus.peek(kDst + 0x10) == 44);
    CHECK(r.bus.peek(kDst + 0x0F) == 33);
    CHECK(r.bus.peek(kDst + 0x0E) == 22);
    CHECK(r.bus.peek(kDst + 0x0D) == 11);
    CHECK(r.bus.read(Dma::kSourceAddress, 20) == kSrc - 1);
  }
  SECTION("no increment: every word goes to one address") {
    Rig r;
    r.setup(kSrc, kDst, 3);
    r.bus.write(Dma::kControlAddress, Dma::kStartRun | Dma::kIncsrc | Dma::kTc, 0);
    r.dma.advance_to(20);
    CHECK(r.bus.peek(kDst) == 33);
    CHECK(r.bus.peek(kDst + 1) == 0);
  }
}

TEST_CASE("DMA with TC = 0 runs on past counter 0, DINT when it reaches 0", "[periph][dma]") {
  Rig r;
  r.setup(kSrc, kDst, 2);
  r.bus.write(Dma::kControlAddress, Dma::kStartRun | Dma::kIncsrc | Dma::kIncdst | Dma::kTcint, 100);
  CHECK(r.bus.read(Dma::kCounterAddress, 106) == 0xFFFFFF);  // writes at 102, 104, 106
  CHECK(r.stat(106) == 3);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kDint, 104}});
  r.bus.write(Dma::kControlAddress, Dma::kStartAbort, 107);  // read at 107 discarded
  CHECK(r.stat(108) == 0);
  CHECK(r.trace() == Trace{"R101", "W102", "R103", "W104", "R105", "W106", "R107"});
  r.dma.advance_to(200);
  CHECK(r.trace().empty());
}

TEST_CASE("DMA START = 01 stops after the access in progress, 11 resumes", "[periph][dma]") {
  SECTION("stopped after a read: STAT = 01, resume with the write") {
    Rig r;
    r.setup(kSrc, kDst, 4);
    r.bus.write(Dma::kControlAddress, kCopy, 100);
    r.bus.write(Dma::kControlAddress, (kCopy & ~3u) | Dma::kStartHaltAfterAccess, 103);
    CHECK(r.stat(103) == 1);
    CHECK(r.stat(109) == 1);
    CHECK(r.bus.read(Dma::kCounterAddress, 109) == 3);
    CHECK(r.bus.peek(kDst + 1) == 0);
    CHECK(r.dma.next_event_cycle() == c30::periph::kNever);
    r.bus.write(Dma::kControlAddress, kCopy, 110);
    r.dma.advance_to(200);
    CHECK(r.trace() == Trace{"R101", "W102", "R103", "W111", "R112", "W113", "R114", "W115"});
    CHECK(r.log.events == std::vector<Irq>{{c30::core::kDint, 115}});
    for (uint32_t i = 0; i < 4; ++i) CHECK(r.bus.peek(kDst + i) == 11 * (i + 1));
  }
  SECTION("stopped after a write: STAT = 00") {
    Rig r;
    r.setup(kSrc, kDst, 4);
    r.bus.write(Dma::kControlAddress, kCopy, 100);
    r.bus.write(Dma::kControlAddress, (kCopy & ~3u) | Dma::kStartHaltAfterAccess, 104);
    CHECK(r.stat(105) == 0);
    CHECK(r.trace() == Trace{"R101", "W102", "R103", "W104"});
  }
}

TEST_CASE("DMA START = 10 finishes the transfer in progress, then stops", "[periph][dma]") {
  SECTION("after a read: the write still happens") {
    Rig r;
    r.setup(kSrc, kDst, 4);
    r.bus.write(Dma::kControlAddress, kCopy, 100);
    r.bus.write(Dma::kControlAddress, (kCopy & ~3u) | Dma::kStartHaltAfterTransfer, 103);
    CHECK(r.stat(103) == 3);  // the write is still to come
    CHECK(r.stat(104) == 0);
    r.dma.advance_to(200);
    CHECK(r.trace() == Trace{"R101", "W102", "R103", "W104"});
    CHECK(r.bus.read(Dma::kCounterAddress, 200) == 2);
    CHECK(r.bus.peek(kDst + 1) == 22);
  }
  SECTION("between transfers: nothing more starts") {
    Rig r;
    r.setup(kSrc, kDst, 4);
    r.bus.write(Dma::kControlAddress, kCopy, 100);
    r.bus.write(Dma::kControlAddress, (kCopy & ~3u) | Dma::kStartHaltAfterTransfer, 102);
    CHECK(r.stat(102) == 0);
    r.dma.advance_to(200);
    CHECK(r.trace() == Trace{"R101", "W102"});
  }
}

TEST_CASE("DMA START = 00 aborts: the read word is lost, the next start reads afresh", "[periph][dma]") {
  Rig r;
  r.setup(kSrc, kDst, 4);
  r.bus.write(Dma::kControlAddress, kCopy, 100);
  r.bus.write(Dma::kControlAddress, kCopy & ~3u, 103);  // word 22 was read at 103
  CHECK(r.stat(103) == 0);
  CHECK(r.bus.read(Dma::kSourceAddress, 104) == kSrc + 2);
  CHECK(r.bus.read(Dma::kCounterAddress, 104) == 3);
  r.bus.write(Dma::kControlAddress, kCopy, 110);
  r.dma.advance_to(200);
  CHECK(r.trace() == Trace{"R101", "W102", "R103", "R111", "W112", "R113", "W114", "R115", "W116"});
  CHECK(r.bus.peek(kDst + 0) == 11);
  CHECK(r.bus.peek(kDst + 1) == 33);
  CHECK(r.bus.peek(kDst + 2) == 44);
  CHECK(r.bus.peek(kDst + 3) == 55);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kDint, 116}});
}

TEST_CASE("DMA with TC = 1 and counter 0 does not start", "[periph][dma]") {
  Rig r;
  r.setup(kSrc, kDst, 0);
  r.bus.write(Dma::kControlAddress, kCopy, 10);
  CHECK(r.stat(11) == 0);
  r.dma.advance_to(100);
  CHECK(r.trace().empty());
}

TEST_CASE("DMA access recording is off unless asked (a long run keeps nothing)", "[periph][dma]") {
  c30::core::Bus bus;
  Dma dma{bus};
  dma.attach();
  for (uint32_t i = 0; i < 8; ++i) bus.poke(kSrc + i, i);
  bus.write(Dma::kSourceAddress, kSrc, 0);
  bus.write(Dma::kDestinationAddress, kDst, 0);
  bus.write(Dma::kCounterAddress, 8, 0);
  bus.write(Dma::kControlAddress, kCopy & ~Dma::kTcint, 0);
  dma.advance_to(1000);
  CHECK(bus.peek(kDst + 7) == 7);  // the transfer ran
  CHECK(dma.accesses().empty());
}

TEST_CASE("DMA accesses pay the bus's wait states", "[periph][dma]") {
  Rig r;
  r.bus.poke(0x001000, 0xABCD);  // external primary bus, 7 software wait states after reset
  r.setup(0x001000, kDst, 1);
  r.bus.write(Dma::kControlAddress, kCopy, 0);
  r.dma.advance_to(100);
  const auto acc = r.dma.take_accesses();
  REQUIRE(acc.size() == 2);
  CHECK(acc[0].where.resource == c30::core::Resource::kPrimaryBus);
  CHECK(acc[0].where.wait_states > 0);
  CHECK(acc[0].cycle == 1);
  CHECK(acc[1].cycle == 2u + acc[0].where.wait_states);
  CHECK(acc[1].where.resource == c30::core::Resource::kRam1);
  CHECK(acc[1].value == 0xABCD);
  CHECK(r.bus.peek(kDst) == 0xABCD);
}

namespace {

// Peripherals rig: timer 0 with period 1 started at cycle 0 -> TINT0 at 4, 8, 12, ...
struct SystemRig {
  c30::core::Bus bus;
  c30::periph::Peripherals p{bus};
  c30::test::IrqLog log;
  uint32_t ie = 1u << (Dma::kDmaEnableShift + c30::core::kTint0);
  SystemRig() {
    p.dma().set_access_recording(true);
    p.set_interrupt_sink(log.sink());
    p.set_ie_source([this] { return ie; });
    for (uint32_t i = 0; i < 8; ++i) bus.poke(kSrc + i, 11 * (i + 1));
    bus.write(Dma::kSourceAddress, kSrc, 0);
    bus.write(Dma::kDestinationAddress, kDst, 0);
    bus.write(Dma::kCounterAddress, 3, 0);
  }
  void start_timer() {
    bus.write(0x808028, 1, 0);
    bus.write(0x808020, 0x2C0, 0);  // GO | HLD | CLKSRC, pulse mode
  }
  Trace trace() {
    Trace out;
    for (const auto& a : p.dma().take_accesses()) out.push_back((a.write ? "W" : "R") + std::to_string(a.cycle));
    return out;
  }
};

}  // namespace

TEST_CASE("DMA source-synchronised by timer 0 interrupts", "[periph][dma]") {
  SystemRig s;
  s.start_timer();
  s.bus.write(Dma::kControlAddress, kCopy | Dma::sync_mode(1), 1);
  CHECK(s.p.next_event_cycle() == 4);  // the timer; the DMA waits
  CHECK(((s.bus.read(Dma::kControlAddress, 3) >> Dma::kStatShift) & 3u) == 3);  // waiting = busy
  s.p.advance_to(20);
  CHECK(s.trace() == Trace{"R5", "W6", "R9", "W10", "R13", "W14"});
  CHECK(s.log.of(c30::core::kDint) == std::vector<Irq>{{c30::core::kDint, 14}});
  CHECK(s.log.of(c30::core::kTint0).size() == 5);  // 4, 8, 12, 16, 20
  for (uint32_t i = 0; i < 3; ++i) CHECK(s.bus.peek(kDst + i) == 11 * (i + 1));
}

TEST_CASE("DMA destination-synchronised and both-synchronised", "[periph][dma]") {
  SECTION("SYNC = 10: each write waits") {
    SystemRig s;
    s.start_timer();
    s.bus.write(Dma::kControlAddress, kCopy | Dma::sync_mode(2), 1);
    s.p.advance_to(20);
    CHECK(s.trace() == Trace{"R2", "W5", "R6", "W9", "R10", "W13"});
  }
  SECTION("SYNC = 11: read and write each wait for their own interrupt") {
    SystemRig s;
    s.start_timer();
    s.bus.write(Dma::kControlAddress, kCopy | Dma::sync_mode(3), 1);
    s.p.advance_to(30);
    CHECK(s.trace() == Trace{"R5", "W9", "R13", "W17", "R21", "W25"});
  }
}

TEST_CASE("DMA ignores interrupts whose DMA enable is 0", "[periph][dma]") {
  SystemRig s;
  s.ie = 1u << c30::core::kTint0;  // CPU enable only
  s.start_timer();
  s.bus.write(Dma::kControlAddress, kCopy | Dma::sync_mode(1), 1);
  s.p.advance_to(100);
  CHECK(s.trace().empty());
  // An external interrupt enabled for the DMA synchronises it.
  s.ie = 1u << (Dma::kDmaEnableShift + c30::core::kInt2);
  s.p.notify_interrupt(c30::core::kInt2, 150);
  s.p.advance_to(200);
  CHECK(s.trace() == Trace{"R151", "W152"});
}

TEST_CASE("DMA moves serial words: DRR -> RAM synchronised by RINT0", "[periph][dma]") {
  SystemRig s;
  s.ie = 1u << (Dma::kDmaEnableShift + c30::core::kRint0);
  auto& port = s.p.serial(0);
  s.bus.write(0x808040, c30::periph::SerialPort::kRreset | c30::periph::SerialPort::kRint |
                            c30::periph::SerialPort::rlen(3), 0);
  s.bus.write(Dma::kSourceAddress, 0x80804C, 0);
  s.bus.write(Dma::kControlAddress, Dma::kStartRun | Dma::kIncdst | Dma::kTc | Dma::kTcint | Dma::sync_mode(1), 1);
  port.host_send(0x100, 10);
  port.host_send(0x200, 20);
  port.host_send(0x300, 30);
  s.p.advance_to(50);
  CHECK(s.trace() == Trace{"R11", "W12", "R21", "W22", "R31", "W32"});
  CHECK(s.bus.peek(kDst + 0) == 0x100);
  CHECK(s.bus.peek(kDst + 1) == 0x200);
  CHECK(s.bus.peek(kDst + 2) == 0x300);
  CHECK((s.bus.read(0x808040, 50) & c30::periph::SerialPort::kRrdy) == 0);  // the DMA read DRR
  CHECK(s.log.of(c30::core::kDint) == std::vector<Irq>{{c30::core::kDint, 32}});
  CHECK_FALSE(s.bus.has_faults());
}

TEST_CASE("Peripherals::next_event_cycle drives an idle fast-forward", "[periph][dma]") {
  SystemRig s;
  s.start_timer();
  uint64_t now = 0;
  std::vector<uint64_t> wakes;
  for (int i = 0; i < 3; ++i) {
    now = s.p.next_event_cycle();
    s.p.advance_to(now);
    wakes.push_back(now);
  }
  CHECK(wakes == std::vector<uint64_t>{4, 8, 12});
  CHECK(s.log.events == std::vector<Irq>{{c30::core::kTint0, 4}, {c30::core::kTint0, 8}, {c30::core::kTint0, 12}});
}
