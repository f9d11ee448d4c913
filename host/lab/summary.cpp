#include "host/lab/summary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace c30::lab {

RunSummary summarise(const ExperimentConfig& config, const RunResult& run) {
  RunSummary s;
  s.controller = run.controller;
  s.link = run.link;
  s.samples = static_cast<uint32_t>(run.rows.size());
  s.cycles_per_sample = run.cycles_per_sample;
  s.clock_mhz = config.clkin_hz / 2e6;
  s.diverged = run.diverged;
  s.dsp_stopped = run.dsp_stopped;
  s.late_replies = run.late_replies;
  s.unexpected_replies = run.unexpected_replies;
  s.bus_warnings = run.bus_warnings;
  s.wall_seconds = run.wall_seconds;
  s.realtime_factor = run.wall_seconds > 0 ? s.samples * config.sample_period / run.wall_seconds : 0;
  std::array<double, 4> se{}, sed{};
  uint64_t cycles_sum = 0;
  s.cycles_min = run.rows.empty() ? 0 : UINT64_MAX;
  for (const SampleRow& r : run.rows) {
    for (int j = 0; j < 4; ++j) {
      JointSummary& js = s.joints[j];
      js.max_e = std::max(js.max_e, std::fabs(r.e[j]));
      js.max_ed = std::max(js.max_ed, std::fabs(r.ed[j]));
      js.max_tau = std::max(js.max_tau, std::fabs(r.tau[j]));
      se[j] += r.e[j] * r.e[j];
      sed[j] += r.ed[j] * r.ed[j];
    }
    s.cycles_min = std::min(s.cycles_min, r.busy_cycles);
    s.cycles_max = std::max(s.cycles_max, r.busy_cycles);
    s.reply_cycles_max = std::max(s.reply_cycles_max, r.reply_cycles);
    cycles_sum += r.busy_cycles;
    if (r.missed) {
      if (s.deadline_misses == 0) s.first_miss_t = r.t;
      ++s.deadline_misses;
    }
    s.overruns += r.overrun;
    s.status_reports += r.status != 0;
  }
  if (!run.rows.empty()) {
    const double n = static_cast<double>(run.rows.size());
    for (int j = 0; j < 4; ++j) {
      s.joints[j].rms_e = std::sqrt(se[j] / n);
      s.joints[j].rms_ed = std::sqrt(sed[j] / n);
    }
    s.cycles_mean = static_cast<double>(cycles_sum) / n;
  }
  s.budget_used_max = s.cycles_per_sample ? static_cast<double>(s.cycles_max) / static_cast<double>(s.cycles_per_sample) : 0;
  return s;
}

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < 4; ++j) {
    const JointSummary& js = s.joints[j];
    joints.push_back({{"joint", j + 1},
                      {"unit", j == 2 ? "m" : "rad"},
                      {"rms_error", js.rms_e},
                      {"max_error", js.max_e},
                      {"rms_velocity_error", js.rms_ed},
                      {"max_velocity_error", js.max_ed},
                      {"max_torque", js.max_tau}});
  }
  // No DSP timed a native run: its cycles are null, not a 0 that reads as an
  // idle DSP (and a clock nothing ran at).
  const bool timed = s.cycles_per_sample != 0;
  auto cycles = [timed](auto v) { return timed ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json dsp = {{"cycles_per_sample_budget", cycles(s.cycles_per_sample)},
                        {"busy_cycles_min", cycles(s.cycles_min)},
                        {"busy_cycles_mean", cycles(s.cycles_mean)},
                        {"busy_cycles_max", cycles(s.cycles_max)},
                        {"reply_cycles_max", cycles(s.reply_cycles_max)},
                        {"budget_used_max", cycles(s.budget_used_max)},
                        {"instruction_clock_mhz", cycles(s.clock_mhz)}};
  return {{"controller", s.controller},
          {"link", s.link},
          {"samples", s.samples},
          {"joints", joints},
          {"dsp", dsp},
          {"deadline_misses", s.deadline_misses},
          {"first_deadline_miss_s", s.first_miss_t < 0 ? nlohmann::json(nullptr) : nlohmann::json(s.first_miss_t)},
          {"mailbox_overruns", s.overruns},
          {"late_replies", s.late_replies},
          {"unexpected_replies", s.unexpected_replies},
          {"bus_warnings", s.bus_warnings},
          {"status_reports", s.status_reports},
          {"diverged", s.diverged},
          {"dsp_stopped", s.dsp_stopped.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.dsp_stopped)},
          {"wall_seconds", s.wall_seconds},
          {"realtime_factor", s.realtime_factor}};
}

