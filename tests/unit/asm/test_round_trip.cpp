// The round trip over the whole table: for >= 1,000,000 random legal words
// (seeded), disassemble at the word's address, assemble that text at the same
// address, and require the same word. Two families of words cannot come back
// because GNU's assembler rules (which c30as follows) never produce them:
//   * G-format indirect with a displacement mode and d = 0 (*+AR0(0)):
//     GNU emits d = 0 as mode 0x18 *ARn (c30-facts.md §4.2);
//   * short-float immediates with exponent -8 other than 0x8000: the
//     disassembler prints them all as 0.0 (docs/fidelity.md F2), which is 0x8000.
// For those the test requires exactly that canonical word instead.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <sstream>

#include "asm/assembler.hpp"
#include "asm/canonical.hpp"
#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"
#include "isa/indirect_modes.hpp"
#include "isa/instruction_table.hpp"

using namespace c30;

namespace {

struct SplitMix64 {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

std::size_t iterations() {
  if (const char* env = std::getenv("C30_PROPERTY_ITERATIONS")) {
    const long n = std::strtol(env, nullptr, 10);
    if (n > 0) return static_cast<std::size_t>(n) * 10;  // the property scale is per operand pair elsewhere
  }
  return 1'000'000;
}

}  // namespace

TEST_CASE("disassemble -> assemble gives the word back for random legal words of every row", "[asm][round-trip]") {
  const auto table = isa::instruction_table();
  SplitMix64 rng{0xC30A5A5Aull};
  const std::size_t wanted = iterations();
  std::size_t legal = 0, canonicalised = 0, failures = 0, tries = 0;
  std::vector<std::size_t> per_row(table.size(), 0);
  std::ostringstream report;
  while (legal < wanted && tries < wanted * 8) {
    ++tries;
    const uint64_t r = rng.next();
    // Half the words fill a random row's free bits, half are any 32 bits.
    uint32_t word = static_cast<uint32_t>(r >> 32);
    if (r & 1) {
      const auto& row = table[static_cast<std::size_t>((r >> 1) % table.size())];
      word = row.match | (word & ~row.mask);
    }
    const isa::DecodedInstruction d = isa::decode(word);
    if (!d.legal()) continue;
    ++legal;
    ++per_row[isa::row_index(*d.row)];
    const uint32_t address = static_cast<uint32_t>(rng.next()) & 0xFFFFFFu;
    isa::DisassemblyOptions options;
    options.address = address;
    const std::string text = isa::disassemble(d, options);
    const uint32_t expected = as::canonical_word(d);
    if (expected != word) ++canonicalised;
    const as::LineAssembly back = as::assemble_line(text, address, 7);
    if (!back.ok() || back.words.size() != 1 || back.words[0] != expected) {
      if (++failures <= 20) {
        report << std::hex << "0x" << word << " at 0x" << address << ": '" << text << "' -> "
               << (back.ok() && !back.words.empty() ? "0x" + [&] { std::ostringstream s; s << std::hex << back.words[0]; return s.str(); }() : back.error)
               << " (expected 0x" << expected << ")\n";
      }
    }
  }
  INFO(report.str());
  CHECK(failures == 0);
  CHECK(legal >= wanted);
  for (std::size_t i = 0; i < table.size(); ++i) {
    INFO("row " << i << " " << table[i].mnemonic << " never drawn");
    CHECK(per_row[i] > 0);
  }
  WARN("round trip: " << legal << " legal words, " << canonicalised << " compared with their GNU-canonical form");
}
