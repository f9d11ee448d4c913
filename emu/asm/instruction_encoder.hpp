// Stage 7: an instruction statement -> its 32-bit word (+ at most one
// relocation). Reads only the isa table (isa/instruction_table.hpp): the rows
// spelled by the mnemonic are tried in table order and the first whose slots
// accept the operands wins (docs/asm.md "Choosing the form").
//
// Spelling rules applied here (c30-facts.md §4.10, GNU as):
//   * "3" suffix optional; 3 operands pick the 3-operand form, 2 the G form,
//     and an explicit "3" with 2 operands means dst = the second source;
//   * a G-format (or LDcond) register source may omit the destination (absi r1);
//   * NOP with no operand; LDP addr = LDIU page,DP;
//   * parallel pairs as "A || B" (on one line or the second line starting
//     with ||); commutative multiply/add sources in either order; the
//     operation || store pairs also written store first (GNU).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asm/expression.hpp"
#include "asm/statement.hpp"

namespace c30::as {

struct Fix {
  uint16_t type = 0;      // coff::RelocType
  int32_t symbol = kNoBase;
};

struct EncodedInstruction {
  uint32_t word = 0;
  std::optional<Fix> fix;
};

struct Report {
  const SourceLine* line = nullptr;
  uint32_t column = 0;
  std::string message;
  bool warning = false;
};

struct EncoderContext {
  SymbolResolver& resolver;
  int32_t section = 0;                 // section holding the instruction
  uint32_t offset = 0;                 // its offset in that section
  std::optional<uint32_t> origin;      // absolute mode: the section's address (labels are numbers)
  int silicon_revision = 0;            // IDLE2/LOPOWER/MAXSPEED need >= 7
};

// Returns false after adding at least one error to `reports` (warnings may be added either way).
bool encode_instruction(const Statement& statement, EncoderContext& context, EncodedInstruction& out,
                        std::vector<Report>& reports);

}  // namespace c30::as
