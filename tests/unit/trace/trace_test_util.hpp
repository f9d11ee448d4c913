// Test support for the trace module: temporary files and small traces.
#pragma once

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "host/trace/reader.hpp"
#include "host/trace/writer.hpp"

namespace c30::test {

// A fresh directory under the system temp dir, removed at scope exit.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() / ("c30trace-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

inline trace::Message msg(trace::Direction d, uint32_t type, uint64_t seq, uint64_t cycle,
                          std::vector<uint32_t> words, bool rejected = false) {
  return trace::Message{d, rejected, type, seq, cycle, std::move(words)};
}

// The error text parse_trace gives for `log` (no sidecar), or "" if it parses.
inline std::string parse_error(const std::string& log, const std::string* sidecar = nullptr) {
  try {
    trace::parse_trace(log, sidecar, "t.log", "t.json");
  } catch (const trace::TraceError& e) {
    return e.what();
  }
  return "";
}

}  // namespace c30::test
