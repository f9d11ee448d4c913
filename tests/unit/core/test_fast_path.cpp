// The unobserved run (Cpu::run_fast and the batched cycle loop, no StepInfo
// for the functional mode) against the observed one (an observer makes
// Machine::run_until go step by step): same state, memory, cycle and
// instruction counts, and in cycle mode the same stall statistics. Also the
// predecoded records: writes to program memory (by the program itself or a
// debugger poke) must take effect at the next fetch.
#include "run_program.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "isa/decoder.hpp"

namespace {

using c30::sim::Machine;
using c30::sim::MachineConfig;
using c30::sim::Mode;
using c30::sim::RunEnd;

void count_step(void* user, const c30::core::Cpu&) { ++*static_cast<uint64_t*>(user); }

struct Snapshot {
  RunEnd end;
  c30::core::CpuState state;
  uint64_t cycle, instructions;
  std::vector<uint32_t> memory;  // internal RAM, then external words 0..0xFFF
  uint64_t stalls, cache_hits, cache_misses;
  c30::core::StepInfo last;  // last_step()
};

Snapshot snapshot(Machine& m, RunEnd end) {
  Snapshot s{end, m.cpu().state(), m.cycle(), m.cpu().instructions(), {}, 0, 0, 0, m.cpu().last_step()};
  for (uint32_t a = c30::core::Bus::kRam0; a < c30::core::Bus::kRam0 + 2 * c30::core::Bus::kRamWords; ++a) {
    s.memory.push_back(m.bus().peek(a));
  }
  for (uint32_t a = 0; a < 0x1000; ++a) s.memory.push_back(m.bus().peek(a));
  s.stalls = m.pipeline().stats().total_stalls();
  s.cache_hits = m.pipeline().stats().cache_hits;
  s.cache_misses = m.pipeline().stats().cache_misses;
  return s;
}

bool same_access(const c30::core::MemoryAccess& a, const c30::core::MemoryAccess& b) {
  return a.address == b.address && a.value == b.value && a.write == b.write && a.where.resource == b.where.resource &&
         a.where.wait_states == b.where.wait_states && a.where.device == b.where.device &&
         a.where.synchronise == b.where.synchronise;
}

// last_step() after a batch against the observed run's: pc, word and row in
// both modes (all a functional batch keeps); in cycle mode every field the
// cycle model, the profiler or a trace may read (all but key_word_head, which
// a batch fills in and step() leaves to the key to build).
void check_same_step(const c30::core::StepInfo& fast, const c30::core::StepInfo& observed, Mode mode) {
  CHECK(fast.pc == observed.pc);
  CHECK(fast.word == observed.word);
  CHECK(fast.row == observed.row);
  if (mode != Mode::kCycle) return;
  CHECK(fast.access_count == observed.access_count);
  for (uint8_t i = 0; i < std::min<uint8_t>(fast.access_count, 4); ++i) {
    INFO("access " << int(i));
    CHECK(same_access(fast.accesses[i], observed.accesses[i]));
  }
  CHECK(fast.access_key == observed.access_key);
  CHECK(fast.registers_written == observed.registers_written);
  CHECK(fast.decode_writes == observed.decode_writes);
  CHECK(fast.address_registers_used == observed.address_registers_used);
  CHECK(fast.wait_cycles == observed.wait_cycles);
  CHECK(fast.interrupt_accesses == observed.interrupt_accesses);
  CHECK(fast.bus_control_write == observed.bus_control_write);
  CHECK(fast.took_branch == observed.took_branch);
  CHECK(fast.interrupt_taken == observed.interrupt_taken);
  CHECK(fast.repeated == observed.repeated);
  CHECK(fast.fetched == observed.fetched);
  CHECK(fast.retired == observed.retired);
  CHECK(fast.fetch_where.resource == observed.fetch_where.resource);
  CHECK(fast.fetch_where.wait_states == observed.fetch_where.wait_states);
}

void check_same(const Snapshot& fast, const Snapshot& observed, Mode mode) {
  CHECK(fast.end == observed.end);
  CHECK(fast.state == observed.state);
  CHECK(fast.cycle == observed.cycle);
  CHECK(fast.instructions == observed.instructions);
  CHECK(fast.memory == observed.memory);
  CHECK(fast.stalls == observed.stalls);
  CHECK(fast.cache_hits == observed.cache_hits);
  CHECK(fast.cache_misses == observed.cache_misses);
  check_same_step(fast.last, observed.last, mode);
}

// Runs `prepare`d machines to each of `stops` (and stops early if the program
// ends), one unobserved and one observed, comparing after every stop.
template <typename Prepare>
void compare_paths(Mode mode, Prepare prepare, const std::vector<uint64_t>& stops) {
  MachineConfig cfg;
  cfg.mode = mode;
  Machine fast(cfg), observed(cfg);
  prepare(fast);
  prepare(observed);
  uint64_t seen = 0;
  observed.set_observer(count_step, &seen);
  for (uint64_t stop : stops) {
    INFO("run_until(" << stop << ")");
    const RunEnd a = fast.run_until(stop);
    const RunEnd b = observed.run_until(stop);
    check_same(snapshot(fast, a), snapshot(observed, b), mode);
    if (a != RunEnd::kCycleLimit || b != RunEnd::kCycleLimit) break;
  }
  CHECK(seen > 0);
}

void compare_source(const std::string& source, const std::vector<uint64_t>& stops,
                    const char* map = c30::test::kRamMap) {
  const c30::coff::File exe = c30::test::build(source, map);
  for (Mode mode : {Mode::kFunctional, Mode::kCycle}) {
    INFO((mode == Mode::kCycle ? "cycle mode" : "functional mode"));
    compare_paths(mode, [&](Machine& m) {
      std::string error;
      REQUIRE(m.load(exe, error));
    }, stops);
  }
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The start of a program that timer 0 interrupts every `period` + 1 cycles
// at `tick` (the program defines tick, stk and t0 = 0808020h), with GIE set.
std::string timer_program(int period) {
  return R"(
        .sect ".vectors"
        .word start
        .space 8
        .word tick               ; TINT0 at vector 9
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   @t0, ar0
        ldi   )" + std::to_string(period) + R"(, r0
        sti   r0, *+ar0(8)       ; period
        ldi   2C0h, r0           ; CLKSRC | HLD | GO
        sti   r0, *ar0
        ldi   100h, ie           ; ETINT0
        or    2000h, st
)";
}

// A timer interrupt every 37 cycles into a main loop that uses the stack,
// delayed branches, RPTB, RPTS, calls, loads and stores to RAM: the batches
// must end exactly where the interrupts and peripheral accesses fall.
const std::string kBusyProgram = timer_program(36) + R"(
        ldi   @buf, ar1
main:   ldi   7, rc
        rptb  blk
        addi  3, r1
        sti   r1, *ar1++(1)
blk:    mpyi  r1, r2
        ldi   @buf, ar1
        rpts  5
        addi  1, r3
        call  sub
        brd   main
        ldi   *ar1, r4
        subi  r4, r6
        xor   r6, r7
sub:    push  r1
        ldi   *ar0, r2           ; read the timer's control register
        pop   r1
        rets
tick:   push  st
        addi  1, r5
        ldi   @t0c, ar2
        ldi   *ar2, r0           ; the timer counter
        pop   st
        reti
stk:    .word 0809f00h
t0:     .word 0808020h
t0c:    .word 0808024h
buf:    .word 0809d00h
)";

}  // namespace

