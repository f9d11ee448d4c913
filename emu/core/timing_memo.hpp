// The cycle model's memo of wake-to-idle segments (docs/cycle-model.md,
// "Segment memo").
//
// After an idle (IDLE, or the wait for an interlock), the pipeline restarts
// empty at the wake cycle W: every stage time is W, no reservation or
// register write lies at or after W. From there on, what the model computes
// for each instruction, relative to W, depends only on the instruction cache's
// state at W and on each instruction's timing inputs (its key below). A
// controller woken by the same interrupt every sample runs the same path
// with the same inputs, so the model's answers can be remembered once and
// looked up afterwards.
//
// The same holds after an instruction that drains the pipeline (a standard
// branch, call, return, trap, RPTS/RPTB set-up) has completed at D: the next
// fetch waits for D, every reservation and register write of earlier
// instructions lies before D, and the only trace of the past the rules still
// read is how long before D the drain was decoded (the branch stall they
// charge the next fetch). So a segment also starts at each drain, from a
// start state (cache, D - decode): loops that never idle repeat too.
//
// The memo is a tree per start state: a node is one instruction, identified
// by its key, holding what the model answered for it (stage times relative to
// W, its stalls, the cache after it). A drain's node names the start state
// its segment goes on from (`next_root`), so the trees link into a graph that
// a loop goes round. Following it costs a key comparison per instruction
// instead of the pipeline rules. When the path leaves the tree (a new key),
// the PipelineModel rebuilds its exact state by running the rules over the
// keys of the path so far from the segment's start and records from there.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "arith/status.hpp"
#include "core/cpu.hpp"
#include "core/instruction_cache.hpp"
#include "isa/registers.hpp"

namespace c30::core {

// The register groups of TI's register conflicts (UG 8-6): group 1 AR0-7,
// IR0, IR1, BK; group 2 DP; group 3 SP. The model and the memo's keys see a
// register only through its group.
inline constexpr std::array<uint32_t, 3> kRegisterGroups = {
    0xFF00u | (1u << isa::reg::kIR0) | (1u << isa::reg::kIR1) | (1u << isa::reg::kBK), 1u << isa::reg::kDP,
    1u << isa::reg::kSP};
inline constexpr uint32_t kAnyRegisterGroup = kRegisterGroups[0] | kRegisterGroups[1] | kRegisterGroups[2];

// Everything PipelineModel::account() reads of one retired instruction (and
// of the ST at its fetch), packed so that equal keys mean equal timing given
// an equal model state. Instructions the memo does not cover (an interlocked
// wait, a write to a bus-control register, more wait states than the key
// holds) have no key.
struct TimingKey {
  uint64_t head = 0;       // pc, timing class, flags, fetch resource and wait states, ST's cache bits
  uint64_t accesses = 0;   // up to four accesses: resource, direction, wait states
  // The registers addressed with (high half) and written (low half), whole
  // masks: the model asks only about the conflict groups', but the masks as
  // they are cost nothing to pack (a path that differs only in which R0-R7
  // it writes is told apart for nothing, which is never wrong).
  uint64_t registers = 0;

