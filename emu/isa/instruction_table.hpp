// THE instruction table of the TMS320C30: every legal instruction form is one
// row (instruction_row.hpp explains the columns). Nothing else in c30lab
// states an encoding; decoder, encoder, disassembler, assembler, emulator and
// cycle model all read these rows.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "isa/instruction_row.hpp"

namespace c30::isa {

std::span<const InstructionRow> instruction_table();

// Position of `row` in instruction_table() (rows are identified by address).
std::size_t row_index(const InstructionRow& row);

// Every row spelled `mnemonic` (case-insensitive), in table order: the
// canonical spelling ("ADDF3", "B<c>D" with the condition written out, e.g.
// "BNED") or an alias ("ADDF" for ADDF3, "B" for BU). For parallel rows use
// "A||B" (e.g. "MPYF3||ADDF3"). Writes at most out.size() rows, returns how
// many matched in all. The condition a spelling implies is returned by
// `spelled_condition`.
std::size_t find_rows(std::string_view mnemonic, std::span<const InstructionRow*> out);

// For a conditional row, the condition code implied by `mnemonic` (e.g. "BNED"
// on B<c>D -> 0x06, "B" on B<c> -> U); nullopt if `mnemonic` does not spell the row.
std::optional<uint8_t> spelled_condition(const InstructionRow& row, std::string_view mnemonic);

// The row's mnemonic with the condition filled in ("B<c>D" + EQ -> "BEQD").
// Writes into `buffer` and returns the used part (16 characters suffice).
std::string_view spell_mnemonic(std::string_view pattern, uint8_t condition, std::span<char> buffer);

// Assembler spellings that stand for a real row with some operands fixed.
struct PseudoInstruction {
  std::string_view mnemonic;   // "LDP"
  Semantics stands_for;        // the row it assembles to
  uint8_t condition;           // its condition field
  uint8_t fixed_destination;   // register placed in the row's last slot
  std::string_view note;
};

std::span<const PseudoInstruction> pseudo_instructions();

}  // namespace c30::isa
