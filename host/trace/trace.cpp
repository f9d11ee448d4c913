#include "host/trace/trace.hpp"

#ifndef C30LAB_VERSION
#define C30LAB_VERSION "unknown"
#endif

namespace c30::trace {

uint32_t encode_id(const FrameId& f) {
  return (f.direction == Direction::kDspToHost ? 1u << id::kDirectionBit : 0u) |
         (f.rejected ? 1u << id::kRejectedBit : 0u) | (f.type & id::kMaxType) << id::kTypeShift |
         (f.words & 0x7Fu) << id::kWordsShift | (f.frame & 0x3u) << id::kFrameShift |
         (f.sequence_low & id::kSequenceMask);
}

FrameId decode_id(uint32_t can_id) {
  FrameId f;
  f.direction = (can_id >> id::kDirectionBit & 1u) ? Direction::kDspToHost : Direction::kHostToDsp;
  f.rejected = (can_id >> id::kRejectedBit & 1u) != 0;
  f.type = can_id >> id::kTypeShift & id::kMaxType;
  f.words = can_id >> id::kWordsShift & 0x7Fu;
  f.frame = can_id >> id::kFrameShift & 0x3u;
  f.sequence_low = can_id & id::kSequenceMask;
  return f;
}

uint32_t frame_count(uint32_t words) {
  return words == 0 ? 1 : (words + id::kWordsPerFrame - 1) / id::kWordsPerFrame;
}

uint32_t words_in_frame(uint32_t words, uint32_t frame) {
  const uint32_t start = frame * id::kWordsPerFrame;
  if (start >= words) return 0;
  return std::min(id::kWordsPerFrame, words - start);
}

uint32_t fd_length(uint32_t bytes) {
  if (bytes <= 8) return bytes;
  static constexpr uint32_t kLengths[] = {12, 16, 20, 24, 32, 48, 64};
  for (uint32_t l : kLengths) {
    if (bytes <= l) return l;
  }
  return 64;
}

uint64_t cycle_to_microseconds(uint64_t cycle, uint64_t clkin_hz) {
  // round(cycle * 2e6 / clkin) = floor((cycle * 4e6 + clkin) / (2 clkin)), in 128 bits.
  __extension__ typedef unsigned __int128 u128;
  const u128 num = static_cast<u128>(cycle) * 4'000'000u + clkin_hz;
  return static_cast<uint64_t>(num / (static_cast<u128>(clkin_hz) * 2u));
}

TraceError::TraceError(std::string file, size_t line, const std::string& message)
    : std::runtime_error(file + (line ? ":" + std::to_string(line) : std::string()) + ": " + message),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

std::filesystem::path sidecar_path(const std::filesystem::path& log) {
  std::filesystem::path p = log;
  if (p.extension() == ".gz") p.replace_extension();
  const auto ext = p.extension();
  if (ext == ".log" || ext == ".asc" || ext == ".blf") p.replace_extension();
  p += ".json";
  return p;
}

const char* c30lab_version() { return C30LAB_VERSION; }

}  // namespace c30::trace
