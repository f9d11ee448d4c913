#include "host/trace/reader.hpp"

#include <zlib.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "diag/input_file.hpp"
#include "host/trace/sha256.hpp"

namespace c30::trace {
namespace {

// candump writes a frame's data as one run of hex digits (the Python reader says the same).
constexpr const char* kSpaceInData = "a space in the data (candump writes the data bytes as one run of hex digits)";

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// One candump line: "(SECONDS.MICROS) CHANNEL IIIIIIII##F<data>".
struct Frame {
  uint64_t us = 0;
  std::string_view channel;
  uint32_t can_id = 0;
  std::vector<uint8_t> data;
};

class LogParser {
 public:
  LogParser(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  [[noreturn]] void fail(const std::string& message) const { throw TraceError(name_, line_, message); }

  // Returns false at the end of the text.
  bool next(Frame& f) {
    if (pos_ >= text_.size()) return false;
    ++line_;
    const size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) fail("truncated line (the file ends without an end of line)");
    std::string_view l = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    parse(l, f);
    return true;
  }
  size_t line() const { return line_; }

 private:
  void parse(std::string_view l, Frame& f) const {
    if (l.empty()) fail("empty line");
    if (!l.empty() && l.back() == '\r') fail("carriage return at the end of the line (candump logs end lines with LF)");
    size_t i = 0;
    if (l[i] != '(') fail("expected '(' and a timestamp at the start of the line");
    ++i;
    const size_t sec_start = i;
    uint64_t sec = 0;
    while (i < l.size() && is_digit(l[i])) {
      if (i - sec_start >= 10) fail("timestamp seconds longer than 10 digits");
      sec = sec * 10 + static_cast<uint64_t>(l[i] - '0');
      ++i;
    }
    if (i == sec_start) fail("expected the timestamp's seconds after '('");
    if (i >= l.size() || l[i] != '.') fail("expected '.' in the timestamp");
    ++i;
    uint64_t micro = 0;
    for (int k = 0; k < 6; ++k, ++i) {
      if (i >= l.size() || !is_digit(l[i])) fail("the timestamp needs exactly 6 digits after '.' (microseconds)");
      micro = micro * 10 + static_cast<uint64_t>(l[i] - '0');
    }
    if (i >= l.size() || l[i] != ')') fail("expected ')' after the timestamp's 6 fraction digits");
    ++i;
    f.us = sec * 1'000'000 + micro;
    if (i >= l.size() || l[i] != ' ') fail("expected one space after the timestamp");
    ++i;
    const size_t ch_start = i;
    while (i < l.size() && l[i] != ' ') ++i;
    if (i == ch_start) fail("expected the interface name after the timestamp");
    f.channel = l.substr(ch_start, i - ch_start);
    if (i >= l.size()) fail("expected a frame 'ID##...' after the interface name");
    ++i;
    const size_t id_start = i;
    while (i < l.size() && hex_value(l[i]) >= 0) ++i;
    const size_t id_len = i - id_start;
    if (i >= l.size() || l[i] != '#') fail("expected a hexadecimal CAN ID and '#'");
    if (id_len == 3) fail("unknown ID " + std::string(l.substr(id_start, 3)) + ": an 11-bit ID (c30lab frames have 29-bit IDs)");
    if (id_len != 8) fail("bad CAN ID '" + std::string(l.substr(id_start, id_len)) + "' (expected 8 hex digits)");
    uint32_t can_id = 0;
    for (size_t k = id_start; k < id_start + 8; ++k) can_id = can_id << 4 | static_cast<uint32_t>(hex_value(l[k]));
    if (can_id > 0x1FFFFFFFu) fail("unknown ID " + std::string(l.substr(id_start, 8)) + ": more than 29 bits");
    f.can_id = can_id;
    ++i;
    if (i >= l.size() || l[i] != '#') {
      if (i < l.size() && l[i] == 'R') fail("remote frame (c30lab frames are CAN FD data frames)");
      fail("classic CAN frame 'ID#data' (c30lab frames are CAN FD: 'ID##' + flags + data)");
    }
    ++i;
    if (i >= l.size() || hex_value(l[i]) < 0) fail("expected the CAN FD flags digit after '##'");
    ++i;
    const size_t data_len = l.size() - i;
    // What is not a hex digit is named first: a space (or one trailing the
    // line) is no truncated frame.
    for (size_t k = i; k < l.size(); ++k) {
      if (l[k] == ' ' || l[k] == '\t') fail(kSpaceInData);
      if (hex_value(l[k]) < 0) fail("bad hex digit in the data");
    }
    if (data_len % 2 != 0) fail("odd number of data hex digits (truncated or corrupt frame)");
    if (data_len / 2 > 64) fail("more than 64 data bytes");
    f.data.resize(data_len / 2);
    for (size_t k = 0; k < data_len / 2; ++k) {
      f.data[k] = static_cast<uint8_t>(hex_value(l[i + 2 * k]) << 4 | hex_value(l[i + 2 * k + 1]));
    }
  }

  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0;
  size_t line_ = 0;
};

std::string format_us(uint64_t us) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%llu.%06llu", static_cast<unsigned long long>(us / 1'000'000),
                static_cast<unsigned long long>(us % 1'000'000));
  return buf;
}