void write_table(std::ostream& out, const RunSummary& s, const ExperimentConfig& config) {
  char line[320];
  out << "controller " << s.controller << " (" << s.link << "), " << setup_text(config) << ", " << s.samples
      << (s.samples == 1 ? " sample\n" : " samples\n");
  std::snprintf(line, sizeof line, "  %-6s %12s %12s %14s %14s %12s\n", "joint", "rms |E|", "max |E|", "rms |E'|",
                "max |E'|", "max |tau|");
  out << line;
  for (int j = 0; j < 4; ++j) {
    const JointSummary& js = s.joints[j];
    const bool linear = j == 2;
    std::snprintf(line, sizeof line, "  %-6d %8.3f %-3s %8.3f %-3s %8.4f %-5s %8.4f %-5s %8.2f %-3s\n", j + 1,
                  js.rms_e * 1e3, linear ? "mm" : "mrad", js.max_e * 1e3, linear ? "mm" : "mrad", js.rms_ed,
                  linear ? "m/s" : "rad/s", js.max_ed, linear ? "m/s" : "rad/s", js.max_tau, linear ? "N" : "N·m");
    out << line;
  }
  if (s.cycles_per_sample) {
    std::snprintf(line, sizeof line,
                  "  DSP: %llu / %.1f / %llu cycles per sample (min/mean/max), max %.2f %% of the %llu-cycle budget "
                  "(%.3g ms at %g MHz)\n",
                  static_cast<unsigned long long>(s.cycles_min), s.cycles_mean,
                  static_cast<unsigned long long>(s.cycles_max), 100.0 * s.budget_used_max,
                  static_cast<unsigned long long>(s.cycles_per_sample), config.sample_period * 1e3, s.clock_mhz);
    out << line;
    // A sample the DSP did not finish is timed to its deadline: the work took longer than shown.
    if (s.deadline_misses) {
      std::snprintf(line, sizeof line,
                    "  (at least: a missed sample's busy cycles stop at its deadline; the slowest reply came %llu cycles "
                    "after its post, %.2f %% of the period)\n",
                    static_cast<unsigned long long>(s.reply_cycles_max),
                    100.0 * static_cast<double>(s.reply_cycles_max) / static_cast<double>(s.cycles_per_sample));
      out << line;
    }
  } else {
    out << "  DSP: n/a (" << s.link << " link: no DSP, no cycles)\n";
  }
  std::snprintf(line, sizeof line, "  deadline misses %u%s, mailbox overruns %u, late replies %llu%s%s%s\n",
                s.deadline_misses, s.deadline_misses ? (" (first at " + std::to_string(s.first_miss_t) + " s)").c_str() : "",
                s.overruns, static_cast<unsigned long long>(s.late_replies),
                s.unexpected_replies ? (", unexpected replies " + std::to_string(s.unexpected_replies)).c_str() : "",
                s.bus_warnings ? (", unmapped/reserved addresses used " + std::to_string(s.bus_warnings)).c_str() : "",
                s.diverged ? ", DIVERGED" : "");
  out << line;
  if (!s.dsp_stopped.empty()) out << "  " << s.dsp_stopped << ": run stopped after " << s.samples << " samples\n";
  std::snprintf(line, sizeof line, "  wall time %.3f s (%.1f x real time)\n", s.wall_seconds, s.realtime_factor);
  out << line;
}

void write_samples_csv(std::ostream& out, const RunResult& run) {
  out << "t";
  const char* series[] = {"q", "qd", "qr", "qrd", "qrdd", "e", "ed", "tau", "q_meas", "qd_meas"};
  for (const char* name : series)
    for (int j = 1; j <= 4; ++j) out << "," << name << j;
  out << ",busy_cycles,reply_cycles,missed,overrun,status\n";
  // Shortest representation that reads back to the same double (std::to_chars):
  // exact, and far cheaper than printf's %.17g.
  char buf[40];
  auto put = [&](double v) {
    buf[0] = ',';
    const auto r = std::to_chars(buf + 1, buf + sizeof buf, v);
    out.write(buf, r.ptr - buf);
  };
  for (const SampleRow& r : run.rows) {
    std::snprintf(buf, sizeof buf, "%.6f", r.t);
    out << buf;
    for (const auto* a : {&r.q, &r.qd, &r.qr, &r.qrd, &r.qrdd, &r.e, &r.ed, &r.tau, &r.q_meas, &r.qd_meas})
      for (double v : *a) put(v);
    out << "," << r.busy_cycles << "," << r.reply_cycles << "," << int(r.missed) << "," << int(r.overrun) << ","
        << r.status << "\n";
  }
}

void write_incidents(std::ostream& out, const RunResult& run) {
  out << "t_s,sample,cycle,what\n";
  for (const Incident& i : run.incidents) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6f,%u,%llu,", i.t, i.sample, static_cast<unsigned long long>(i.cycle));
    out << buf << "\"" << i.what << "\"\n";
  }
}

}  // namespace c30::lab
