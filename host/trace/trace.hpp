// Traces: every host<->DSP mailbox message of a run, kept as a candump-format
// CAN FD log (the canonical, diffable text) plus a JSON sidecar that holds what
// the log cannot: exact DSP cycle stamps, the clock, the firmware's SHA-256,
// the experiment config. The frame mapping, the ID layout and the sidecar
// schema are documented in docs/traces.md; this header is their one
// definition in C++ (host/python/c30lab/trace.py mirrors it).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace c30::trace {

enum class Direction : uint8_t { kHostToDsp = 0, kDspToHost = 1 };

// One mailbox message as the trace keeps it. `rejected`: the mailbox refused it
// (a post into a full inbound FIFO, or a doorbell with the outbound FIFO full;
// docs/mailbox.md "Overruns"). A rejected reply's words are lost in the
// mailbox, so it is recorded with none.
struct Message {
  Direction direction = Direction::kHostToDsp;
  bool rejected = false;
  uint32_t type = 0;        // 0-255 (the ID has 8 bits for it)
  uint64_t sequence = 0;    // the mailbox's per-direction sequence number
  uint64_t cycle = 0;       // exact DSP cycle of the post / doorbell
  std::vector<uint32_t> words;  // 0-64
  friend bool operator==(const Message&, const Message&) = default;
};

// ---- the 29-bit CAN ID (docs/traces.md "ID layout") ----
namespace id {
inline constexpr unsigned kDirectionBit = 28;  // 1 = DSP -> host
inline constexpr unsigned kRejectedBit = 27;   // 1 = the mailbox refused the message
inline constexpr unsigned kTypeShift = 19;     // 8 bits: message type
inline constexpr unsigned kWordsShift = 12;    // 7 bits: the message's word count (0-64)
inline constexpr unsigned kFrameShift = 10;    // 2 bits: frame index within the message
inline constexpr unsigned kSequenceBits = 10;  // bits 9-0: sequence number mod 1024
inline constexpr uint32_t kSequenceMask = (1u << kSequenceBits) - 1;
inline constexpr uint32_t kMaxType = 0xFF;
inline constexpr uint32_t kMaxWords = 64;
inline constexpr uint32_t kWordsPerFrame = 16;  // 64 bytes, the largest CAN FD payload
}  // namespace id

struct FrameId {
  Direction direction = Direction::kHostToDsp;
  bool rejected = false;
  uint32_t type = 0;
  uint32_t words = 0;          // the whole message's word count
  uint32_t frame = 0;          // index of this frame
  uint32_t sequence_low = 0;   // sequence mod 1024
};
uint32_t encode_id(const FrameId& f);
FrameId decode_id(uint32_t can_id);
// Frames a message of `words` words takes (a message with no words still takes one).
uint32_t frame_count(uint32_t words);
// Words in frame `frame` of such a message, and the CAN FD payload length that
// carries them (the next valid FD length; padding bytes are zero).
uint32_t words_in_frame(uint32_t words, uint32_t frame);
uint32_t fd_length(uint32_t bytes);

// ---- time ----
// Log timestamps are emulated time since reset, cycle * 2 / clkin_hz seconds,
// rounded to the nearest microsecond (ties up), computed exactly in integers.
uint64_t cycle_to_microseconds(uint64_t cycle, uint64_t clkin_hz);

// ---- what a trace says about how it was made (the sidecar) ----
// The emulated machine's memory system as recorded (sim::MachineConfig's
// bus, unmapped policy and timer option), so a replay builds the same machine.
// Absent from older sidecars: then the machine's defaults.
struct AddressSpan {
  uint32_t first = 0, last = 0;
  friend bool operator==(const AddressSpan&, const AddressSpan&) = default;
};
struct MachineSetup {
  bool microcomputer_mode = false;
  std::vector<AddressSpan> primary_memory, expansion_memory;
  uint32_t primary_ready_wait_states = 0, expansion_ready_wait_states = 0;
  std::string on_unmapped = "warn";           // warn | stop
  std::string timer_match = "next_increment";  // next_increment | match (docs/peripherals.md)
  friend bool operator==(const MachineSetup&, const MachineSetup&) = default;
};

struct TraceInfo {
  std::string channel = "c30mbx";  // the candump interface name
  uint64_t clkin_hz = 40'000'000;  // one DSP cycle = 2 CLKIN periods
  std::string mode = "cycle";      // emulator mode: cycle or functional
  uint32_t inbound_depth = 1;      // MailboxConfig
  uint32_t outbound_depth = 4;
  uint32_t interrupt_pin = 0;
  std::optional<MachineSetup> setup;  // the bus and peripheral settings (absent: defaults)
  std::string firmware_path;       // as given; informational
  std::string firmware_sha256;     // hex SHA-256 of the firmware image file ("" = unknown)
  std::string experiment_config;   // the experiment config text (TOML), verbatim
  std::string c30lab_version;      // filled in by the writer
  // The cycle the capture watched the mailbox to (a reply up to it would have
  // been recorded); absent in older sidecars and traces written without it:
  // then the last message's cycle.
  std::optional<uint64_t> end_cycle;
  friend bool operator==(const TraceInfo&, const TraceInfo&) = default;
};

struct Trace {
  TraceInfo info;
  bool has_sidecar = false;      // without one: cycles are derived from timestamps (info.clkin_hz)
  std::vector<Message> messages; // in log order
  std::vector<size_t> first_line;  // per message: the log line (1-based) of its first frame
  std::string log_sha256;
};

// Every bad input is a TraceError naming the file and (for the log) the line.
class TraceError : public std::runtime_error {
 public:
  TraceError(std::string file, size_t line, const std::string& message);
  const std::string& file() const { return file_; }
  size_t line() const { return line_; }   // 0: not tied to a line (sidecar, I/O)
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  size_t line_;
  std::string message_;
};

// The sidecar that belongs to a log: run.log, run.log.gz, run.asc, run.blf -> run.json.
std::filesystem::path sidecar_path(const std::filesystem::path& log);

// c30lab's version (the CMake project version).
const char* c30lab_version();

}  // namespace c30::trace
