// Serial ports (c30-facts.md §3.5) with the timing model of
// emu/periph/serial_port.hpp. Standard rig: transmit timer period 1, pulse
// mode, started at cycle 0 -> timer events (bit edges) at 4, 8, 12, ...
// A word written at cycle 5 loads at edge 8 (XRDY 0 -> 1, XINT) and its n
// bits shift out on the next n edges: delivered at 8 + 4n.
#include <catch2/catch.hpp>

#include "core/bus.hpp"
#include "core/cpu.hpp"
#include "periph/peripherals.hpp"
#include "periph/serial_port.hpp"
#include "periph_test.hpp"

using c30::periph::SerialPort;
using c30::test::Irq;

namespace {

constexpr uint32_t kBase = SerialPort::kBase0;
constexpr uint32_t kGcr = kBase + SerialPort::kGlobalControl;
constexpr uint32_t kTimCtl = kBase + SerialPort::kTimerControl;
constexpr uint32_t kTimCnt = kBase + SerialPort::kTimerCounter;
constexpr uint32_t kTimPer = kBase + SerialPort::kTimerPeriod;
constexpr uint32_t kDxr = kBase + SerialPort::kDxr;
constexpr uint32_t kDrr = kBase + SerialPort::kDrr;
constexpr uint32_t kTxTimerRun = SerialPort::kTimerGo | SerialPort::kTimerHld | SerialPort::kTimerClksrc;
constexpr uint32_t kEnable = SerialPort::kXreset | SerialPort::kRreset | SerialPort::kXclksrce | SerialPort::kXint |
                             SerialPort::kRint;

struct Rig {
  c30::core::Bus bus;
  SerialPort port{0};
  c30::test::IrqLog log;
  Rig() {
    port.attach(bus);
    port.set_interrupt_sink(log.sink());
  }
  uint32_t rd(uint32_t a, uint64_t c) { return bus.read(a, c); }
  void wr(uint32_t a, uint32_t v, uint64_t c) { bus.write(a, v, c); }
  uint32_t gcr(uint64_t c) { return rd(kGcr, c); }
  void start(unsigned len_code, uint32_t timer_control = kTxTimerRun, uint32_t extra = 0) {
    wr(kTimPer, 1, 0);
    wr(kTimCtl, timer_control, 0);
    wr(kGcr, kEnable | SerialPort::xlen(len_code) | SerialPort::rlen(len_code) | extra, 0);
  }
};

bool bit(uint32_t v, uint32_t mask) { return (v & mask) != 0; }

}  // namespace

TEST_CASE("serial reset state: transmitter and receiver in reset, ready and empty", "[periph][serial]") {
  Rig r;
  CHECK(r.gcr(0) == (SerialPort::kXrdy | SerialPort::kXsrempty));
  CHECK(r.port.next_event_cycle() == c30::periph::kNever);
  r.wr(kDxr, 0x55, 1);  // XRESET = 0: stored, not sent
  CHECK(r.gcr(2) == (SerialPort::kXrdy | SerialPort::kXsrempty));
  CHECK(r.rd(kDxr, 2) == 0x55);
  r.port.advance_to(10000);
  CHECK_FALSE(r.port.host_receive().has_value());
  CHECK(r.log.events.empty());
}

