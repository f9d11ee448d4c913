// One closed-loop run: the true SCARA plant (host/plant, host/sim) and a
// controller behind a ControllerLink, exchanging one sample per period.
//
// Per sample k at t_k = k T:
//   1. the sensors read the true state (quantisation, noise; velocity exact or
//      by backward difference of the quantised position);
//   2. the command generator gives q_r, q_r', q_r'' (trajectories A-D);
//   3. the link posts them and gets τ(k) back (DSP cycles measured);
//   4. the plant integrates [t_k, t_k+1) with the torque held: τ(k−1) with the
//      default one-sample delay (the paper's set-up), τ(k) with no delay. A
//      missing reply (deadline miss) keeps the torque held before, as a DAC would.
// docs/experiments.md §"The loop".
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "host/lab/config.hpp"
#include "host/link/controller_link.hpp"

namespace c30::lab {

// The per-sample record (one row of the CSV).
struct SampleRow {
  double t = 0;
  std::array<double, 4> q{}, qd{}, qr{}, qrd{}, qrdd{}, e{}, ed{}, tau{};  // tau: applied over [t, t+T)
  std::array<double, 4> q_meas{}, qd_meas{};
  uint64_t busy_cycles = 0;   // post to IDLE
  uint64_t reply_cycles = 0;  // post to doorbell
  bool missed = false;        // no reply before the next sample
  bool overrun = false;
  uint32_t status = 0;
};

struct Incident {
  double t = 0;
  uint32_t sample = 0;
  uint64_t cycle = 0;
  std::string what;
};

struct RunResult {
  std::string controller;  // adaptive | pid
  std::string link;        // emulator | native
  std::vector<SampleRow> rows;
  std::vector<Incident> incidents;  // deadline misses, overruns, status bits, divergence
  bool diverged = false;            // the plant state left the finite range: the run stopped
  std::string dsp_stopped;          // the DSP stopped while serving a sample (DspStopped): the run stopped; "" if not
  uint64_t cycles_per_sample = 0;   // 0 natively
  uint64_t late_replies = 0;
  uint64_t unexpected_replies = 0;  // replies the protocol has no place for (SampleReply::unexpected)
  uint64_t bus_warnings = 0;        // unmapped or reserved addresses the firmware used (SampleReply::bus_warnings)
  double wall_seconds = 0;
};

// Progress callback: fraction done in [0, 1].
using Progress = std::function<void(double)>;

// Runs `config` with `controller` over `link` (already constructed; configured here).
RunResult run_experiment(const ExperimentConfig& config, const std::string& controller,
                         link::ControllerLink& link, const Progress& progress = {});

}  // namespace c30::lab
