#include "core/timing_memo.hpp"

#include <algorithm>

#include "arith/status.hpp"

namespace c30::core {

namespace {

// TimingKey::head, low bit first.
constexpr unsigned kTimingShift = 24, kFetchedBit = 28, kInterruptBit = 29, kInterruptAccessesShift = 30,
                   kAccessCountShift = 33, kFetchResourceShift = 36, kFetchWaitShift = 40,
                   kCacheBitsAt = 48;  // ST's CF (bit 10) and CE (bit 11) at 48-49
constexpr uint32_t kCacheBits = st::kCF | st::kCE;
static_assert(kCacheBits == 3u << 10);
// TimingKey::accesses: 13 bits an access.
constexpr unsigned kAccessBits = 13, kAccessWriteBit = 4, kAccessWaitShift = 5;

// TimingKey::registers: the registers of the conflict groups (bits 8-20 of a
// register mask: AR0-7, DP, IR0, IR1, BK, SP) as they are, 16 bits each; the
// model only asks for their groups, but keeping them is cheaper than mapping.
constexpr unsigned kGroupRegistersShift = 8;
static_assert((kAnyRegisterGroup >> kGroupRegistersShift) <= 0xFFFFu &&
              (kAnyRegisterGroup & ((1u << kGroupRegistersShift) - 1)) == 0);

}  // namespace

bool TimingKey::of(const StepInfo& step, uint32_t st, TimingKey& key) {
  static_assert(static_cast<size_t>(Resource::kNone) < 16 && std::tuple_size_v<decltype(step.accesses)> == 4);
  if (step.wait_cycles != 0) return false;
  const auto timing = step.row ? step.row->timing : isa::TimingClass::kSingleCycle;
  uint64_t head = step.pc & 0xFFFFFFu;
  head |= uint64_t{static_cast<uint8_t>(timing)} << kTimingShift;
  head |= uint64_t{step.fetched} << kFetchedBit;
  head |= uint64_t{step.interrupt_taken} << kInterruptBit;
  head |= uint64_t{step.interrupt_accesses} << kInterruptAccessesShift;
  head |= uint64_t{step.access_count} << kAccessCountShift;
  head |= uint64_t{static_cast<uint8_t>(step.fetch_where.resource)} << kFetchResourceShift;
  head |= uint64_t{step.fetch_where.wait_states} << kFetchWaitShift;
  head |= uint64_t{st & kCacheBits} << (kCacheBitsAt - 10);
  uint64_t accesses = 0;
  for (uint8_t i = 0; i < step.access_count; ++i) {
    const MemoryAccess& a = step.accesses[i];
    // A bus-control write changes how later fetches are timed from a cycle of
    // its own (PipelineModel::fetch_timing): not covered.
    if (a.write && (a.address == Bus::kPrimaryBusControl || a.address == Bus::kExpansionBusControl)) return false;
    const uint64_t bits = uint64_t{static_cast<uint8_t>(a.where.resource)} | (uint64_t{a.write} << kAccessWriteBit) |
                          (uint64_t{a.where.wait_states} << kAccessWaitShift);
    accesses |= bits << (kAccessBits * i);
  }
  key.head = head;
  key.accesses = accesses;
  key.registers = ((step.address_registers_used & kAnyRegisterGroup) >> kGroupRegistersShift) |
                  (((step.registers_written & kAnyRegisterGroup) >> kGroupRegistersShift) << 16);
  return true;
}

StepInfo TimingKey::step_info(const isa::InstructionRow* row) const {
  StepInfo s;
  s.pc = static_cast<uint32_t>(head & 0xFFFFFFu);
  s.row = row;
  s.fetched = (head >> kFetchedBit) & 1u;
  s.interrupt_taken = (head >> kInterruptBit) & 1u;
  s.interrupt_accesses = static_cast<uint8_t>((head >> kInterruptAccessesShift) & 7u);
  s.access_count = static_cast<uint8_t>((head >> kAccessCountShift) & 7u);
  s.fetch_where.resource = static_cast<Resource>((head >> kFetchResourceShift) & 15u);
  s.fetch_where.wait_states = static_cast<uint8_t>((head >> kFetchWaitShift) & 0xFFu);
  s.address_registers_used = (registers & 0xFFFFu) << kGroupRegistersShift;
  s.registers_written = (registers >> 16) << kGroupRegistersShift;
  for (uint8_t i = 0; i < s.access_count; ++i) {
    const uint64_t bits = accesses >> (kAccessBits * i);
    MemoryAccess& a = s.accesses[i];
    a.where.resource = static_cast<Resource>(bits & 15u);
    a.write = (bits >> kAccessWriteBit) & 1u;
    a.where.wait_states = static_cast<uint8_t>((bits >> kAccessWaitShift) & 0xFFu);
  }
  s.retired = true;
  return s;
}

uint32_t TimingKey::st() const { return static_cast<uint32_t>(head >> (kCacheBitsAt - 10)) & kCacheBits; }

uint32_t TimingMemo::root(const InstructionCache& cache) {
  for (const auto& [start, node] : roots_) {
    if (start == cache) return node;
  }
  if (roots_.size() >= kMaxRoots || full()) return kNone;
  const auto node = static_cast<uint32_t>(nodes_.size());
  nodes_.emplace_back().cache = cache;  // a root's "cache after it" is the start state
  roots_.emplace_back(cache, node);
  return node;
}

uint32_t TimingMemo::add(uint32_t parent, const Node& node) {
  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back(node);
  Node& n = nodes_.back();
  n.parent = parent;
  n.first_child = kNone;
  n.next_sibling = nodes_[parent].first_child;
  nodes_[parent].first_child = index;
  return index;
}

std::vector<uint32_t> TimingMemo::path_to(uint32_t node) const {
  std::vector<uint32_t> path;
  for (uint32_t n = node; nodes_[n].parent != kNone; n = nodes_[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace c30::core
