// What a run comes to: tracking errors, torque peaks, DSP cycles against the
// budget, deadline misses and overruns. Written as JSON (summary.json), as a
// readable table, and the per-sample rows as CSV (samples.csv).
#pragma once

#include <array>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "host/lab/config.hpp"
#include "host/lab/experiment.hpp"

namespace c30::lab {

struct JointSummary {
  double rms_e = 0, max_e = 0;    // |q_r − q| [rad; m]
  double rms_ed = 0, max_ed = 0;  // |q_r' − q'| [rad/s; m/s]
  double max_tau = 0;             // peak |τ| [N·m; N]
};

struct RunSummary {
  std::string controller, link;
  uint32_t samples = 0;
  std::array<JointSummary, 4> joints{};
  uint64_t cycles_min = 0, cycles_max = 0;  // busy cycles per sample (post to IDLE)
  double cycles_mean = 0;
  uint64_t reply_cycles_max = 0;            // post to doorbell
  uint64_t cycles_per_sample = 0;           // the budget (sample period in DSP cycles); 0: no DSP (native)
  double budget_used_max = 0;               // cycles_max / cycles_per_sample
  double clock_mhz = 0;                     // instruction cycles per µs
  uint32_t deadline_misses = 0, overruns = 0, status_reports = 0;
  uint64_t late_replies = 0;
  uint64_t unexpected_replies = 0;
  uint64_t bus_warnings = 0;                // unmapped or reserved addresses used (once per address)
  bool diverged = false;
  std::string dsp_stopped;                  // why the DSP stopped during a sample ("" if it did not)
  double first_miss_t = -1;                 // [s], −1: none
  double wall_seconds = 0, realtime_factor = 0;
};

RunSummary summarise(const ExperimentConfig& config, const RunResult& run);
nlohmann::json to_json(const RunSummary& s);
void write_table(std::ostream& out, const RunSummary& s, const ExperimentConfig& config);
void write_samples_csv(std::ostream& out, const RunResult& run);
void write_incidents(std::ostream& out, const RunResult& run);

}  // namespace c30::lab
