#include "core/instruction_cache.hpp"

#include <cstddef>

#include "arith/status.hpp"

namespace c30::core {

void InstructionCache::clear() {
  for (Segment& s : segments_) s = Segment{};
  mru_ = 0;
}

// Everything but a hit in the most recently used segment (fetch()).
CacheOutcome InstructionCache::fetch_other(uint32_t address, uint32_t st) {
  const bool frozen = (st & st::kCF) != 0;
  const uint32_t tag = tag_of(address);
  const uint32_t word = 1u << (address & 31u);
  for (int i = 0; i < 2; ++i) {
    Segment& s = segments_[static_cast<std::size_t>(i)];
    if (s.tag != tag) continue;
    if (s.present & word) {
      if (!frozen) mru_ = i;
      return CacheOutcome::kHit;
    }
    if (!frozen) {
      s.present |= word;  // subsegment miss: fetch and keep the word
      mru_ = i;
    }
    return CacheOutcome::kWordMiss;
  }
  if (!frozen) {  // segment miss: replace the least recently used segment
    const int lru = 1 - mru_;
    Segment& s = segments_[static_cast<std::size_t>(lru)];
    s.tag = tag;
    s.present = word;
    mru_ = lru;
  }
  return CacheOutcome::kSegmentMiss;
}

}  // namespace c30::core
