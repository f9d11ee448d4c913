// A whole emulated C30 system: bus, CPU, and (next) peripherals, the cycle
// model and the host mailbox, with one run loop. c30run and the host program
// drive the chip only through this class.
#pragma once

#include <algorithm>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "coff/coff.hpp"
#include "core/bus.hpp"
#include "core/cpu.hpp"
#include "core/pipeline_model.hpp"
#include "periph/peripherals.hpp"
#include "sim/mailbox.hpp"

namespace c30::sim {

enum class Mode : uint8_t { kFunctional, kCycle };

struct MachineConfig {
  core::BusConfig bus;
  Mode mode = Mode::kCycle;
  double clkin_hz = 40e6;  // CLKIN; one instruction cycle = 2 CLKIN periods (c30-facts.md §5.1)
  core::UnmappedPolicy on_unmapped = core::UnmappedPolicy::kWarn;
  // Cycle mode: remember the pipeline model's answers per wake-to-idle path
  // (core/timing_memo.hpp). The same cycles either way; off only to prove it.
  bool timing_memo = true;
  MailboxConfig mailbox;
  periph::PeripheralsConfig peripherals;
};

enum class RunEnd : uint8_t {
  kHalted,       // the program stopped itself (self-branch with GIE = 0, IDLE nothing can wake)
  kCycleLimit,   // run_until / max cycles reached
  kIllegal,      // illegal instruction (fault() says where)
  kBusFault,     // unmapped/reserved access with the stop policy
  kSoftwareBreak,
  kBreakpoint,
};

// Called after every retired instruction (traces, profiles); may be empty.
using StepObserver = void (*)(void* user, const core::Cpu& cpu);

class Machine {
  void sync_interrupt_pins();
  void fast_forward_idle(uint64_t limit);
  void sync_peripherals();
  RunEnd finish_step(core::StopReason why);
  RunEnd run_batch(uint64_t cycle);
  // Each step must be seen one at a time (observer, breakpoints).
  bool observed() const { return observer_ || !breakpoints_.empty() || resume_from_breakpoint_; }

 public:
  explicit Machine(MachineConfig config = {});

  // Loads an executable and resets the chip; PC starts at the entry point.
  bool load(const coff::File& executable, std::string& error);
  void reset();

  // The last cycle a run can reach: the peripherals' schedule says "no event"
  // with UINT64_MAX, so run_until() and run_until_idle() stop one short of it.
  static constexpr uint64_t kLastCycle = UINT64_MAX - 1;
  // Runs until the cycle count reaches `cycle` (at most kLastCycle) or the program stops.
  RunEnd run_until(uint64_t cycle);
  // True when the CPU waits in IDLE with nothing to wake it: no interrupt
  // pending and no message in the mailbox's inbound FIFO (a post's pulse
  // reaches IF only at the next step).
  bool sleeping() const;
  // Runs until sleeping(), the cycle count reaches `limit`, or the program
  // stops (kCycleLimit in the first two cases: ask sleeping()). A host calls
  // it after a post to learn when the DSP is done.
  RunEnd run_until_idle(uint64_t limit);
  RunEnd step();

  core::Cpu& cpu() { return cpu_; }
  const core::Cpu& cpu() const { return cpu_; }
  core::Bus& bus() { return bus_; }
  const core::PipelineModel& pipeline() const { return pipeline_; }
  Mailbox& mailbox() { return mailbox_; }
  periph::Peripherals& peripherals() { return periph_; }

  // ---- host API: the only way the host program talks to the DSP ----
  // Posts a message stamped with the current DSP cycle (raises the host interrupt).
  Mailbox::PostResult post(uint32_t type, std::span<const uint32_t> words) {
    return mailbox_.post(type, words, cpu_.cycle());
  }
  std::vector<MailboxMessage> take_replies() { return mailbox_.take_replies(); }
  uint64_t cycle() const { return cpu_.cycle(); }
  const MachineConfig& config() const { return config_; }
  double cycle_seconds() const { return 2.0 / config_.clkin_hz; }

  void set_observer(StepObserver observer, void* user) {
    observer_ = observer;
    observer_user_ = user;
  }
  // False when `address` has a breakpoint already (one per address).
  bool add_breakpoint(uint32_t address) {
    address &= 0xFFFFFFu;
    if (std::find(breakpoints_.begin(), breakpoints_.end(), address) != breakpoints_.end()) return false;
    breakpoints_.push_back(address);
    return true;
  }
  void clear_breakpoints() { breakpoints_.clear(); }
  // False when there was no breakpoint at `address`.
  bool remove_breakpoint(uint32_t address) { return std::erase(breakpoints_, address & 0xFFFFFFu) != 0; }
  // The next step() runs the instruction at PC even if a breakpoint is there:
  // a debugger resuming where it stopped, also when the stop was not reported
  // as a breakpoint (a step that ended on one), steps off it.
  void step_over_breakpoint() { resume_from_breakpoint_ = true; }

 private:
  MachineConfig config_;
  core::Bus bus_;
  core::Cpu cpu_;
  core::PipelineModel pipeline_;
  Mailbox mailbox_;
  periph::Peripherals periph_;
  uint64_t next_peripheral_event_ = 0;
  std::optional<uint32_t> entry_;
  StepObserver observer_ = nullptr;
  void* observer_user_ = nullptr;
  std::vector<uint32_t> breakpoints_;
  bool resume_from_breakpoint_ = false;
};

const char* run_end_name(RunEnd e);

}  // namespace c30::sim
