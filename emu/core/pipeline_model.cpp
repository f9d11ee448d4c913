#include "core/pipeline_model.hpp"

#include <algorithm>


namespace c30::core {

namespace {

using isa::TimingClass;

constexpr const std::array<uint32_t, 3>& kGroups = kRegisterGroups;  // timing_memo.hpp
constexpr uint32_t kAnyGroup = kAnyRegisterGroup;

// Instructions that change the PC the standard way: the next fetch waits for
// their execute stage (UG 7-9: branches, calls, returns, traps, repeats).
// A table by timing class (the rule is asked once per instruction).
constexpr auto kDrains = [] {
  std::array<bool, 16> d{};
  for (TimingClass t : {TimingClass::kStandardBranch, TimingClass::kTrap, TimingClass::kRepeatSetup,
                        TimingClass::kSoftwareInterruptEntry}) {
    d[static_cast<size_t>(t)] = true;
  }
  return d;
}();
static_assert(static_cast<size_t>(TimingClass::kInterlockedSignal) < kDrains.size());

}  // namespace

const char* stall_cause_name(StallCause c) {
  switch (c) {
    case StallCause::kBranch: return "branch";
    case StallCause::kRegister: return "register";
    case StallCause::kMemory: return "memory";
    case StallCause::kWaitState: return "wait state";
    case StallCause::kCacheMiss: return "cache miss";
    case StallCause::kInterlock: return "interlock";
    case StallCause::kDma: return "DMA";
    case StallCause::kCount: break;
  }
  return "?";
}

uint64_t CycleStats::total_stalls() const {
  uint64_t n = 0;
  for (uint64_t s : stalls) n += s;
  return n;
}

void PipelineModel::reset() {
  cache_.clear();
  last_ = Timing{};
  fetch_barrier_ = 0;
  barrier_is_branch_ = false;
  group_ready_.fill(0);
  slots_.fill(Slot{});
  stats_ = CycleStats{};
  retired_any_ = false;
  control_changes_ = {};
  memo_.clear();
  memo_state_ = MemoState::kOff;
  memo_enabled_ = memo_allowed_;
  memo_node_ = memo_root_ = TimingMemo::kNone;
  memo_counts_ = {};
}

// How a fetch starting at `fetch_cycle` is timed: as the CPU classified it
// (with the bus-control values it sees when it steps the instruction) unless
// a write to those registers took effect after the fetch had started.
Access PipelineModel::fetch_timing(const StepInfo& step, uint64_t fetch_cycle) const {
  for (const ControlChange& c : control_changes_) {
    if (fetch_cycle < c.effective) return bus_.classify(step.pc, c.before);
  }
  return step.fetch_where;
}

void PipelineModel::keep_reservations() {
  if (!memo_enabled_) return;
  leave_memo();
  memo_enabled_ = false;
}

uint64_t PipelineModel::first_free(Resource r, uint64_t t, uint32_t length) {
  // The DMA asks about the reservations themselves, which a memo replay does
  // not make: the memo stays off from the first question on (until reset),
  // if no register write turned it off before (keep_reservations()).
  keep_reservations();
  if (r == Resource::kNone) return t;
  const auto ri = static_cast<size_t>(r);
  for (uint64_t start = t;; ++start) {
    if (start + length > settled()) return kUnsettled;
    bool free = true;
    for (uint64_t c = start; c < start + length; ++c) {
      const Slot& slot = slots_[c % kWindow];
      if (slot.cycle == c && slot.count(ri) >= capacity(r)) {
        free = false;
        break;
      }
    }
    if (free) return start;
  }
}

uint64_t PipelineModel::reserve_search(Resource r, uint64_t t, uint32_t length) {
  if (r == Resource::kNone) return t;
  const auto ri = static_cast<size_t>(r);
  const uint8_t cap = capacity(r);
  for (uint64_t start = t;; ++start) {
    bool free = true;
    for (uint64_t c = start; c < start + length; ++c) {
      const Slot& slot = slots_[c % kWindow];
      if (slot.cycle == c && slot.count(ri) >= cap) {
        free = false;
        break;
      }
    }
    if (!free) continue;
    for (uint64_t c = start; c < start + length; ++c) {
      Slot& slot = slots_[c % kWindow];
      if (slot.cycle != c) {
        slot.cycle = c;
        slot.use = 0;
      }
      slot.use += Slot::one(ri);
    }
    return start;
  }
}

// Candidate causes are noted as the stages are computed (in a local record,
// Charges); commit() then gives the instruction's real stall cycles to them
// in cause order, so the stall counts always add up to the cycles actually lost.
void PipelineModel::commit(const Charges& pending, uint64_t stall_cycles) {
  for (size_t i = 0; i < pending.size() && stall_cycles; ++i) {
    const uint64_t n = std::min(pending[i], stall_cycles);
    stats_.stalls[i] += n;
    last_stalls_[i] = static_cast<uint16_t>(last_stalls_[i] + n);
    stall_cycles -= n;
  }
}

// While the CPU idles or waits, nothing moves: the pipeline restarts at `cycle`,
// empty, and a memo segment starts there (from the start state of an idle:
// the cache alone).
void PipelineModel::idle_until(uint64_t cycle) {
  if (cycle <= last_.done) return;
  if (memo_state_ == MemoState::kReplay) {  // what the replay did not keep
    cache_ = memo_[memo_node_].cache;
    if (memo_[memo_node_].parent != TimingMemo::kNone) last_stalls_ = memo_[memo_node_].stalls;  // (a root's are none)
    sync_stats();
  }
  memo_state_ = MemoState::kOff;
  fetch_barrier_ = cycle;
  barrier_is_branch_ = false;
  last_.fetch = last_.decode = last_.read = last_.execute = last_.done = cycle;
  if (!memo_enabled_ || !retired_any_) return;
  const uint32_t root = memo_.root({cache_, 0, false});
  if (root != TimingMemo::kNone) begin_segment(root, cycle);
}

void PipelineModel::clear_cache() {
  leave_memo();  // a key does not say that the cache was cleared before it
  cache_.clear();
}

void PipelineModel::set_memo(bool on) {
  memo_allowed_ = on;
  if (!on) {
    leave_memo();
    memo_enabled_ = false;
  }
}

uint64_t PipelineModel::enter_interrupt(const StepInfo& step, uint32_t st_at_fetch) {
  leave_memo();
  last_stalls_.fill(0);
  return account<true>(step, st_at_fetch);
}

namespace {
bool drains(const StepInfo& step) { return step.row && kDrains[static_cast<size_t>(step.row->timing)]; }
}  // namespace

// Everything but a replayed instruction (retire()).
uint64_t PipelineModel::retire_slow(const StepInfo& step, uint32_t st_at_fetch) {
  if (memo_state_ == MemoState::kOff) {
    const uint64_t done = retire_by_rules(step, st_at_fetch);
    if (memo_enabled_ && drains(step)) drain_point();  // a segment starts after it
    return done;
  }
  TimingKey key;
  const bool covered = TimingKey::of(step, st_at_fetch, key);
  return retire_and_record(step, st_at_fetch, covered, key);
}

uint64_t PipelineModel::retire_and_record(const StepInfo& step, uint32_t st_at_fetch, bool covered,
                                          const TimingKey& key) {
  if (!covered) {
    leave_memo();
    return retire_by_rules(step, st_at_fetch);
  }
  if (memo_state_ == MemoState::kReplay && at_crossed_drain()) {
    // The hint's part of the root's children did not have the key.
    const uint32_t next = root_child(key);
    if (next != TimingMemo::kNone) {
      replay(next);
      return last_.done;
    }
  }
  if (memo_state_ == MemoState::kReplay) rebuild();  // a new path from here: the rules take over, the memo records it
  const uint64_t done = retire_by_rules(step, st_at_fetch);
  record(key, step.row);
  if (drains(step)) drain_point();
  return done;
}

uint64_t PipelineModel::retire_by_rules(const StepInfo& step, uint32_t st_at_fetch) {
  last_stalls_.fill(0);
  if (step.interrupt_taken) account<true>(step, st_at_fetch);
  return account<false>(step, st_at_fetch);
}

// ---- The segment memo (timing_memo.hpp) ----

void PipelineModel::begin_segment(uint32_t root, uint64_t wake) {
  memo_root_ = memo_node_ = root;
  memo_wake_ = wake;  // == last_.done: the replay's now()
  memo_start_stats_ = stats_;
  memo_state_ = MemoState::kReplay;  // (a root without a path yet: the first key misses, and recording starts)
}

// The state the rules have at the start of the segment, from its start
// state alone: nothing before the wake W matters to them any more but the
// cache and, after a drain, how far before W it was decoded (the branch
// stall they charge the next fetch). Every earlier reservation and register
// write lies before W, where no later instruction looks (timing_memo.hpp),
// so they need no restoring: the ring's slots there are stale, and the
// register groups count as written long ago.
void PipelineModel::restore_start() {
  const TimingMemo::Start& start = memo_.start_of(memo_root_);
  const uint64_t wake = memo_wake_;
  const uint64_t decoded = wake - start.drain_lead;
  last_ = Timing{decoded, decoded, decoded, decoded, wake};
  fetch_barrier_ = wake;
  barrier_is_branch_ = start.after_drain;
  group_ready_.fill(0);
  cache_ = start.cache;
  stats_ = memo_start_stats_;
}

// The state the rules would have reached on the path replayed so far: the
// segment's start state, then the rules over the path's keys.
void PipelineModel::rebuild() {
  if (at_crossed_drain()) memo_node_ = memo_root_;  // (the path so far is none of the root's segment)
  restore_start();
  for (const uint32_t node : memo_.path_to(memo_node_)) {
    const TimingMemo::Node& n = memo_[node];
    retire_by_rules(n.key.step_info(n.row), n.key.st());
  }
  memo_state_ = MemoState::kRecord;
  ++memo_counts_.rebuilds;
}

void PipelineModel::drain_point() {
  const TimingMemo::Start start{cache_, static_cast<uint32_t>(last_.done - last_.decode), true};
  uint32_t root = TimingMemo::kNone;
  if (memo_state_ == MemoState::kRecord) {  // (TimingMemo::kLongSegment)
    root = memo_.find_root(start);
    if (root == TimingMemo::kNone && memo_[memo_node_].depth >= TimingMemo::kLongSegment) root = memo_.root(start);
    if (root == TimingMemo::kNone) return;  // the segment goes on
    memo_.link_drain(memo_node_, root);
  } else {  // no segment: one starts here
    root = memo_.root(start);
    if (root == TimingMemo::kNone) return;
  }
  begin_segment(root, last_.done);
}

void PipelineModel::cross() {
  const TimingMemo::Node& n = memo_[memo_node_];
  last_stalls_ = n.stalls;  // last_stalls() once the root is the current node
  memo_start_stats_.cache_hits += n.hit_sum;
  memo_start_stats_.cache_misses += n.miss_sum;
  for (size_t i = 0; i < n.stall_sums.size(); ++i) memo_start_stats_.stalls[i] += n.stall_sums[i];
  memo_wake_ = last_.done;
  memo_root_ = memo_.next_root(memo_node_);
}

uint32_t PipelineModel::root_child(const TimingKey& key) {
  const uint32_t drain = memo_node_;
  memo_node_ = memo_root_;
  const uint32_t next = memo_.child(memo_root_, key);
  if (next != TimingMemo::kNone) memo_.set_hint(drain, next);
  return next;
}

void PipelineModel::sync_stats() const {
  if (memo_state_ != MemoState::kReplay) return;
  const TimingMemo::Node& n = memo_[at_crossed_drain() ? memo_root_ : memo_node_];  // (a root's sums are 0)
  const CycleStats& start = memo_start_stats_;
  stats_.cache_hits = start.cache_hits + n.hit_sum;
  stats_.cache_misses = start.cache_misses + n.miss_sum;
  for (size_t i = 0; i < n.stall_sums.size(); ++i) stats_.stalls[i] = start.stalls[i] + n.stall_sums[i];
}

void PipelineModel::record(const TimingKey& key, const isa::InstructionRow* row) {
  const uint64_t w = memo_wake_;
  // Offsets are 32-bit: a segment longer than that (a program that never
  // idles for minutes of emulated time) is not remembered further.
  if (memo_.full() || last_.done - w > UINT32_MAX || fetch_barrier_ < w) {
    memo_state_ = MemoState::kOff;
    return;
  }
  TimingMemo::Node n;
  n.key = key;
  n.row = row;
  n.decode = static_cast<uint32_t>(last_.decode - w);
  n.done = static_cast<uint32_t>(last_.done - w);
  n.barrier = static_cast<uint32_t>(fetch_barrier_ - w);
  n.stalls = last_stalls_;
  // Recording follows the rules from the segment's start (begin_segment or
  // rebuild()), so the segment's sums are the totals less the start's; a
  // segment is shorter than 2^32 cycles (above), so are they.
  const CycleStats& start = memo_start_stats_;
  n.hit_sum = static_cast<uint32_t>(stats_.cache_hits - start.cache_hits);
  n.miss_sum = static_cast<uint32_t>(stats_.cache_misses - start.cache_misses);
  for (size_t i = 0; i < n.stall_sums.size(); ++i) n.stall_sums[i] = static_cast<uint32_t>(stats_.stalls[i] - start.stalls[i]);
  n.cache = cache_;
  memo_node_ = memo_.add(memo_node_, n);
  ++memo_counts_.recorded;
}

// Back to the rules alone until the next idle, with the state they would have.
void PipelineModel::leave_memo() {
  if (memo_state_ == MemoState::kReplay) rebuild();
  memo_state_ = MemoState::kOff;
}

// One instruction (or, with `pseudo_interrupt`, the interrupt entry before it,
// timed like a TRAP: vector read, PC push, pipeline drained).
template <bool pseudo_interrupt>
uint64_t PipelineModel::account(const StepInfo& step, uint32_t st) {
  const Timing prev = last_;
  Timing t;
  // Candidate stall causes, by StallCause (locals: most instructions have none).
  uint64_t branch = 0, registers = 0, memory = 0, wait = 0, miss = 0;
  const TimingClass timing = pseudo_interrupt ? TimingClass::kTrap
                                              : (step.row ? step.row->timing : TimingClass::kSingleCycle);
  // The accesses as locals: reserve() writes this model's slots, which the
  // compiler cannot tell apart from `step`, so it would reload them.
  const MemoryAccess* const accesses = step.accesses.data();
  const uint8_t first_access = pseudo_interrupt ? 0 : step.interrupt_accesses;
  const uint8_t end_access = pseudo_interrupt ? step.interrupt_accesses : step.access_count;

  // ---- Fetch: the stage is free once the previous instruction has moved to
  // decode; after a pipeline-draining instruction, not before it executed.
  const uint64_t stage_free = prev.decode;
  t.fetch = std::max(stage_free, fetch_barrier_);
  if (fetch_barrier_ > stage_free && barrier_is_branch_) branch = fetch_barrier_ - stage_free;
  uint64_t fetched = t.fetch + 1;  // RPTS repetitions and the interrupt entry need no fetch
  if (!pseudo_interrupt && step.fetched) {
    // Classified once per record (Cpu::step), with the bus-control values in force when the fetch began.
    const Access where = t.fetch < control_changes_[1].effective ? fetch_timing(step, t.fetch) : step.fetch_where;
    const bool external = where.resource == Resource::kPrimaryBus || where.resource == Resource::kExpansionBus;
    const CacheOutcome c = external ? cache_.fetch(step.pc, st) : CacheOutcome::kBypass;
    if (c == CacheOutcome::kHit) {
      ++stats_.cache_hits;
    } else {
      const uint64_t start = reserve(where.resource, t.fetch, 1u + where.wait_states);
      memory = start - t.fetch;
      if (c == CacheOutcome::kBypass) {
        wait = where.wait_states;
      } else {
        ++stats_.cache_misses;
        miss = where.wait_states;
      }
      fetched = start + 1 + where.wait_states;
    }
  }

  // ---- Decode: after the fetch, once the previous instruction moved on to
  // read, and not before the registers it addresses with are written (UG 8-6).
  t.decode = std::max(fetched, prev.read);
  if (!pseudo_interrupt && (step.address_registers_used & kAnyGroup)) {
    uint64_t registers_ready = 0;
    for (size_t g = 0; g < kGroups.size(); ++g) {
      if (step.address_registers_used & kGroups[g]) registers_ready = std::max(registers_ready, group_ready_[g]);
    }
    if (registers_ready > t.decode) {
      registers = registers_ready - t.decode;
      t.decode = registers_ready;
    }
  }

  // ---- Read: memory operands in program order; each waits for its resource.
  t.read = std::max(t.decode + 1, prev.execute);
  uint64_t read_done = t.read + 1;
  bool any_write = false;
  for (uint8_t i = first_access; i < end_access; ++i) {
    const MemoryAccess& a = accesses[i];
    if (a.write) {
      any_write = true;
      continue;
    }
    const uint64_t start = reserve(a.where.resource, t.read, 1u + a.where.wait_states);
    memory += start - t.read;
    wait += a.where.wait_states;
    read_done = std::max(read_done, start + 1 + a.where.wait_states);
  }

  // ---- Execute: one instruction at a time; results and memory writes.
  t.execute = std::max(read_done, prev.done);
  // TRAP: 5 cycles (UG 13-243); an interlocked instruction's handshake waits.
  const uint64_t interlock = pseudo_interrupt ? 0 : step.wait_cycles;
  t.done = t.execute + (timing == TimingClass::kTrap ? 2 : 1) + interlock;
  if (any_write) {
    for (uint8_t i = first_access; i < end_access; ++i) {
      const MemoryAccess& a = accesses[i];
      if (!a.write) continue;
      const uint64_t start = reserve(a.where.resource, t.execute, 1u + a.where.wait_states);
      memory += start - t.execute;
      wait += a.where.wait_states;
      t.done = std::max(t.done, start + 1 + a.where.wait_states);
      if (a.address == Bus::kPrimaryBusControl || a.address == Bus::kExpansionBusControl) {
        control_changes_[0] = control_changes_[1];
        control_changes_[1] = {start + 1 + a.where.wait_states, bus_.controls_before_write()};
      }
    }
  }

  if (!pseudo_interrupt && (step.registers_written & kAnyGroup)) {
    for (size_t g = 0; g < kGroups.size(); ++g) {
      if (step.registers_written & kGroups[g]) group_ready_[g] = t.done;
    }
  }
  // The cycles this instruction completed later than one after its predecessor
  // (the pipeline fill before the very first one is not a stall).
  const uint64_t expected = retired_any_ ? prev.done + 1 : 4;
  static_assert(static_cast<size_t>(StallCause::kCount) == 7, "one local per cause above");
  if (t.done > expected) [[unlikely]] commit({branch, registers, memory, wait, miss, interlock, 0}, t.done - expected);
  retired_any_ = true;
  if (pseudo_interrupt || kDrains[static_cast<size_t>(timing)]) {
    fetch_barrier_ = t.done;
    barrier_is_branch_ = true;
  }
  last_ = t;
  return t.done;
}

}  // namespace c30::core
