// Differential testing (diffgen.hpp): a seeded few hundred random programs,
// each compiled at -O0, -O1 and -O2 and run on the emulator, must leave every
// global word and main's value exactly as the C30-arithmetic oracle computes
// them. `cc_difftest N` (tests/bench) runs thousands.
#include <catch2/catch.hpp>

#include "diffrun.hpp"

using namespace c30::cc::diff;

TEST_CASE("differential: random programs agree bit for bit with the oracle", "[differential]") {
  constexpr uint64_t kPrograms = 250;
  int skipped = 0;
  for (uint64_t seed = 1; seed <= kPrograms; ++seed) {
    const Generated g = generate(seed);
    for (int level : {0, 1, 2}) {
      const Verdict v = check(g, level);
      if (v.skipped) { ++skipped; continue; }
      INFO(v.report);
      REQUIRE(v.pass);
    }
  }
  CHECK(skipped < 10);
}