const char* direction_name(Direction d) { return d == Direction::kDspToHost ? "DSP->host" : "host->DSP"; }

// The log alone: messages with unwrapped sequence numbers, cycles from timestamps.
struct Parsed {
  std::vector<Message> messages;
  std::vector<size_t> first_line;
  std::vector<uint64_t> us;  // per message
  std::string channel;
};

Parsed parse_log(std::string_view text, const std::string& name, uint64_t clkin_hz) {
  LogParser p(text, name);
  Parsed out;
  Frame f;
  uint64_t last_us = 0;
  bool have_last[2] = {false, false};
  uint64_t last_seq[2] = {0, 0};
  // The message being assembled.
  Message cur;
  FrameId cur_id;
  uint32_t next_frame = 0, frames_needed = 0;
  uint64_t cur_us = 0;
  size_t cur_line = 0;
  bool open = false;
  while (p.next(f)) {
    if (out.messages.empty() && !open) {
      out.channel = std::string(f.channel);
    } else if (f.channel != out.channel) {
      p.fail("interface '" + std::string(f.channel) + "' differs from '" + out.channel + "' of the lines before");
    }
    if ((open || !out.messages.empty()) && f.us < last_us) {
      p.fail("out-of-order timestamp " + format_us(f.us) + " (the line before has " + format_us(last_us) + ")");
    }
    last_us = f.us;
    const FrameId id = decode_id(f.can_id);
    char idtext[12];
    std::snprintf(idtext, sizeof idtext, "%08X", f.can_id);
    if (id.words > id::kMaxWords) p.fail(std::string("unknown ID ") + idtext + ": word count " + std::to_string(id.words) + " over 64");
    if (id.frame >= frame_count(id.words)) {
      p.fail(std::string("unknown ID ") + idtext + ": frame " + std::to_string(id.frame) + " of a " +
             std::to_string(id.words) + "-word message (which has " + std::to_string(frame_count(id.words)) + ")");
    }
    if (id.rejected && id.direction == Direction::kDspToHost && id.words != 0) {
      p.fail(std::string("unknown ID ") + idtext + ": a rejected reply with words (the mailbox keeps none)");
    }
    const uint32_t nw = words_in_frame(id.words, id.frame);
    const uint32_t want_len = fd_length(4 * nw);
    if (f.data.size() != want_len) {
      p.fail("frame " + std::to_string(id.frame) + " of a " + std::to_string(id.words) + "-word message needs " +
             std::to_string(want_len) + " data bytes, the line has " + std::to_string(f.data.size()));
    }
    for (size_t k = 4 * nw; k < f.data.size(); ++k) {
      if (f.data[k] != 0) p.fail("padding byte " + std::to_string(k) + " is not zero");
    }
    if (open) {
      if (id.frame == 0) {
        p.fail("a new message starts, but the message at line " + std::to_string(cur_line) + " lacks frame " +
               std::to_string(next_frame) + " of " + std::to_string(frames_needed));
      }
      if (id.frame != next_frame || id.direction != cur_id.direction || id.rejected != cur_id.rejected ||
          id.type != cur_id.type || id.words != cur_id.words || id.sequence_low != cur_id.sequence_low) {
        p.fail("frame does not continue the message at line " + std::to_string(cur_line) + " (expected its frame " +
               std::to_string(next_frame) + ")");
      }
      if (f.us != cur_us) p.fail("frame " + std::to_string(id.frame) + " has another timestamp than frame 0 (line " + std::to_string(cur_line) + ")");
    } else {
      if (id.frame != 0) p.fail("frame " + std::to_string(id.frame) + " without the frames before it");
      cur = Message{};
      cur_id = id;
      cur.direction = id.direction;
      cur.rejected = id.rejected;
      cur.type = id.type;
      cur.words.reserve(id.words);
      cur_us = f.us;
      cur_line = p.line();
      frames_needed = frame_count(id.words);
      next_frame = 0;
      open = true;
    }
    for (uint32_t k = 0; k < nw; ++k) {
      cur.words.push_back(uint32_t{f.data[4 * k]} | uint32_t{f.data[4 * k + 1]} << 8 |
                          uint32_t{f.data[4 * k + 2]} << 16 | uint32_t{f.data[4 * k + 3]} << 24);
    }
    ++next_frame;
    if (next_frame == frames_needed) {
      const int d = cur.direction == Direction::kDspToHost ? 1 : 0;
      // The smallest sequence number above the previous one with these low bits.
      uint64_t seq = cur_id.sequence_low;
      if (have_last[d]) {
        const uint64_t base = (last_seq[d] + 1) & ~uint64_t{id::kSequenceMask};
        seq = base | cur_id.sequence_low;
        if (seq <= last_seq[d]) seq += uint64_t{1} << id::kSequenceBits;
        // The same low bits as the previous message of its direction would mean
        // 1023 messages missing in between: what a --bus-view export (sequence
        // bits cleared for CAN tools) looks like, never a capture.
        if (seq == last_seq[d] + (uint64_t{1} << id::kSequenceBits)) {
          throw TraceError(name, cur_line,
                           "sequence number " + std::to_string(cur_id.sequence_low) + " again right after the previous " +
                               (d ? "DSP->host" : "host->DSP") +
                               " message (1023 messages missing?); a c30trace --bus-view export is for CAN tools, "
                               "not a trace c30lab reads");
        }
      }
      have_last[d] = true;
      last_seq[d] = seq;
      cur.sequence = seq;
      __extension__ typedef unsigned __int128 u128;
      cur.cycle = static_cast<uint64_t>(static_cast<u128>(cur_us) * clkin_hz / 2'000'000u);
      out.messages.push_back(std::move(cur));
      out.first_line.push_back(cur_line);
      out.us.push_back(cur_us);
      open = false;
    }
  }
  if (open) {
    throw TraceError(name, cur_line, "truncated: the message lacks frame " + std::to_string(next_frame) + " of " +
                                         std::to_string(frames_needed) + " at the end of the file");
  }
  return out;
}

