// Capture for a host program that drives a sim::Machine: post() and
// take_replies() stand in for the Machine's own and record every message,
// accepted or rejected, with its exact cycle and sequence number. With no
// writer (capture off) they only forward. docs/traces.md "Capture".
//
//   c30::trace::TraceWriter writer("run.log", c30::trace::info_for(machine.config(), fw_path, config_text));
//   c30::trace::MachineCapture cap(machine, &writer);     // or nullptr: capture off
//   per sample:  machine.run_until(t);  for (auto& r : cap.take_replies()) ...;  cap.post(type, words);
//   at the end:  cap.take_replies(); writer.close();
//
// Replies must be taken (captured) before the next post, so that the log's
// cycles never go back (TraceWriter::add checks it).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "sim/machine.hpp"
#include "host/trace/writer.hpp"

namespace c30::trace {

// A TraceInfo for a machine built from `config`, running the firmware image
// at `firmware_path` (hashed here; "" = none), with the experiment's config text.
TraceInfo info_for(const sim::MachineConfig& config, const std::string& firmware_path = "",
                   const std::string& experiment_config = "");

class MachineCapture {
 public:
  MachineCapture(sim::Machine& machine, TraceWriter* writer);

  // machine.post(type, words), recorded (kTooLong posts are not messages: not recorded).
  sim::Mailbox::PostResult post(uint32_t type, std::span<const uint32_t> words);
  // machine.take_replies(), recorded together with any reply the mailbox
  // rejected since the last call (an outbound overrun, recorded without words).
  std::vector<sim::MailboxMessage> take_replies();
  // The same as trace messages, the rejected replies included, in sequence order.
  std::vector<Message> take_events();

  bool capturing() const { return writer_ != nullptr; }

 private:
  sim::Machine& machine_;
  TraceWriter* writer_;
  uint64_t next_in_sequence_ = 0;
  size_t overruns_seen_ = 0;
};

}  // namespace c30::trace
