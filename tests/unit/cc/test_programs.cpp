// Every tests/cc/*.c program: compiled at -O0, -O1 and -O2, run on the emulator;
// main returns 0 when all its own checks pass (a nonzero value names the check).
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cc_test.hpp"

using namespace c30::cc::test;

namespace {
std::vector<std::filesystem::path> programs() {
  std::vector<std::filesystem::path> v;
  for (const auto& e : std::filesystem::directory_iterator(C30CC_TEST_PROGRAMS))
    if (e.path().extension() == ".c") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST_CASE("tests/cc programs return 0 at -O2, -O1 and -O0", "[programs]") {
  const auto files = programs();
  REQUIRE(files.size() >= 1);
  for (const auto& f : files) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    for (int level : {2, 1, 0}) {
      DYNAMIC_SECTION(f.filename().string() << " -O" << level) {
        Outcome o = run_c(s.str(), level, c30::sim::Mode::kFunctional, 50'000'000, f.string());
        INFO(o.log);
        REQUIRE(o.built);
        CHECK(o.end == c30::sim::RunEnd::kHalted);
        CHECK(o.exit_code == 0);
      }
    }
  }
}

TEST_CASE("a program runs the same in cycle mode", "[programs]") {
  Outcome o = run_c("int f(int x) { return x * 3 + 1; } int main(void) { return f(4) - 13; }", 1, c30::sim::Mode::kCycle);
  INFO(o.log);
  REQUIRE(o.built);
  CHECK(o.end == c30::sim::RunEnd::kHalted);
  CHECK(o.exit_code == 0);
}
