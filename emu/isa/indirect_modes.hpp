// The 26 indirect addressing modes of the 5-bit modification field
// (c30-facts.md §4.2, §4.2.1 circular, §4.2.2 bit-reversed; TI-UG ch. 6).
// Codes 0x1A-0x1F are illegal on the C30.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace c30::isa {

// What is added to / subtracted from ARn.
enum class IndexSource : uint8_t {
  kNone,          // *ARn
  kDisplacement,  // d: 8 bits in the G format, implied 1 in the T and parallel formats
  kIR0,
  kIR1,
};

// When ARn +/- index is formed and whether ARn keeps it.
enum class Modify : uint8_t {
  kUnchanged,   // address = ARn +/- index, ARn unchanged       (*+ARn(d), *-ARn(d))
  kPre,         // address = ARn +/- index, ARn = that address  (*++ARn(d), *--ARn(d))
  kPost,        // address = ARn, then ARn = ARn +/- index      (*ARn++(d), *ARn--(d))
  kPostCircular,     // as kPost, wrapping in the BK-sized buffer (§4.2.1)
  kPostBitReversed,  // as kPost with reverse-carry addition of IR0 (§4.2.2)
};

struct IndirectModeRow {
  uint8_t code;
  std::string_view syntax;  // TI form, "n" = AR number, "d" = displacement
  IndexSource index;
  bool subtract;            // index is subtracted (the "-" forms)
  Modify modify;
};

inline constexpr uint8_t kIndirectModeCount = 0x1A;   // codes 0x00-0x19
inline constexpr uint8_t kIndirectPlainCode = 0x18;   // *ARn

std::span<const IndirectModeRow> indirect_mode_table();
// The row for a modification code, or nullptr for 0x1A-0x1F.
const IndirectModeRow* find_indirect_mode(unsigned code);

constexpr bool uses_displacement(const IndirectModeRow& row) { return row.index == IndexSource::kDisplacement; }

}  // namespace c30::isa
