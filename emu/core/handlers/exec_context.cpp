#include "core/handlers/exec_context.hpp"

#include "core/addressing.hpp"

namespace c30::core {

using isa::OperandType;

ExecContext::ExecContext(Cpu& c, const isa::DecodedInstruction& decoded)
    : cpu(c), s(c.state()), d(decoded) {
  // Decode stage: every address from the old ARs, then the AR updates.
  std::array<IndirectResult, isa::kMaxOperands> updates{};
  uint32_t used = 0;
  for (size_t i = 0; i < count(); ++i) {
    const isa::Operand& o = op(i);
    if (o.type == OperandType::kDirect) {
      address_[i] = direct_address(s, o);
      used |= 1u << isa::reg::kDP;
    } else if (o.type == OperandType::kIndirect) {
      updates[i] = indirect_address(s, o);
      address_[i] = updates[i].address;
      used |= 1u << (isa::reg::kAR0 + updates[i].ar);
      if (o.mod >= 0x08 && o.mod <= 0x0F) used |= 1u << isa::reg::kIR0;
      if (o.mod >= 0x10 && o.mod <= 0x17) used |= 1u << isa::reg::kIR1;
      if (o.mod == 0x19) used |= 1u << isa::reg::kIR0;
      if (o.mod == 0x06 || o.mod == 0x07 || o.mod == 0x0E || o.mod == 0x0F || o.mod == 0x16 || o.mod == 0x17) {
        used |= 1u << isa::reg::kBK;
      }
    }
  }
  // Write the AR updates so that, when two operands modify one ARn, the
  // winner's update is written last (docs/fidelity.md G2): the field in bits
  // 15-8 for MPY||ADD (TI-UG 13-26) and for LD||LD / ST||ST and the T format,
  // the field in bits 7-0 for op||store (MAME's order; TI calls it undefined).
  const bool low_field_wins = d.row->klass == isa::InstructionClass::kParallelOpStore;
  auto field_rank = [&](size_t i) {
    const bool high = slot(i).field.lsb >= 8;
    return high == low_field_wins ? 0 : 1;  // 1 = written last
  };
  for (int pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < count(); ++i) {
      if (op(i).type != OperandType::kIndirect || !updates[i].updates || field_rank(i) != pass) continue;
      s.ar[updates[i].ar] = updates[i].new_value;
      cpu.note_decode_write(isa::reg::kAR0 + updates[i].ar);
    }
  }
  cpu.note_address_registers(used);
}

bool ExecContext::is_memory(size_t i) const {
  const OperandType t = op(i).type;
  return t == OperandType::kDirect || t == OperandType::kIndirect;
}

uint32_t ExecContext::read_int(size_t i) {
  const isa::Operand& o = op(i);
  switch (o.type) {
    case OperandType::kRegister: return s.get(o.reg);
    case OperandType::kDirect:
    case OperandType::kIndirect: return cpu.read_data(address_[i]);
    case OperandType::kImmediate:
      return slot(i).immediate == isa::ImmediateKind::kUnsigned ? isa::immediate_unsigned(o)
                                                                 : static_cast<uint32_t>(isa::immediate_signed(o));
    default: return o.value;
  }
}

Extended ExecContext::read_float(size_t i) {
  const isa::Operand& o = op(i);
  switch (o.type) {
    case OperandType::kRegister: return s.r[o.reg & 7u];
    case OperandType::kDirect:
    case OperandType::kIndirect: return from_single(cpu.read_data(address_[i]));
    case OperandType::kImmediate: return from_short(isa::immediate_short_float(o));
    default: return kZero;
  }
}

void ExecContext::commit_flags(unsigned dst_reg, uint32_t st_after) {
  switch (d.row->flag_rule) {
    case isa::FlagRule::kNever: return;
    case isa::FlagRule::kWhenDstExtended:
      if (dst_reg > 7) return;
      break;
    case isa::FlagRule::kAlways: break;
  }
  s.st = st_after;
}

void ExecContext::write_int(size_t i, uint32_t value, uint32_t st_after) {
  const unsigned r = reg(i);
  commit_flags(r, st_after);
  cpu.write_register(r, value);  // after the flags: a write to ST itself wins
}

void ExecContext::write_float(size_t i, Extended value, uint32_t st_after) {
  const unsigned r = reg(i) & 7u;
  commit_flags(r, st_after);
  cpu.write_float_register(r, value);
}

}  // namespace c30::core