using nlohmann::json;

const json& member(const json& j, const char* key, const std::string& where, const std::string& file) {
  if (!j.is_object() || !j.contains(key)) throw TraceError(file, 0, "sidecar lacks '" + where + key + "'");
  return j.at(key);
}

uint64_t get_uint(const json& j, const char* key, const std::string& where, const std::string& file) {
  const json& v = member(j, key, where, file);
  if (!v.is_number_unsigned()) throw TraceError(file, 0, "sidecar '" + where + key + "' is not an unsigned integer");
  return v.get<uint64_t>();
}

std::string get_string(const json& j, const char* key, const std::string& where, const std::string& file) {
  const json& v = member(j, key, where, file);
  if (!v.is_string()) throw TraceError(file, 0, "sidecar '" + where + key + "' is not a string");
  return v.get<std::string>();
}

// machine.bus, machine.on_unmapped, machine.timer_match (written together).
MachineSetup read_setup(const json& machine, const std::string& file) {
  MachineSetup m;
  const json& bus = member(machine, "bus", "machine.", file);
  const json& mc = member(bus, "microcomputer_mode", "machine.bus.", file);
  if (!mc.is_boolean()) throw TraceError(file, 0, "sidecar 'machine.bus.microcomputer_mode' is not true or false");
  m.microcomputer_mode = mc.get<bool>();
  auto spans = [&](const char* key) {
    const json& a = member(bus, key, "machine.bus.", file);
    const std::string where = std::string("sidecar 'machine.bus.") + key + "'";
    if (!a.is_array()) throw TraceError(file, 0, where + " is not an array");
    std::vector<AddressSpan> out;
    for (const json& r : a) {
      if (!r.is_array() || r.size() != 2 || !r[0].is_number_unsigned() || !r[1].is_number_unsigned() ||
          r[0].get<uint64_t>() > r[1].get<uint64_t>() || r[1].get<uint64_t>() > 0xFFFFFF) {
        throw TraceError(file, 0, where + " entries must be [first, last] word addresses, first <= last <= 0xFFFFFF");
      }
      out.push_back({static_cast<uint32_t>(r[0].get<uint64_t>()), static_cast<uint32_t>(r[1].get<uint64_t>())});
    }
    return out;
  };
  m.primary_memory = spans("primary_memory");
  m.expansion_memory = spans("expansion_memory");
  auto wait = [&](const char* key) {
    const uint64_t v = get_uint(bus, key, "machine.bus.", file);
    if (v > 255) throw TraceError(file, 0, std::string("sidecar machine.bus.") + key + " over 255");
    return static_cast<uint32_t>(v);
  };
  m.primary_ready_wait_states = wait("primary_ready_wait_states");
  m.expansion_ready_wait_states = wait("expansion_ready_wait_states");
  m.on_unmapped = get_string(machine, "on_unmapped", "machine.", file);
  if (m.on_unmapped != "warn" && m.on_unmapped != "stop") throw TraceError(file, 0, "sidecar machine.on_unmapped is neither warn nor stop");
  m.timer_match = get_string(machine, "timer_match", "machine.", file);
  if (m.timer_match != "next_increment" && m.timer_match != "match") {
    throw TraceError(file, 0, "sidecar machine.timer_match is neither next_increment nor match");
  }
  return m;
}

