#include "host/trace/writer.hpp"

#include <nlohmann/json.hpp>

#include <cctype>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace c30::trace {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";

void append_hex(std::string& out, uint64_t v, int digits) {
  for (int i = digits - 1; i >= 0; --i) out += kHex[(v >> (4 * i)) & 0xF];
}

void append_decimal(std::string& out, uint64_t v, int min_digits) {
  char buf[24];
  int n = 0;
  do {
    buf[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  while (n < min_digits) buf[n++] = '0';
  while (n > 0) out += buf[--n];
}

bool valid_channel(const std::string& c) {
  if (c.empty() || c.size() > 15) return false;
  for (char ch : c) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.')) return false;
  }
  return true;
}

}  // namespace

void append_log_lines(std::string& out, const Message& m, const std::string& channel, uint64_t clkin_hz) {
  const uint64_t us = cycle_to_microseconds(m.cycle, clkin_hz);
  const auto n = static_cast<uint32_t>(m.words.size());
  FrameId f{m.direction, m.rejected, m.type, n, 0, static_cast<uint32_t>(m.sequence & id::kSequenceMask)};
  for (uint32_t k = 0; k < frame_count(n); ++k) {
    f.frame = k;
    out += '(';
    append_decimal(out, us / 1'000'000, 10);
    out += '.';
    append_decimal(out, us % 1'000'000, 6);
    out += ") ";
    out += channel;
    out += ' ';
    append_hex(out, encode_id(f), 8);
    out += "##0";
    const uint32_t nw = words_in_frame(n, k);
    for (uint32_t i = 0; i < nw; ++i) {
      const uint32_t w = m.words[k * id::kWordsPerFrame + i];
      for (unsigned b = 0; b < 4; ++b) append_hex(out, (w >> (8 * b)) & 0xFF, 2);  // little-endian
    }
    for (uint32_t pad = fd_length(4 * nw) - 4 * nw; pad > 0; --pad) out += "00";
    out += '\n';
  }
}

std::string sidecar_json(const TraceInfo& info, const std::vector<Message>& messages, const std::string& log_name,
                         const std::string& log_sha256) {
  nlohmann::ordered_json j;
  j["format"] = "c30lab-trace";
  j["format_version"] = 1;
  j["c30lab_version"] = info.c30lab_version;
  j["log"] = log_name;
  j["log_sha256"] = log_sha256;
  j["channel"] = info.channel;
  j["clock"] = {{"clkin_hz", info.clkin_hz},
                {"cycle_seconds", 2.0 / static_cast<double>(info.clkin_hz)},
                {"timestamps", "cycle * cycle_seconds, rounded to the nearest microsecond (ties up)"}};
  j["machine"] = {{"mode", info.mode},
                  {"inbound_depth", info.inbound_depth},
                  {"outbound_depth", info.outbound_depth},
                  {"interrupt_pin", info.interrupt_pin}};
  if (info.setup) {
    const MachineSetup& m = *info.setup;
    auto spans = [](const std::vector<AddressSpan>& v) {
      nlohmann::ordered_json a = nlohmann::ordered_json::array();
      for (const AddressSpan& r : v) a.push_back({r.first, r.last});
      return a;
    };
    j["machine"]["bus"] = {{"microcomputer_mode", m.microcomputer_mode},
                           {"primary_memory", spans(m.primary_memory)},
                           {"expansion_memory", spans(m.expansion_memory)},
                           {"primary_ready_wait_states", m.primary_ready_wait_states},
                           {"expansion_ready_wait_states", m.expansion_ready_wait_states}};
    j["machine"]["on_unmapped"] = m.on_unmapped;
    j["machine"]["timer_match"] = m.timer_match;
  }
  j["firmware"] = {{"path", info.firmware_path}, {"sha256", info.firmware_sha256}};
  j["experiment"] = {{"config", info.experiment_config}};
  std::vector<uint64_t> cycles, sequences;
  cycles.reserve(messages.size());
  sequences.reserve(messages.size());
  for (const Message& m : messages) {
    cycles.push_back(m.cycle);
    sequences.push_back(m.sequence);
  }
  j["messages"] = {{"count", messages.size()}, {"cycle", cycles}, {"sequence", sequences}};
  if (info.end_cycle) j["messages"]["end_cycle"] = *info.end_cycle;
  return j.dump(1) + "\n";
}

