// bench_lab: wall time of 10 s of simulated time of the default experiment
// (adaptive, 5 kg, trajectory A held after 3 s), one core, best of N runs:
// the DSP-in-the-loop run in cycle and functional mode (no profiler), and the
// host-native run (the plant alone). Figures: docs/performance.md.
// Usage: bench_lab [REPEATS] [cycle|functional|native]  (the last: one run only, e.g. under callgrind)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "host/lab/runner.hpp"

namespace {

using namespace c30::lab;

double best_wall(const ExperimentConfig& config, int repeats) {
  double best = 1e30;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const RunResult r = run_controller(config, "adaptive", "");
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.rows.size() != static_cast<size_t>(config.duration / config.sample_period + 0.5) || r.diverged) {
      std::fprintf(stderr, "bench_lab: the run did not complete\n");
      std::exit(1);
    }
    best = std::min(best, wall);
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string first = argc > 1 ? argv[1] : "";
  if (first == "--help" || first == "-h") {
    std::printf("usage: bench_lab [REPEATS] [cycle|functional|native]\n"
                "Wall time of 10 s of simulated time of the default SCARA experiment, best of REPEATS (3),\n"
                "for each run or only the one named. Figures: docs/performance.md.\n");
    return 0;
  }
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::string only = argc > 2 ? argv[2] : "";
  if (!only.empty() && only != "cycle" && only != "functional" && only != "native") {
    std::fprintf(stderr, "bench_lab: error: '%s': expected cycle, functional or native\n", only.c_str());
    return 2;
  }
  ExperimentConfig base;
  base.duration = 10.0;
  base.plots = false;
  base.profile = false;
  struct Case {
    const char* name;
    const char* key;
    ExperimentConfig config;
  };
  ExperimentConfig functional = base, native = base;
  functional.mode = "functional";
  native.link = "native";
  const Case cases[] = {{"DSP-in-the-loop, cycle mode", "cycle", base},
                        {"DSP-in-the-loop, functional mode", "functional", functional},
                        {"host-native controller (plant only)", "native", native}};
  std::printf("%-40s %10s %14s\n", "10 s of simulated time", "wall [s]", "x real time");
  for (const Case& c : cases) {
    if (!only.empty() && only != c.key) continue;
    const double wall = best_wall(c.config, repeats);
    std::printf("%-40s %10.3f %14.1f\n", c.name, wall, c.config.duration / wall);
  }
  return 0;
}
