// The cycle model's segment memo (core/timing_memo.hpp) changes no answer:
// machines with and without it retire every instruction at the same cycle,
// with the same stalls, cache statistics and final state, on programs built
// to leave the remembered paths in every way the memo has to notice (a
// data-dependent branch, external accesses with wait states, a bus-control
// write, a cache clear, a DMA transfer). Each test also checks that the memo
// was used, and left, so that it cannot pass with the memo idle.
#include "run_program.hpp"

#include <array>
#include <cstdio>
#include <iterator>
#include <random>
#include <string>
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

// Loops that never idle: the memo's segments start at drains (timing_memo.hpp).
// An RPTS dot product (a drain at RPTS and at the loop's BR), and a loop
// from external memory with the cache on whose body has a data-dependent
// branch, a call, register conflicts (an AR loaded and used at once),
// external data with wait states and a DB loop.
const char* kDotLoop = R"(
        .text
start:  ldp   pa
top:    ldi   @pa, ar0
        ldi   @pb, ar1
        ldf   0.0, r0
        ldf   0.0, r2
        rpts  15
        mpyf3 *ar0++, *ar1++, r0
||      addf3 r0, r2, r2
        addf  r0, r2
        br    top
pa:     .word a
pb:     .word b
        .data
a:      .float 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5
b:      .float 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0
)";

const char* kExternalLoop = R"(
        .sect ".ext"
start:  ldp   xw
        ldi   @stk, sp
        or    800h, st           ; cache on
loop:   addi  1, r5
        ldi   @px, ar2           ; a register conflict: used at once
        ldi   *ar2, r0           ; external data: wait states
        addi  r5, r0
        sti   r0, *ar2
        tstb  2, r5
        bz    even
        call  sub
even:   ldi   2, ar4
inner:  mpyi  3, r6
        db    ar4, inner
        br    loop
sub:    ldi   @px, ar3
        ldi   *+ar3(1), r1
        rets
stk:    .word 0809f00h
px:     .word xw
xw:     .word 0, 0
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

