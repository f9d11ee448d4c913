#include "core/handlers/exec_context.hpp"

#include "core/addressing.hpp"

namespace c30::core {

using isa::OperandType;

namespace {

// Registers besides ARn that an indirect mode's address generation reads
// (IR0, IR1, BK), by modification code (c30-facts.md §4.2): the register-
// conflict groups of the cycle model need them.
constexpr std::array<uint32_t, 32> kModeRegisters = [] {
  std::array<uint32_t, 32> t{};
  for (unsigned m = 0x08; m <= 0x0F; ++m) t[m] |= 1u << isa::reg::kIR0;
  for (unsigned m = 0x10; m <= 0x17; ++m) t[m] |= 1u << isa::reg::kIR1;
  t[0x19] |= 1u << isa::reg::kIR0;
  for (unsigned m : {0x06u, 0x07u, 0x0Eu, 0x0Fu, 0x16u, 0x17u}) t[m] |= 1u << isa::reg::kBK;
  return t;
}();

}  // namespace

// Decode stage: every address from the old ARs, then the AR updates.
void ExecContext::decode_stage() {
  IndirectResult updates[2];
  size_t update_slot[2];
  unsigned n_updates = 0;
  const size_t n = count();
  for (size_t i = 0; i < n; ++i) {
    const isa::Operand& o = op(i);
    if (o.type == OperandType::kDirect) {
      address_[i] = direct_address(s, o);
    } else if (o.type == OperandType::kIndirect) {
      const IndirectResult r = indirect_address(s, o);
      address_[i] = r.address;
      if (r.updates && n_updates < 2) {
        updates[n_updates] = r;
        update_slot[n_updates++] = i;
      }
    }
  }
  if (n_updates) {
    // When two operands modify one ARn the winner's update is written last
    // (docs/fidelity.md G2): the field in bits 15-8 for MPY||ADD (TI-UG 13-26),
    // LD||LD, ST||ST and the T format; the field in bits 7-0 for op||store
    // (MAME's order; TI calls it undefined).
    if (n_updates == 2) {
      const bool low_field_wins = d.row->klass == isa::InstructionClass::kParallelOpStore;
      const bool first_is_high = slot(update_slot[0]).field.lsb >= 8;
      if (first_is_high != low_field_wins) std::swap(updates[0], updates[1]);  // the winner goes second
    }
    for (unsigned k = 0; k < n_updates; ++k) {
      s.ar[updates[k].ar] = updates[k].new_value;
      cpu.note_decode_write(isa::reg::kAR0 + updates[k].ar);
    }
  }
}

bool ExecContext::is_memory(size_t i) const {
  const OperandType t = op(i).type;
  return t == OperandType::kDirect || t == OperandType::kIndirect;
}

uint32_t address_registers_of(const isa::Operand& o) {
  if (o.type == OperandType::kDirect) return 1u << isa::reg::kDP;
  if (o.type == OperandType::kIndirect) return (1u << (isa::reg::kAR0 + (o.ar & 7u))) | kModeRegisters[o.mod & 31u];
  return 0;
}

}  // namespace c30::core
