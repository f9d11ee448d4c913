// cc_difftest [COUNT [FIRST_SEED]]: the differential tester's long run (the
// bench job runs thousands; ctest runs a few hundred). Prints the first
// failure's program and report; exit status 1 when any program disagrees.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "diffrun.hpp"

// cc_difftest --emit DIR COUNT FIRST: writes COUNT frozen programs (diffgen.hpp)
// whose -O0 and -O1 results agree, as DIR/diff_<seed>.c.
static int emit(const char* dir, uint64_t count, uint64_t first) {
  c30::cc::diff::GenOptions o;
  o.main_name = "gen_main";
  uint64_t written = 0;
  for (uint64_t seed = first; written < count; ++seed) {
    const auto g = c30::cc::diff::generate(seed, o);
    c30::cc::diff::Model m0, m1;
    m0.locals_in_memory = true;
    const auto w0 = c30::cc::diff::evaluate(g, m0), w1 = c30::cc::diff::evaluate(g, m1);
    if (!w0.ok || w0.words != w1.words || w0.exit_code != w1.exit_code) continue;
    const std::string path = std::string(dir) + "/diff_" + std::to_string(seed) + ".c";
    FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return 2;
    const std::string text = c30::cc::diff::frozen_test(g, w1);
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    ++written;
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[1]) == "--emit")
    return emit(argv[2], std::strtoull(argv[3], nullptr, 10), std::strtoull(argv[4], nullptr, 10));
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
