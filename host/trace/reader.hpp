// Reads a trace written by TraceWriter (or any candump log that follows
// docs/traces.md), strictly: every malformed, truncated or unknown line, an
// out-of-order timestamp, a missing frame and any disagreement with the
// sidecar is a TraceError naming the file and line. Nothing is skipped.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "host/trace/trace.hpp"

namespace c30::trace {

struct ReadOptions {
  bool use_sidecar = true;        // read sidecar_path(log) when it exists
  bool require_sidecar = false;   // a missing sidecar is an error
  uint64_t clkin_hz = 40'000'000; // without a sidecar: the clock that turns timestamps into cycles
};

Trace read_trace(const std::filesystem::path& log, const ReadOptions& options = {});

// The same on text in memory (tests, fuzzing). `sidecar` may be null; names
// are only used in error messages.
Trace parse_trace(std::string_view log_text, const std::string* sidecar, const std::string& log_name,
                  const std::string& sidecar_name, const ReadOptions& options = {});

}  // namespace c30::trace
