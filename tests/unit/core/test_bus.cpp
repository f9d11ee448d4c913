// The bus's plain-external fast path (Bus::plain_external): it must agree with
// the general read/write path and classify() wherever it answers, and refuse
// every page where an access could do more than touch the word.
#include <catch2/catch.hpp>

#include "core/bus.hpp"

namespace {

using c30::core::Access;
using c30::core::Bus;
using c30::core::Resource;

struct NullDevice : c30::core::Device {
  uint32_t read(uint32_t, uint64_t) override { return 0x1234; }
  void write(uint32_t, uint32_t, uint64_t) override {}
};

}  // namespace

TEST_CASE("plain external pages share the storage and timing of the general path", "[core][bus]") {
  Bus bus;
  Access where;
  uint32_t* w = bus.plain_external(0x001234, where);
  REQUIRE(w != nullptr);
  CHECK(where.resource == Resource::kPrimaryBus);
  CHECK(where.wait_states == bus.classify(0x001234).wait_states);
  CHECK(where.wait_states == 7);  // reset: SWW = 11, WTCNT = 7
  *w = 0xCAFE;
  CHECK(bus.read(0x001234, 0) == 0xCAFE);
  bus.write(0x001235, 0xBEEF, 0);
  CHECK(*bus.plain_external(0x001235, where) == 0xBEEF);
  CHECK(bus.word_storage(0x001234) == w);  // the predecoded records compare against it
}

TEST_CASE("a bus-control write changes the wait states the fast path reports", "[core][bus]") {
  Bus bus;
  Access where;
  REQUIRE(bus.plain_external(0x002000, where));
  CHECK(where.wait_states == 7);
  bus.write(Bus::kPrimaryBusControl, 0x00000008u | (2u << 5), 0);  // SWW = 01 (WTCNT only), WTCNT = 2
  REQUIRE(bus.plain_external(0x002000, where));
  CHECK(where.wait_states == bus.classify(0x002000).wait_states);
  CHECK(where.wait_states == 2);
}

TEST_CASE("pages with a device, unpopulated words or other resources are not plain", "[core][bus]") {
  c30::core::BusConfig cfg;
  cfg.primary_memory = {{0x000000, 0x0017FF}};  // ends inside page 0x001000
  Bus bus(cfg);
  Access where;
  CHECK(bus.plain_external(0x000800, where) != nullptr);
  CHECK(bus.plain_external(0x001000, where) == nullptr);  // partly populated
  CHECK(bus.plain_external(0x005000, where) == nullptr);  // unpopulated
  CHECK(bus.plain_external(0x809800, where) == nullptr);  // internal RAM has its own path
  CHECK(bus.plain_external(0x808064, where) == nullptr);  // peripheral bus

  Bus expansion;
  REQUIRE(expansion.plain_external(0x800010, where) != nullptr);  // cached as plain first
  NullDevice dev;
  expansion.attach({0x800FF0, 0x800FFF}, &dev);  // same page: the cache must not answer
  CHECK(expansion.plain_external(0x800010, where) == nullptr);
  CHECK(expansion.read(0x800FF0, 0) == 0x1234);
}

namespace {

// Answers its own address and a tag, and counts accesses; wait states as given.
struct TaggedDevice : c30::core::Device {
  TaggedDevice(uint32_t tag_bits, uint8_t ready_states) : tag(tag_bits), ready(ready_states) {}
  uint32_t read(uint32_t address, uint64_t) override {
    ++reads;
    return tag | (address & 0xFFFF);
  }
  void write(uint32_t address, uint32_t value, uint64_t) override {
    ++writes;
    last_write = address ^ value;
  }
  uint8_t ready_wait_states() const override { return ready; }
  uint32_t tag;
  uint8_t ready;
  unsigned reads = 0, writes = 0;
  uint32_t last_write = 0;
};

}  // namespace

// The device window (the last device reached, for the next access in its
// range) must answer exactly as the device search and classify() do.
TEST_CASE("repeated device accesses reach the same device with the same timing", "[core][bus]") {
  Bus bus;
  TaggedDevice mailbox(0xA0000000u, 0), slow(0xB0000000u, 3), wide(0xC0000000u, 0);
  bus.attach({0x804000, 0x8042FF}, &mailbox);  // the expansion bus, one page
  bus.attach({0x804300, 0x8043FF}, &slow);     // next to it, own wait states
  bus.attach({0x700FF0, 0x701010}, &wide);     // across a page boundary: never windowed
  for (int round = 0; round < 3; ++round) {
    for (uint32_t a : {0x804000u, 0x804100u, 0x8042FFu, 0x804300u, 0x8043FFu, 0x804400u, 0x700FF0u, 0x701010u,
                       0x804001u}) {
      INFO("address " << std::hex << a << " round " << round);
      Access where;
      const uint32_t v = bus.read(a, 0, &where);
      const Access expected = bus.classify(a);
      CHECK(where.resource == expected.resource);
      CHECK(where.wait_states == expected.wait_states);
      if (a == 0x804400u) {  // past both devices: unmapped, reported
        CHECK(v == 0);
        CHECK_FALSE(where.device);
        CHECK(bus.has_faults());
        bus.take_faults();
        continue;
      }
      CHECK(where.device);
      const uint32_t tag = a >= 0x804300u && a <= 0x8043FFu ? 0xB0000000u : a >= 0x804000u ? 0xA0000000u : 0xC0000000u;
      CHECK(v == (tag | (a & 0xFFFF)));
    }
    // Writes take the same way.
    bus.write(0x804200, 0x55, 0);
    CHECK(mailbox.last_write == (0x804200u ^ 0x55u));
    bus.write(0x804310, 0x66, 0);
    CHECK(slow.last_write == (0x804310u ^ 0x66u));
  }
  CHECK(mailbox.reads == 12);
  CHECK(slow.reads == 6);
  CHECK(wide.reads == 6);
  // A bus-control write changes the timing the window reports. SWW = 00:
  // the device's RDY alone; SWW = 01, WTCNT = 2: the count alone.
  struct Setting {
    uint32_t control;
    uint8_t mailbox, slow;  // wait states expected at each device
  };
  for (const Setting& c : {Setting{0, 0, 3}, Setting{(2u << 5) | (1u << 3), 2, 2}}) {
    INFO("expansion bus control " << std::hex << c.control);
    bus.read(0x804311, 0, nullptr);  // the window holds the slow device, timed before the write
    bus.write(Bus::kExpansionBusControl, c.control, 0);
    for (uint32_t a : {0x804310u, 0x804311u, 0x804000u, 0x804001u}) {
      Access where;
      bus.read(a, 0, &where);
      CHECK(where.wait_states == (a >= 0x804300u ? c.slow : c.mailbox));
    }
  }
}