TEST_CASE("fast and observed runs agree on every test program", "[core][fast]") {
  const std::filesystem::path dir = C30_TEST_PROGRAMS;
  size_t programs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".asm") continue;
    ++programs;
    INFO(entry.path().filename().string());
    compare_source(read(entry.path()), {1000, 12345, 50'000'000}, c30::link::default_command_file().c_str());
  }
  CHECK(programs > 0);
}

TEST_CASE("fast and observed runs agree with timer interrupts and peripheral accesses", "[core][fast]") {
  compare_source(kBusyProgram, {1, 17, 100, 1000, 4321, 20'000, 100'000});
}

TEST_CASE("a batch that stops inside a run of single-cycle instructions keeps the last one as last_step()", "[core][fast]") {
  // A timer wakes the program from IDLE every 100 cycles into straight code
  // with a different word at every address (in cycle mode the timing memo
  // answers for it from the second wake on), stopped every 2, 3, 4 and 5
  // cycles through a late period each, so that a batch runs a few of them
  // and ends anywhere in the run: the batch's last_step() is the observed
  // run's (check_same: pc, word and row, in cycle mode all of it).
  std::vector<uint64_t> late_wake = {900};
  for (uint64_t every = 2; every <= 5; ++every) {
    for (uint64_t c = 1000 + 200 * every; c <= 1100 + 200 * every; c += every) late_wake.push_back(c);
  }
  compare_source(timer_program(99) + R"(
wait:   idle
        br    wait
tick:   ldi   1, r0
        addi  2, r0
        ldi   3, r1
        mpyi  r0, r1
        subi  4, r1
        lsh   1, r1
        ldi   r1, r2
        xor   r0, r2
        addi  5, r3
        and   7, r2
        or    8, r3
        ldi   r3, r4
        reti
stk:    .word 0809f00h
t0:     .word 0808020h
)", late_wake);
}

