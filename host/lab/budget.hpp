// The DSP cycle budget of a run: which firmware function costs how many
// cycles per sample, the pipeline stalls by cause, and the headroom to the
// sample period; plus a Chrome/Perfetto trace of the first samples and folded
// stacks for flame graphs (the same outputs as c30run --profile).
#pragma once

#include <memory>
#include <ostream>

#include <nlohmann/json.hpp>

#include "coff/coff.hpp"
#include "host/link/dsp_link.hpp"
#include "profile/profiler.hpp"

namespace c30::lab {

class BudgetRecorder {
 public:
  // Attaches to `link`'s machine (observes every instruction from now on).
  BudgetRecorder(const coff::File& firmware, link::DspLink& link, int chrome_samples);
  ~BudgetRecorder();
  BudgetRecorder(const BudgetRecorder&) = delete;
  BudgetRecorder& operator=(const BudgetRecorder&) = delete;

  // Call once configuration is done, before sample 0: boot and configuration
  // cycles are left out of the per-sample figures.
  void start_sampling();

  nlohmann::json to_json(uint32_t samples, uint64_t busy_max) const;
  // `missed`: the run's deadline misses (the table then says its means are lower bounds).
  void write_table(std::ostream& out, uint32_t samples, uint64_t busy_max, uint32_t missed = 0) const;
  void write_chrome_trace(std::ostream& out, const std::string& process);
  void write_folded(std::ostream& out) const;

 private:
  link::DspLink& link_;
  profile::Profiler profiler_;
  int chrome_samples_;
  uint32_t posts_seen_ = 0;
  bool sampling_ = false;
};

}  // namespace c30::lab