TEST_CASE("serial loopback of 8/16/24/32-bit words with XRDY/RRDY and interrupts", "[periph][serial]") {
  const unsigned code = GENERATE(0u, 1u, 2u, 3u);
  const unsigned bits = 8 * (code + 1);
  const uint64_t done = 8 + 4 * bits;
  const uint32_t expected = bits == 32 ? 0xDEADBEEFu : 0xDEADBEEFu & ((1u << bits) - 1);
  Rig r;
  r.port.set_loopback(true);
  r.start(code);
  CHECK(r.gcr(4) == (kEnable | SerialPort::xlen(code) | SerialPort::rlen(code) | SerialPort::kXrdy |
                     SerialPort::kXsrempty));
  r.wr(kDxr, 0xDEADBEEF, 5);
  uint32_t g = r.gcr(5);
  CHECK_FALSE(bit(g, SerialPort::kXrdy));
  CHECK(bit(g, SerialPort::kXsrempty));
  CHECK(r.port.next_event_cycle() == 8);
  g = r.gcr(7);
  CHECK_FALSE(bit(g, SerialPort::kXrdy));
  g = r.gcr(8);  // loaded into the shifter
  CHECK(bit(g, SerialPort::kXrdy));
  CHECK_FALSE(bit(g, SerialPort::kXsrempty));
  CHECK_FALSE(bit(g, SerialPort::kRrdy));
  g = r.gcr(done - 1);
  CHECK_FALSE(bit(g, SerialPort::kRrdy));
  CHECK_FALSE(bit(g, SerialPort::kXsrempty));
  g = r.gcr(done);
  CHECK(bit(g, SerialPort::kRrdy));
  CHECK(bit(g, SerialPort::kXsrempty));
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kXint0, 8}, {c30::core::kRint0, done}});
  CHECK(r.rd(kDrr, done + 1) == expected);
  CHECK_FALSE(bit(r.gcr(done + 1), SerialPort::kRrdy));
  CHECK(r.port.next_event_cycle() == c30::periph::kNever);
}

TEST_CASE("serial back-to-back words, receive shifter full and DRR refill", "[periph][serial]") {
  Rig r;
  r.port.set_loopback(true);
  r.start(0);
  r.wr(kDxr, 0x11, 5);  // loads at 8, done at 40
  r.wr(kDxr, 0x22, 9);  // waits in DXR; loads at 40, done at 72
  CHECK_FALSE(bit(r.gcr(39), SerialPort::kXrdy));
  CHECK(bit(r.gcr(40), SerialPort::kXrdy));
  CHECK_FALSE(bit(r.gcr(40), SerialPort::kXsrempty));
  const uint32_t g = r.gcr(72);
  CHECK(bit(g, SerialPort::kRrdy));
  CHECK(bit(g, SerialPort::kRsrfull));  // 0x22 waits: DRR not read yet
  CHECK(bit(g, SerialPort::kXsrempty));
  CHECK(r.rd(kDrr, 80) == 0x11);
  CHECK(bit(r.gcr(80), SerialPort::kRrdy));  // 0x22 moved in
  CHECK_FALSE(bit(r.gcr(80), SerialPort::kRsrfull));
  CHECK(r.rd(kDrr, 81) == 0x22);
  CHECK_FALSE(bit(r.gcr(81), SerialPort::kRrdy));
  // At edge 40 the first word is delivered (RINT), then the second loads (XINT).
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kXint0, 8},
                                         {c30::core::kRint0, 40},
                                         {c30::core::kXint0, 40},
                                         {c30::core::kRint0, 80}});
  CHECK(r.port.overruns() == 0);
}

TEST_CASE("serial clock mode: one bit per rising edge (every other timer event)", "[periph][serial]") {
  Rig r;
  r.port.set_loopback(true);
  r.start(0, kTxTimerRun | SerialPort::kTimerClockMode);  // events 4, 8, ...; rising at 4, 12, 20, ...
  CHECK(bit(r.rd(kTimCtl, 4), SerialPort::kTimerTstat));
  CHECK_FALSE(bit(r.rd(kTimCtl, 8), SerialPort::kTimerTstat));
  r.wr(kDxr, 0x3C, 9);  // loads at 12, 8 bits at 20 ... 76
  r.port.advance_to(200);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kXint0, 12}, {c30::core::kRint0, 76}});
  CHECK(r.rd(kDrr, 200) == 0x3C);
}

TEST_CASE("serial host collection and injection", "[periph][serial]") {
  Rig r;
  r.start(1);  // 16 bits, no loopback
  r.wr(kDxr, 0xCAFE, 5);
  r.port.advance_to(100);
  auto w = r.port.host_receive();
  REQUIRE(w.has_value());
  CHECK(w->value == 0xCAFE);
  CHECK(w->cycle == 72);
  CHECK_FALSE(r.port.host_receive().has_value());
  CHECK_FALSE(bit(r.gcr(100), SerialPort::kRrdy));  // nothing looped back

  r.port.host_send(0x12345678, 150);  // RLEN 16
  CHECK(bit(r.gcr(150), SerialPort::kRrdy));
  CHECK(r.log.of(c30::core::kRint0) == std::vector<Irq>{{c30::core::kRint0, 150}});
  CHECK(r.rd(kDrr, 151) == 0x5678);
  r.port.host_send(1, 160);
  r.port.host_send(2, 161);  // waits in the receive shifter
  r.port.host_send(3, 162);  // lost
  CHECK(r.port.overruns() == 1);
  CHECK(bit(r.gcr(163), SerialPort::kRsrfull));
}

