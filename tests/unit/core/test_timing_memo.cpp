// The cycle model's segment memo (core/timing_memo.hpp) changes no answer:
// machines with and without it retire every instruction at the same cycle,
// with the same stalls, cache statistics and final state, on programs built
// to leave the remembered paths in every way the memo has to notice (a
// data-dependent branch, external accesses with wait states, a bus-control
// write, a cache clear, a DMA transfer). Each test also checks that the memo
// was used, and left, so that it cannot pass with the memo idle.
#include "run_program.hpp"

#include <array>
#include <vector>

namespace {

using c30::sim::Machine;
using c30::sim::MachineConfig;
using c30::sim::Mode;
using c30::sim::RunEnd;

// A timer interrupt wakes the program from IDLE every 200 cycles (the
// controller's sample, in small). The handler's path depends on the wake
// count: every fourth wake it reads and writes an external word (wait
// states) and leaves by a delayed branch (its slots run in a batch's plain
// run); the others multiply, and every eighth of those toggles a wait
// state bit of the primary bus control register; every sixteenth wake sets
// ST.CC (clears the cache). Code runs from external memory with the cache
// on; in four wakes of every eight the handler turns it off (ST.CE) at the
// same instruction for all, so that the same path runs both ways and only
// the keys' cache bits tell the two apart.
const char* kWakeProgram = R"(
        .sect ".vectors"
        .word start
        .space 8
        .word tick               ; TINT0 at vector 9
        .sect ".ext"
start:  ldp   stk
        ldi   @stk, sp
        or    800h, st           ; cache on
        ldi   @t0, ar0
        ldi   199, r0
        sti   r0, *+ar0(8)       ; period
        ldi   2C0h, r0           ; CLKSRC | HLD | GO
        sti   r0, *ar0
        ldi   100h, ie           ; ETINT0
        or    2000h, st
        ldi   0, r5
wait:   idle
        cmpi  WAKES, r5
        blt   wait
        andn  2000h, st
        br    $
tick:   push  st
        push  r0
        push  ar1
        addi  1, r5
        ldi   r5, r0
        and   4, r0
        lsh   9, r0              ; CE (ST bit 11) when bit 2 of the wake count is set
        xor   r0, st             ; the cache off in those wakes, until POP ST
        ldi   r5, r0
        and   3, r0
        bnz   other
        ldi   @xword, ar1
        ldi   *ar1, r0           ; external: wait states
        addi  1, r0
        sti   r0, *ar1
        bd    done
        addi  2, r7              ; the delay slots
        subi  1, r7
        xor   r5, r7
other:  mpyi  3, r6
        ldi   r5, r0
        and   7, r0
        cmpi  6, r0
        bne   done
        ldi   @pbc, ar1
        ldi   *ar1, r0
        xor   20h, r0            ; one wait state more or less (WTCNT)
        sti   r0, *ar1
done:   ldi   r5, r0
        and   15, r0
        cmpi  13, r0
        bne   out
        or    1000h, st          ; CC: clear the cache
out:    pop   ar1
        pop   r0
        pop   st
        reti
xword:  .word 0
stk:    .word 0809f00h
t0:     .word 0808020h
pbc:    .word 0808064h
)";

// Every step's completion cycle and stalls, and the final statistics.
struct Trace {
  std::vector<uint64_t> cycles;
  std::vector<std::array<uint16_t, 7>> stalls;
  RunEnd end = RunEnd::kCycleLimit;
  c30::core::CpuState state;
  uint64_t total_stalls = 0, hits = 0, misses = 0;
};

struct Observed {
  Machine* machine;
  Trace* trace;
};

void observe(void* user, const c30::core::Cpu& cpu) {
  auto& o = *static_cast<Observed*>(user);
  o.trace->cycles.push_back(cpu.cycle());
  const auto& s = o.machine->pipeline().last_stalls();
  o.trace->stalls.push_back({s[0], s[1], s[2], s[3], s[4], s[5], s[6]});
}

