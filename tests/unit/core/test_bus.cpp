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