TraceWriter::TraceWriter(const std::filesystem::path& log_path, TraceInfo info)
    : log_path_(log_path), info_(std::move(info)) {
  info_.c30lab_version = c30lab_version();
  if (info_.clkin_hz == 0) throw TraceError(log_path_.string(), 0, "the clock (clkin_hz) must not be 0");
  if (!valid_channel(info_.channel)) {
    throw TraceError(log_path_.string(), 0, "bad channel name '" + info_.channel + "' (1-15 of A-Z a-z 0-9 _ - .)");
  }
  if (log_path_.extension() != ".log") {  // a .log.gz or .asc name would hold text of another format
    throw TraceError(log_path_.string(), 0, "the writer writes candump .log files (gzip or export it afterwards)");
  }
  file_ = std::fopen(log_path_.string().c_str(), "wb");
  if (!file_) throw TraceError(log_path_.string(), 0, std::string("cannot write: ") + std::strerror(errno));
  buffer_.reserve(1 << 17);
}

TraceWriter::~TraceWriter() {
  try {
    close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): documented; close() reports
  }
}

void TraceWriter::add(const Message& m) {
  if (closed_) throw std::logic_error("TraceWriter::add after close");
  if (m.type > id::kMaxType) throw std::invalid_argument("trace: message type " + std::to_string(m.type) + " over 255");
  if (m.words.size() > id::kMaxWords) {
    throw std::invalid_argument("trace: message of " + std::to_string(m.words.size()) + " words (at most 64)");
  }
  if (m.rejected && m.direction == Direction::kDspToHost && !m.words.empty()) {
    throw std::invalid_argument("trace: a rejected reply has no words (the mailbox drops them)");
  }
  if (!cycles_.empty() && m.cycle < last_cycle_) {
    throw std::invalid_argument("trace: cycle " + std::to_string(m.cycle) + " before the previous message's " +
                                std::to_string(last_cycle_) + " (capture replies before the next post)");
  }
  const int d = m.direction == Direction::kDspToHost ? 1 : 0;
  if (have_last_[d] && m.sequence <= last_sequence_[d]) {
    throw std::invalid_argument("trace: sequence " + std::to_string(m.sequence) + " not above the previous " +
                                std::to_string(last_sequence_[d]) + " in its direction");
  }
  have_last_[d] = true;
  last_sequence_[d] = m.sequence;
  last_cycle_ = m.cycle;
  append_log_lines(buffer_, m, info_.channel, info_.clkin_hz);
  frames_ += frame_count(static_cast<uint32_t>(m.words.size()));
  cycles_.push_back(Message{m.direction, m.rejected, m.type, m.sequence, m.cycle, {}});  // no words: the sidecar needs none
  if (buffer_.size() >= (1 << 16)) flush_buffer();
}

void TraceWriter::flush_buffer() {
  if (buffer_.empty() || !file_) return;
  hash_.update(buffer_);
  if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) failed_ = true;
  buffer_.clear();
}

void TraceWriter::set_end_cycle(uint64_t cycle) {
  if (!cycles_.empty() && cycle < last_cycle_) {
    throw std::invalid_argument("trace end cycle " + std::to_string(cycle) + " is before the last message's cycle " +
                                std::to_string(last_cycle_));
  }
  info_.end_cycle = cycle;
}

void TraceWriter::close() {
  if (closed_) return;
  closed_ = true;
  flush_buffer();
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  if (failed_) throw TraceError(log_path_.string(), 0, "write error");
  const auto side = sidecar_path(log_path_);
  std::ofstream out(side, std::ios::binary);
  out << sidecar_json(info_, cycles_, log_path_.filename().string(), hash_.hex());
  out.close();
  if (!out) throw TraceError(side.string(), 0, "cannot write the sidecar");
}

}  // namespace c30::trace
