// c30replay: replays a trace's host->DSP messages into a firmware on the
// emulator and compares its replies with the recording. docs/traces.md.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "coff/coff.hpp"
#include "core/cpu.hpp"
#include "core/loader.hpp"
#include "host/trace/reader.hpp"
#include "host/trace/replay.hpp"
#include "host/trace/sha256.hpp"

namespace {
constexpr int kIdentical = 0;
constexpr int kDiverged = 1;
constexpr int kBadInput = 2;

// A CLI11 check: the whole text is a finite number that `ok` accepts (NaN, "5x" and
// out-of-range values are bad input, never a quiet change of mode).
template <typename Ok>
CLI::Validator number_in(const char* name, const std::string& expected, Ok ok) {
  return CLI::Validator(
      [expected, ok](std::string& v) {
        double d = 0;
        size_t used = 0;
        try {
          d = std::stod(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (v.empty() || used != v.size() || !std::isfinite(d) || !ok(d)) {
          return "expected " + expected + ", got '" + v + "'";
        }
        return std::string();
      },
      name);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30replay: replay a c30lab trace against a firmware and compare every DSP->host message"};
  std::string trace_path, firmware_path;
  double tolerance = -1;
  bool strict_timing = false, no_sidecar = false, quiet = false;
  uint64_t tail = 1'000'000, wait = 1'000'000;
  double clock_mhz = 40.0;
  std::string record_path;
  app.add_option("TRACE", trace_path, "candump .log or .log.gz written by the capture (its .json sidecar is read too)")->required();
  app.add_option("--firmware", firmware_path, "COFF executable to run (.out)")->required();
  app.add_option("--tolerance", tolerance,
                 "compare float fields numerically: pass when |actual - expected| <= this; prints RMS/max per signal")
      ->check(number_in("NUMBER>=0", "a finite number >= 0", [](double d) { return d >= 0; }));
  app.add_flag("--strict-timing", strict_timing, "a reply at another cycle than recorded is a divergence too");
  const CLI::Validator whole_cycles(
      [](std::string& v) {  // CLI11 would wrap "-5" into a huge unsigned
        const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
        // 10^12 cycles: 14 hours at 40 MHz; more is a typo (and would wrap the cycle counter).
        if (digits && (v.size() < 13 || v == "1000000000000")) return std::string();
        return "expected a whole number of cycles from 0 to 1000000000000, got '" + v + "'";
      },
      "CYCLES");
  app.add_option("--tail-cycles", tail, "after the last message, cycles to wait for missing replies (default 1000000)")
      ->check(whole_cycles);
  app.add_option("--wait-cycles", wait,
                 "a post the recording has accepted that finds the inbound FIFO full (this firmware has not taken "
                 "the last message yet) waits this long for room, then goes in late (default 1000000; not with "
                 "--strict-timing, where it is rejected and diverges)")
      ->check(whole_cycles);
  app.add_flag("--no-sidecar", no_sidecar, "ignore the sidecar: cycles from the 1 us timestamps (inexact)");
  CLI::Option* clock_option =
      app.add_option("--clock-mhz", clock_mhz, "CLKIN in MHz when there is no sidecar (default 40)")
          ->check(number_in("MHZ", "a CLKIN from 1 MHz to 100 MHz, as c30run, c30lab and Machine",
                            [](double d) { return d >= 1 && d <= 100; }));
  app.add_option("--record", record_path,
                 "also write the replayed run (the posts and the firmware's actual replies) as a new trace: "
                 "re-records a golden trace for a changed firmware");
  app.add_flag("-q,--quiet", quiet, "print only the divergence (if any) and the result line, not the firmware line or the totals");
  app.footer(
      "Feeds each recorded host->DSP message at its recorded cycle (run_until, then post) and compares\n"
      "the DSP's replies bit for bit (type, word count, words) in order. A trace of host messages alone\n"
      "(c30trace map) records no replies: the firmware's are counted, not compared (--record keeps them).\n"
      "Exit status: 0 identical (or nothing to compare), 1 divergence (the first is reported), 2 bad input.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "c30replay: error: " << e.what() << " (see c30replay --help)\n";
    return kBadInput;
  }
  if (!record_path.empty()) {  // the recording must not replace what is being replayed
    std::error_code ec1, ec2;
    const auto same = [&](const std::string& a, const std::string& b) {
      const auto ca = std::filesystem::weakly_canonical(a, ec1), cb = std::filesystem::weakly_canonical(b, ec2);
      return !ec1 && !ec2 && ca == cb;
    };
    const auto sidecar_of = [](const std::string& log) { return c30::trace::sidecar_path(log).string(); };
    if (same(record_path, trace_path) || same(sidecar_of(record_path), sidecar_of(trace_path))) {
      std::cerr << "c30replay: error: --record " << record_path << " would overwrite the trace being replayed ("
                << trace_path << " or its sidecar): record to another file, compare, then copy it over\n";
      return kBadInput;
    }
  }
  c30::trace::Trace trace;
  try {
    c30::trace::ReadOptions ro;
    ro.use_sidecar = !no_sidecar;
    ro.clkin_hz = static_cast<uint64_t>(clock_mhz * 1e6 + 0.5);
    trace = c30::trace::read_trace(trace_path, ro);
  } catch (const c30::trace::TraceError& e) {
    std::cerr << "c30replay: error: " << e.what() << "\n";
    return kBadInput;
  }
  auto file = c30::coff::read_file(firmware_path);
  if (!file.file) {
    std::cerr << "c30replay: error: " << firmware_path << ": " << file.error.describe() << "\n";
    return kBadInput;
  }
  if (trace.messages.empty()) {  // an empty capture must not pass as "identical"
    std::cerr << "c30replay: error: " << trace_path << ": the trace holds no messages: nothing to replay\n";
    return kBadInput;
  }
  if (!trace.has_sidecar) {
    std::cerr << "c30replay: warning: no sidecar: cycles come from 1 us timestamps, replies may shift\n";
  } else if (clock_option->count() > 0) {
    std::cerr << "c30replay: warning: --clock-mhz is ignored: the sidecar gives the clock ("
              << static_cast<double>(trace.info.clkin_hz) / 1e6 << " MHz)\n";
  }
  c30::trace::ReplayOptions options;
  options.tolerance_mode = tolerance >= 0;
  options.tolerance = tolerance >= 0 ? tolerance + 0.0 : 0;  // (+ 0.0: "-0" is 0, not printed as -0)
  options.strict_timing = strict_timing;
  options.tail_cycles = tail;
  options.wait_cycles = wait;
  // A firmware that cannot run is bad input before anything is written.
  if (const std::string why = c30::core::not_runnable(*file.file); !why.empty()) {
    std::cerr << "c30replay: error: " << firmware_path << ": " << why << "\n";
    return kBadInput;
  }
  // The recording is opened before anything is printed or run: a name it cannot
  // write (.log.gz, a missing folder) is bad input at once.
  std::unique_ptr<c30::trace::TraceWriter> recorder;
  try {
    if (!record_path.empty()) {
      c30::trace::TraceInfo info = trace.info;
      info.firmware_path = firmware_path;
      info.firmware_sha256 = c30::trace::sha256_file(firmware_path);
      recorder = std::make_unique<c30::trace::TraceWriter>(record_path, info);
      options.record = recorder.get();
    }
  } catch (const c30::trace::TraceError& e) {
    std::cerr << "c30replay: error: " << e.what() << "\n";
    return kBadInput;
  }
  const auto r = c30::trace::replay(trace, *file.file, options);
  if (!r.load_error.empty()) {
    std::cerr << "c30replay: error: " << firmware_path << ": " << r.load_error << "\n";
    return kBadInput;
  }
  if (!quiet && trace.has_sidecar && !trace.info.firmware_sha256.empty()) {
    try {
      if (c30::trace::sha256_file(firmware_path) != trace.info.firmware_sha256) {
        std::cout << "firmware: differs from the recorded image (sha256 " << trace.info.firmware_sha256.substr(0, 12)
                  << "...)\n";
      } else {
        std::cout << "firmware: the recorded image\n";
      }
    } catch (const c30::trace::TraceError&) {
    }
  }
  if (recorder) {
    try {
      recorder->close();
      if (!quiet) std::cout << "recorded: " << record_path << " (" << recorder->messages() << " messages)\n";
    } catch (const c30::trace::TraceError& e) {
      std::cerr << "c30replay: error: " << e.what() << "\n";
      return kBadInput;
    }
  }
  for (const std::string& w : r.bus_warnings) std::cerr << "c30replay: warning: " << w << "\n";
  if (r.fault_addresses > c30::core::Cpu::kReportedFaultAddresses) {
    std::cerr << "c30replay: warning: unmapped or reserved accesses at " << r.fault_addresses << " addresses in all\n";
  }
  if (r.diverged) {
    std::cout << "first divergence: " << r.first_divergence << "\n";
  }
  if (!quiet) {
    std::cout << r.totals();
    if (options.tolerance_mode) {
      std::cout << "signal                    count        rms          max  (at message)\n";
      for (const auto& s : r.signals) {
        std::printf("%-22s %8zu %12.6g %12.6g  (%zu)\n", s.name.c_str(), s.count, s.rms(), s.max_abs, s.max_message);
      }
      std::fflush(stdout);
    }
  }
  std::cout << "result: "
            << (r.diverged                ? "DIVERGED"
                : r.replies_expected == 0 ? "not compared (the trace records no replies; --record keeps them)"
                : options.tolerance_mode  ? "within tolerance"
                                          : "identical")
            << "\n";
  return r.diverged ? kDiverged : kIdentical;
}
