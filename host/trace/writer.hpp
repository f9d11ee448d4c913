// Writes a trace: the candump .log (one line per CAN FD frame) as messages
// arrive, and the JSON sidecar when it is closed. docs/traces.md.
#pragma once

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "host/trace/sha256.hpp"
#include "host/trace/trace.hpp"

namespace c30::trace {

// Appends one message's candump lines (one per frame) to `out`.
void append_log_lines(std::string& out, const Message& m, const std::string& channel, uint64_t clkin_hz);

// The sidecar's JSON text for messages (in log order) written to a log named
// `log_name` whose bytes hash to `log_sha256`.
std::string sidecar_json(const TraceInfo& info, const std::vector<Message>& messages, const std::string& log_name,
                         const std::string& log_sha256);

class TraceWriter {
 public:
  // Opens (truncates) `log_path`; the sidecar goes to sidecar_path(log_path).
  // Throws TraceError if the file cannot be opened or `info` is unusable
  // (clock 0, a channel name candump cannot hold).
  TraceWriter(const std::filesystem::path& log_path, TraceInfo info);
  ~TraceWriter();  // close(); errors there are lost: call close() to see them
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Records one message. Throws std::invalid_argument for what the format
  // cannot hold: a type over 255, more than 64 words, words on a rejected
  // reply, a cycle before the previous message's, a sequence number not above
  // the previous one in its direction.
  void add(const Message& m);

  // The cycle the capture watched the mailbox to (sidecar messages.end_cycle):
  // no earlier than the last message's. Throws std::invalid_argument if it is.
  void set_end_cycle(uint64_t cycle);

  // Flushes the log and writes the sidecar. Throws TraceError on an I/O error.
  // Idempotent; add() after close() throws std::logic_error.
  void close();

  size_t messages() const { return cycles_.size(); }
  size_t frames() const { return frames_; }
  const std::filesystem::path& log_path() const { return log_path_; }
  const TraceInfo& info() const { return info_; }

 private:
  void flush_buffer();
  std::filesystem::path log_path_;
  TraceInfo info_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  Sha256 hash_;
  std::vector<Message> cycles_;  // messages without their words: what the sidecar needs
  size_t frames_ = 0;
  bool closed_ = false;
  bool failed_ = false;
  bool have_last_[2] = {false, false};
  uint64_t last_sequence_[2] = {0, 0};
  uint64_t last_cycle_ = 0;
};

}  // namespace c30::trace
