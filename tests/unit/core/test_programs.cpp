// Every assembly program in tests/programs runs in both modes: the final state
// must be identical, and the `; expect` lines in the source must hold:
//   ; expect SYMBOL[+N] = 0xWORD      a memory word after the run
//   ; expect Rn = ee:mmmmmmmm         a 40-bit register (or Rn = 0xWORD: bits 31-0)
//   ; expect NAME = 0xWORD            any other register (AR0, ST, ...)
#include "run_program.hpp"

#include <filesystem>
#include <fstream>
#include <regex>
#include <cctype>
#include <sstream>

#include "arith/number_text.hpp"
#include "isa/registers.hpp"

namespace {

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("assembly programs: both modes agree and expectations hold", "[core][programs]") {
  const std::filesystem::path dir = C30_TEST_PROGRAMS;
  size_t programs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".asm") continue;
    ++programs;
    const std::string source = read(entry.path());
    INFO(entry.path().filename().string());
    const auto exe = c30::test::build(source, c30::link::default_command_file().c_str());
    c30::sim::MachineConfig fcfg;
    fcfg.mode = c30::sim::Mode::kFunctional;
    c30::sim::Machine functional(fcfg), cycle;
    const auto f = c30::test::run(functional, exe, 50'000'000);
    const auto c = c30::test::run(cycle, exe, 50'000'000);
    REQUIRE(f.end == c30::sim::RunEnd::kHalted);
    REQUIRE(c.end == c30::sim::RunEnd::kHalted);
    CHECK(f.state == c.state);
    CHECK(f.instructions == c.instructions);
    const std::regex expect(R"(^; expect (\S+) = (\S+)\s*$)");
    std::istringstream lines(source);
    size_t checks = 0;
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (!std::regex_match(line, m, expect)) continue;
      ++checks;
      const std::string what = m[1], want = m[2];
      INFO(line);
      if (auto reg = c30::isa::register_from_name(what)) {
        // Rn as ee:mmmmmmmm (all 40 bits) or 0x... (the integer view, bits 31-0).
        if (*reg < 8 && want.find(':') != std::string::npos) {
          CHECK(c30::format_extended(c.state.r[*reg]) == lower(want));
        } else {
          CHECK(c30::format_word(c.state.get(*reg)) == lower(want));
        }
        continue;
      }
      std::string symbol = what;
      uint32_t offset = 0;
      if (auto plus = what.find('+'); plus != std::string::npos) {
        symbol = what.substr(0, plus);
        offset = static_cast<uint32_t>(std::stoul(what.substr(plus + 1), nullptr, 0));
      }
      const c30::coff::Symbol* s = exe.find_symbol(symbol);
      REQUIRE(s);
      const uint32_t word = cycle.bus().peek(static_cast<uint32_t>(s->value) + offset);
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", word);
      CHECK(std::string(hex) == want);
    }
    CHECK(checks > 0);
  }
  CHECK(programs >= 2);
}
