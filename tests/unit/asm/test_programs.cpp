// A substantial program (FIR, FFT bit-reversal and butterfly, parallel dot
// product) checked word by word, and every relocation, against words derived
// by hand from c30-facts.md (tests/asm/programs/*.words).
#include <catch2/catch.hpp>

#include <map>
#include <sstream>

#include "asm_test_util.hpp"
#include "coff/coff.hpp"

using namespace c30::as;

namespace {

struct ExpectedWord {
  std::string section;
  uint32_t offset = 0;
  uint32_t word = 0;
  std::string relocation;  // "" or e.g. "R_REL24"
  std::string symbol;
  int line = 0;
};

std::vector<ExpectedWord> read_words(const std::string& path) {
  std::vector<ExpectedWord> out;
  std::istringstream in(test::read_text(path));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream f(line);
    ExpectedWord w;
    std::string offset, word;
    if (!(f >> w.section >> offset >> word)) continue;
    w.offset = static_cast<uint32_t>(std::stoul(offset, nullptr, 16));
    w.word = static_cast<uint32_t>(std::stoul(word, nullptr, 16));
    f >> w.relocation >> w.symbol;
    w.line = number;
    out.push_back(w);
  }
  return out;
}

std::string relocation_name(uint16_t type) {
  switch (type) {
    case c30::coff::kRelRel24: return "R_REL24";
    case c30::coff::kRelPcrWord: return "R_PCRWORD";
    case c30::coff::kRelLong: return "R_RELLONG";
    case c30::coff::kRelPartLs16: return "R_PARTLS16";
    case c30::coff::kRelPartMs8: return "R_PARTMS8";
    case c30::coff::kRelWord: return "R_RELWORD";
    default: return "?";
  }
}

}  // namespace

TEST_CASE("dsp_kernels.asm: every word and relocation as derived by hand", "[asm][program]") {
  const std::string dir = test::test_dir() + "/programs/";
  const Result r = assemble_file(dir + "dsp_kernels.asm", {});
  INFO(test::diagnostics_text(r));
  REQUIRE(r.ok());
  CHECK(r.diagnostics.all().empty());
  const auto expected = read_words(dir + "dsp_kernels.words");
  REQUIRE(expected.size() == 49);
  std::map<std::string, std::size_t> counted;
  for (const auto& e : expected) {
    INFO("dsp_kernels.words:" << e.line);
    const Section* section = nullptr;
    for (const auto& s : r.program.sections) {
      if (s.name == e.section) section = &s;
    }
    REQUIRE(section != nullptr);
    REQUIRE(e.offset < section->words.size());
    CHECK(section->words[e.offset] == e.word);
    const Relocation* reloc = nullptr;
    for (const auto& rel : section->relocations) {
      if (rel.offset == e.offset) reloc = &rel;
    }
    if (e.relocation.empty()) {
      CHECK(reloc == nullptr);
    } else {
      REQUIRE(reloc != nullptr);
      CHECK(relocation_name(reloc->type) == e.relocation);
      CHECK(r.program.symbols[static_cast<std::size_t>(reloc->symbol)].name == e.symbol);
    }
    ++counted[e.section];
  }
  for (const auto& s : r.program.sections) {
    if (s.uninitialized) continue;
    INFO(s.name);
    CHECK(s.words.size() == counted[s.name]);  // no word left unchecked
  }
  CHECK(r.program.sections[2].name == ".bss");
  CHECK(r.program.sections[2].size == 16);
}
