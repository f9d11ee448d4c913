// bench_lab: wall time of 10 s of simulated time of the default experiment
// (adaptive, 5 kg, trajectory A held after 3 s), one core, best of N runs:
// the DSP-in-the-loop run in cycle and functional mode, with the per-function
// profiler, and the host-native run (the plant alone). Figures: docs/performance.md.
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
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  ExperimentConfig base;
  base.duration = 10.0;
  base.plots = false;
  base.profile = false;
  struct Case {
    const char* name;
    ExperimentConfig config;
  };
  ExperimentConfig functional = base, native = base;
  functional.mode = "functional";
  native.link = "native";
  const Case cases[] = {{"DSP-in-the-loop, cycle mode", base},
                        {"DSP-in-the-loop, functional mode", functional},
                        {"host-native controller (plant only)", native}};
  std::printf("%-40s %10s %14s\n", "10 s of simulated time", "wall [s]", "x real time");
  for (const Case& c : cases) {
    const double wall = best_wall(c.config, repeats);
    std::printf("%-40s %10.3f %14.1f\n", c.name, wall, c.config.duration / wall);
  }
  return 0;
}