TEST_CASE("serial XRESET/RRESET clear the transmitter and receiver", "[periph][serial]") {
  Rig r;
  r.port.set_loopback(true);
  r.start(0);
  r.wr(kDxr, 1, 5);
  r.wr(kDxr, 2, 9);
  r.wr(kGcr, kEnable & ~SerialPort::kXreset, 20);  // abort both words
  CHECK(r.gcr(21) == ((kEnable & ~SerialPort::kXreset) | SerialPort::kXrdy | SerialPort::kXsrempty));
  r.port.advance_to(200);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kXint0, 8}});
  r.port.host_send(7, 210);
  CHECK(bit(r.gcr(211), SerialPort::kRrdy));
  r.wr(kGcr, kEnable & ~(SerialPort::kXreset | SerialPort::kRreset), 220);
  CHECK_FALSE(bit(r.gcr(221), SerialPort::kRrdy));
}

TEST_CASE("serial timer registers and XTINT", "[periph][serial]") {
  Rig r;
  r.wr(kTimPer, 0x00030001, 0);  // transmit period 1, receive period 3
  CHECK(r.rd(kTimPer, 0) == 0x00030001);
  const uint32_t both = kTxTimerRun | (kTxTimerRun << SerialPort::kReceiveTimerShift);
  r.wr(kTimCtl, both, 0);
  CHECK(r.rd(kTimCtl, 1) == ((both & ~(SerialPort::kTimerGo | (SerialPort::kTimerGo << 6)))));
  CHECK(r.rd(kTimCnt, 2) == 0x00010001);
  CHECK(r.rd(kTimCnt, 4) == 0x00020000);
  CHECK(r.rd(kTimCnt, 6) == 0x00030001);
  CHECK(r.rd(kTimCnt, 8) == 0x00000000);  // tx event at 8, rx event at 8
  r.wr(kGcr, SerialPort::kXtint | SerialPort::kRtint, 9);
  CHECK(r.port.next_event_cycle() == 12);
  r.port.advance_to(16);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kXint0, 12}, {c30::core::kXint0, 16}, {c30::core::kRint0, 16}});
  r.wr(kBase + SerialPort::kTransmitPortControl, 0xFFF, 20);
  CHECK(r.rd(kBase + SerialPort::kTransmitPortControl, 20) == 0x777);
}

TEST_CASE("serial external bit clock", "[periph][serial]") {
  Rig r;
  r.port.set_loopback(true);
  r.port.set_external_clock(10);
  r.wr(kGcr, kEnable & ~SerialPort::kXclksrce, 0);
  r.wr(kDxr, 0x81, 5);  // loads at 10, bits at 20 ... 90
  CHECK(r.port.next_event_cycle() == 10);
  r.port.advance_to(100);
  CHECK(r.log.events == std::vector<Irq>{{c30::core::kXint0, 10}, {c30::core::kRint0, 90}});
}

TEST_CASE("serial port 1 at 0x808050 through Peripherals::connect_loopback", "[periph][serial]") {
  c30::core::Bus bus;
  c30::periph::Peripherals p(bus);
  c30::test::IrqLog log;
  p.set_interrupt_sink(log.sink());
  p.connect_loopback(1);
  bus.write(0x808056, 1, 0);
  bus.write(0x808054, kTxTimerRun, 0);
  bus.write(0x808050, kEnable | SerialPort::xlen(0) | SerialPort::rlen(0), 0);
  bus.write(0x808058, 0x5A, 5);
  CHECK(p.next_event_cycle() == 8);
  p.advance_to(40);
  CHECK(log.events == std::vector<Irq>{{c30::core::kXint1, 8}, {c30::core::kRint1, 40}});
  CHECK(bus.read(0x80805C, 41) == 0x5A);
  CHECK_FALSE(bus.has_faults());
}
