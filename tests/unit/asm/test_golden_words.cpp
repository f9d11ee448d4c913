// Every ✔ word of c30-facts.md (GNU `as -m30`), table-driven from
// tests/asm/verified_words.txt: each line is assembled at its address and must
// give exactly the listed words.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <sstream>

#include "asm_test_util.hpp"

using namespace c30::as;

namespace {

struct GoldenLine {
  int number = 0;
  uint32_t address = 0;
  std::vector<std::string> expected;  // 8 hex digits each, '?' = any nibble
  std::string source;
};

std::vector<GoldenLine> read_golden(const std::string& path) {
  std::vector<GoldenLine> out;
  std::istringstream in(test::read_text(path));
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    if (const auto semi = line.find(';'); semi != std::string::npos) line.erase(semi);
    std::istringstream fields(line);
    GoldenLine g;
    g.number = number;
    std::string address, word;
    fields >> address;
    g.address = static_cast<uint32_t>(std::strtoul(address.c_str(), nullptr, 16));
    std::streampos before = fields.tellg();
    while (fields >> word && word.size() == 10 && word.rfind("0x", 0) == 0) {
      g.expected.push_back(word.substr(2));
      before = fields.tellg();
    }
    fields.clear();
    fields.seekg(before);
    std::getline(fields, g.source);
    while (!g.source.empty() && g.source.back() == ' ') g.source.pop_back();
    while (!g.source.empty() && g.source.front() == ' ') g.source.erase(0, 1);
    out.push_back(g);
  }
  return out;
}

bool matches(uint32_t word, const std::string& pattern) {
  static const char* kDigits = "0123456789ABCDEF";
  for (int i = 0; i < 8; ++i) {
    const char want = static_cast<char>(std::toupper(static_cast<unsigned char>(pattern[static_cast<std::size_t>(i)])));
    if (want == '?') continue;
    if (kDigits[(word >> (28 - 4 * i)) & 15] != want) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("every verified word of c30-facts.md assembles exactly", "[asm][golden]") {
  const auto lines = read_golden(test::test_dir() + "/verified_words.txt");
  REQUIRE(lines.size() >= 140);
  for (const GoldenLine& g : lines) {
    Options options;
    options.absolute_origin = g.address;
    options.silicon_revision = 7;
    const Result r = test::assemble_text("start .set 0\n " + g.source + "\n", options);
    const auto words = test::words_of(r);
    INFO("verified_words.txt:" << g.number << ": " << g.source << "\n" << test::diagnostics_text(r));
    REQUIRE(r.ok());
    REQUIRE(words.size() == g.expected.size());
    for (std::size_t i = 0; i < words.size(); ++i) {
      INFO("word " << i << " = 0x" << std::hex << words[i] << ", expected 0x" << g.expected[i]);
      CHECK(matches(words[i], g.expected[i]));
    }
  }
}

TEST_CASE("assemble_line gives the same words as the whole assembler", "[asm][golden]") {
  const auto lines = read_golden(test::test_dir() + "/verified_words.txt");
  for (const GoldenLine& g : lines) {
    if (g.source.find("start") != std::string::npos || g.source[0] == '.') continue;
    const LineAssembly a = assemble_line(g.source, g.address);
    INFO(g.source << ": " << a.error);
    REQUIRE(a.ok());
    REQUIRE(a.words.size() == 1);
    CHECK(matches(a.words[0], g.expected[0]));
  }
}
