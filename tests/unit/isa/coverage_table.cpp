#include "coverage_table.hpp"

#include <cstdio>

#include "arith/status.hpp"
#include "isa/conditions.hpp"
#include "isa/indirect_modes.hpp"
#include "isa/instruction_table.hpp"

namespace c30::isa::test {
namespace {

// Concatenation without `"literal" + std::string` (GCC 12 warns about it, -Wrestrict).
template <typename... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(std::string_view(parts)), ...);
  return out;
}

std::string hex8(uint32_t value) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%08X", value);
  return buffer;
}

std::string bits(const BitField& field) {
  const int high = field.lsb + field.width - 1;
  return field.width == 1 ? std::to_string(field.lsb) : cat(std::to_string(high), "-", std::to_string(field.lsb));
}

std::string register_set_text(RegisterSet set) {
  switch (set) {
    case RegisterSet::kAny: return "any reg";
    case RegisterSet::kExtended: return "R0-R7";
    case RegisterSet::kAuxiliary: return "AR0-AR7";
    case RegisterSet::kR0R1: return "R0/R1";
    case RegisterSet::kR2R3: return "R2/R3";
    case RegisterSet::kNone: return "";
  }
  return "?";
}

std::string slot_text(const OperandSlot& slot) {
  switch (slot.kind) {
    case SlotKind::kGeneralSource: {
      std::string modes;
      if (slot.modes & modes::kRegister) modes += "r";
      if (slot.modes & modes::kDirect) modes += "d";
      if (slot.modes & modes::kIndirect) modes += "i";
      if (slot.modes & modes::kImmediate) modes += "m";
      std::string text = cat("G[", modes, "]");
      if (slot.modes & modes::kRegister) text += cat(" ", register_set_text(slot.registers));
      switch (slot.immediate) {
        case ImmediateKind::kSigned: text += " s16"; break;
        case ImmediateKind::kUnsigned: text += " u16"; break;
        case ImmediateKind::kShortFloat: text += " f16"; break;
        case ImmediateKind::kNone: break;
      }
      if (slot.implicit_r0) text += " (optional)";
      return text;
    }
    case SlotKind::kRegister:
    case SlotKind::kRegisterOffset: return cat(register_set_text(slot.registers), " @", bits(slot.field));
    case SlotKind::kRegisterOrIndirect:
      return cat(register_set_text(slot.registers), "/ind @", bits(slot.field), " (bit ",
                 std::to_string(slot.selector_bit), ")");
    case SlotKind::kIndirect: return cat("ind @", bits(slot.field));
    case SlotKind::kAbsoluteAddress: return "addr24";
    case SlotKind::kPcRelative: return cat("PC+", std::to_string(slot.pc_offset), "+disp16");
    case SlotKind::kTrapVector: return "N @4-0";
  }
  return "?";
}

std::string operands_text(const InstructionRow& row) {
  std::string text;
  for (uint8_t i = 0; i < row.operands.count; ++i) {
    if (i > 0) text += i == row.operands.first_half ? " \\|\\| " : ", ";
    text += slot_text(row.operands.slots[i]);
  }
  return text.empty() ? "-" : text;
}

std::string flags_text(const InstructionRow& row) {
  using namespace c30::st;
  const std::pair<uint32_t, const char*> names[] = {{kN, "N"},   {kZ, "Z"},     {kV, "V"},   {kC, "C"},
                                                    {kUF, "UF"}, {kLV, "LV"},   {kLUF, "LUF"}, {kRM, "RM"},
                                                    {kGIE, "GIE"}};
  std::string text;
  for (const auto& [mask, name] : names) {
    if (row.flags & mask) text += cat(text.empty() ? "" : " ", name);
  }
  if (text.empty()) return "-";
  if (row.flag_rule == FlagRule::kWhenDstExtended) text += " (dst R0-R7)";
  return text;
}

std::string mnemonic_text(const InstructionRow& row) {
  std::string text(row.mnemonic);
  if (row.is_parallel()) text += cat(" \\|\\| ", row.parallel_mnemonic);
  return text;
}

std::string aliases_text(const InstructionRow& row) {
  std::string text;
  for (char c : row.aliases) text += c == '|' ? std::string("\\|") : std::string(1, c);
  return text.empty() ? "-" : text;
}

}  // namespace

std::string render_coverage_table() {
  std::string out =
      "| # | mnemonic | aliases | match | mask | class | operands (written order) | cond | ST written | timing "
      "(base cycles) | silicon | semantics key |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto rows = instruction_table();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    out += "| " + std::to_string(i) + " | " + mnemonic_text(row) + " | " + aliases_text(row) + " | `" +
           hex8(row.match) + "` | `" + hex8(row.mask) + "` | " + std::string(instruction_class_name(row.klass)) +
           " | " + operands_text(row) + " | " +
           (row.has_condition() ? bits(BitField{row.condition_lsb, 5}) : std::string("-")) + " | " +
           flags_text(row) + " | " + std::string(timing_class_name(row.timing)) + " (" +
           std::to_string(base_cycles(row.timing)) + ") | " + (row.silicon == Silicon::kRev7 ? "rev >= 7" : "all") +
           " | " + std::string(semantics_name(row.semantics)) + " |\n";
  }
  return out;
}

std::string render_condition_table() {
  std::string out = "| code | name | aliases | true when |\n|---|---|---|---|\n";
  using namespace c30::st;
  const std::pair<uint32_t, const char*> names[] = {{kC, "C"}, {kV, "V"}, {kZ, "Z"},   {kN, "N"},
                                                    {kUF, "UF"}, {kLV, "LV"}, {kLUF, "LUF"}};
  for (const auto& row : condition_table()) {
    std::string flags;
    for (const auto& [mask, name] : names) {
      if (row.flags & mask) flags += cat(flags.empty() ? "" : ", ", name);
    }
    std::string when = row.flags == 0 ? "always"
                       : row.test == ConditionTest::kAnySet ? cat("any of {", flags, "} set")
                                                            : cat("none of {", flags, "} set");
    char code[8];
    std::snprintf(code, sizeof code, "0x%02X", row.code);
    out += std::string("| ") + code + " | " + std::string(row.name) + " | " +
           (row.aliases.empty() ? "-" : std::string(row.aliases)) + " | " + when + " |\n";
  }
  return out;
}

std::string render_indirect_table() {
  std::string out = "| mod | TI syntax | index | modify |\n|---|---|---|---|\n";
  for (const auto& mode : indirect_mode_table()) {
    const char* index = mode.index == IndexSource::kNone           ? "-"
                        : mode.index == IndexSource::kDisplacement ? "d"
                        : mode.index == IndexSource::kIR0          ? "IR0"
                                                                   : "IR1";
    const char* modify = mode.modify == Modify::kUnchanged      ? "ARn unchanged"
                         : mode.modify == Modify::kPre          ? "pre-modify (ARn = address)"
                         : mode.modify == Modify::kPost         ? "post-modify"
                         : mode.modify == Modify::kPostCircular ? "post-modify, circular (BK)"
                                                                : "post-modify, bit-reversed";
    char code[8];
    std::snprintf(code, sizeof code, "0x%02X", mode.code);
    std::string sign = mode.index == IndexSource::kNone ? "" : (mode.subtract ? " (subtracted)" : " (added)");
    out += std::string("| ") + code + " | `" + std::string(mode.syntax) + "` | " + index + sign + " | " + modify +
           " |\n";
  }
  return out;
}

}  // namespace c30::isa::test
