// The cycle model: TI's four-stage pipeline (fetch, decode, read, execute;
// TI-UG 8-2) applied to the instructions the CPU retires, in order.
//
// For each instruction it computes the cycle it enters each stage from the
// rules below, each a named step in retire() citing its source:
//   * a stage takes one instruction at a time, and an instruction leaves a
//     stage only when the next stage is free (in-order; a stall holds every
//     instruction behind it);
//   * priority E > R > D > F > DMA for memory (UG 8-3): older instructions'
//     accesses are reserved first, so younger fetches wait for them;
//   * branch conflicts: after an instruction that changes the PC the standard
//     way (branches, calls, returns, traps, RPTS/RPTB set-up, interrupts) the
//     next fetch waits until it has executed (UG 7-9, 8-6): 4 cycles;
//     delayed branches cost nothing extra;
//   * register conflicts: decode waits until an earlier instruction's execute
//     has written a register of a group the decode uses for addressing
//     (group 1 AR0-7/IR0/IR1/BK, group 2 DP, group 3 SP; UG 8-6);
//   * memory conflicts: each internal RAM block serves two accesses per
//     cycle, the ROM, each external bus and the peripheral bus one; an access
//     holds its resource for 1 + wait states cycles (docs/fidelity.md T3-T5);
//   * the instruction cache serves external fetches without a bus cycle;
//   * RPTS fetches its instruction once.
// The model never changes what the CPU computes; it only says when.
#pragma once

#include <array>
#include <cstdint>

#include "core/bus.hpp"
#include "core/cpu.hpp"
#include "core/instruction_cache.hpp"
#include "core/timing_memo.hpp"

namespace c30::core {

enum class StallCause : uint8_t { kBranch, kRegister, kMemory, kWaitState, kCacheMiss, kInterlock, kDma, kCount };
const char* stall_cause_name(StallCause c);

struct CycleStats {
  std::array<uint64_t, static_cast<size_t>(StallCause::kCount)> stalls{};
  uint64_t cache_hits = 0;
  uint64_t cache_misses = 0;
  uint64_t total_stalls() const;
};

class PipelineModel {
 public:
  explicit PipelineModel(const Bus& bus) : bus_(bus) { reset(); }

  void reset();
  // Accounts one retired instruction (and the interrupt entry before it, if
  // any). Returns the cycle at which its execute stage completes.
  uint64_t retire(const StepInfo& step, uint32_t st_at_fetch) {
    // The replay is the common case of a controller's interrupt: inline and
    // short; everything else is out of line.
    if (memo_state_ == MemoState::kReplay) {
      TimingKey key;
      if (TimingKey::of(step, st_at_fetch, key)) [[likely]] {
        const uint32_t next = memo_.child(memo_node_, key);
        if (next != TimingMemo::kNone) [[likely]] {
          replay(next);
          return last_.done;
        }
      }
    }
    return retire_slow(step, st_at_fetch);
  }
  // retire() for a step the memo knows by `key` (TimingKey::known_head),
  // without reading its StepInfo: true, and now() is its completion. false
  // (the memo is not replaying, or the path leaves it here) changes nothing:
  // the caller then retires the step with its whole StepInfo.
  bool replay_known(const TimingKey& key) {
    if (memo_state_ != MemoState::kReplay) return false;
    const uint32_t next = memo_.child(memo_node_, key);
    if (next == TimingMemo::kNone) return false;
    replay(next);
    return true;
  }
  // Accounts only the interrupt entry of a step that stopped after it (a
  // breakpoint on the handler); the handler's first instruction retires in the
  // next step. entry + that instruction time exactly as retire() does both.
  uint64_t enter_interrupt(const StepInfo& step, uint32_t st_at_fetch);
  // Time passed outside the pipeline (IDLE): nothing is fetched before `cycle`.
  void idle_until(uint64_t cycle);
  void clear_cache();
  // The segment memo (timing_memo.hpp; on by default): the same answers, bit
  // for bit, looked up instead of computed when a path from an idle's wake or
  // from a drain repeats.
  // Off is for the tests that prove that.
  void set_memo(bool on);
  struct MemoCounts {
    uint64_t replayed = 0;  // instructions answered from the memo
    uint64_t recorded = 0;  // instructions timed by the rules and remembered
    uint64_t rebuilds = 0;  // paths that left the memo (the rules re-run over them)
  };
  const MemoCounts& memo_counts() const { return memo_counts_; }

