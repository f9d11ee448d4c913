// Shared helpers for the peripheral tests: an interrupt recorder.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "periph/peripheral.hpp"

namespace c30::test {

struct Irq {
  unsigned bit = 0;
  uint64_t cycle = 0;
  bool operator==(const Irq&) const = default;
};

inline std::ostream& operator<<(std::ostream& os, const Irq& i) {
  return os << "{bit " << i.bit << " @" << i.cycle << "}";
}

struct IrqLog {
  std::vector<Irq> events;
  periph::InterruptSink sink() {
    return [this](unsigned bit, uint64_t cycle) { events.push_back({bit, cycle}); };
  }
  std::vector<Irq> of(unsigned bit) const {
    std::vector<Irq> out;
    for (const Irq& e : events) {
      if (e.bit == bit) out.push_back(e);
    }
    return out;
  }
};

}  // namespace c30::test
