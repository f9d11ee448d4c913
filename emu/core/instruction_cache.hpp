// The 64-word instruction cache (TI-UG 4-19..4-21; c30-facts.md §6): two
// 32-word segments with 19-bit segment start addresses (address bits 23-5), a
// present flag per word, and a 2-entry LRU stack. Only fetches from external
// memory use it. ST controls it: CE enables, CF freezes (hits are served, the
// LRU order and contents do not change), CC clears.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "arith/status.hpp"

namespace c30::core {

enum class CacheOutcome : uint8_t { kBypass, kHit, kWordMiss, kSegmentMiss };

class InstructionCache {
 public:
  InstructionCache() { clear(); }

  bool operator==(const InstructionCache&) const = default;

  // Reset state: all present flags clear, segment 0 most recently used (UG 4-20).
  void clear();
  // One fetch from external memory at `address` with the current ST. A hit in
  // the most recently used segment (the common case: straight-line code and
  // loops) changes nothing, frozen or not, so it is answered here.
  CacheOutcome fetch(uint32_t address, uint32_t st) {
    if (!(st & st::kCE)) return CacheOutcome::kBypass;
    const Segment& m = segments_[static_cast<std::size_t>(mru_)];
    if (m.tag == tag_of(address) && ((m.present >> (address & 31u)) & 1u)) return CacheOutcome::kHit;
    return fetch_other(address, st);
  }

 private:
  static uint32_t tag_of(uint32_t address) { return (address >> 5) & 0x7FFFF; }
  CacheOutcome fetch_other(uint32_t address, uint32_t st);

  struct Segment {
    uint32_t tag = 0xFFFFFFFF;  // address bits 23-5
    uint32_t present = 0;       // bit n = word n present
    bool operator==(const Segment&) const = default;
  };
  std::array<Segment, 2> segments_{};
  int mru_ = 0;  // the other segment is the LRU one
};

}  // namespace c30::core
