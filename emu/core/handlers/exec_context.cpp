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

// Every address from the old ARs, then the AR updates in the order the
// record lists them (the winner of two updates of one ARn last, fidelity G2).
void ExecContext::decode_stage_ordered() {
  using F = Predecoded::AddressForm;
  constexpr uint32_t kLow24 = 0x00FFFFFFu;
  std::array<uint32_t, isa::kMaxOperands> new_ar;
  for (unsigned k = 0; k < p.memory_count; ++k) {
    const Predecoded::MemoryOperand& m = p.memory[k];
    const uint32_t ar = s().ar[m.ar];
    const uint32_t moved = (ar & ~kLow24) | ((ar + static_cast<uint32_t>(m.step)) & kLow24);
    switch (m.form) {
      case F::kDirect: address_[m.slot] = direct_address(s(), op(m.slot)); break;
      case F::kPlain: address_[m.slot] = ar & kLow24; break;
      case F::kOffset: address_[m.slot] = moved & kLow24; break;
      case F::kPreModify:
        address_[m.slot] = moved & kLow24;
        new_ar[k] = moved;
        break;
      case F::kPostModify:
        address_[m.slot] = ar & kLow24;
        new_ar[k] = moved;
        break;
      case F::kGeneral: {
        const IndirectResult r = indirect_address(s(), op(m.slot), m.mode);
        address_[m.slot] = r.address;
        new_ar[k] = r.new_value;
        break;
      }
    }
  }
  for (unsigned u = 0; u < p.update_count; ++u) {
    const unsigned k = p.update_order[u];
    s().ar[p.memory[k].ar] = new_ar[k];  // (Predecoded::decode_write_mask has these ARs)
  }
}

void ExecContext::form_general_address(const Predecoded::MemoryOperand& m) {
  const IndirectResult r = indirect_address(s(), op(m.slot), m.mode);
  address_[m.slot] = r.address;
  if (r.updates) s().ar[m.ar] = r.new_value;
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
