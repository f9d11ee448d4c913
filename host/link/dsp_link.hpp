// The controller firmware on the emulated C30: each exchange posts a SAMPLE
// message at the sample's DSP cycle, runs the DSP until it is back in IDLE (or
// the next sample's cycle, the deadline), and takes its TORQUE reply.
// Values cross the mailbox as C30 single-precision words (never IEEE).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coff/coff.hpp"
#include "host/link/controller_link.hpp"
#include "host/trace/capture.hpp"
#include "sim/machine.hpp"

namespace c30::link {

struct DspLinkConfig {
  sim::MachineConfig machine;
  double sample_period = 1e-3;        // [s]; must be a whole number of DSP cycles
  uint64_t boot_cycle_limit = 1'000'000;  // the firmware must reach IDLE by then
  uint64_t config_cycle_limit = 200'000;  // per CONFIG/RESET acknowledgement
};

class DspLink : public ControllerLink {
 public:
  // Loads the firmware and runs it until it waits in IDLE; throws
  // std::runtime_error (with PC and cycle) if it faults or never idles.
  // With `capture`, every mailbox message (CONFIG and RESET included) is
  // recorded there (docs/traces.md); the writer must outlive the link.
  DspLink(const coff::File& firmware, DspLinkConfig config, trace::TraceWriter* capture = nullptr);

  void configure(const ControllerParameters& parameters) override;
  SampleReply exchange(const SampleInput& input) override;
  std::string name() const override { return "emulator"; }

  sim::Machine& machine() { return *machine_; }
  uint64_t cycles_per_sample() const { return cycles_per_sample_; }
  // The DSP cycle of sample 0's post (fixed by configure()).
  uint64_t start_cycle() const { return start_cycle_; }
  // Takes the replies still in the mailbox (so that a capture ends complete).
  void drain();
  // Called once the DSP has been advanced to a post's cycle (before the post):
  // a profiler uses it to book the idle time.
  void set_before_post(std::function<void(uint64_t cycle)> hook) { before_post_ = std::move(hook); }
  // Replies that arrived after their sample's deadline (counted, not used).
  uint64_t late_replies() const { return late_replies_; }

 private:
  // Throws unless `end` is the cycle limit: DspStopped while serving samples
  // (the run keeps what it has), std::runtime_error during boot or configuration.
  enum class Phase : uint8_t { kSetUp, kSamples };
  void check(sim::RunEnd end, const char* during, Phase phase = Phase::kSetUp);
  std::vector<sim::MailboxMessage> take();
  void post(uint32_t type, const std::vector<uint32_t>& words, bool* overrun);
  // Posts a CONFIG/RESET and waits for its ACK; returns the ACK code.
  uint32_t request(uint32_t type, const std::vector<uint32_t>& words);

  DspLinkConfig config_;
  std::unique_ptr<sim::Machine> machine_;
  size_t bad_doorbells_seen_ = 0;  // of the mailbox's BadDoorbell records, those reported
  uint64_t cycles_per_sample_ = 0;
  uint64_t start_cycle_ = 0;
  uint64_t late_replies_ = 0;
  trace::MachineCapture capture_;
  std::function<void(uint64_t)> before_post_;
};

// The C30 single-precision word nearest to v (round to nearest; saturating).
uint32_t to_c30_word(double v);
double from_c30_word(uint32_t word);

}  // namespace c30::link