Trace run(const std::string& source, bool memo, bool observed, c30::core::PipelineModel::MemoCounts* counts = nullptr) {
  MachineConfig cfg;
  cfg.mode = Mode::kCycle;
  cfg.timing_memo = memo;
  Machine m(cfg);
  std::string error;
  REQUIRE(m.load(c30::test::build(source), error));
  Trace t;
  Observed o{&m, &t};
  if (observed) m.set_observer(observe, &o);
  // Stops in the middle of handlers too: a run may end inside a segment.
  for (uint64_t stop : {777u, 5'000u, 12'345u, 40'000u, 2'000'000u}) {
    t.end = m.run_until(stop);
    t.cycles.push_back(m.cycle());
    const auto& s = m.pipeline().last_stalls();  // idle here, mostly: the last instruction's before the idle
    t.stalls.push_back({s[0], s[1], s[2], s[3], s[4], s[5], s[6]});
    if (t.end != RunEnd::kCycleLimit) break;
  }
  t.state = m.cpu().state();
  t.total_stalls = m.pipeline().stats().total_stalls();
  t.hits = m.pipeline().stats().cache_hits;
  t.misses = m.pipeline().stats().cache_misses;
  if (counts) *counts = m.pipeline().memo_counts();
  return t;
}

void check_same(const Trace& with, const Trace& without) {
  CHECK(with.end == without.end);
  CHECK(with.state == without.state);
  CHECK(with.cycles == without.cycles);
  CHECK(with.stalls == without.stalls);
  CHECK(with.total_stalls == without.total_stalls);
  CHECK(with.hits == without.hits);
  CHECK(with.misses == without.misses);
}

std::string with_wakes(std::string source, int wakes) {
  const auto at = source.find("WAKES");
  source.replace(at, 5, std::to_string(wakes));
  return source;
}

}  // namespace

TEST_CASE("the timing memo gives the rules' cycles on paths that change every way it must notice", "[core][memo]") {
  const std::string source = with_wakes(kWakeProgram, 120);
  for (const bool observed : {false, true}) {
    INFO((observed ? "step by step" : "batches"));
    c30::core::PipelineModel::MemoCounts counts;
    const Trace with = run(source, true, observed, &counts);
    const Trace without = run(source, false, observed);
    REQUIRE(with.end == RunEnd::kHalted);
    check_same(with, without);
    CHECK(counts.replayed > counts.recorded);  // the common path repeats
    CHECK(counts.rebuilds > 0);                // and the others leave it
  }
}

TEST_CASE("the timing memo stays off once the DMA asks for the CPU's reservations", "[core][memo]") {
  // The same program, with a DMA block copy in internal RAM started at the
  // tenth wake and running while the handlers do.
  std::string source = with_wakes(kWakeProgram, 60);
  const std::string start_dma = R"(
        cmpi  10, r5
        bne   nodma
        ldi   @dma, ar1
        ldi   @src, r0
        sti   r0, *+ar1(4)
        ldi   @dst, r0
        sti   r0, *+ar1(6)
        ldi   200, r0
        sti   r0, *+ar1(8)
        ldi   453h, r0           ; TC | INCSRC | INCDST | START run
        sti   r0, *ar1
nodma:  ldi   r5, r0
        and   3, r0)";
  const auto at = source.find("        ldi   r5, r0\n        and   3, r0");
  source.replace(at, std::string("        ldi   r5, r0\n        and   3, r0").size(), start_dma);
  source += "dma:    .word 0808000h\nsrc:    .word 0809800h\ndst:    .word 0809a00h\n";
  c30::core::PipelineModel::MemoCounts counts;
  const Trace with = run(source, true, false, &counts);
  const Trace without = run(source, false, false);
  REQUIRE(with.end == RunEnd::kHalted);
  check_same(with, without);
  CHECK(counts.replayed > 0);  // before the DMA started
}

TEST_CASE("the timing memo is off with set_memo(false) and counts nothing", "[core][memo]") {
  c30::core::PipelineModel::MemoCounts counts;
  run(with_wakes(kWakeProgram, 20), false, false, &counts);
  CHECK(counts.replayed == 0);
  CHECK(counts.recorded == 0);
}
