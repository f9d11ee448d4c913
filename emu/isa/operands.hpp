// Operand values: what the decoder extracts from a word and what the encoder
// packs into one. Same struct both ways, so encode(decode(w)) can be exact.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "isa/bits.hpp"
#include "isa/instruction_row.hpp"

namespace c30::isa {

enum class OperandType : uint8_t {
  kNone,
  kRegister,     // `reg`
  kDirect,       // `value` = address bits 15-0; bits 23-16 come from DP (§4.2)
  kIndirect,     // `mod`, `ar`, `displacement`
  kImmediate,    // `value` = the raw 16 bits; the slot's ImmediateKind says how to read them
  kAbsolute,     // `value` = 24-bit address (BR, BRD, CALL, RPTB)
  kPcRelative,   // `value` = raw 16-bit displacement; target = PC + slot.pc_offset + sext16
  kTrapVector,   // `value` = N (0-31)
};

struct Operand {
  OperandType type = OperandType::kNone;
  uint8_t reg = 0;           // kRegister: register number 0x00-0x1B (registers.hpp)
  uint8_t mod = 0;           // kIndirect: modification code 0x00-0x19 (indirect_modes.hpp)
  uint8_t ar = 0;            // kIndirect: n of ARn
  // kIndirect: the displacement d. In the G format it is bits 7-0 (0 for modes
  // without d); in the 8-bit T/parallel fields it is implied: 1 for modes with
  // d, 0 otherwise (§4.1) — so address arithmetic reads the same for every format.
  uint8_t displacement = 0;
  uint32_t value = 0;

  friend constexpr bool operator==(const Operand&, const Operand&) = default;
};

// The operands of one instruction in TI written order, plus its condition.
struct Operands {
  uint8_t condition = 0;     // condition code, for rows with a condition field
  uint8_t count = 0;
  std::array<Operand, kMaxOperands> list{};

  constexpr std::span<const Operand> all() const { return {list.data(), count}; }
  friend constexpr bool operator==(const Operands&, const Operands&) = default;
};

// ---- building operands (for the assembler) ----
constexpr Operand register_operand(uint8_t number) { return {OperandType::kRegister, number}; }
constexpr Operand direct_operand(uint16_t low_address) { return {OperandType::kDirect, 0, 0, 0, 0, low_address}; }
constexpr Operand indirect_operand(uint8_t mod, uint8_t ar, uint8_t displacement) {
  return {OperandType::kIndirect, 0, mod, ar, displacement, 0};
}
constexpr Operand immediate_operand(uint16_t raw) { return {OperandType::kImmediate, 0, 0, 0, 0, raw}; }
constexpr Operand absolute_operand(uint32_t address) { return {OperandType::kAbsolute, 0, 0, 0, 0, address}; }
constexpr Operand pc_relative_operand(uint16_t raw) { return {OperandType::kPcRelative, 0, 0, 0, 0, raw}; }
constexpr Operand trap_operand(uint8_t n) { return {OperandType::kTrapVector, 0, 0, 0, 0, n}; }

// ---- reading immediates (§4.2 "Immediate") ----
constexpr int32_t immediate_signed(const Operand& op) { return sign_extend(op.value, 16); }
constexpr uint32_t immediate_unsigned(const Operand& op) { return op.value & 0xFFFFu; }
constexpr uint16_t immediate_short_float(const Operand& op) { return static_cast<uint16_t>(op.value); }

// ---- PC-relative targets (§4.7: PC+1 standard, PC+3 delayed; 24-bit addresses) ----
constexpr uint32_t kAddressMask = 0x00FFFFFFu;

constexpr uint32_t pc_relative_target(const OperandSlot& slot, const Operand& op, uint32_t pc) {
  return (pc + slot.pc_offset + static_cast<uint32_t>(sign_extend(op.value, 16))) & kAddressMask;
}

// The 16-bit displacement field that reaches `target` from an instruction at
// `pc`, or false if it is out of the signed 16-bit range.
constexpr bool pc_relative_field(const OperandSlot& slot, uint32_t pc, uint32_t target, uint16_t& field) {
  // Distance in 24-bit address space, taken as a signed 24-bit number.
  const int32_t distance = sign_extend((target - pc - slot.pc_offset) & kAddressMask, 24);
  if (distance < -32768 || distance > 32767) return false;
  field = static_cast<uint16_t>(static_cast<uint32_t>(distance) & 0xFFFFu);
  return true;
}

}  // namespace c30::isa
