// Slot <-> bits. Field layouts: c30-facts.md §4.1 (formats), §4.2 (indirect
// field = mod 15-11 / ARn 10-8 / d 7-0 in the G format; mod 7-3 / ARn 2-0 in
// 8-bit fields), §4.6 (parallel fields), §4.7 (program control).
#include "isa/operand_codec.hpp"

#include "isa/indirect_modes.hpp"
#include "isa/registers.hpp"

namespace c30::isa {
namespace {

// G field (bits 22-21) values, §4.1.
constexpr BitField kGField{21, 2};
constexpr uint32_t kGRegister = 0, kGDirect = 1, kGIndirect = 2, kGImmediate = 3;

// Inside a G-format source (bits 15-0).
constexpr BitField kSourceRegister{0, 5};
constexpr BitField kSourceRegisterUnused{5, 11};   // bits 15-5 must be 0 in register mode
constexpr BitField kSourceMod{11, 5};
constexpr BitField kSourceAr{8, 3};
constexpr BitField kSourceDisplacement{0, 8};

// Inside an 8-bit T/parallel field (relative to the field's lsb).
constexpr BitField kByteRegister{0, 5};
constexpr BitField kByteRegisterUnused{5, 3};
constexpr BitField kByteMod{3, 5};
constexpr BitField kByteAr{0, 3};

constexpr uint8_t register_base(RegisterSet set) {
  switch (set) {
    case RegisterSet::kR2R3: return 2;
    case RegisterSet::kAuxiliary: return reg::kAR0;
    default: return 0;
  }
}

FieldError check_register(unsigned number, RegisterSet set) {
  if (!is_c30_register(number)) return FieldError::kReservedRegister;
  if (!in_register_set(number, set)) return FieldError::kRegisterNotAllowed;
  return FieldError::kNone;
}

// Indirect (mod, ARn, d) read from a G-format source.
FieldError decode_g_indirect(uint32_t source, Operand& out) {
  const IndirectModeRow* mode = find_indirect_mode(kSourceMod.extract(source));
  if (mode == nullptr) return FieldError::kReservedIndirectMode;
  const auto displacement = static_cast<uint8_t>(kSourceDisplacement.extract(source));
  if (!uses_displacement(*mode) && displacement != 0) return FieldError::kNonZeroUnusedBits;
  out = indirect_operand(mode->code, static_cast<uint8_t>(kSourceAr.extract(source)), displacement);
  return FieldError::kNone;
}

// Indirect read from an 8-bit field; d is implied (1 for modes that have one).
FieldError decode_byte_indirect(uint32_t byte, Operand& out) {
  const IndirectModeRow* mode = find_indirect_mode(kByteMod.extract(byte));
  if (mode == nullptr) return FieldError::kReservedIndirectMode;
  out = indirect_operand(mode->code, static_cast<uint8_t>(kByteAr.extract(byte)), uses_displacement(*mode) ? 1 : 0);
  return FieldError::kNone;
}

FieldError check_indirect(const Operand& op, bool implied_displacement) {
  const IndirectModeRow* mode = find_indirect_mode(op.mod);
  if (mode == nullptr) return FieldError::kReservedIndirectMode;
  if (op.ar > 7) return FieldError::kValueOutOfRange;
  if (implied_displacement) {
    if (op.displacement != (uses_displacement(*mode) ? 1 : 0)) return FieldError::kImpliedDisplacement;
  } else if (!uses_displacement(*mode) && op.displacement != 0) {
    return FieldError::kNonZeroUnusedBits;
  }
  return FieldError::kNone;
}

uint32_t byte_of_indirect(const Operand& op) { return kByteAr.insert(kByteMod.insert(0, op.mod), op.ar); }

FieldError decode_general(const OperandSlot& slot, uint32_t word, Operand& out) {
  const uint32_t g = kGField.extract(word);
  if ((slot.modes & (1u << g)) == 0) return FieldError::kModeNotAllowed;
  const uint32_t source = slot.field.extract(word);
  switch (g) {
    case kGRegister: {
      if (kSourceRegisterUnused.extract(source) != 0) return FieldError::kNonZeroUnusedBits;
      const uint32_t number = kSourceRegister.extract(source);
      if (const auto error = check_register(number, slot.registers); error != FieldError::kNone) return error;
      out = register_operand(static_cast<uint8_t>(number));
      return FieldError::kNone;
    }
    case kGDirect: out = direct_operand(static_cast<uint16_t>(source)); return FieldError::kNone;
    case kGIndirect: return decode_g_indirect(source, out);
    default: out = immediate_operand(static_cast<uint16_t>(source)); return FieldError::kNone;
  }
}

uint32_t g_code_of(OperandType type) {
  switch (type) {
    case OperandType::kRegister: return kGRegister;
    case OperandType::kDirect: return kGDirect;
    case OperandType::kIndirect: return kGIndirect;
    case OperandType::kImmediate: return kGImmediate;
    default: return 4;  // no G code: never allowed
  }
}

FieldError encode_general(const OperandSlot& slot, const Operand& op, uint32_t& word) {
  const uint32_t g = g_code_of(op.type);
  if (g > 3 || (slot.modes & (1u << g)) == 0) return FieldError::kModeNotAllowed;
  uint32_t source = 0;
  if (op.type == OperandType::kRegister) {
    if (const auto error = check_register(op.reg, slot.registers); error != FieldError::kNone) return error;
    source = kSourceRegister.insert(0, op.reg);
  } else if (op.type == OperandType::kIndirect) {
    if (const auto error = check_indirect(op, false); error != FieldError::kNone) return error;
    source = kSourceDisplacement.insert(kSourceAr.insert(kSourceMod.insert(0, op.mod), op.ar), op.displacement);
  } else {  // direct address bits or immediate: 16 raw bits
    if (op.value > 0xFFFF) return FieldError::kValueOutOfRange;
    source = op.value;
  }
  word = slot.field.insert(kGField.insert(word, g), source);
  return FieldError::kNone;
}

}  // namespace

std::string_view field_error_text(FieldError error) {
  switch (error) {
    case FieldError::kNone: return "no error";
    case FieldError::kReservedRegister: return "register number 0x1C-0x1F is not a C30 register";
    case FieldError::kRegisterNotAllowed: return "register not allowed in this operand";
    case FieldError::kModeNotAllowed: return "addressing mode not allowed in this operand";
    case FieldError::kReservedIndirectMode: return "indirect modification code 0x1A-0x1F is reserved";
    case FieldError::kNonZeroUnusedBits: return "bits that must be zero are not";
    case FieldError::kValueOutOfRange: return "value does not fit its field";
    case FieldError::kImpliedDisplacement: return "this format implies displacement 1 (or none)";
  }
  return "?";
}

FieldError decode_slot(const OperandSlot& slot, uint32_t word, Operand& out) {
  const uint32_t bits = slot.field.extract(word);
  switch (slot.kind) {
    case SlotKind::kGeneralSource: return decode_general(slot, word, out);
    case SlotKind::kRegister: {
      if (const auto error = check_register(bits, slot.registers); error != FieldError::kNone) return error;
      out = register_operand(static_cast<uint8_t>(bits));
      return FieldError::kNone;
    }
    case SlotKind::kRegisterOffset:
      out = register_operand(static_cast<uint8_t>(register_base(slot.registers) + bits));
      return FieldError::kNone;
    case SlotKind::kRegisterOrIndirect: {
      if (((word >> slot.selector_bit) & 1u) != 0) return decode_byte_indirect(bits, out);
      if (kByteRegisterUnused.extract(bits) != 0) return FieldError::kNonZeroUnusedBits;
      const uint32_t number = kByteRegister.extract(bits);
      if (const auto error = check_register(number, slot.registers); error != FieldError::kNone) return error;
      out = register_operand(static_cast<uint8_t>(number));
      return FieldError::kNone;
    }
    case SlotKind::kIndirect: return decode_byte_indirect(bits, out);
    case SlotKind::kAbsoluteAddress: out = absolute_operand(bits); return FieldError::kNone;
    case SlotKind::kPcRelative: out = pc_relative_operand(static_cast<uint16_t>(bits)); return FieldError::kNone;
    case SlotKind::kTrapVector: out = trap_operand(static_cast<uint8_t>(bits)); return FieldError::kNone;
  }
  return FieldError::kModeNotAllowed;
}

FieldError encode_slot(const OperandSlot& slot, const Operand& op, uint32_t& word) {
  const auto expect = [&](OperandType type) { return op.type == type ? FieldError::kNone : FieldError::kModeNotAllowed; };
  switch (slot.kind) {
    case SlotKind::kGeneralSource: return encode_general(slot, op, word);
    case SlotKind::kRegister: {
      if (const auto error = expect(OperandType::kRegister); error != FieldError::kNone) return error;
      if (const auto error = check_register(op.reg, slot.registers); error != FieldError::kNone) return error;
      word = slot.field.insert(word, op.reg);
      return FieldError::kNone;
    }
    case SlotKind::kRegisterOffset: {
      if (const auto error = expect(OperandType::kRegister); error != FieldError::kNone) return error;
      if (const auto error = check_register(op.reg, slot.registers); error != FieldError::kNone) return error;
      word = slot.field.insert(word, op.reg - register_base(slot.registers));
      return FieldError::kNone;
    }
    case SlotKind::kRegisterOrIndirect: {
      const uint32_t selector = 1u << slot.selector_bit;
      if (op.type == OperandType::kRegister) {
        if (const auto error = check_register(op.reg, slot.registers); error != FieldError::kNone) return error;
        word = slot.field.insert(word & ~selector, op.reg);
        return FieldError::kNone;
      }
      if (const auto error = expect(OperandType::kIndirect); error != FieldError::kNone) return error;
      if (const auto error = check_indirect(op, true); error != FieldError::kNone) return error;
      word = slot.field.insert(word | selector, byte_of_indirect(op));
      return FieldError::kNone;
    }
    case SlotKind::kIndirect: {
      if (const auto error = expect(OperandType::kIndirect); error != FieldError::kNone) return error;
      if (const auto error = check_indirect(op, true); error != FieldError::kNone) return error;
      word = slot.field.insert(word, byte_of_indirect(op));
      return FieldError::kNone;
    }
    case SlotKind::kAbsoluteAddress:
    case SlotKind::kPcRelative:
    case SlotKind::kTrapVector: {
      const OperandType type = slot.kind == SlotKind::kAbsoluteAddress ? OperandType::kAbsolute
                               : slot.kind == SlotKind::kPcRelative    ? OperandType::kPcRelative
                                                                       : OperandType::kTrapVector;
      if (const auto error = expect(type); error != FieldError::kNone) return error;
      if (op.value > slot.field.max_value()) return FieldError::kValueOutOfRange;
      word = slot.field.insert(word, op.value);
      return FieldError::kNone;
    }
  }
  return FieldError::kModeNotAllowed;
}

}  // namespace c30::isa
