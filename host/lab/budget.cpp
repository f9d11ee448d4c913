#include "host/lab/budget.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace c30::lab {

BudgetRecorder::BudgetRecorder(const coff::File& firmware, link::DspLink& link, int chrome_samples)
    : link_(link), profiler_(firmware, link.machine(), false), chrome_samples_(chrome_samples) {
  link_.machine().set_observer(&profile::Profiler::observe, &profiler_);
  link_.set_before_post([this](uint64_t cycle) {
    profiler_.book_idle(cycle);
    if (!sampling_) return;
    if (posts_seen_ == 0 && chrome_samples_ > 0) profiler_.start_chrome_events();
    if (posts_seen_ == static_cast<uint32_t>(chrome_samples_)) profiler_.stop_chrome_events();
    ++posts_seen_;
  });
}

BudgetRecorder::~BudgetRecorder() {
  link_.machine().set_observer(nullptr, nullptr);
  link_.set_before_post({});
}

void BudgetRecorder::start_sampling() {
  profiler_.reset_counts();
  sampling_ = true;
}

namespace {

struct Row {
  std::string name;
  profile::FunctionStats stats;
};

std::vector<Row> sorted_rows(const std::map<std::string, profile::FunctionStats>& functions) {
  std::vector<Row> rows;
  for (const auto& [name, s] : functions)
    if (name != "(idle)") rows.push_back({name, s});
  std::sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    return a.stats.cycles != b.stats.cycles ? a.stats.cycles > b.stats.cycles : a.name < b.name;
  });
  return rows;
}

constexpr size_t kCauses = static_cast<size_t>(core::StallCause::kCount);

double as_double(uint64_t v) { return static_cast<double>(v); }

}  // namespace

nlohmann::json BudgetRecorder::to_json(uint32_t samples, uint64_t busy_max) const {
  const double n = samples ? static_cast<double>(samples) : 1.0;
  const uint64_t budget = link_.cycles_per_sample();
  nlohmann::json functions = nlohmann::json::array();
  uint64_t total = 0;
  std::array<uint64_t, kCauses> stalls{};
  for (const Row& r : sorted_rows(profiler_.functions())) {
    nlohmann::json by_cause = nlohmann::json::object();
    for (size_t c = 0; c < kCauses; ++c) {
      by_cause[core::stall_cause_name(static_cast<core::StallCause>(c))] = as_double(r.stats.stalls_by_cause[c]) / n;
      stalls[c] += r.stats.stalls_by_cause[c];
    }
    total += r.stats.cycles;
    functions.push_back({{"function", r.name},
                         {"cycles_per_sample", as_double(r.stats.cycles) / n},
                         {"instructions_per_sample", as_double(r.stats.instructions) / n},
                         {"stalls_per_sample", as_double(r.stats.stalls) / n},
                         {"stalls_by_cause_per_sample", by_cause},
                         {"budget_fraction", budget ? as_double(r.stats.cycles) / n / as_double(budget) : 0.0}});
  }
  nlohmann::json causes = nlohmann::json::object();
  for (size_t c = 0; c < kCauses; ++c) causes[core::stall_cause_name(static_cast<core::StallCause>(c))] = as_double(stalls[c]) / n;
  return {{"samples", samples},
          {"cycles_per_sample_budget", budget},
          {"busy_cycles_per_sample_mean", as_double(total) / n},
          {"busy_cycles_per_sample_max", busy_max},
          {"headroom_cycles_min", budget > busy_max ? budget - busy_max : 0},
          {"stalls_per_sample", causes},
          {"functions", functions}};
}

