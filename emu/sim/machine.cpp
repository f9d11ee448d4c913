#include "sim/machine.hpp"

#include <algorithm>

#include "core/loader.hpp"

namespace c30::sim {

const char* run_end_name(RunEnd e) {
  switch (e) {
    case RunEnd::kHalted: return "halted";
    case RunEnd::kCycleLimit: return "cycle limit reached";
    case RunEnd::kIllegal: return "illegal instruction";
    case RunEnd::kBusFault: return "bus fault";
    case RunEnd::kSoftwareBreak: return "SWI";
    case RunEnd::kBreakpoint: return "breakpoint";
  }
  return "?";
}

Machine::Machine(MachineConfig config)
    : config_(std::move(config)),
      bus_(config_.bus),
      cpu_(bus_),
      pipeline_(bus_),
      mailbox_(config_.mailbox),
      periph_(bus_, config_.peripherals) {
  bus_.attach({mailbox_reg::kBase, mailbox_reg::kLast}, &mailbox_);
  periph_.set_interrupt_sink([this](unsigned bit, uint64_t) { cpu_.raise_interrupt(bit); });
  periph_.set_ie_source([this] { return cpu_.state().ie; });
  // Cycle mode: the DMA waits for cycles in which the CPU's accesses fill the
  // memory it needs (lowest priority, UG 8-3; docs/fidelity.md T8).
  static_assert(core::PipelineModel::kUnsettled == periph::Dma::kCpuUseUnknown);
  if (config_.mode == Mode::kCycle) {
    periph_.dma().set_cpu_resource_use(
        [this](core::Resource r, uint64_t t, uint32_t length) { return pipeline_.first_free(r, t, length); });
    periph_.dma().set_before_write([this] { pipeline_.keep_reservations(); });
  }
  pipeline_.set_memo(config_.timing_memo);
  cpu_.set_unmapped_policy(config_.on_unmapped);
  cpu_.set_entry_breakpoints(&breakpoints_);  // a breakpoint on a handler stops after the interrupt entry
  cpu_.reset();
}

void Machine::reset() {
  cpu_.reset();
  pipeline_.reset();
  mailbox_.reset();
  periph_.reset();
  next_peripheral_event_ = periph_.next_event_cycle();
  if (entry_) cpu_.state().pc = *entry_;
}

bool Machine::load(const coff::File& executable, std::string& error) {
  const core::LoadResult r = core::load(executable, bus_);
  if (!r.ok) {
    error = r.error;
    return false;
  }
  entry_.reset();
  if (r.has_entry) entry_ = r.entry;
  reset();
  return true;
}

RunEnd Machine::step() {
  const uint32_t pc = cpu_.state().pc;
  if (!resume_from_breakpoint_ && !breakpoints_.empty() &&
      std::find(breakpoints_.begin(), breakpoints_.end(), pc) != breakpoints_.end()) {
    resume_from_breakpoint_ = true;
    return RunEnd::kBreakpoint;
  }
  resume_from_breakpoint_ = false;
  sync_interrupt_pins();
  const uint32_t st_at_fetch = cpu_.state().st;
  const core::StopReason why = cpu_.step();
  if (config_.mode == Mode::kCycle) {
    if (cpu_.take_cache_clear()) pipeline_.clear_cache();
    const core::StepInfo& info = cpu_.last_step();
    if (info.retired) {
      cpu_.set_cycle(pipeline_.retire(info, st_at_fetch));
    } else if (why == core::StopReason::kBreakpoint && info.interrupt_taken) {
      cpu_.set_cycle(pipeline_.enter_interrupt(info, st_at_fetch));
    } else if (why == core::StopReason::kNone) {
      pipeline_.idle_until(cpu_.cycle());  // an interlocked instruction waited a cycle
    }
  }
  if (why == core::StopReason::kBreakpoint) {  // stopped inside an interrupt entry, at a breakpoint
    sync_peripherals();
    resume_from_breakpoint_ = true;
    return RunEnd::kBreakpoint;
  }
  if (observer_ && why != core::StopReason::kIdle && why != core::StopReason::kIllegal) {
    observer_(observer_user_, cpu_);
  }
  sync_peripherals();
  return finish_step(why);
}

// What the run loop does after a step (or a batch) ended with `why`.
RunEnd Machine::finish_step(core::StopReason why) {
  switch (why) {
    case core::StopReason::kNone:
    case core::StopReason::kBreakpoint: return RunEnd::kCycleLimit;  // "keep going"
    case core::StopReason::kIdle:
      cpu_.add_cycles(1);
      if (config_.mode == Mode::kCycle) pipeline_.idle_until(cpu_.cycle());
      return RunEnd::kCycleLimit;
    case core::StopReason::kHalted: return RunEnd::kHalted;
    case core::StopReason::kIllegal: return RunEnd::kIllegal;
    case core::StopReason::kBusFault: return RunEnd::kBusFault;
    case core::StopReason::kSoftwareBreak: return RunEnd::kSoftwareBreak;
  }
  return RunEnd::kCycleLimit;
}

// A host post pulses the mailbox's interrupt pin: the CPU latches it in IF
// (TI-UG 7-32), once per post (docs/mailbox.md).
void Machine::sync_interrupt_pins() {
  if (mailbox_.take_interrupt_pulses()) {
    const unsigned bit = core::kInt0 + mailbox_.interrupt_pin();
    cpu_.raise_interrupt(bit);
    periph_.notify_interrupt(bit, cpu_.cycle());  // INTn can synchronise the DMA too
    next_peripheral_event_ = periph_.next_event_cycle();
  }
}

// An idle CPU with nothing pending costs no host time: jump to `limit` (the
// caller's next event, e.g. the next sample's post).
// The peripherals only need time when one of them has an event due, or when
// the instruction touched a peripheral register (that can start a timer or a
// DMA transfer, i.e. move the next event): advancing them every step would
// cost more than the instruction.
void Machine::sync_peripherals() {
  const uint64_t now = cpu_.cycle();
  const bool touched = cpu_.take_peripheral_touched();
  if (!touched && now < next_peripheral_event_) return;
  periph_.advance_to(now);
  // IF bits the program set: the DMA's synchronisation events, as INTn pulses are
  for (uint32_t forced = cpu_.take_forced_interrupts(); forced != 0; forced &= forced - 1) {
    periph_.notify_interrupt(static_cast<unsigned>(__builtin_ctz(forced)), now);
  }
  next_peripheral_event_ = periph_.next_event_cycle();
}

// Peripheral events (timer and serial interrupts, DMA transfers) still happen
// on time: the jump stops at each one so an interrupt can wake the CPU.
void Machine::fast_forward_idle(uint64_t limit) {
  while (cpu_.idle() && !cpu_.interrupt_pending() && cpu_.cycle() < limit) {
    if ((cpu_.state().ie & 0x7FFu) == 0) return;  // nothing can wake it: step() reports the halt
    const uint64_t to = std::min(limit, std::max(periph_.next_event_cycle(), cpu_.cycle() + 1));
    // The pipeline first, so that the DMA sees the idle cycles as settled (T8).
    if (config_.mode == Mode::kCycle) pipeline_.idle_until(to);
    periph_.advance_to(to);
    next_peripheral_event_ = periph_.next_event_cycle();
    cpu_.set_cycle(to);
  }
}

// Steps nobody watches, up to the next peripheral event or `cycle`: the CPU
// runs them as one batch and stops early when an instruction touched the
// peripheral bus or rang the mailbox's doorbell (a host's on_reply may post:
// Device::synchronises; the mailbox's other registers wait for the host), so
// the peripherals and the mailbox's interrupt pulses are synchronised exactly
// where step() by step() would have done it.
// In cycle mode the CPU records each step and the pipeline model times it at
// once, as step() does, without step()'s per-instruction checks for
// observers, breakpoints and the mailbox (none can change inside a batch).
RunEnd Machine::run_batch(uint64_t cycle) {
  const uint64_t limit = std::min(cycle, next_peripheral_event_);
  const core::StopReason why =
      config_.mode == Mode::kFunctional ? cpu_.run_fast(limit) : cpu_.run_timed(limit, pipeline_);
  sync_peripherals();
  return finish_step(why);
}

bool Machine::sleeping() const {
  return cpu_.idle() && !cpu_.interrupt_pending() && mailbox_.inbound_pending() == 0;
}

RunEnd Machine::run_until_idle(uint64_t limit) {
  limit = std::min(limit, kLastCycle);
  while (cpu_.cycle() < limit) {
    sync_interrupt_pins();
    if (sleeping()) return RunEnd::kCycleLimit;
    const RunEnd e = observed() ? step() : run_batch(limit);
    if (e != RunEnd::kCycleLimit) return e;
  }
  return RunEnd::kCycleLimit;
}

RunEnd Machine::run_until(uint64_t cycle) {
  cycle = std::min(cycle, kLastCycle);
  while (cpu_.cycle() < cycle) {
    sync_interrupt_pins();
    fast_forward_idle(cycle);
    if (cpu_.cycle() >= cycle) break;
    const RunEnd e = observed() ? step() : run_batch(cycle);
    if (e != RunEnd::kCycleLimit) return e;
  }
  return RunEnd::kCycleLimit;
}

}  // namespace c30::sim
