// Toolchain throughput: decoder and disassembler words/s, assembler lines/s.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "asm/assembler.hpp"
#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"

namespace {

// Legal words from a fixed generator (every table row is reached).
const std::vector<uint32_t>& legal_words() {
  static const std::vector<uint32_t> words = [] {
    std::vector<uint32_t> w;
    uint64_t x = 0xC30C30C30ull;
    while (w.size() < 65536) {
      x = x * 6364136223846793005ull + 1442695040888963407ull;
      const auto word = static_cast<uint32_t>(x >> 32);
      if (c30::isa::decode(word).legal()) w.push_back(word);
    }
    return w;
  }();
  return words;
}

void decode_words(benchmark::State& state) {
  const auto& w = legal_words();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(c30::isa::decode(w[i++ & 0xFFFF]));
  state.SetItemsProcessed(state.iterations());
}

void disassemble_words(benchmark::State& state) {
  const auto& w = legal_words();
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(c30::isa::disassemble(w[i++ & 0xFFFF]));
  state.SetItemsProcessed(state.iterations());
}

void assemble_lines(benchmark::State& state) {
  // A realistic source: the disassembly of legal words, as a program of N lines.
  std::string source = "        .text\n";
  const auto& w = legal_words();
  for (size_t i = 0; i < 4096; ++i) source += "        " + c30::isa::disassemble(w[i]) + "\n";
  for (auto _ : state) {
    auto r = c30::as::assemble_source(source, "bench.asm", {});
    benchmark::DoNotOptimize(r.program.sections.size());
  }
  state.SetItemsProcessed(state.iterations() * 4097);
}

}  // namespace

BENCHMARK(decode_words);
BENCHMARK(disassemble_words);
BENCHMARK(assemble_lines)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
