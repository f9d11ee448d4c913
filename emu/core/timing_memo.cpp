#include "core/timing_memo.hpp"

#include <algorithm>

#include "arith/status.hpp"

namespace c30::core {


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
  s.address_registers_used = static_cast<uint32_t>(registers >> 32);
  s.registers_written = static_cast<uint32_t>(registers);
  for (uint8_t i = 0; i < s.access_count; ++i) {
    const uint64_t bits = accesses >> (AccessKey::kBits * i);
    MemoryAccess& a = s.accesses[i];
    a.where.resource = static_cast<Resource>(bits & 15u);
    a.write = (bits >> AccessKey::kWriteBit) & 1u;
    a.where.wait_states = static_cast<uint8_t>((bits >> AccessKey::kWaitShift) & 0xFFu);
  }
  s.access_key = accesses;
  s.retired = true;
  return s;
}

uint32_t TimingKey::st() const { return static_cast<uint32_t>(head >> (kCacheBitsAt - 10)) & kCacheBits; }

uint32_t TimingMemo::find_root(const Start& start) const {
  for (size_t k = 0; k < starts_.size(); ++k) {
    if (starts_[k] == start) return roots_[k];
  }
  return kNone;
}

uint32_t TimingMemo::root(const Start& start) {
  if (const uint32_t known = find_root(start); known != kNone) return known;
  if (roots_.size() >= kMaxRoots || full()) return kNone;
  const auto node = static_cast<uint32_t>(nodes_.size());
  Node& n = nodes_.emplace_back();
  n.cache = start.cache;  // a root's "cache after it" is the start state's
  n.start = static_cast<uint32_t>(starts_.size());
  links_.emplace_back();
  starts_.push_back(start);
  roots_.push_back(node);
  return node;
}

uint32_t TimingMemo::add(uint32_t parent, const Node& node) {
  const auto index = static_cast<uint32_t>(nodes_.size());
  nodes_.push_back(node);
  nodes_.back().parent = parent;
  nodes_.back().depth = nodes_[parent].depth + 1;
  links_.push_back({node.key, kNone, links_[parent].first_child, node.done});
  links_[parent].first_child = index;
  return index;
}

std::vector<uint32_t> TimingMemo::path_to(uint32_t node) const {
  std::vector<uint32_t> path;
  for (uint32_t n = node; nodes_[n].parent != kNone; n = nodes_[n].parent) path.push_back(n);
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace c30::core
