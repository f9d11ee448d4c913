// The link between the host and the controller: the host hands over one
// sample (measured q, q', the reference q_r, q_r', q_r'' of four joints) and
// gets the controller's torques back. Two implementations: DspLink (the
// firmware on the emulated C30, through the mailbox) and NativeLink (the same
// controller C compiled for the host, IEEE float; docs/experiments.md §5).
// Timing policy (delays, deadlines held torques) lives in the experiment loop.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "firmware/include/scara_protocol.h"

namespace c30::link {

inline constexpr int kJoints = SCARA_JOINTS;

// One joint's controller parameters as the firmware loads them
// (scara_protocol.h: SCARA_MSG_CONFIG).
struct JointParameters {
  uint32_t kind = SCARA_CTRL_ADAPTIVE;
  std::vector<double> values;
};
using ControllerParameters = std::array<JointParameters, kJoints>;

// The 20 inputs of a sample: joint j at 5j: q, q', q_r, q_r', q_r''.
struct SampleInput {
  uint32_t index = 0;
  std::array<double, kJoints * SCARA_SAMPLE_STRIDE> joints{};
};

struct SampleReply {
  bool replied = false;               // a TORQUE reply for this sample arrived in time
  std::array<double, kJoints> tau{};  // as the controller computed them
  uint32_t status = 0;                // SCARA_STATUS_* bits
  uint64_t post_cycle = 0;            // DSP cycle of the post (DspLink; 0 natively)
  uint64_t reply_cycle = 0;           // DSP cycle of the doorbell
  uint64_t busy_cycles = 0;           // post to the DSP's return to IDLE
  bool overrun = false;               // the post was rejected: the inbound FIFO was full
  // TORQUE replies to earlier samples that came during this exchange, after their
  // deadlines (DspLink): counted and reported, never applied.
  struct Late {
    uint32_t index = 0;     // the sample it answers
    uint64_t cycle = 0;     // its doorbell
    uint64_t post = 0;      // that sample's post
    uint64_t deadline = 0;  // and its deadline (the next sample's post)
    uint32_t status = 0;
  };
  std::vector<Late> late;
  // Replies the protocol has no place for (DspLink): not a TORQUE of the
  // right size, a second TORQUE for this sample (the first is applied), or a
  // TORQUE for a sample not posted yet. Counted and reported, never applied.
  struct Unexpected {
    uint64_t cycle = 0;  // its doorbell
    std::string what;    // "a second torque for sample 12", ...
  };
  std::vector<Unexpected> unexpected;
  // Unmapped or reserved addresses the firmware read or wrote during this
  // exchange (or the configuration before it), as the CPU reports them: PC,
  // address and cycle, once per address (DspLink).
  std::vector<std::string> bus_warnings;
};

// The DSP stopped (illegal instruction, bus fault with stop, SWI, a halt)
// while serving a sample: what happened, where and when. The run ends there
// with what it has (RunResult::dsp_stopped), not as bad input.
struct DspStopped : std::runtime_error {
  DspStopped(const std::string& what, uint64_t at) : std::runtime_error(what), cycle(at) {}
  uint64_t cycle = 0;  // the DSP's cycle when it stopped
};

class ControllerLink {
 public:
  virtual ~ControllerLink() = default;
  // Loads every joint's parameters and resets the controller state; throws
  // std::runtime_error with the controller's complaint if it refuses.
  virtual void configure(const ControllerParameters& parameters) = 0;
  // Exchanges sample `input.index` (0, 1, ... at the sample period).
  virtual SampleReply exchange(const SampleInput& input) = 0;
  virtual std::string name() const = 0;
};

}  // namespace c30::link
