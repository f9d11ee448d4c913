// Shared helpers of the lab tests: run one case DSP-in-the-loop and summarise.
#pragma once

#include <string>

#include "host/lab/config.hpp"
#include "host/lab/runner.hpp"
#include "host/lab/summary.hpp"

namespace c30::lab::test {

inline ExperimentConfig base_config(const std::string& trajectory, double payload) {
  ExperimentConfig c;
  c.trajectory = trajectory;
  c.payload = payload;
  c.plots = false;
  c.profile = false;
  return c;
}

struct CaseResult {
  RunResult run;
  RunSummary summary;
};

inline CaseResult run_case(const ExperimentConfig& config, const std::string& controller = "adaptive") {
  CaseResult r;
  r.run = run_controller(config, controller, "");
  r.summary = summarise(config, r.run);
  return r;
}

}  // namespace c30::lab::test
