// The 64-word instruction cache (TI-UG 4-19..4-21; c30-facts.md §6): two
// 32-word segments with 19-bit segment start addresses (address bits 23-5), a
// present flag per word, and a 2-entry LRU stack. Only fetches from external
// memory use it. ST controls it: CE enables, CF freezes (hits are served, the
// LRU order and contents do not change), CC clears.
#pragma once

#include <array>
#include <cstdint>

namespace c30::core {

enum class CacheOutcome : uint8_t { kBypass, kHit, kWordMiss, kSegmentMiss };

class InstructionCache {
 public:
  InstructionCache() { clear(); }

  // Reset state: all present flags clear, segment 0 most recently used (UG 4-20).
  void clear();
  // One fetch from external memory at `address` with the current ST.
  CacheOutcome fetch(uint32_t address, uint32_t st);

  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }

 private:
  struct Segment {
    uint32_t tag = 0xFFFFFFFF;  // address bits 23-5
    uint32_t present = 0;       // bit n = word n present
  };
  std::array<Segment, 2> segments_{};
  int mru_ = 0;  // the other segment is the LRU one
  uint64_t hits_ = 0, misses_ = 0;
};

}  // namespace c30::core