  uint64_t now() const { return last_.done; }
  // The first cycle >= t at which `r` has room for an access of `length`
  // cycles beside the CPU's accesses (the DMA asks: docs/fidelity.md T8), or
  // kUnsettled if an instruction not yet retired may still use a cycle of
  // [t, t + length): only cycles before settled() are final.
  static constexpr uint64_t kUnsettled = UINT64_MAX - 1;
  // (Asking turns the memo off until reset(): it does not keep reservations.)
  uint64_t first_free(Resource r, uint64_t t, uint32_t length);
  // The DMA may ask from now on: the memo is off until reset(), with every
  // reservation from the current segment's start on made by the rules. (At
  // the first first_free() would be too late: a replayed segment that
  // started after the cycle asked about left no reservations before it.)
  void keep_reservations();
  // Cycles before this are final: the next instruction's fetch, and so every
  // later access, cannot start before the last one's decode stage (or an idle
  // restart).
  uint64_t settled() const {
    if (memo_state_ == MemoState::kReplay) {  // replay() keeps only the completion
      if (at_crossed_drain()) return memo_wake_;  // the root's segment starts at the drain's completion
      const TimingMemo::Node& n = memo_[memo_node_];
      return memo_wake_ + std::max(n.decode, n.barrier);
    }
    return std::max(last_.decode, fetch_barrier_);
  }
  const CycleStats& stats() const {
    sync_stats();
    return stats_;
  }
  // Stall cycles of the most recent retire(), by cause. (At a segment's root,
  // nothing retired since the idle: the last instruction before it.)
  const std::array<uint16_t, static_cast<size_t>(StallCause::kCount)>& last_stalls() const {
    const bool replayed = memo_state_ == MemoState::kReplay && memo_[memo_node_].parent != TimingMemo::kNone;
    return replayed ? memo_[memo_node_].stalls : last_stalls_;
  }

 private:
  struct Timing {
    uint64_t fetch = 0, decode = 0, read = 0, execute = 0, done = 0;
  };
  static constexpr size_t kWindow = 256;  // cycles of resource bookkeeping kept ahead

  // First cycle >= t at which `r` has room for an access lasting `length` cycles; reserves it.
  uint64_t reserve(Resource r, uint64_t t, uint32_t length) {
    if (length == 1 && r != Resource::kNone) {  // the common case: free at t
      Slot& slot = slots_[t % kWindow];
      const auto ri = static_cast<size_t>(r);
      if (slot.cycle != t) {
        slot.cycle = t;
        slot.use = Slot::one(ri);
        return t;
      }
      if (slot.count(ri) < capacity(r)) {
        slot.use += Slot::one(ri);
        return t;
      }
    }
    return reserve_search(r, t, length);
  }
  uint64_t reserve_search(Resource r, uint64_t t, uint32_t length);
  // Internal RAM blocks are dual-access (c30-facts.md §3.1, TI C31 data sheet);
  // the ROM, the peripheral bus and each external bus serve one access a cycle.
  static constexpr uint8_t capacity(Resource r) { return (r == Resource::kRam0 || r == Resource::kRam1) ? 2 : 1; }
  using Charges = std::array<uint64_t, static_cast<size_t>(StallCause::kCount)>;
  void commit(const Charges& pending, uint64_t stall_cycles);
  [[gnu::noinline]] uint64_t retire_slow(const StepInfo& step, uint32_t st);
  [[gnu::noinline]] uint64_t retire_by_rules(const StepInfo& step, uint32_t st);
  [[gnu::noinline]] uint64_t retire_and_record(const StepInfo& step, uint32_t st, bool covered, const TimingKey& key);
  template <bool pseudo_interrupt>
  uint64_t account(const StepInfo& step, uint32_t st);

