// The disassembler: one pass over the row's operand slots (spelling rules in
// disassembler.hpp).
#include "isa/disassembler.hpp"

#include <array>
#include <cstdio>

#include "isa/indirect_modes.hpp"
#include "isa/instruction_table.hpp"
#include "isa/registers.hpp"

namespace c30::isa {
namespace {

std::string hex(uint32_t value, int digits) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "0x%0*X", digits, value);
  return buffer;
}

std::string address_text(uint32_t address, const DisassemblyOptions& options) {
  if (options.symbols) {
    std::string name = options.symbols(address);
    if (!name.empty()) return name;
  }
  return hex(address, 6);
}

// The TI syntax pattern of the mode with "ARn" -> "AR<ar>" and "(d)" -> "(<d>)",
// the displacement left out when it is 1 (TI: no displacement means 1).
std::string indirect_text(const Operand& op) {
  const IndirectModeRow* mode = find_indirect_mode(op.mod);
  if (mode == nullptr) return "?";
  std::string text(mode->syntax);
  std::string ar = std::to_string(op.ar);
  ar.insert(0, "AR");
  text.replace(text.find("ARn"), 3, ar);
  if (const auto d = text.find("(d)"); d != std::string::npos) {
    std::string displacement;
    if (op.displacement != 1) {
      displacement += '(';
      displacement += std::to_string(op.displacement);
      displacement += ')';
    }
    text.replace(d, 3, displacement);
  }
  return text;
}

std::string immediate_text(const OperandSlot& slot, const Operand& op, const DisassemblyOptions& options) {
  switch (slot.immediate) {
    case ImmediateKind::kSigned: return std::to_string(immediate_signed(op));
    case ImmediateKind::kShortFloat: return format_short_float(immediate_short_float(op), options.floats);
    case ImmediateKind::kUnsigned:
    case ImmediateKind::kNone: {
      const uint32_t value = immediate_unsigned(op);
      return value < 10 ? std::to_string(value) : hex(value, 1);
    }
  }
  return "?";
}

std::string operand_list(const InstructionRow& row, const Operands& operands, std::size_t first, std::size_t end,
                         const DisassemblyOptions& options) {
  std::string text;
  for (std::size_t i = first; i < end; ++i) {
    std::string operand = format_operand(row.operands.slots[i], operands.list[i], options);
    if (operand.empty()) continue;
    if (!text.empty()) text += ',';
    text += operand;
  }
  return text;
}

std::string instruction_text(std::string_view mnemonic, const std::string& operands) {
  std::string text(mnemonic);
  if (!operands.empty()) text += ' ' + operands;
  return text;
}

}  // namespace

std::string format_operand(const OperandSlot& slot, const Operand& op, const DisassemblyOptions& options) {
  switch (op.type) {
    case OperandType::kNone: return {};
    case OperandType::kRegister:
      if (slot.implicit_r0 && op.reg == reg::kR0) return {};
      return std::string(register_name(op.reg));
    case OperandType::kDirect: {
      std::string text = hex(op.value, 4);
      text.insert(text.begin(), '@');
      return text;
    }
    case OperandType::kIndirect: return indirect_text(op);
    case OperandType::kImmediate: return immediate_text(slot, op, options);
    case OperandType::kAbsolute: return address_text(op.value, options);
    case OperandType::kPcRelative: return address_text(pc_relative_target(slot, op, options.address), options);
    case OperandType::kTrapVector: return std::to_string(op.value);
  }
  return "?";
}

DisassembledParts disassemble_parts(const DecodedInstruction& decoded, const DisassemblyOptions& options) {
  DisassembledParts parts;
  if (!decoded.legal()) {
    parts.first = hex(decoded.word, 8);
    parts.first.insert(0, ".word ");
    return parts;
  }
  const InstructionRow& row = *decoded.row;
  std::array<char, 16> buffer{};
  const std::string_view mnemonic = spell_mnemonic(row.mnemonic, decoded.operands.condition, buffer);
  const std::size_t split = row.operands.first_half;
  parts.first = instruction_text(mnemonic, operand_list(row, decoded.operands, 0, split, options));
  if (row.is_parallel()) {
    parts.second = instruction_text(row.parallel_mnemonic,
                                    operand_list(row, decoded.operands, split, decoded.operands.count, options));
  }
  return parts;
}

std::string disassemble(const DecodedInstruction& decoded, const DisassemblyOptions& options) {
  return disassemble_parts(decoded, options).joined();
}

std::string disassemble(uint32_t word, const DisassemblyOptions& options) {
  return disassemble(decode(word, options.decode), options);
}

}  // namespace c30::isa