const std::vector<uint64_t> kWakeStops = {777u, 5'000u, 12'345u, 40'000u, 2'000'000u};

Trace run(const std::string& source, bool memo, bool observed, c30::core::PipelineModel::MemoCounts* counts = nullptr,
          const std::vector<uint64_t>& stops = kWakeStops) {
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
  for (uint64_t stop : stops) {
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

namespace {
// Runs `source` with and without the memo, step by step and in batches, and
// checks that they agree; returns the memo's counts of each way.
std::array<c30::core::PipelineModel::MemoCounts, 2> compare_memo(const std::string& source,
                                                                 const std::vector<uint64_t>& stops) {
  std::array<c30::core::PipelineModel::MemoCounts, 2> counts;
  for (const bool observed : {false, true}) {
    INFO((observed ? "step by step" : "batches"));
    const Trace with = run(source, true, observed, &counts[observed], stops);
    const Trace without = run(source, false, observed, nullptr, stops);
    check_same(with, without);
  }
  return counts;
}
}  // namespace

TEST_CASE("the timing memo gives the rules' cycles on loops that never idle", "[core][memo]") {
  for (const char* source : {kDotLoop, kExternalLoop}) {
    for (const auto& counts : compare_memo(source, {3u, 101u, 1'000u, 7'777u, 30'001u, 100'000u})) {
      // The loop closes on a drain's start state: after the first rounds
      // nearly everything is replayed.
      CHECK(counts.replayed > 10 * counts.recorded);
    }
  }
}

namespace {

// A random program that loops for ever: blocks of random data instructions
// (register and indirect memory operands in RAM and external memory, AR and
// DP loads used at once, stores, parallel pairs), each ended by a random
// kind of control (a branch on a counter's bits, a call, RPTS, a DB loop, a
// delayed branch with its slots, RPTB, or none), from internal RAM or from
// external memory with the cache on or off.
std::string random_loop_program(std::mt19937& rng) {
  auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const char* data_ops[] = {
      "addi  r%d, r%d",         "subi  r%d, r%d",       "mpyi  r%d, r%d",       "xor   r%d, r%d",
      "addf  r%d, r%d",         "mpyf  r%d, r%d",       "ldi   *ar0++(1), r%d", "ldf   *+ar1(2), r%d",
      "addi  *ar2, r%d",        "sti   r%d, *ar1++(1)", "sti   r%d, *ar2",      "ldi   @pr, ar0",
      "ldi   @px, ar2",         "ldp   pr",             "lsh   1, r%d",         "cmpi  r%d, r%d",
      "mpyf3 *ar0++(1), *ar1++(1), r0\n||      addf3 r0, r2, r2", "ldi   *ar3, r%d",
  };
  const bool external = pick(3) != 0;
  std::string src = external ? "        .sect \".ext\"\n" : "        .text\n";
  src += "start:  ldp   pr\n        ldi   @stk, sp\n";
  if (external && pick(2)) src += "        or    800h, st\n";
  src += "        ldi   @px, ar3\nloop:   addi  1, r5\n        ldi   @pr, ar0\n        ldi   @pr, ar1\n"
         "        ldi   @px, ar2\n";
  const int blocks = 2 + pick(5);
  char line[160];
  for (int b = 0; b < blocks; ++b) {
    std::snprintf(line, sizeof line, "b%d:\n", b);
    src += line;
    for (int i = 1 + pick(4); i > 0; --i) {
      const int r1 = pick(8), r2 = pick(8);
      std::snprintf(line, sizeof line, data_ops[pick(static_cast<int>(std::size(data_ops)))], r1, r2);
      src += "        " + std::string(line) + "\n";
    }
    const int next = b + 1;
    switch (pick(7)) {
      case 0: std::snprintf(line, sizeof line, "        tstb  %d, r5\n        bnz   b%d\n", 1 << pick(3), next); break;
      case 1: std::snprintf(line, sizeof line, "        call  sub\n"); break;
      case 2: std::snprintf(line, sizeof line, "        rpts  %d\n        addi  1, r6\n", pick(5)); break;
      case 3: std::snprintf(line, sizeof line, "        ldi   %d, ar4\nd%d:     mpyi  3, r7\n        db    ar4, d%d\n", pick(3), b, b); break;
      case 4: std::snprintf(line, sizeof line, "        bd    b%d\n        addi  1, r4\n        ldi   *ar3, r3\n        subi  r5, r4\n", next); break;
      case 5: std::snprintf(line, sizeof line, "        ldi   %d, rc\n        rptb  e%d\n        addi  2, r6\ne%d:     xor   r6, r7\n", pick(3), b, b); break;
      default: line[0] = 0; break;
    }
    src += line;
  }
  std::snprintf(line, sizeof line, "b%d:     br    loop\n", blocks);
  src += line;
  src += "sub:    ldi   *ar3, r1\n        rets\n"
         "stk:    .word 0809f00h\npr:     .word 0809c00h\npx:     .word xd\nxd:     .word 5, 6, 7\n"
         "        .data\n        .space 512\n";
  return src;
}

}  // namespace

TEST_CASE("the timing memo gives the rules' cycles on random programs that never idle", "[core][memo]") {
  std::mt19937 rng(20261215);
  const std::vector<uint64_t> stops = {5u, 333u, 4'000u, 25'000u};
  uint64_t replayed = 0;
  for (int program = 0; program < 40; ++program) {
    const std::string source = random_loop_program(rng);
    INFO("program " << program << ":\n" << source);
    for (const auto& counts : compare_memo(source, stops)) replayed += counts.replayed;
  }
  CHECK(replayed > 0);
}

TEST_CASE("the timing memo is off from the DMA's first register write: a synchronised DMA under a loop that never idles",
          "[core][memo]") {
  // The DMA synchronises on timer 0: it latches the timer's event at the
  // timer's own cycle and asks the model about the cycles after it, which can
  // lie before the wake of the segment the memo is replaying (a crossed
  // drain's completion). Found by a review: with the memo turned off only at
  // the DMA's first question, the CPU's CALL pushes to the external stack and
  // its fetches, in a segment replayed before, held no reservations, and the
  // DMA (and its DINT, and R6) came earlier than the rules say.
  const std::string source = R"(
        .sect ".vectors"
        .word start
        .space 10
        .word dint               ; DINT, vector 11
        .sect ".ext"
start:  ldp   stk
        ldi   @stk, sp
        ldi   @t0, ar0
        ldi   289, r0
        sti   r0, *+ar0(8)
        ldi   2C0h, r0
        sti   r0, *ar0           ; timer 0 running
        ldi   @dma, ar1
        ldi   @src, r0
        sti   r0, *+ar1(4)
        ldi   @dst, r0
        sti   r0, *+ar1(6)
        ldi   1, r0
        sti   r0, *+ar1(8)       ; one word
        ldi   @ie0, ie           ; EDINT, and TINT0 for the DMA (bit 24)
        or    2000h, st
        ldi   @ctl, r0           ; TCINT | TC | SYNC = read | INCDST | INCSRC | START
        sti   r0, *ar1
loop:   call  sub
        br    loop
sub:    addi  1, r7
        rets
dint:   ldi   r7, r6
        reti
stk:    .word 01000h             ; the stack in external memory
t0:     .word 0808020h
dma:    .word 0808000h
src:    .word 02000h
dst:    .word 0809c00h
ie0:    .word 01000400h
ctl:    .word 0D53h
)";
  compare_memo(source, {5'000u, 20'000u});
}
