// The long round-trip sweep of the benchmark run (the CI test does 1 M):
// N random 32-bit words; every legal one must disassemble and reassemble to
// itself (or to its documented GNU-canonical form: asm/canonical.hpp).
// Usage: roundtrip_sweep [N]   (default 100000000). Prints progress and a summary.
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "asm/assembler.hpp"
#include "asm/canonical.hpp"
#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"

int main(int argc, char** argv) {
  const unsigned long long n = argc > 1 ? std::strtoull(argv[1], nullptr, 0) : 100'000'000ull;
  uint64_t x = 0x5EEDC30ull;
  unsigned long long legal = 0, failures = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (unsigned long long i = 0; i < n; ++i) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const auto word = static_cast<uint32_t>(x >> 32);
    const auto d = c30::isa::decode(word);
    if (!d.legal()) continue;
    ++legal;
    const uint32_t address = static_cast<uint32_t>(x) & 0xFFFFFFu;
    c30::isa::DisassemblyOptions o;
    o.address = address;
    const std::string text = c30::isa::disassemble(d, o);
    const auto back = c30::as::assemble_line(text, address, 7);
    if (!back.ok() || back.words.size() != 1 || back.words[0] != c30::as::canonical_word(d)) {
      if (++failures <= 20) std::printf("FAIL 0x%08X at 0x%06X: '%s'\n", word, address, text.c_str());
    }
    if ((i + 1) % 10'000'000ull == 0) {
      std::printf("%llu words, %llu legal, %llu failures\n", i + 1, legal, failures);
      std::fflush(stdout);
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("round-trip sweep: %llu words, %llu legal, %llu failures, %.1f s (%.0f legal words/s)\n", n, legal,
              failures, s, static_cast<double>(legal) / s);
  return failures ? 1 : 0;
}