TEST_CASE("fast and observed runs agree on external code with the cache", "[core][fast]") {
  compare_source(R"(
        .sect ".ext"
start:  or    800h, st           ; cache on
        ldi   0, r0
        ldi   50, r1
loop:   addi  1, r0
        subi  1, r1
        bnzd  loop
        lsh   1, r2
        nop
        or    1, r2
        andn  800h, st
        br    $
)", {10, 333, 100'000});
}

TEST_CASE("fast and observed runs agree on RPTS loops that write RC, their own word or take interrupts", "[core][fast]") {
  compare_source(R"(
        .sect ".vectors"
        .word start
        .word isr0
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   1, ie
        ldi   @pbody, ar0
        ldi   @newop, r1
        rpts  9
body:   sti   r1, *ar0           ; stores addi 5, r2 over itself: the held sti still repeats
        rpts  20
        addi  1, r3
        rpts  30
        ldi   r3, rc             ; RC written inside its own loop
        or    2000h, st
        or    1, if              ; INT0 pending during the next loop: taken after it
        rpts  40
        mpyi  3, r4
        andn  2000h, st
        ldi   @buf, ar1
        rpts  63
        addf3 *ar1++(1), r5, r5
        br    $
isr0:   ldi   r4, r6
        reti
newop:  addi  5, r2
pbody:  .word body
stk:    .word 0809f00h
buf:    .word 0809d00h
)", {3, 25, 60, 111, 100'000});
}

TEST_CASE("fast and observed runs agree on random single-cycle instruction streams", "[core][fast]") {
  std::mt19937 rng(20261213);
  for (int program = 0; program < 24; ++program) {
    // 400 random legal words that are not program control (they may still
    // write ST, the ARs, memory, peripherals and their own code).
    std::vector<uint32_t> words;
    while (words.size() < 400) {
      const auto w = static_cast<uint32_t>(rng());
      const auto d = c30::isa::decode(w);
      if (!d.legal()) continue;
      const auto t = d.row->timing;
      if (t != c30::isa::TimingClass::kSingleCycle && t != c30::isa::TimingClass::kInterlockedStore) continue;
      words.push_back(w);
    }
    INFO("program " << program);
    for (Mode mode : {Mode::kFunctional, Mode::kCycle}) {
      INFO((mode == Mode::kCycle ? "cycle mode" : "functional mode"));
      compare_paths(mode, [&](Machine& m) {
        m.bus().poke(0, c30::core::Bus::kRam0);  // reset vector
        for (size_t i = 0; i < words.size(); ++i) {
          m.bus().poke(c30::core::Bus::kRam0 + static_cast<uint32_t>(i), words[i]);
        }
        m.reset();
      }, {50, 301, 2000});
    }
  }
}

namespace {
// The program halts with R0 = `r0` in both modes.
void check_halts_with_r0(const char* src, uint32_t r0) {
  for (Mode mode : {Mode::kFunctional, Mode::kCycle}) {
    INFO((mode == Mode::kCycle ? "cycle mode" : "functional mode"));
    const auto r = c30::test::run_source(src, mode);
    CHECK(r.end == RunEnd::kHalted);
    CHECK(r.state.r[0].mantissa == r0);
  }
}
}  // namespace

TEST_CASE("self-modifying code: a store over a predecoded instruction takes effect", "[core][fast]") {
  // The first pass runs `addi 1`; each pass then stores the word of
  // `addi 16` over it, so the result is 1 + 16 + 16.
  const char* src = R"(
        .text
start:  ldi   0, r0
        ldi   3, r1
        ldp   newop
loop:
patch:  addi  1, r0
        ldi   @newop, r2
        sti   r2, @patch
        subi  1, r1
        bnz   loop
        br    $
newop:  addi  16, r0
)";
  check_halts_with_r0(src, 33u);
  compare_source(src, {5, 20, 10'000});
}

TEST_CASE("self-modifying code: the next instruction rewritten by the one before it", "[core][fast]") {
  const char* src = R"(
        .text
start:  ldi   0, r0
        ldp   newop
        ldi   @newop, r2
        sti   r2, @next
next:   addi  1, r0              ; replaced by addi 5 before it is fetched
        br    $
newop:  addi  5, r0
)";
  for (Mode mode : {Mode::kFunctional, Mode::kCycle}) {
    const auto r = c30::test::run_source(src, mode);
    CHECK(r.state.r[0].mantissa == 5u);
  }
}

