// Timers 0/1 (c30-facts.md §3.4). Expected cycles worked out by hand from the
// rules in emu/periph/timer_core.hpp: one tick every 2 cycles, first tick 2
// cycles after GO/resume, counter 0..period then reset on the next tick
// (event every 2 * (period + 1) cycles).
#include <catch2/catch.hpp>

#include "core/bus.hpp"
#include "core/cpu.hpp"
#include "periph/timer.hpp"
#include "periph_test.hpp"

using c30::periph::Timer;
using c30::periph::TimerMatch;
using c30::test::Irq;

namespace {

constexpr uint32_t kCtl = Timer::kBase0;
constexpr uint32_t kCnt = Timer::kBase0 + Timer::kCounter;
constexpr uint32_t kPer = Timer::kBase0 + Timer::kPeriod;
constexpr uint32_t kRunInternal = Timer::kGo | Timer::kHld | Timer::kClksrc;

struct Rig {
  c30::core::Bus bus;
  Timer timer{0};
  c30::test::IrqLog log;
  explicit Rig(TimerMatch match = TimerMatch::kResetOnNextIncrement) : timer(0, match) {
    timer.attach(bus);
    timer.set_interrupt_sink(log.sink());
  }
  uint32_t rd(uint32_t a, uint64_t c) { return bus.read(a, c); }
  void wr(uint32_t a, uint32_t v, uint64_t c) { bus.write(a, v, c); }
  bool tstat(uint64_t c) { return (rd(kCtl, c) & Timer::kTstat) != 0; }
};

}  // namespace

TEST_CASE("timer reset state: control 0, held, nothing scheduled", "[periph][timer]") {
  Rig r;
  CHECK(r.rd(kCtl, 0) == 0);
  CHECK(r.rd(kCnt, 0) == 0);
  CHECK(r.rd(kPer, 0) == 0);
  CHECK(r.timer.next_event_cycle() == c30::periph::kNever);
  r.timer.advance_to(1000);
  CHECK(r.log.events.empty());
  CHECK_FALSE(r.bus.has_faults());
}

TEST_CASE("timer pulse mode: TINT every 2*(period+1) cycles, one-cycle TSTAT pulse", "[periph][timer]") {
  Rig r;
  r.wr(kPer, 4, 0);
  r.wr(kCtl, kRunInternal, 10);  // C/P = 0: pulse mode
  CHECK(r.timer.next_event_cycle() == 20);
  CHECK(r.rd(kCnt, 11) == 0);
  CHECK(r.rd(kCnt, 12) == 1);
  CHECK(r.rd(kCnt, 13) == 1);
  CHECK(r.rd(kCnt, 18) == 4);
  CHECK_FALSE(r.tstat(19));
  CHECK(r.rd(kCnt, 19) == 4);
  CHECK(r.tstat(20));  // the pulse is in the event cycle only
  CHECK(r.rd(kCnt, 20) == 0);
  CHECK_FALSE(r.tstat(21));
  CHECK(r.rd(kCnt, 22) == 1);
  CHECK(r.timer.next_event_cycle() == 30);
  r.timer.advance_to(45);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 20}, {c30::core::kTint0, 30}, {c30::core::kTint0, 40}});
  CHECK((r.rd(kCtl, 46) & Timer::kGo) == 0);  // GO is self-clearing
  CHECK(r.rd(kCtl, 46) == (Timer::kHld | Timer::kClksrc));
}

TEST_CASE("timer clock mode: TSTAT toggles at every event (50% duty)", "[periph][timer]") {
  Rig r;
  r.wr(kPer, 4, 0);
  r.wr(kCtl, kRunInternal | Timer::kClockMode, 10);
  CHECK_FALSE(r.tstat(19));
  CHECK(r.tstat(20));
  CHECK(r.tstat(29));
  CHECK_FALSE(r.tstat(30));
  CHECK_FALSE(r.tstat(39));
  CHECK(r.tstat(40));
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 20}, {c30::core::kTint0, 30}, {c30::core::kTint0, 40}});
}

TEST_CASE("timer HLD = 0 freezes the counter, HLD = 1 resumes without reset", "[periph][timer]") {
  Rig r;
  r.wr(kPer, 10, 0);
  r.wr(kCtl, kRunInternal, 0);           // ticks at 2, 4, 6, 8: counter 4 at cycle 9
  r.wr(kCtl, Timer::kClksrc, 9);          // HLD = 0
  CHECK(r.rd(kCnt, 9) == 4);
  CHECK(r.rd(kCnt, 100) == 4);
  CHECK(r.timer.next_event_cycle() == c30::periph::kNever);
  r.wr(kCtl, Timer::kHld | Timer::kClksrc, 100);  // resume: ticks at 102, 104, ...
  CHECK(r.rd(kCnt, 101) == 4);
  CHECK(r.rd(kCnt, 102) == 5);
  CHECK(r.rd(kCnt, 112) == 10);
  CHECK(r.timer.next_event_cycle() == 114);
  r.timer.advance_to(114);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 114}});
}

TEST_CASE("timer GO resets the counter and restarts, GO without HLD is ignored", "[periph][timer]") {
  Rig r;
  r.wr(kPer, 10, 0);
  r.wr(kCtl, kRunInternal, 0);
  CHECK(r.rd(kCnt, 15) == 7);
  r.wr(kCtl, kRunInternal, 15);  // restart
  CHECK(r.rd(kCnt, 16) == 0);
  CHECK(r.rd(kCnt, 17) == 1);
  CHECK(r.timer.next_event_cycle() == 37);  // 15 + 2 * 11
  r.wr(kCtl, Timer::kGo | Timer::kClksrc, 20);  // GO with HLD = 0: hold, no reset
  CHECK(r.rd(kCnt, 30) == 2);
  CHECK(r.log.events.empty());
}

