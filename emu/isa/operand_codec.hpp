// Reading one operand slot out of a word and writing it back: the only code
// that knows how each SlotKind maps to bits. Decoder and encoder both use it,
// so a field can only be read the way it is written.
#pragma once

#include <cstdint>
#include <string_view>

#include "isa/instruction_row.hpp"
#include "isa/operands.hpp"

namespace c30::isa {

enum class FieldError : uint8_t {
  kNone,
  kReservedRegister,      // register number 0x1C-0x1F (C4x registers, §1.1)
  kRegisterNotAllowed,    // a register the slot does not accept (e.g. AR0 where only R0-R7 are allowed)
  kModeNotAllowed,        // an addressing mode / operand type the slot does not accept
  kReservedIndirectMode,  // modification code 0x1A-0x1F (§4.2)
  kNonZeroUnusedBits,     // bits TI shows as 0 are not 0 (bits 15-5 of a register source, bits
                          // 7-5 of a T-format register byte, d of a mode without displacement)
  kValueOutOfRange,       // (encoder) a value wider than its field
  kImpliedDisplacement,   // (encoder) an 8-bit indirect field with d other than its implied value
};

std::string_view field_error_text(FieldError error);

FieldError decode_slot(const OperandSlot& slot, uint32_t word, Operand& out);
FieldError encode_slot(const OperandSlot& slot, const Operand& operand, uint32_t& word);

}  // namespace c30::isa
