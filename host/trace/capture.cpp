#include "host/trace/capture.hpp"

#include <algorithm>

#include "host/trace/sha256.hpp"

namespace c30::trace {

TraceInfo info_for(const sim::MachineConfig& config, const std::string& firmware_path,
                   const std::string& experiment_config) {
  TraceInfo info;
  info.clkin_hz = static_cast<uint64_t>(config.clkin_hz + 0.5);
  info.mode = config.mode == sim::Mode::kFunctional ? "functional" : "cycle";
  info.inbound_depth = static_cast<uint32_t>(config.mailbox.inbound_depth);
  info.outbound_depth = static_cast<uint32_t>(config.mailbox.outbound_depth);
  info.interrupt_pin = config.mailbox.interrupt_pin;
  MachineSetup m;
  m.microcomputer_mode = config.bus.microcomputer_mode;
  for (const auto& r : config.bus.primary_memory) m.primary_memory.push_back({r.first, r.last});
  for (const auto& r : config.bus.expansion_memory) m.expansion_memory.push_back({r.first, r.last});
  m.primary_ready_wait_states = config.bus.primary_ready_wait_states;
  m.expansion_ready_wait_states = config.bus.expansion_ready_wait_states;
  m.on_unmapped = config.on_unmapped == core::UnmappedPolicy::kStop ? "stop" : "warn";
  m.timer_match = config.peripherals.timer_match == periph::TimerMatch::kResetOnMatch ? "match" : "next_increment";
  info.setup = std::move(m);
  info.firmware_path = firmware_path;
  if (!firmware_path.empty()) info.firmware_sha256 = sha256_file(firmware_path);
  info.experiment_config = experiment_config;
  return info;
}

MachineCapture::MachineCapture(sim::Machine& machine, TraceWriter* writer)
    : machine_(machine), writer_(writer), overruns_seen_(machine.mailbox().overruns().size()) {}

sim::Mailbox::PostResult MachineCapture::post(uint32_t type, std::span<const uint32_t> words) {
  const uint64_t cycle = machine_.cycle();
  const auto r = machine_.post(type, words);
  if (r == sim::Mailbox::PostResult::kTooLong || !writer_) return r;
  Message m;
  m.direction = Direction::kHostToDsp;
  m.rejected = r == sim::Mailbox::PostResult::kOverrun;
  m.type = type;
  m.sequence = next_in_sequence_++;
  m.cycle = cycle;
  m.words.assign(words.begin(), words.end());
  writer_->add(m);
  return r;
}

std::vector<Message> MachineCapture::take_events() {
  std::vector<Message> out;
  for (auto& r : machine_.take_replies()) {
    out.push_back(Message{Direction::kDspToHost, false, r.type, r.sequence, r.cycle, std::move(r.words)});
  }
  const auto& overruns = machine_.mailbox().overruns();
  for (size_t k = overruns_seen_; k < overruns.size(); ++k) {
    if (!overruns[k].inbound) {
      out.push_back(Message{Direction::kDspToHost, true, overruns[k].type, overruns[k].sequence, overruns[k].cycle, {}});
    }
  }
  overruns_seen_ = overruns.size();
  std::sort(out.begin(), out.end(), [](const Message& a, const Message& b) { return a.sequence < b.sequence; });
  if (writer_) {
    for (const Message& m : out) writer_->add(m);
  }
  return out;
}

std::vector<sim::MailboxMessage> MachineCapture::take_replies() {
  if (!writer_) {
    overruns_seen_ = machine_.mailbox().overruns().size();
    return machine_.take_replies();
  }
  std::vector<sim::MailboxMessage> replies;
  for (Message& m : take_events()) {
    if (!m.rejected) replies.push_back(sim::MailboxMessage{m.type, std::move(m.words), m.cycle, static_cast<uint32_t>(m.sequence)});
  }
  return replies;
}

}  // namespace c30::trace