TEST_CASE("timer counter and period writes take effect at once", "[periph][timer]") {
  Rig r;
  r.wr(kPer, 10, 0);
  r.wr(kCtl, kRunInternal, 0);
  r.wr(kCnt, 8, 10);  // ticks 12 -> 9, 14 -> 10, 16 -> reset
  CHECK(r.timer.next_event_cycle() == 16);
  r.timer.advance_to(16);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 16}});
  r.wr(kPer, 1, 17);  // ticks 18 -> 1, 20 -> reset
  r.timer.advance_to(24);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 16}, {c30::core::kTint0, 20}, {c30::core::kTint0, 24}});
}

TEST_CASE("timer period 0 raises TINT on every tick", "[periph][timer]") {
  Rig r;
  r.wr(kCtl, kRunInternal, 0);
  r.timer.advance_to(7);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 2}, {c30::core::kTint0, 4}, {c30::core::kTint0, 6}});
}

TEST_CASE("timer kResetOnMatch: event every `period` ticks", "[periph][timer]") {
  Rig r(TimerMatch::kResetOnMatch);
  r.wr(kPer, 4, 0);
  r.wr(kCtl, kRunInternal, 10);
  CHECK(r.rd(kCnt, 16) == 3);
  CHECK(r.rd(kCnt, 18) == 0);  // never reads 4
  r.timer.advance_to(26);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 18}, {c30::core::kTint0, 26}});
}

TEST_CASE("timer external clock counts rising TCLK edges (inverted with INV)", "[periph][timer]") {
  Rig r;
  r.wr(kPer, 2, 0);
  r.wr(kCtl, Timer::kFunc | Timer::kGo | Timer::kHld, 0);  // CLKSRC = 0: external
  CHECK(r.timer.next_event_cycle() == c30::periph::kNever);
  CHECK_FALSE(r.timer.tclk_is_output());
  r.timer.advance_to(1000);
  CHECK(r.rd(kCnt, 1000) == 0);  // no edges, no counting
  uint64_t c = 1000;
  auto pulse = [&] {
    r.timer.set_tclk(true, c += 5);
    r.timer.set_tclk(false, c += 5);
  };
  pulse();
  CHECK(r.rd(kCnt, c) == 1);
  pulse();
  CHECK(r.rd(kCnt, c) == 2);
  CHECK(r.log.events.empty());
  pulse();  // rising edge at 1025: counter equals period -> reset, TINT
  CHECK(r.rd(kCnt, c) == 0);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 1025}});
  CHECK((r.rd(kCtl, c) & Timer::kDatin) == 0);  // pin low now

  // INV = 1: falling edges count. Period 0: every counted edge is an event.
  r.wr(kPer, 0, 2000);
  r.wr(kCtl, Timer::kFunc | Timer::kHld | Timer::kInv, 2000);
  r.log.events.clear();
  r.timer.set_tclk(true, 2010);
  CHECK(r.log.events.empty());
  r.timer.set_tclk(false, 2020);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kTint0, 2020}});
}

TEST_CASE("timer TCLK as general-purpose I/O and as timer output", "[periph][timer]") {
  Rig r;
  // FUNC = 0, I/O = 0: input; DATIN follows the pin.
  CHECK_FALSE(r.timer.tclk_is_output());
  r.timer.set_tclk(true, 5);
  CHECK((r.rd(kCtl, 6) & Timer::kDatin) != 0);
  r.timer.set_tclk(false, 7);
  CHECK((r.rd(kCtl, 8) & Timer::kDatin) == 0);
  // FUNC = 0, I/O = 1: output DATOUT; the host's level is ignored.
  r.wr(kCtl, Timer::kIo | Timer::kDatout, 10);
  CHECK(r.timer.tclk_is_output());
  CHECK(r.timer.tclk_pin(11));
  CHECK(r.rd(kCtl, 11) == (Timer::kIo | Timer::kDatout | Timer::kDatin));
  r.wr(kCtl, Timer::kIo, 12);
  CHECK_FALSE(r.timer.tclk_pin(13));
  // FUNC = 1, internal clock, clock mode, INV: the pin is the inverted TSTAT.
  r.wr(kPer, 0, 20);
  r.wr(kCtl, Timer::kFunc | kRunInternal | Timer::kClockMode | Timer::kInv, 20);
  CHECK(r.timer.tclk_pin(21));  // TSTAT 0, inverted
  CHECK_FALSE(r.tstat(21));
  CHECK(r.tstat(22));  // first event at 22
  CHECK_FALSE(r.timer.tclk_pin(22));
  CHECK((r.rd(kCtl, 22) & Timer::kDatin) == 0);
}

TEST_CASE("timer 1 sits at 0x808030 and raises TINT1, reserved addresses fault", "[periph][timer]") {
  c30::core::Bus bus;
  Timer t1(1);
  c30::test::IrqLog log;
  t1.attach(bus);
  t1.set_interrupt_sink(log.sink());
  bus.write(0x808038, 2, 0);
  bus.write(0x808030, kRunInternal, 0);
  CHECK(bus.read(0x808034, 2) == 1);
  t1.advance_to(6);
  CHECK(log.events == std::vector<Irq>{{c30::core::kTint1, 6}});
  CHECK_FALSE(bus.has_faults());
  bus.read(0x808031, 7);
  bus.write(0x80802C, 1, 7);
  CHECK(bus.take_faults().size() == 2);
}
