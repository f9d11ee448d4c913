// encode(row, operands): the word for one instruction form, from the same
// Operands struct the decoder produces. Errors are returned, never thrown.
// Property (tests/unit/isa): for every legal word w,
//   encode(*decode(w).row, decode(w).operands).word == w.
#pragma once

#include <cstdint>
#include <string>

#include "isa/instruction_row.hpp"
#include "isa/operand_codec.hpp"
#include "isa/operands.hpp"

namespace c30::isa {

enum class EncodeError : uint8_t {
  kNone,
  kWrongOperandCount,   // operands.count differs from the row's slot count
  kReservedCondition,   // condition code 0x0B / 0x15-0x1F, or a condition on a row without one
  kBadOperand,          // see `field_error` and `operand_index`
};

struct EncodeResult {
  uint32_t word = 0;
  EncodeError error = EncodeError::kNone;
  FieldError field_error = FieldError::kNone;
  uint8_t operand_index = 0;   // 0-based, in written order

  constexpr bool ok() const { return error == EncodeError::kNone; }
};

EncodeResult encode(const InstructionRow& row, const Operands& operands);

// "operand 2: register not allowed in this operand", "" when ok.
std::string describe_error(const EncodeResult& result);

}  // namespace c30::isa
