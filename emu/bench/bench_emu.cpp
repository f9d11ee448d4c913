// Emulated instructions per second, functional and cycle mode, on three
// kernels (issue: emulator benchmark): (a) a dot product with RPTS and
// MPYF3 || ADDF3 in internal RAM, (b) a branchy integer kernel, (c) code in
// external memory with wait states and the cache enabled.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "asm/assembler.hpp"
#include "asm/object_writer.hpp"
#include "link/linker.hpp"
#include "sim/machine.hpp"

namespace {

const char* kMap = R"(
MEMORY {
  EXT:  origin = 0x001000, length = 0x1000
  RAM0: origin = 0x809800, length = 0x400
  RAM1: origin = 0x809C00, length = 0x400
}
SECTIONS {
  .text: > RAM0
  .data: > RAM1
  .ext:  > EXT
}
)";

// Runs forever; the benchmark stops it by cycle budget.
const char* kDot = R"(
        .text
start:  ldp   pa
top:    ldi   @pa, ar0
        ldi   @pb, ar1
        ldf   0.0, r0
        ldf   0.0, r2
        rpts  62
        mpyf3 *ar0++, *ar1++, r0
||      addf3 r0, r2, r2
        addf  r0, r2
        br    top
pa:     .word a
pb:     .word b
        .data
a:      .float 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5
        .float 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5
        .float 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5
        .float 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5, 1.5, -2.25, 3.0, 0.5
b:      .float 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0
        .float 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0
        .float 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0
        .float 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0, 0.25, 1.0, -1.0, 2.0
)";

// Collatz steps: compares, conditional branches, shifts, adds.
const char* kBranchy = R"(
        .text
start:  ldi   27, r1
next:   ldi   r1, r0
loop:   cmpi  1, r0
        beq   done
        tstb  1, r0
        bnz   odd
        lsh   -1, r0
        br    loop
odd:    mpyi  3, r0
        addi  1, r0
        br    loop
done:   addi  2, r1
        and   0ffh, r1
        br    next
)";

const char* kExternal = R"(
        .sect ".ext"
start:  or    800h, st           ; cache on
        ldi   0, r0
loop:   addi  1, r0
        subi  1, r1
        xor   r0, r1
        lsh   1, r1
        br    loop
)";

c30::coff::File build(const char* src) {
  auto r = c30::as::assemble_source(src, "bench.asm", {});
  if (!r.ok()) throw std::runtime_error("bench kernel does not assemble");
  c30::link::Options o;
  o.command_file = kMap;
  auto l = c30::link::link({{"bench.obj", c30::as::to_coff(r.program)}}, o);
  if (!l.executable) throw std::runtime_error("bench kernel does not link");
  return *l.executable;
}

void run_kernel(benchmark::State& state, const char* src, c30::sim::Mode mode) {
  const c30::coff::File exe = build(src);
  c30::sim::MachineConfig cfg;
  cfg.mode = mode;
  c30::sim::Machine m(cfg);
  std::string error;
  m.load(exe, error);
  uint64_t instructions = 0;
  for (auto _ : state) {
    const uint64_t before = m.cpu().instructions();
    m.run_until(m.cycle() + 1'000'000);
    instructions += m.cpu().instructions() - before;
  }
  state.counters["instr/s"] = benchmark::Counter(static_cast<double>(instructions), benchmark::Counter::kIsRate);
  state.counters["CPI"] = static_cast<double>(m.cycle()) / static_cast<double>(m.cpu().instructions());
}

}  // namespace

BENCHMARK_CAPTURE(run_kernel, dot_functional, kDot, c30::sim::Mode::kFunctional)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_kernel, dot_cycle, kDot, c30::sim::Mode::kCycle)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_kernel, branchy_functional, kBranchy, c30::sim::Mode::kFunctional)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_kernel, branchy_cycle, kBranchy, c30::sim::Mode::kCycle)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_kernel, external_functional, kExternal, c30::sim::Mode::kFunctional)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(run_kernel, external_cycle, kExternal, c30::sim::Mode::kCycle)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