  bool operator==(const TimingKey& o) const {
    return head == o.head && accesses == o.accesses && registers == o.registers;
  }
  // Builds the key of `step`; false if the memo cannot cover it. (Inline:
  // it runs for every instruction the memo answers.)
  static bool of(const StepInfo& step, uint32_t st, TimingKey& key);
  // The part of the head fixed by the word at a PC and how its fetch is
  // timed: the CPU keeps it with the predecoded record and hands it over in
  // StepInfo::key_word_head (with kWordHeadKnown set), so that of() need not
  // rebuild it for every instruction.
  static uint64_t word_head(uint32_t pc, const isa::InstructionRow* row, Access fetch_where) {
    const auto timing = row ? row->timing : isa::TimingClass::kSingleCycle;
    return uint64_t{pc & 0xFFFFFFu} | (uint64_t{static_cast<uint8_t>(timing)} << kTimingShift) |
           (uint64_t{static_cast<uint8_t>(fetch_where.resource)} << kFetchResourceShift) |
           (uint64_t{fetch_where.wait_states} << kFetchWaitShift);
  }
  static constexpr uint64_t kWordHeadKnown = uint64_t{1} << 63;
  // StepInfo::key_word_head of a step a cycle-mode batch ran from a record
  // (no interrupt entry before it): the record's head (word_head() with
  // kWordHeadKnown) and whether the word was fetched (not an RPTS repetition).
  static uint64_t batch_head(uint64_t record_head, bool fetched) {
    return record_head | (uint64_t{fetched} << kFetchedBit);
  }
  // The key of a step with a known word head (batch_head()) from its own
  // parts: of() for a step without an interrupt entry, a wait or a
  // bus-control write. A cycle-mode batch keys the steps of a plain run with
  // it (an instruction that waits or writes a bus-control register ends the
  // run first), without assembling their whole StepInfo.
  static TimingKey known_head(uint64_t batch_head, uint32_t st, uint8_t access_count, uint64_t access_key,
                              uint32_t address_registers_used, uint32_t registers_written) {
    TimingKey key;
    key.head = (batch_head & ~kWordHeadKnown) | (uint64_t{access_count} << kAccessCountShift) |
               (uint64_t{st & kCacheBits} << (kCacheBitsAt - 10));
    key.accesses = access_key;
    key.registers = (uint64_t{address_registers_used} << 32) | registers_written;
    return key;
  }
  // The step info account() would see (the inverse of of(), up to the fields
  // account() does not read): how the model is re-run over a remembered path.
  StepInfo step_info(const isa::InstructionRow* row) const;
  uint32_t st() const;

 private:
  // head, low bit first.
  static constexpr unsigned kTimingShift = 24, kFetchedBit = 28, kInterruptBit = 29, kInterruptAccessesShift = 30,
                            kAccessCountShift = 33, kFetchResourceShift = 36, kFetchWaitShift = 40,
                            kCacheBitsAt = 48;  // ST's CF (bit 10) and CE (bit 11) at 48-49
  static constexpr uint32_t kCacheBits = st::kCF | st::kCE;
  static_assert(kCacheBits == 3u << 10);
  static_assert(kFetchWaitShift + 8 <= kCacheBitsAt && kCacheBitsAt + 2 < 63, "kWordHeadKnown is outside the head");
  // accesses: AccessKey's 13 bits an access (packed by the CPU as it records them).
  static_assert(AccessKey::kBits * 4 <= 64);
};

inline bool TimingKey::of(const StepInfo& step, uint32_t st, TimingKey& key) {
  static_assert(static_cast<size_t>(Resource::kNone) < 16 && std::tuple_size_v<decltype(step.accesses)> == 4);
  // A bus-control write is not covered (StepInfo::bus_control_write).
  if (step.wait_cycles != 0 || step.bus_control_write) return false;
  uint64_t head = step.key_word_head;
  if (!(head & kWordHeadKnown)) [[unlikely]] {  // not batch_head(): built here, with any interrupt entry
    head = word_head(step.pc, step.row, step.fetch_where) | (uint64_t{step.fetched} << kFetchedBit) |
           (uint64_t{step.interrupt_taken} << kInterruptBit) |
           (uint64_t{step.interrupt_accesses} << kInterruptAccessesShift);
  }
  key = known_head(head, st, step.access_count, step.access_key, step.address_registers_used, step.registers_written);
  return true;
}

class TimingMemo {
 public:
  static constexpr uint32_t kNone = UINT32_MAX;
  // Bounds: a program whose wake-to-idle paths never repeat (a loop over
  // data-dependent branches, say) stops being recorded once these are full;
  // what is recorded is still used.
  static constexpr size_t kMaxNodes = 1u << 17;
  static constexpr size_t kMaxRoots = 64;
  // A segment goes on through drains (a path from a wake to the next idle
  // stays one path of the tree) unless a drain's start state already is a
  // root, which closes a loop, or the segment has grown this long: a loop
  // that never idles is unrolled at most this far before it closes.
  static constexpr uint32_t kLongSegment = 1024;

