// Throughput of the arithmetic library's hot operations: what the emulator's
// execute stage pays per float instruction. Operands are drawn from a fixed
// table of varied values so the branches see realistic data.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdint>
#include <random>

#include "arith/float_ops.hpp"

namespace {

// A power of two (cheap wrap-around), and large enough that the host's
// branch predictor cannot learn the sequence: with 4096 entries an AMD EPYC
// did, and data-dependent branches looked free (2026-12-14).
constexpr size_t kTable = 65536;

struct Operands {
  std::array<c30::Extended, kTable> f;
  std::array<uint32_t, kTable> i;
  Operands() {
    std::mt19937_64 rng(0xC30);
    for (size_t k = 0; k < kTable; ++k) {
      // Exponents within +-20 of 0 keep most results in range, as real code does.
      const auto e = static_cast<int8_t>(static_cast<int>(rng() % 41) - 20);
      f[k] = c30::Extended{e, static_cast<uint32_t>(rng())};
      i[k] = static_cast<uint32_t>(rng());
    }
  }
};

const Operands& operands() {
  static const Operands ops;
  return ops;
}

template <c30::Extended (*Op)(c30::Extended, c30::Extended, uint32_t&)>
void binary_float(benchmark::State& state) {
  const auto& ops = operands();
  uint32_t st = 0;
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Op(ops.f[k & (kTable - 1)], ops.f[(k + 1) & (kTable - 1)], st));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}

// The dependency the emulator's dot-product kernel (bench_emu (a)) has: each
// MPYF3 || ADDF3 adds the previous product into one accumulator, so every
// ADDF waits for the one before it. Time per item is the floor of that
// kernel's time per emulated instruction with this arithmetic, whatever the
// emulator around it costs (docs/performance.md, "What bounds the kernels").
void dot_chain(benchmark::State& state) {
  const auto& ops = operands();
  uint32_t st_m = 0, st_a = 0;
  c30::Extended acc{0, 0}, product{-128, 0};
  size_t k = 0;
  for (auto _ : state) {
    acc = c30::addf(acc, product, st_a);
    product = c30::mpyf(ops.f[k & (kTable - 1)], ops.f[(k + 1) & (kTable - 1)], st_m);
    // Keep the sum in range: the kernel's data do not let it overflow either.
    if ((k & 63) == 63) acc = c30::Extended{-128, 0};
    ++k;
  }
  benchmark::DoNotOptimize(acc);
  state.SetItemsProcessed(state.iterations());
}

// One-operand conversions: FLOAT reads the integer table, FIX the float one.
template <typename Op>
void conversion(benchmark::State& state, Op op) {
  const auto& ops = operands();
  uint32_t st = 0;
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(op(ops, k & (kTable - 1), st));
    ++k;
  }
  state.SetItemsProcessed(state.iterations());
}

void float_conversion(benchmark::State& state) {
  conversion(state, [](const Operands& o, size_t i, uint32_t& st) { return c30::float_(o.i[i], st); });
}

void fix_conversion(benchmark::State& state) {
  conversion(state, [](const Operands& o, size_t i, uint32_t& st) { return c30::fix(o.f[i], st); });
}

}  // namespace

BENCHMARK(binary_float<c30::addf>)->Name("ADDF");
BENCHMARK(binary_float<c30::mpyf>)->Name("MPYF");
BENCHMARK(dot_chain)->Name("MPYF||ADDF chain");
BENCHMARK(float_conversion)->Name("FLOAT");
BENCHMARK(fix_conversion)->Name("FIX");

BENCHMARK_MAIN();
