// The indirect-mode table (c30-facts.md §4.2; ✔ G-format and byte examples there).
#include "isa/indirect_modes.hpp"

#include <array>

namespace c30::isa {
namespace {

using enum IndexSource;
using enum Modify;

constexpr std::array<IndirectModeRow, kIndirectModeCount> kIndirectModes = {{
    // code  syntax            index          subtract  modify
    {0x00, "*+ARn(d)",     kDisplacement, false, kUnchanged},
    {0x01, "*-ARn(d)",     kDisplacement, true,  kUnchanged},
    {0x02, "*++ARn(d)",    kDisplacement, false, kPre},
    {0x03, "*--ARn(d)",    kDisplacement, true,  kPre},
    {0x04, "*ARn++(d)",    kDisplacement, false, kPost},
    {0x05, "*ARn--(d)",    kDisplacement, true,  kPost},
    {0x06, "*ARn++(d)%",   kDisplacement, false, kPostCircular},
    {0x07, "*ARn--(d)%",   kDisplacement, true,  kPostCircular},
    {0x08, "*+ARn(IR0)",   kIR0,          false, kUnchanged},
    {0x09, "*-ARn(IR0)",   kIR0,          true,  kUnchanged},
    {0x0A, "*++ARn(IR0)",  kIR0,          false, kPre},
    {0x0B, "*--ARn(IR0)",  kIR0,          true,  kPre},
    {0x0C, "*ARn++(IR0)",  kIR0,          false, kPost},
    {0x0D, "*ARn--(IR0)",  kIR0,          true,  kPost},
    {0x0E, "*ARn++(IR0)%", kIR0,          false, kPostCircular},
    {0x0F, "*ARn--(IR0)%", kIR0,          true,  kPostCircular},
    {0x10, "*+ARn(IR1)",   kIR1,          false, kUnchanged},
    {0x11, "*-ARn(IR1)",   kIR1,          true,  kUnchanged},
    {0x12, "*++ARn(IR1)",  kIR1,          false, kPre},
    {0x13, "*--ARn(IR1)",  kIR1,          true,  kPre},
    {0x14, "*ARn++(IR1)",  kIR1,          false, kPost},
    {0x15, "*ARn--(IR1)",  kIR1,          true,  kPost},
    {0x16, "*ARn++(IR1)%", kIR1,          false, kPostCircular},
    {0x17, "*ARn--(IR1)%", kIR1,          true,  kPostCircular},
    {0x18, "*ARn",         kNone,         false, kUnchanged},
    {0x19, "*ARn++(IR0)B", kIR0,          false, kPostBitReversed},
}};

static_assert([] {
  for (std::size_t i = 0; i < kIndirectModes.size(); ++i) {
    if (kIndirectModes[i].code != i) return false;
  }
  return true;
}(), "indirect modes must be listed in code order");

}  // namespace

std::span<const IndirectModeRow> indirect_mode_table() { return kIndirectModes; }

const IndirectModeRow* find_indirect_mode(unsigned code) {
  return code < kIndirectModes.size() ? &kIndirectModes[code] : nullptr;
}

}  // namespace c30::isa
