// The TMS320C30 register file as seen by the 5-bit register fields of the
// instruction word (c30-facts.md §1.1; TI-UG 13-28 for the R0-R7 flag rule).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace c30::isa {

// Register numbers as encoded in instruction fields.
namespace reg {
inline constexpr uint8_t kR0 = 0x00;   // R0-R7: 0x00-0x07, 40-bit extended precision
inline constexpr uint8_t kAR0 = 0x08;  // AR0-AR7: 0x08-0x0F
inline constexpr uint8_t kDP = 0x10;
inline constexpr uint8_t kIR0 = 0x11;
inline constexpr uint8_t kIR1 = 0x12;
inline constexpr uint8_t kBK = 0x13;
inline constexpr uint8_t kSP = 0x14;
inline constexpr uint8_t kST = 0x15;
inline constexpr uint8_t kIE = 0x16;
inline constexpr uint8_t kIF = 0x17;
inline constexpr uint8_t kIOF = 0x18;
inline constexpr uint8_t kRS = 0x19;
inline constexpr uint8_t kRE = 0x1A;
inline constexpr uint8_t kRC = 0x1B;
// 0x1C-0x1F are undefined on the C30 (C4x registers); assemblers reject them (§1.1).
inline constexpr uint8_t kCount = 0x1C;
}  // namespace reg

// Which registers a register field may name.
enum class RegisterSet : uint8_t {
  kNone,         // the slot holds no register
  kAny,          // any of the 28 C30 registers (integer operands, §4.2 "Register")
  kExtended,     // R0-R7 only (floating-point operands and results, §1.1)
  kAuxiliary,    // AR0-AR7 (DBcond's 3-bit ARn field, §4.7)
  kR0R1,         // the multiply result of MPY||ADD (d1, §4.6.1)
  kR2R3,         // the add/sub result of MPY||ADD (d2, §4.6.1)
};

constexpr bool is_c30_register(unsigned number) { return number < reg::kCount; }
constexpr bool is_extended_register(unsigned number) { return number <= 7; }
constexpr bool in_register_set(unsigned number, RegisterSet set) {
  switch (set) {
    case RegisterSet::kNone: return false;
    case RegisterSet::kAny: return is_c30_register(number);
    case RegisterSet::kExtended: return is_extended_register(number);
    case RegisterSet::kAuxiliary: return number >= reg::kAR0 && number <= reg::kAR0 + 7;
    case RegisterSet::kR0R1: return number <= 1;
    case RegisterSet::kR2R3: return number == 2 || number == 3;
  }
  return false;
}

// Canonical (TI, uppercase) name of a register number: "R0", "AR7", "IOF"...;
// "?" for numbers outside 0x00-0x1B.
std::string_view register_name(unsigned number);

// The register named `name` (case-insensitive; "F0".."F7" are accepted as
// GNU's synonyms of R0-R7); nullopt for anything else.
std::optional<uint8_t> register_from_name(std::string_view name);

}  // namespace c30::isa
