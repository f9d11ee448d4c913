#include "asm/canonical.hpp"

#include "isa/indirect_modes.hpp"

namespace c30::as {

uint32_t canonical_word(const isa::DecodedInstruction& d) {
  uint32_t word = d.word;
  for (std::size_t i = 0; i < d.row->operands.count; ++i) {
    const isa::OperandSlot& slot = d.row->operands.slots[i];
    const isa::Operand& op = d.operands.list[i];
    if (slot.kind != isa::SlotKind::kGeneralSource) continue;
    if (op.type == isa::OperandType::kIndirect && op.displacement == 0 &&
        isa::uses_displacement(*isa::find_indirect_mode(op.mod))) {
      word = (word & ~0xFFFFu) | (uint32_t{isa::kIndirectPlainCode} << 11) | (uint32_t{op.ar} << 8);
    }
    if (op.type == isa::OperandType::kImmediate && slot.immediate == isa::ImmediateKind::kShortFloat &&
        (op.value & 0xF000u) == 0x8000u) {
      word = (word & ~0xFFFFu) | 0x8000u;
    }
  }
  return word;
}

}  // namespace c30::as
