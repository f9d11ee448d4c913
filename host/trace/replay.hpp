// Replay: feeds a trace's host->DSP messages into an emulated DSP at their
// recorded cycles (no plant) and compares every DSP->host message with the
// recording. docs/traces.md "Replay".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coff/coff.hpp"
#include "host/trace/trace.hpp"
#include "host/trace/writer.hpp"

namespace c30::trace {

struct ReplayOptions {
  bool tolerance_mode = false;  // compare float fields numerically instead of bit for bit
  double tolerance = 0.0;       // largest |actual - expected| a float field may differ by
  bool strict_timing = false;   // a reply at another cycle, or a post that cannot go in at its cycle, diverges
  uint64_t tail_cycles = 1'000'000;  // after the last message: how long to wait for missing replies
  // A post the recording has accepted that finds the inbound FIFO full (a
  // firmware slower than the recorded one has not taken the message before):
  // how long to wait for room before posting it anyway (not with strict_timing).
  uint64_t wait_cycles = 1'000'000;
  TraceWriter* record = nullptr;     // if set: records the replayed run (posts and actual replies) as a new trace
};

struct SignalStats {
  std::string name;      // "TORQUE.tau[0]"
  size_t count = 0;
  double sum_squares = 0;
  double max_abs = 0;
  size_t max_message = 0;  // trace index of the message with the largest difference
  double rms() const;
};

struct ReplayResult {
  bool diverged = false;
  bool fault = false;             // the firmware stopped with an illegal instruction, bus fault or SWI
  bool halted = false;            // the firmware halted (branch to itself or IDLE with GIE = 0) before the trace's end
  std::string load_error;         // the firmware could not be loaded (nothing ran); "" otherwise
  std::string first_divergence;   // the report of the first one (several lines), "" if none
  size_t first_message = 0;       // its trace index
  size_t posts = 0, posts_off_cycle = 0;  // posts fed; posts the DSP reached only after the recorded cycle
  size_t posts_waited = 0;        // of those: posts held until the inbound FIFO had room (ReplayOptions::wait_cycles)
  uint64_t max_wait = 0;          // the longest such wait [cycles]
  size_t replies_expected = 0, replies_compared = 0, replies_identical = 0, replies_differing = 0;
  size_t replies_within_tolerance = 0;  // --tolerance: not bit-identical, every float within it
  size_t replies_unrecorded = 0;        // replies to a trace that records none (host messages alone)
  size_t replies_missing = 0, replies_extra = 0, replies_after_end = 0;
  size_t reply_cycles_differing = 0;
  int64_t max_cycle_shift = 0;    // actual - expected, largest in magnitude
  std::vector<SignalStats> signals;  // tolerance mode: per float field
  // Unmapped or reserved addresses the firmware read or wrote (PC, address,
  // cycle; once per address, the first Cpu::kReportedFaultAddresses), and how
  // many addresses in all: not a divergence, but never silent.
  std::vector<std::string> bus_warnings;
  size_t fault_addresses = 0;
  std::string totals() const;     // several lines
};

ReplayResult replay(const Trace& trace, const coff::File& firmware, const ReplayOptions& options = {});

}  // namespace c30::trace
