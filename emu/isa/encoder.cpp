// The encoder: the row's fixed bits, then the condition, then every slot.
#include "isa/encoder.hpp"

#include "isa/conditions.hpp"

namespace c30::isa {

EncodeResult encode(const InstructionRow& row, const Operands& operands) {
  EncodeResult result;
  const auto slots = row.operands.all();
  if (operands.count != slots.size()) {
    result.error = EncodeError::kWrongOperandCount;
    return result;
  }
  uint32_t word = row.match;
  if (row.has_condition()) {
    if (find_condition(operands.condition) == nullptr) {
      result.error = EncodeError::kReservedCondition;
      return result;
    }
    word = BitField{row.condition_lsb, 5}.insert(word, operands.condition);
  } else if (operands.condition != 0) {
    result.error = EncodeError::kReservedCondition;
    return result;
  }
  for (uint8_t i = 0; i < slots.size(); ++i) {
    const FieldError error = encode_slot(slots[i], operands.list[i], word);
    if (error != FieldError::kNone) {
      result.error = EncodeError::kBadOperand;
      result.field_error = error;
      result.operand_index = i;
      return result;
    }
  }
  result.word = word;
  return result;
}

std::string describe_error(const EncodeResult& result) {
  switch (result.error) {
    case EncodeError::kNone: return {};
    case EncodeError::kWrongOperandCount: return "wrong number of operands";
    case EncodeError::kReservedCondition: return "no such condition for this instruction";
    case EncodeError::kBadOperand:
      return "operand " + std::to_string(result.operand_index + 1) + ": " +
             std::string(field_error_text(result.field_error));
  }
  return "?";
}

}  // namespace c30::isa
