// Stage 5: one lexed line -> a statement (docs/asm.md "Syntax").
//
//   line      := [label [':']] [mnemonic [operand (',' operand)*]] ['||' mnemonic operands]
//              | '||' mnemonic operands          (second half of a parallel pair)
//   label     := an identifier in column 1 (':' optional), or any identifier followed by ':'
//
// Instruction operands are parsed here (once); directive operands are kept as
// token lists and read by the directive that owns them.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "asm/lexer.hpp"
#include "asm/operand_parser.hpp"
#include "asm/source_reader.hpp"

namespace c30::as {

struct Half {
  const SourceLine* line = nullptr;
  Token mnemonic;
  std::vector<std::vector<Token>> operand_tokens;
  std::vector<ParsedOperand> operands;   // instructions only
};

struct Statement {
  const SourceLine* line = nullptr;
  std::optional<Token> label;
  std::optional<Half> first;             // the mnemonic/directive and its operands
  std::optional<Half> second;            // parallel second half ("|| ...")
  uint32_t bars_column = 0;              // where the "||" was
  const SourceLine* bars_line = nullptr;
  bool continuation = false;             // a "||" line (merged into the statement before it)
  bool syntax_error = false;             // reported already; skip in both passes

  bool is_directive() const { return first && !first->mnemonic.text.empty() && first->mnemonic.text[0] == '.'; }
  bool is_instruction() const { return first && !is_directive(); }
};

struct StatementError {
  const SourceLine* line = nullptr;
  uint32_t column = 0;
  std::string message;
};

// Parses one line. A line starting with "||" yields continuation = true and
// its half in `second` (the driver merges it into the previous statement).
bool parse_statement(const SourceLine& line, Statement& out, StatementError& error);

}  // namespace c30::as