TEST_CASE("self-modifying code: a predecoded neighbour rewritten inside a run of single-cycle instructions", "[core][fast]") {
  // Pass 1 predecodes `next` (the store writes the word it already holds);
  // in pass 2 the store just before it writes `addi 5`, and the batch's run
  // of sequential records must see that: 1 + 5.
  const char* src = R"(
        .text
start:  ldi   0, r0
        ldp   orig
        ldi   @orig, r2
        ldi   2, r1
loop:   sti   r2, @next
next:   addi  1, r0
        ldi   @newop, r2
        subi  1, r1
        bnz   loop
        br    $
orig:   addi  1, r0
newop:  addi  5, r0
)";
  check_halts_with_r0(src, 6u);
  compare_source(src, {3, 17, 10'000});
}

TEST_CASE("a debugger poke into running code takes effect at the next fetch", "[core][fast]") {
  const char* src = R"(
        .text
inc:    addi  1, r0
        br    inc
alt:    addi  100, r0
)";
  const auto exe = c30::test::build(src);
  for (Mode mode : {Mode::kFunctional, Mode::kCycle}) {
    MachineConfig cfg;
    cfg.mode = mode;
    Machine m(cfg);
    std::string error;
    REQUIRE(m.load(exe, error));
    m.run_until(1000);
    const uint32_t before = m.cpu().state().r[0].mantissa;
    CHECK(before > 0u);
    const uint32_t inc = exe.find_symbol("inc")->value, alt = exe.find_symbol("alt")->value;
    REQUIRE(m.bus().poke(inc, m.bus().peek(alt)));
    m.run_until(2000);
    const uint32_t after = m.cpu().state().r[0].mantissa;
    CHECK(after > before);
    CHECK((after - before) % 100u == 0u);
  }
}

TEST_CASE("unobserved runs stop at breakpoints as observed ones do", "[core][fast]") {
  const auto exe = c30::test::build(kBusyProgram);
  Machine m;
  std::string error;
  REQUIRE(m.load(exe, error));
  const uint32_t sub = exe.find_symbol("sub")->value;
  m.add_breakpoint(sub);
  CHECK(m.run_until(1'000'000) == RunEnd::kBreakpoint);
  CHECK(m.cpu().state().pc == sub);
  m.clear_breakpoints();
  CHECK(m.run_until(m.cycle() + 1000) == RunEnd::kCycleLimit);
}

TEST_CASE("a step that ended on a breakpoint can step off it", "[core][fast]") {
  const auto exe = c30::test::build(R"(
        .text
start:  ldi   1, r0
next:   ldi   2, r0
        br    $
)");
  Machine m;
  std::string error;
  REQUIRE(m.load(exe, error));
  const uint32_t next = exe.find_symbol("next")->value;
  m.add_breakpoint(next);
  CHECK(m.step() == RunEnd::kCycleLimit);  // onto the breakpoint: not reported yet
  REQUIRE(m.cpu().state().pc == next);
  const uint64_t cycle = m.cycle();
  CHECK(m.step() == RunEnd::kBreakpoint);  // reported now, nothing run
  CHECK(m.cycle() == cycle);
  CHECK(m.step() == RunEnd::kCycleLimit);  // then run
  CHECK(m.cpu().state().r[0].mantissa == 2u);
  REQUIRE(m.load(exe, error));
  CHECK(m.step() == RunEnd::kCycleLimit);
  m.step_over_breakpoint();  // a debugger resuming from there
  CHECK(m.step() == RunEnd::kCycleLimit);
  CHECK(m.cpu().state().pc == next + 1);
  CHECK(m.cpu().state().r[0].mantissa == 2u);
}

TEST_CASE("a program running through memory keeps a bounded store of predecoded records", "[core][fast]") {
  // Zero words decode as ABSF R0, R0: from 0x1000 the CPU walks 300 K words of
  // external memory, 290 pages of records, more than the store keeps (one word
  // a cycle in functional mode; 1 + 7 reset wait states a fetch in cycle mode).
  for (Mode mode : {Mode::kFunctional, Mode::kCycle}) {
    INFO((mode == Mode::kCycle ? "cycle mode" : "functional mode"));
    MachineConfig cfg;
    cfg.mode = mode;
    Machine m(cfg);
    std::string error;
    REQUIRE(m.load(c30::test::build("        .text\nstart:  br    1000h\n"), error));
    REQUIRE(m.run_until(mode == Mode::kCycle ? 8 * 300'000 : 300'000) == RunEnd::kCycleLimit);
    CHECK(m.cpu().predecoded_pages() <= c30::core::PredecodeStore::kMaxPages);
    CHECK(m.cpu().state().pc > 0x1000u + 290'000u);  // and it kept running
    CHECK(m.cpu().instructions() > 290'000u);
  }
}
