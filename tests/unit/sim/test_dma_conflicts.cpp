// docs/fidelity.md T8: in cycle mode a DMA access waits for cycles in which
// the CPU's accesses fill the memory it needs (the DMA has the lowest
// priority, TI-UG 8-3); the CPU is never delayed by the DMA. Functional mode
// and a CPU that leaves the bus alone see the DMA's own timing unchanged
// (one access a cycle, one word every 2, with zero-wait memory: docs/peripherals.md D1).
#include "../core/run_program.hpp"

#include <string>

namespace {

// Code in RAM0. The primary bus is set to zero wait states, a 16-word DMA copy
// from 0x1000 to 0x2000 is started, then the CPU runs an RPTS loop of 101
// reads: from external memory at 0x3000 (`ext`, one primary-bus read every
// cycle) or from RAM1 (`ram`).
std::string program(const char* reader, uint32_t count) {
  return std::string(R"(
        .sect ".vectors"
        .word start
        .text
start:  ldp   pbus
        ldi   @pbus, ar0
        ldi   0, r0
        sti   r0, *ar0            ; SWW = 00: the (zero-wait) RDY only
        ldi   @pdma, ar1
        ldi   @psrc, r0
        sti   r0, *+ar1(4)
        ldi   @pdst, r0
        sti   r0, *+ar1(6)
        ldi   )") + std::to_string(count) + R"(, r0
        sti   r0, *+ar1(8)
        ldi   @ctl, r0
        sti   r0, *ar1            ; INCSRC | INCDST | TC | START = 11
        ldi   @)" + reader + R"(, ar2
        rpts  100
        ldi   *ar2, r2
        rpts  60
        addi  1, r3
        br    $
pbus:   .word 0808064h
pdma:   .word 0808000h
psrc:   .word 01000h
pdst:   .word 02000h
ctl:    .word 0453h
ext:    .word 03000h
ram:    .word 0809d00h
)";
}

struct Result {
  std::vector<c30::periph::DmaAccess> accesses;
  uint64_t conflict_cycles = 0, halt_cycle = 0;
  c30::core::CpuState state;
};

Result run(c30::sim::Mode mode, const char* reader, uint32_t count, bool observed = false) {
  c30::sim::MachineConfig cfg;
  cfg.mode = mode;
  c30::sim::Machine m(cfg);
  m.peripherals().dma().set_access_recording(true);
  std::string error;
  REQUIRE(m.load(c30::test::build(program(reader, count)), error));
  for (uint32_t i = 0; i < 16; ++i) m.bus().poke(0x1000 + i, 0xA000 + i);
  uint64_t steps = 0;
  if (observed) m.set_observer([](void* n, const c30::core::Cpu&) { ++*static_cast<uint64_t*>(n); }, &steps);
  REQUIRE(m.run_until(100'000) == c30::sim::RunEnd::kHalted);
  Result r{m.peripherals().dma().take_accesses(), m.peripherals().dma().conflict_cycles(), m.cycle(), m.cpu().state()};
  for (uint32_t i = 0; i < count; ++i) CHECK(m.bus().peek(0x2000 + i) == 0xA000 + i);
  return r;
}

uint64_t largest_gap(const std::vector<c30::periph::DmaAccess>& a) {
  uint64_t gap = 0;
  for (size_t i = 1; i < a.size(); ++i) gap = std::max(gap, a[i].cycle - a[i - 1].cycle);
  return gap;
}

}  // namespace

TEST_CASE("T8: DMA accesses wait while the CPU reads the same bus every cycle", "[sim][dma][cycles]") {
  const Result quiet = run(c30::sim::Mode::kCycle, "ram", 16);
  const Result busy = run(c30::sim::Mode::kCycle, "ext", 16);
  REQUIRE(quiet.accesses.size() == 32u);
  REQUIRE(busy.accesses.size() == 32u);
  // A CPU on internal RAM leaves the primary bus to the DMA: an access every cycle.
  CHECK(quiet.conflict_cycles == 0u);
  CHECK(largest_gap(quiet.accesses) == 1u);
  // 101 primary-bus reads in a row hold the DMA back for about as long.
  CHECK(busy.conflict_cycles >= 90u);
  CHECK(largest_gap(busy.accesses) >= 90u);
  CHECK(busy.accesses.back().cycle > quiet.accesses.back().cycle + 90);
}

TEST_CASE("T8: the CPU is never delayed by the DMA", "[sim][dma][cycles]") {
  const Result with_dma = run(c30::sim::Mode::kCycle, "ext", 16);
  const Result without = run(c30::sim::Mode::kCycle, "ext", 0);  // counter 0 with TC: nothing to move
  CHECK(without.accesses.empty());
  CHECK(with_dma.halt_cycle == without.halt_cycle);
  CHECK(with_dma.state.r[2].mantissa == without.state.r[2].mantissa);
}

TEST_CASE("T8: functional mode keeps the DMA's own timing", "[sim][dma]") {
  const Result busy = run(c30::sim::Mode::kFunctional, "ext", 16);
  REQUIRE(busy.accesses.size() == 32u);
  CHECK(busy.conflict_cycles == 0u);
  CHECK(largest_gap(busy.accesses) == 1u);
}

TEST_CASE("T8: batched and step-by-step runs give the same DMA timing", "[sim][dma][batches]") {
  for (const char* reader : {"ext", "ram"}) {
    INFO(reader);
    const Result fast = run(c30::sim::Mode::kCycle, reader, 16), slow = run(c30::sim::Mode::kCycle, reader, 16, true);
    REQUIRE(fast.accesses.size() == slow.accesses.size());
    for (size_t i = 0; i < fast.accesses.size(); ++i) CHECK(fast.accesses[i].cycle == slow.accesses[i].cycle);
    CHECK(fast.conflict_cycles == slow.conflict_cycles);
    CHECK(fast.halt_cycle == slow.halt_cycle);
    CHECK(fast.state == slow.state);
  }
}

TEST_CASE("an IF bit the program sets synchronises the DMA as an INTn pulse does", "[sim][dma]") {
  // docs/peripherals.md: the DMA's events are interrupts, a software-forced one
  // (IF 0 -> 1, TI-UG 7-32) included; the count stayed at 3 before.
  const char* source = R"(
        .sect ".vectors"
        .word start
        .text
start:  ldp   pdma
        ldi   @pdma, ar1
        ldi   @psrc, r0
        sti   r0, *+ar1(4)
        ldi   @pdst, r0
        sti   r0, *+ar1(6)
        ldi   3, r0
        sti   r0, *+ar1(8)
        ldi   1, r0
        lsh   16, r0
        ldi   r0, ie              ; the DMA's INT0 enable only (no CPU interrupt)
        ldi   @ctl, r0
        sti   r0, *ar1            ; INCSRC | INCDST | TC | SYNC = 01 | START = 11
        rpts  20
        nop
        ldi   *+ar1(8), r2        ; 3: nothing to wait for yet
        or    1, if               ; INT0 forced: one read may go
        rpts  20
        nop
        ldi   *+ar1(8), r3        ; 2
        or    1, if               ; already set: not a new event
        rpts  20
        nop
        ldi   *+ar1(8), r4        ; 2
        andn  1, if
        or    1, if               ; set again: an event
        rpts  20
        nop
        ldi   *+ar1(8), r5        ; 1
        br    $
pdma:   .word 0808000h
psrc:   .word 0809C00h
pdst:   .word 0809C10h
ctl:    .word 0553h              ; START = 11, INCSRC, INCDST, SYNC = 01, TC
)";
  for (const auto mode : {c30::sim::Mode::kCycle, c30::sim::Mode::kFunctional}) {
    const auto r = c30::test::run_source(source, mode);
    CHECK(r.state.r[2].mantissa == 3u);
    CHECK(r.state.r[3].mantissa == 2u);
    CHECK(r.state.r[4].mantissa == 2u);
    CHECK(r.state.r[5].mantissa == 1u);
  }
}
