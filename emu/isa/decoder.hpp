// decode(word): the row a 32-bit word belongs to and its operand values, or
// the reason it is not a C30 instruction. Allocation-free and table-driven
// (a 2048-entry dispatch on bits 31-21, built once from the instruction table),
// so an emulator may predecode whole memories with it.
//
// Strictness: a word decodes only if encode() can produce it again, i.e. every
// bit TI shows as 0 is 0 (bits 15-5 of a register source, bits 7-5 of a
// T-format register byte, d of an indirect mode without displacement, unused
// parallel fields). GNU as and TI's assembler only emit such words.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "isa/instruction_row.hpp"
#include "isa/operand_codec.hpp"
#include "isa/operands.hpp"

namespace c30::isa {

enum class IllegalReason : uint8_t {
  kNone,
  kNoSuchInstruction,     // no row matches (unassigned opcode, or a C4x-only encoding)
  kLaterSilicon,          // the row needs a later silicon revision than the one decoded for
  kReservedCondition,     // condition code 0x0B or 0x15-0x1F (§4.3)
  kBadOperand,            // an operand field is illegal; see `field_error` and `operand_index`
};

struct DecodedInstruction {
  const InstructionRow* row = nullptr;  // nullptr when illegal
  uint32_t word = 0;
  Operands operands{};

  // Why the word is illegal. `resembles` is the row whose fixed bits matched,
  // if any (e.g. STI with an immediate destination: kBadOperand, resembles STI).
  IllegalReason illegal = IllegalReason::kNone;
  FieldError field_error = FieldError::kNone;
  uint8_t operand_index = 0;
  const InstructionRow* resembles = nullptr;   // see also foreign_form(word), foreign_encodings.hpp

  constexpr bool legal() const { return row != nullptr; }
  // The operands of each instruction of a parallel pair (the second is empty otherwise).
  std::span<const Operand> first_operands() const;
  std::span<const Operand> second_operands() const;
};

struct DecodeOptions {
  Silicon silicon = Silicon::kRev7;  // accept IDLE2/LOPOWER/MAXSPEED unless told the chip predates them
};

DecodedInstruction decode(uint32_t word, DecodeOptions options = {});

// One-line explanation of an illegal word, e.g. "STI: operand 2: addressing
// mode not allowed in this operand (C4x STIK)". Empty for a legal word.
std::string describe_illegal(const DecodedInstruction& decoded);

}  // namespace c30::isa