  // Where a segment starts, apart from its cycle: the cache then, and (after
  // a drain) how many cycles before it the drain was decoded; an idle's wake
  // has none (the fetch waits for the wake, which is no branch stall).
  struct Start {
    InstructionCache cache;
    uint32_t drain_lead = 0;  // D - the drain's decode cycle
    bool after_drain = false;
    bool operator==(const Start&) const = default;
  };

  struct Node {
    TimingKey key;
    const isa::InstructionRow* row = nullptr;
    uint32_t parent = kNone;
    // What the model answered, relative to the segment's wake cycle: its
    // decode and completion, and the fetch barrier after it.
    uint32_t decode = 0, done = 0, barrier = 0;
    std::array<uint16_t, 7> stalls{};  // PipelineModel::last_stalls() after it
    // The statistics the segment added from its wake up to and including this
    // instruction: a replay adds nothing per instruction, the model's totals
    // are the segment start's plus these (PipelineModel::sync_stats).
    std::array<uint32_t, 7> stall_sums{};
    uint32_t hit_sum = 0, miss_sum = 0;
    InstructionCache cache;  // the cache after it
    uint32_t start = 0;      // a root's start state (starts_)
    uint32_t depth = 0;      // instructions from its root up to and including it
  };

  void clear() {
    nodes_.clear();
    links_.clear();
    roots_.clear();
    starts_.clear();
  }
  bool full() const { return nodes_.size() >= kMaxNodes; }
  // The root for segments starting from `start` (kNone if none and no room).
  uint32_t root(const Start& start);
  // The same without adding one.
  uint32_t find_root(const Start& start) const;
  const Start& start_of(uint32_t root) const { return starts_[nodes_[root].start]; }
  // The child of `parent` with `key`, or kNone. (For a drain linked to a
  // root: the root's child, found from the one taken after it last time on;
  // kNone may then mean that it lies before that one: PipelineModel asks the
  // root itself.)
  uint32_t child(uint32_t parent, const TimingKey& key) const {
    for (uint32_t c = links_[parent].first_child; c != kNone; c = links_[c].next_sibling) {
      if (links_[c].key == key) return c;
    }
    return kNone;
  }
  // The root's child taken after a linked drain: where child() starts next time.
  void set_hint(uint32_t drain, uint32_t child) { links_[drain].first_child = child; }
  // A node's completion (Node::done), as a replay reads it.
  uint32_t done(uint32_t i) const { return links_[i].done; }
  // The root a drain's segment goes on from (kNone: the segment goes on).
  uint32_t next_root(uint32_t i) const { return links_[i].next_root; }
  // Links the drain `node` (a leaf) to the root its successors start from.
  void link_drain(uint32_t node, uint32_t root) {
    links_[node].next_root = root;
    links_[node].first_child = links_[root].first_child;  // the hint: the root's children from the first
  }
  // Adds a child to `parent` (the caller checked full() and child()).
  uint32_t add(uint32_t parent, const Node& node);
  const Node& operator[](uint32_t i) const { return nodes_[i]; }
  // The nodes from the root's first instruction down to `node`, in order.
  std::vector<uint32_t> path_to(uint32_t node) const;
  size_t size() const { return nodes_.size(); }

 private:
  // What a replay reads of every node it passes (child(), done(),
  // next_root()), apart from the rest: 40 bytes a node, so that a segment's
  // path of a few hundred instructions stays in the first-level cache and in
  // address order. A drain linked to a root has no children of its own: its
  // first_child is a hint, the child of next_root taken after it last time.
  struct Link {
    TimingKey key;
    uint32_t first_child = kNone, next_sibling = kNone;
    uint32_t done = 0;
    uint32_t next_root = kNone;
  };
  static_assert(sizeof(TimingKey) == 24);
  std::vector<Node> nodes_;
  std::vector<Link> links_;  // links_[i] belongs to nodes_[i]
  std::vector<Start> starts_;   // starts_[k] is the start of roots_[k]
  std::vector<uint32_t> roots_;
};

}  // namespace c30::core