  const Bus& bus_;
  InstructionCache cache_;
  Timing last_{};
  uint64_t fetch_barrier_ = 0;  // no fetch before this cycle (branch conflicts, IDLE)
  bool barrier_is_branch_ = false;
  // When the execute-stage write of each register group completes.
  std::array<uint64_t, 3> group_ready_{};
  // Resource use per cycle: ring buffer indexed by cycle % kWindow; a slot
  // whose `cycle` is not the cycle asked about is empty.
  // (`use` packs one 8-bit count per Resource, so a new cycle's slot is
  // one store, not eight.)
  struct Slot {
    uint64_t cycle = UINT64_MAX;
    uint64_t use = 0;
    static constexpr uint64_t one(size_t resource) { return uint64_t{1} << (8 * resource); }
    unsigned count(size_t resource) const { return static_cast<unsigned>((use >> (8 * resource)) & 0xFFu); }
  };
  static_assert(static_cast<size_t>(Resource::kNone) < 8, "one count byte per resource");
  std::array<Slot, kWindow> slots_{};
  // While the memo replays, stats_ holds the segment's start; sync_stats()
  // adds what the path replayed so far adds (the node's sums) when asked.
  mutable CycleStats stats_;
  void sync_stats() const;
  std::array<uint16_t, static_cast<size_t>(StallCause::kCount)> last_stalls_{};
  bool retired_any_ = false;
  // The last writes to a bus-control register: from `effective` on the new
  // values hold; a fetch that starts earlier found `before` (the chip had
  // already begun it when the write executed).
  struct ControlChange {
    uint64_t effective = 0;
    Bus::Controls before{};
  };
  std::array<ControlChange, 2> control_changes_{};  // the most recent last
  Access fetch_timing(const StepInfo& step, uint64_t fetch_cycle) const;

  // The segment memo: kReplay follows remembered answers (only last_.decode,
  // last_.done, fetch_barrier_, the stalls and the stats are kept then;
  // rebuild() restores the rest, and idle_until() needs no more), kRecord
  // runs the rules and remembers their answers, kOff runs the rules alone.
  enum class MemoState : uint8_t { kOff, kRecord, kReplay };
  // A segment from `root` whose first fetch waits for `wake` (an idle's
  // wake, or a drain's completion): the model's state as the rules would
  // have it (restore_start), then replay if the root has a path, else record.
  void begin_segment(uint32_t root, uint64_t wake);
  void restore_start();
  // After a drain the rules timed: the segment goes on from the root of the
  // state it leaves (linked to the drain's node when recording).
  void drain_point();
  // `node` is a child of the current node (of its next root, if the current
  // node is a drain linked to one: TimingMemo::child() finds it from the hint).
  void replay(uint32_t node) {
    // Only what is read before the segment ends or rebuild() restores the
    // rest: the completion (now(), idle_until()'s test); settled(),
    // last_stalls() and the statistics read the node itself (sync_stats).
    last_.done = memo_wake_ + memo_.done(node);
    memo_node_ = node;
    ++memo_counts_.replayed;
    if (memo_.next_root(node) != TimingMemo::kNone) [[unlikely]] cross();
  }
  // A drain linked to a root has just been replayed: the root's segment
  // starts at its completion. The current node stays the drain, whose
  // children are the root's (TimingMemo::child() from the hint), so that the
  // next lookup needs no test of its own; the few places that read the
  // current node as a segment's node ask at_crossed_drain() first.
  [[gnu::noinline]] void cross();
  bool at_crossed_drain() const { return memo_.next_root(memo_node_) != TimingMemo::kNone; }
  // A key the drain's hint did not lead to: the root's child with it (kNone
  // if none), the current node then the root.
  uint32_t root_child(const TimingKey& key);
  [[gnu::noinline]] void rebuild();
  void record(const TimingKey& key, const isa::InstructionRow* row);
  void leave_memo();
  TimingMemo memo_;
  MemoState memo_state_ = MemoState::kOff;
  bool memo_allowed_ = true;  // set_memo()
  bool memo_enabled_ = true;  // allowed, and no DMA has asked first_free() since reset
  uint32_t memo_node_ = TimingMemo::kNone;  // the last instruction's node (or the root)
  uint32_t memo_root_ = TimingMemo::kNone;  // the segment's root
  uint64_t memo_wake_ = 0;
  CycleStats memo_start_stats_;  // the statistics at the segment's start
  MemoCounts memo_counts_;
};

}  // namespace c30::core
