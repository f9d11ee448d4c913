#include "periph/dma.hpp"

#include <algorithm>

#include "core/cpu.hpp"

namespace c30::periph {

namespace {
constexpr uint32_t kMask24 = 0xFFFFFFu;
constexpr uint32_t kControlWritable = 0x00000FF3u;  // START and bits 4-11

uint32_t step_address(uint32_t address, bool inc, bool dec) {
  if (inc == dec) return address;  // neither, or both (guess: no change)
  return (inc ? address + 1 : address - 1) & kMask24;
}
}  // namespace

Dma::Dma(core::Bus& bus) : bus_(bus) { reset(); }

void Dma::attach() {
  for (uint32_t a : {kControlAddress, kSourceAddress, kDestinationAddress, kCounterAddress}) bus_.attach({a, a}, this);
}

void Dma::reset() {
  control_ = 0;
  source_ = destination_ = counter_ = 0;
  phase_ = Phase::kRead;
  data_ = 0;
  next_access_ = 0;
  sync_event_.fill(kNever);
  time_ = 0;  // the CPU's cycle count restarts at 0 on reset
  accesses_.clear();
  conflict_cycles_ = 0;
}

bool Dma::runnable() const {
  if (start() == kStartRun) return !(phase_ == Phase::kRead && (control_ & kTc) && counter_ == 0);
  if (start() == kStartHaltAfterTransfer) return phase_ == Phase::kWrite;
  return false;
}

bool Dma::needs_sync(Phase phase) const {
  const uint32_t mode = (control_ >> kSyncShift) & 3u;
  return phase == Phase::kRead ? (mode & 1u) != 0 : (mode & 2u) != 0;
}

uint64_t Dma::sync_ready_cycle() const {
  const uint64_t first = *std::min_element(sync_event_.begin(), sync_event_.end());
  return first == kNever ? kNever : first + 1;
}

void Dma::consume_sync(uint64_t cycle) {
  auto it = std::min_element(sync_event_.begin(), sync_event_.end());
  const auto bit = static_cast<unsigned>(it - sync_event_.begin());
  *it = kNever;
  if (acknowledge_) acknowledge_(bit, cycle);
}

uint64_t Dma::next_access_cycle() const {
  if (!runnable()) return kNever;
  if (!needs_sync(phase_)) return next_access_;
  const uint64_t ready = sync_ready_cycle();
  return ready == kNever ? kNever : std::max(next_access_, ready);
}

uint64_t Dma::next_event_cycle() const { return next_access_cycle(); }

bool Dma::waiting_for_cpu() const {
  if (!cpu_use_) return false;
  const uint64_t t = next_access_cycle();
  if (t == kNever) return false;
  const core::Access at = bus_.classify(phase_ == Phase::kRead ? source_ : destination_);
  return cpu_use_(at.resource, t, 1u + at.wait_states) == kCpuUseUnknown;
}

void Dma::advance_to(uint64_t cycle) {
  if (in_advance_) return;  // a DMA access reached the DMA's own registers
  in_advance_ = true;
  for (uint64_t t = next_access_cycle(); t <= cycle; t = next_access_cycle()) {
    if (!do_access(t)) break;
  }
  time_ = std::max(time_, cycle);
  in_advance_ = false;
}

bool Dma::do_access(uint64_t cycle) {
  if (cpu_use_) {  // the CPU's accesses of this cycle come first (T8): try again when it leaves room
    const core::Access at = bus_.classify(phase_ == Phase::kRead ? source_ : destination_);
    const uint64_t free = cpu_use_(at.resource, cycle, 1u + at.wait_states);
    if (free == kCpuUseUnknown) {
      next_access_ = cycle;  // still due: the next advance_to() asks again
      return false;
    }
    if (free > cycle) {
      conflict_cycles_ += free - cycle;
      next_access_ = free;
      return true;
    }
  }
  if (needs_sync(phase_)) consume_sync(cycle);
  core::Access where;
  if (phase_ == Phase::kRead) {
    const uint32_t address = source_;
    data_ = bus_.read(address, cycle, &where);
    if (record_) accesses_.push_back({cycle, address, data_, false, where});
    source_ = step_address(source_, control_ & kIncsrc, control_ & kDecsrc);
    phase_ = Phase::kWrite;
  } else {
    counter_ = (counter_ - 1u) & kMask24;  // decremented as the write begins [MEM]
    const uint32_t address = destination_;
    bus_.write(address, data_, cycle, &where);
    if (record_) accesses_.push_back({cycle, address, data_, true, where});
    destination_ = step_address(destination_, control_ & kIncdst, control_ & kDecdst);
    phase_ = Phase::kRead;
    if (counter_ == 0 && (control_ & kTcint)) raise(core::kDint, cycle);
  }
  next_access_ = cycle + 1 + where.wait_states;
  return true;
}

void Dma::notify_interrupt(unsigned bit, uint64_t cycle) {
  if (bit >= sync_event_.size()) return;
  if (!((ie() >> (kDmaEnableShift + bit)) & 1u)) return;
  if (sync_event_[bit] == kNever) sync_event_[bit] = std::max(cycle, time_);
}

uint32_t Dma::control() const {
  uint32_t stat = 0;
  if (runnable()) {
    stat = 3;  // busy, or waiting for a synchronisation event
  } else if (phase_ == Phase::kWrite) {
    stat = 1;  // held between the read and the write
  }
  return control_ | (stat << kStatShift);
}

uint32_t Dma::read(uint32_t address, uint64_t cycle) {
  sync(cycle);
  switch (address) {
    case kControlAddress: return control();
    case kSourceAddress: return source_;
    case kDestinationAddress: return destination_;
    case kCounterAddress: return counter_;
    default: return 0;
  }
}

void Dma::write(uint32_t address, uint32_t value, uint64_t cycle) {
  if (before_write_) before_write_();
  sync(cycle);
  // Any register write can (re)start the DMA (e.g. a counter written after a
  // TC stop, UG 12-54); its next access is never before the next cycle.
  next_access_ = std::max(next_access_, cycle + 1);
  switch (address) {
    case kControlAddress: {
      control_ = value & kControlWritable;
      if (start() == kStartAbort) {
        phase_ = Phase::kRead;  // a word already read is thrown away
        sync_event_.fill(kNever);
      }
      break;
    }
    case kSourceAddress: source_ = value & kMask24; break;
    case kDestinationAddress: destination_ = value & kMask24; break;
    case kCounterAddress: counter_ = value & kMask24; break;
    default: break;
  }
}

std::vector<DmaAccess> Dma::take_accesses() {
  std::vector<DmaAccess> out;
  out.swap(accesses_);
  return out;
}

}  // namespace c30::periph
