// Stage 6: the tokens of one operand -> what it says (docs/asm.md "Operands").
//
//   operand  := register                       R0-R7 (F0-F7), AR0-AR7, DP, IR0, IR1, BK, SP, ST, IE, IF, IOF, RS, RE, RC
//             | '*' indirect
//             | '@' expr                       direct (low 16 bits; DP supplies bits 23-16)
//             | expr                           immediate, branch target, or (a bare label) direct
//   indirect := [ '+' | '-' | '++' | '--' ] ARn [ '++' | '--' ] [ '(' (expr | IR0 | IR1) ')' ] [ '%' | 'B' ]
//
// The form is checked against the 26 modes of isa/indirect_modes.hpp here;
// displacement values are checked when the instruction is encoded (they
// depend on the format: 0-255 in the G format, 0 or 1 in T/parallel fields).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "asm/expression.hpp"
#include "asm/lexer.hpp"

namespace c30::as {

enum class IndexKind : uint8_t { kNone, kDisplacement, kIR0, kIR1 };

struct IndirectSyntax {
  uint8_t mode = 0;            // the modification code (isa/indirect_modes.hpp)
  uint8_t ar = 0;              // n of ARn
  IndexKind index = IndexKind::kNone;
  ExprPtr displacement;        // when written; a missing displacement means 1
  uint32_t displacement_column = 0;
};

struct ParsedOperand {
  enum class Kind : uint8_t { kRegister, kIndirect, kDirect, kExpression };
  Kind kind = Kind::kExpression;
  uint8_t reg = 0;
  IndirectSyntax indirect;
  ExprPtr expr;                // kDirect / kExpression
  uint32_t column = 0;
  std::string text;            // the operand as written (for messages)
};

// `line` is the source line the tokens view into (for the operand's text).
bool parse_operand(std::span<const Token> tokens, std::string_view line, ParsedOperand& out, EvalError& error);

}  // namespace c30::as