void apply_sidecar(Trace& t, const Parsed& parsed, std::string_view log_text, const std::string& sidecar,
                   const std::string& log_name, const std::string& file) {
  json j;
  try {
    j = json::parse(sidecar);
  } catch (const json::exception& e) {
    throw TraceError(file, 0, std::string("sidecar is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw TraceError(file, 0, "sidecar is not a JSON object");
  if (get_string(j, "format", "", file) != "c30lab-trace") throw TraceError(file, 0, "sidecar 'format' is not \"c30lab-trace\"");
  const uint64_t version = get_uint(j, "format_version", "", file);
  if (version != 1) throw TraceError(file, 0, "sidecar format_version " + std::to_string(version) + " (this reader knows 1)");
  TraceInfo& info = t.info;
  info.c30lab_version = get_string(j, "c30lab_version", "", file);
  info.channel = get_string(j, "channel", "", file);
  const json& clock = member(j, "clock", "", file);
  info.clkin_hz = get_uint(clock, "clkin_hz", "clock.", file);
  if (info.clkin_hz < 1'000'000 || info.clkin_hz > 100'000'000) {
    throw TraceError(file, 0, "sidecar clock.clkin_hz " + std::to_string(info.clkin_hz) +
                                  " is outside 1 MHz to 100 MHz (the C30 tools' range)");
  }
  {
    if (!clock.contains("cycle_seconds")) throw TraceError(file, 0, "sidecar lacks 'clock.cycle_seconds'");
    const json* cs = &clock["cycle_seconds"];
    if (!cs->is_number()) throw TraceError(file, 0, "sidecar 'clock.cycle_seconds' is not a number");
    const double want = 2.0 / static_cast<double>(info.clkin_hz);
    if (!(std::fabs(cs->get<double>() - want) <= 1e-12 * want)) {
      std::ostringstream m;
      m << std::setprecision(17) << "sidecar clock.cycle_seconds " << cs->get<double>() << " is not 2 / clock.clkin_hz ("
        << want << ")";
      throw TraceError(file, 0, m.str());
    }
  }
  const json& machine = member(j, "machine", "", file);
  info.mode = get_string(machine, "mode", "machine.", file);
  if (info.mode != "cycle" && info.mode != "functional") throw TraceError(file, 0, "sidecar machine.mode is neither cycle nor functional");
  auto small = [&](const char* key) {
    const uint64_t v = get_uint(machine, key, "machine.", file);
    if (v > 1024) throw TraceError(file, 0, std::string("sidecar machine.") + key + " out of range");
    return static_cast<uint32_t>(v);
  };
  info.inbound_depth = small("inbound_depth");
  info.outbound_depth = small("outbound_depth");
  // A mailbox holds at least one message each way (docs/mailbox.md): 0 is not a setup that was run.
  if (info.inbound_depth == 0) throw TraceError(file, 0, "sidecar machine.inbound_depth is 0 (at least 1)");
  if (info.outbound_depth == 0) throw TraceError(file, 0, "sidecar machine.outbound_depth is 0 (at least 1)");
  info.interrupt_pin = small("interrupt_pin");
  if (info.interrupt_pin > 3) throw TraceError(file, 0, "sidecar machine.interrupt_pin over 3");
  if (machine.contains("bus")) info.setup = read_setup(machine, file);
  const json& fw = member(j, "firmware", "", file);
  info.firmware_path = get_string(fw, "path", "firmware.", file);
  info.firmware_sha256 = get_string(fw, "sha256", "firmware.", file);
  info.experiment_config = get_string(member(j, "experiment", "", file), "config", "experiment.", file);
  const json& msgs = member(j, "messages", "", file);
  const uint64_t count = get_uint(msgs, "count", "messages.", file);
  const json& cycles = member(msgs, "cycle", "messages.", file);
  const json& seqs = member(msgs, "sequence", "messages.", file);
  if (!cycles.is_array() || !seqs.is_array() || cycles.size() != count || seqs.size() != count) {
    throw TraceError(file, 0, "sidecar messages.cycle and messages.sequence must be arrays of messages.count entries");
  }
  if (info.channel != parsed.channel && !t.messages.empty()) {
    throw TraceError(file, 0, "sidecar channel '" + info.channel + "' but the log's interface is '" + parsed.channel + "'");
  }
  if (count != t.messages.size()) {
    throw TraceError(file, 0, "sidecar has " + std::to_string(count) + " messages, " + log_name + " has " +
                                  std::to_string(t.messages.size()));
  }
  bool have_last[2] = {false, false};
  uint64_t last_seq[2] = {0, 0};
  for (size_t k = 0; k < count; ++k) {
    Message& m = t.messages[k];
    const size_t line = parsed.first_line[k];
    if (!cycles[k].is_number_unsigned() || !seqs[k].is_number_unsigned()) {
      throw TraceError(file, 0, "sidecar messages entry " + std::to_string(k) + " is not an unsigned integer");
    }
    const uint64_t cycle = cycles[k].get<uint64_t>(), seq = seqs[k].get<uint64_t>();
    if (k > 0 && cycle < t.messages[k - 1].cycle) {
      throw TraceError(log_name, line, "sidecar cycle " + std::to_string(cycle) + " of this message is before the previous message's");
    }
    const uint64_t us = cycle_to_microseconds(cycle, info.clkin_hz);
    if (us != parsed.us[k]) {
      throw TraceError(log_name, line, "timestamp " + format_us(parsed.us[k]) + " does not match the sidecar's cycle " +
                                           std::to_string(cycle) + " (= " + format_us(us) + " s at " +
                                           std::to_string(info.clkin_hz) + " Hz)");
    }
    if ((seq & id::kSequenceMask) != (m.sequence & id::kSequenceMask)) {
      throw TraceError(log_name, line, "sequence bits " + std::to_string(m.sequence & id::kSequenceMask) +
                                           " of the ID do not match the sidecar's sequence " + std::to_string(seq));
    }
    const int d = m.direction == Direction::kDspToHost ? 1 : 0;
    if (have_last[d] && seq <= last_seq[d]) {
      throw TraceError(log_name, line, "sidecar sequence " + std::to_string(seq) + " is not above the previous " +
                                           direction_name(m.direction) + " message's " + std::to_string(last_seq[d]));
    }
    have_last[d] = true;
    last_seq[d] = seq;
    m.cycle = cycle;
    m.sequence = seq;
  }
  if (msgs.contains("end_cycle")) {
    info.end_cycle = get_uint(msgs, "end_cycle", "messages.", file);
    if (!t.messages.empty() && *info.end_cycle < t.messages.back().cycle) {
      throw TraceError(file, 0, "sidecar messages.end_cycle " + std::to_string(*info.end_cycle) +
                                    " is before the last message's cycle " + std::to_string(t.messages.back().cycle));
    }
  }
  if (j.contains("log_sha256")) {
    const std::string want = get_string(j, "log_sha256", "", file);
    if (want != t.log_sha256) {
      throw TraceError(file, 0, "sidecar log_sha256 does not match " + log_name + " (the log was changed after capture)");
    }
  }
  (void)log_text;
  t.has_sidecar = true;
}

}  // namespace

Trace parse_trace(std::string_view log_text, const std::string* sidecar, const std::string& log_name,
                  const std::string& sidecar_name, const ReadOptions& options) {
  if (options.clkin_hz == 0) throw TraceError(log_name, 0, "clock 0");
  Parsed parsed = parse_log(log_text, log_name, options.clkin_hz);
  Trace t;
  t.info.clkin_hz = options.clkin_hz;
  t.info.channel = parsed.channel.empty() ? t.info.channel : parsed.channel;
  t.messages = std::move(parsed.messages);
  t.first_line = parsed.first_line;
  t.log_sha256 = sha256_hex(log_text);
  if (sidecar) apply_sidecar(t, parsed, log_text, *sidecar, log_name, sidecar_name);
  return t;
}

namespace {

// A .log.gz's bytes decompressed: one gzip member or several in a row (as
// `cat a.gz b.gz` makes, which gunzip and Python's gzip read), and nothing
// else: bytes after the last member that are no gzip member are an error,
// not ignored (zlib's gzread ignores them; the Python reader refuses them).
std::string gunzip(const std::string& raw, const std::string& name) {
  auto magic_at = [&](size_t at) {
    return raw.size() - at >= 2 && static_cast<uint8_t>(raw[at]) == 0x1F && static_cast<uint8_t>(raw[at + 1]) == 0x8B;
  };
  if (!magic_at(0)) throw TraceError(name, 0, "not a valid gzip file: no gzip header");
  std::string text;
  std::vector<char> buf(1 << 16);
  size_t at = 0;
  while (at < raw.size()) {
    if (!magic_at(at)) {
      throw TraceError(name, 0, "not a valid gzip file: " + std::to_string(raw.size() - at) +
                                    " bytes after the gzip data (from byte " + std::to_string(at) + ")");
    }
    z_stream z{};
    if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw TraceError(name, 0, "cannot decompress: zlib failed to start");
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(raw.data() + at));
    z.avail_in = static_cast<uInt>(std::min<size_t>(raw.size() - at, UINT32_MAX));
    int r = Z_OK;
    std::string problem;
    for (;;) {
      z.next_out = reinterpret_cast<Bytef*>(buf.data());
      z.avail_out = static_cast<uInt>(buf.size());
      r = inflate(&z, Z_NO_FLUSH);
      text.append(buf.data(), buf.size() - z.avail_out);
      if (r == Z_STREAM_END) break;
      if ((r == Z_OK || r == Z_BUF_ERROR) && z.avail_in == 0 && z.avail_out != 0) {
        problem = "the compressed data ends early (truncated)";
        break;
      }
      if (r != Z_OK) {
        problem = z.msg ? z.msg : "corrupt compressed data";
        break;
      }
    }
    const size_t used = (raw.size() - at) - z.avail_in;
    inflateEnd(&z);
    if (!problem.empty()) throw TraceError(name, 0, "not a valid gzip file: " + problem);
    at += used;
  }
  return text;
}

// The whole log as text: a .log as it is, a .log.gz decompressed (gunzip();
// the sidecar's log_sha256 is over the decompressed bytes).
std::string read_log_text(const std::filesystem::path& log, const std::string& name) {
  if (log.extension() == ".asc" || log.extension() == ".blf") {
    throw TraceError(name, 0, "the C++ reader reads candump .log and .log.gz files; convert with c30trace (Python) first");
  }
  if (log.extension() == ".gz") {
    if (const std::string why = diag::unreadable_reason(log.string()); !why.empty()) {
      throw TraceError(name, 0, "cannot read the file: " + why);
    }
    std::string why;
    const std::optional<std::string> raw = diag::read_input_file(log.string(), why);
    if (!raw) throw TraceError(name, 0, "cannot read the file: " + why);
    return gunzip(*raw, name);
  }
  std::string why;
  std::optional<std::string> text = diag::read_input_file(log.string(), why);
  if (!text) throw TraceError(name, 0, "cannot read the file: " + why);
  return std::move(*text);
}

}  // namespace

Trace read_trace(const std::filesystem::path& log, const ReadOptions& options) {
  const std::string name = log.string();
  const std::string text = read_log_text(log, name);
  std::string sidecar;
  const auto side = sidecar_path(log);
  bool have_side = false;
  if (options.use_sidecar) {
    std::ifstream s(side, std::ios::binary);
    if (s) {
      std::stringstream sss;
      sss << s.rdbuf();
      sidecar = sss.str();
      have_side = true;
    }
  }
  if (!have_side && options.require_sidecar) throw TraceError(side.string(), 0, "the sidecar is missing");
  return parse_trace(text, have_side ? &sidecar : nullptr, name, side.string(), options);
}

}  // namespace c30::trace