void BudgetRecorder::write_table(std::ostream& out, uint32_t samples, uint64_t busy_max, uint32_t missed) const {
  const double n = samples ? static_cast<double>(samples) : 1.0;
  const uint64_t budget = link_.cycles_per_sample();
  const double us = link_.machine().cycle_seconds() * 1e6;
  char line[256];
  out << "DSP cycle budget per sample (mean over " << samples << " samples; self cycles of each function)\n";
  std::snprintf(line, sizeof line, "  %-22s %10s %8s %9s %8s   %s\n", "function", "cycles", "% budget", "instr", "stalls",
                "stalls by cause");
  out << line;
  uint64_t total = 0, instructions = 0, stalled = 0;
  std::array<uint64_t, kCauses> stalls{};
  for (const Row& r : sorted_rows(profiler_.functions())) {
    instructions += r.stats.instructions;
    stalled += r.stats.stalls;
    std::string causes;
    for (size_t c = 0; c < kCauses; ++c) {
      stalls[c] += r.stats.stalls_by_cause[c];
      if (r.stats.stalls_by_cause[c] == 0) continue;
      char b[64];
      std::snprintf(b, sizeof b, "%s%s %.1f", causes.empty() ? "" : ", ",
                    core::stall_cause_name(static_cast<core::StallCause>(c)), as_double(r.stats.stalls_by_cause[c]) / n);
      causes += b;
    }
    total += r.stats.cycles;
    std::snprintf(line, sizeof line, "  %-22s %10.1f %7.3f%% %9.1f %8.1f   %s\n", r.name.c_str(), as_double(r.stats.cycles) / n,
                  budget ? 100.0 * as_double(r.stats.cycles) / n / as_double(budget) : 0.0, as_double(r.stats.instructions) / n, as_double(r.stats.stalls) / n,
                  causes.c_str());
    out << line;
  }
  std::snprintf(line, sizeof line, "  %-22s %10.1f %7.3f%%  (%.2f us of %.0f us)\n", "total", as_double(total) / n,
                budget ? 100.0 * as_double(total) / n / as_double(budget) : 0.0, as_double(total) / n * us, as_double(budget) * us);
  out << line;
  std::string causes;
  for (size_t c = 0; c < kCauses; ++c) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%s %.1f", causes.empty() ? "" : ", ", core::stall_cause_name(static_cast<core::StallCause>(c)),
                  as_double(stalls[c]) / n);
    causes += b;
  }
  out << "  stalls per sample: " << causes << "\n";
  // A function's cycles are its instructions (one each), their stalls, and the
  // interrupt entries that led into it: the entry from IDLE (vector read, PC
  // push, the pipeline refilling) is neither an instruction nor a stall. In
  // functional mode there are no stalls and no entry is timed: the rest is
  // the base cycles of the multi-cycle instructions (branches, calls, ...).
  const bool functional = link_.machine().config().mode == sim::Mode::kFunctional;
  if (functional) {
    out << "  functional mode: each instruction's base cycles only; no stalls or interrupt entries are modelled "
           "(dsp.mode = \"cycle\" times them)\n";
  } else if (total > instructions + stalled) {
    std::snprintf(line, sizeof line,
                  "  interrupt entries per sample: %.1f cycles (in the handler's cycles: not instructions, not stalls)\n",
                  as_double(total - instructions - stalled) / n);
    out << line;
  }
  std::snprintf(line, sizeof line, "  worst sample: %llu cycles; headroom %llu cycles (%.1f %% of the period)\n",
                static_cast<unsigned long long>(busy_max),
                static_cast<unsigned long long>(budget > busy_max ? budget - busy_max : 0),
                budget ? 100.0 * static_cast<double>(budget > busy_max ? budget - busy_max : 0) / as_double(budget) : 0.0);
  out << line;
  if (missed) {
    std::snprintf(line, sizeof line,
                  "  %u of the %u samples missed their deadline: a missed sample's work is partly or not counted, so "
                  "the means above are lower bounds (summary.txt, incidents.csv)\n",
                  missed, samples);
    out << line;
  }
}

void BudgetRecorder::write_chrome_trace(std::ostream& out, const std::string& process) {
  profiler_.write_chrome_trace(out, link_.machine().cycle_seconds() * 1e6, process);
}

void BudgetRecorder::write_folded(std::ostream& out) const { profiler_.write_folded(out); }

}  // namespace c30::lab
