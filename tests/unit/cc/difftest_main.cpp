// cc_difftest [COUNT [FIRST_SEED]]: the differential tester's long run (the
// bench job runs thousands; ctest runs a few hundred). Prints the first
// failure's program and report; exit status 1 when any program disagrees.
#include <cstdio>
#include <cstdlib>

#include "diffrun.hpp"

int main(int argc, char** argv) {
  const uint64_t count = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 3000;
  const uint64_t first = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100000;
  uint64_t pass = 0, fail = 0, skipped = 0, cycles = 0;
  for (uint64_t seed = first; seed < first + count; ++seed) {
    const auto g = c30::cc::diff::generate(seed);
    for (int level : {0, 1, 2}) {
      const auto v = c30::cc::diff::check(g, level);
      if (v.skipped) { ++skipped; continue; }
      cycles += v.cycles;
      if (v.pass) { ++pass; continue; }
      if (fail++ == 0) std::printf("%s\n", v.report.c_str());
      else std::printf("seed %llu -O%d fails\n", static_cast<unsigned long long>(seed), level);
    }
  }
  std::printf("cc_difftest: %llu programs from seed %llu: %llu runs agree, %llu disagree, %llu skipped; %llu emulated cycles\n",
              static_cast<unsigned long long>(count), static_cast<unsigned long long>(first),
              static_cast<unsigned long long>(pass), static_cast<unsigned long long>(fail),
              static_cast<unsigned long long>(skipped), static_cast<unsigned long long>(cycles));
  return fail ? 1 : 0;
}
