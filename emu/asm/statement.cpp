#include "asm/statement.hpp"

#include <algorithm>

namespace c30::as {
namespace {

// Splits tokens[pos..end) at top-level commas (parentheses balanced).
std::vector<std::vector<Token>> split_operands(std::span<const Token> tokens) {
  std::vector<std::vector<Token>> out;
  if (tokens.empty()) return out;
  out.emplace_back();
  int depth = 0;
  for (const Token& t : tokens) {
    if (t.is("(")) ++depth;
    if (t.is(")")) --depth;
    if (t.is(",") && depth <= 0) {
      out.emplace_back();
      continue;
    }
    out.back().push_back(t);
  }
  return out;
}

bool parse_half(const SourceLine& line, std::span<const Token> tokens, Half& half, StatementError& error) {
  half.line = &line;
  if (tokens.empty() || tokens[0].kind != TokenKind::kIdentifier) {
    const uint32_t column = tokens.empty() ? static_cast<uint32_t>(line.text.size() + 1) : tokens[0].column;
    error = {&line, column,
             tokens.empty() ? "expected an instruction after '||'"
                            : "expected an instruction or directive, got '" + std::string(tokens[0].text) + "'"};
    return false;
  }
  half.mnemonic = tokens[0];
  half.operand_tokens = split_operands(tokens.subspan(1));
  if (half.mnemonic.text[0] == '.') return true;  // directive: operands read later
  for (std::size_t k = 0; k < half.operand_tokens.size(); ++k) {
    const auto& op = half.operand_tokens[k];
    if (op.empty()) {
      // Column of the comma after (or, for the last operand, before) the gap.
      std::vector<uint32_t> commas;
      int depth = 0;
      for (const Token& t : tokens.subspan(1)) {
        if (t.is("(")) ++depth;
        if (t.is(")")) --depth;
        if (t.is(",") && depth <= 0) commas.push_back(t.column);
      }
      const uint32_t column = commas.empty() ? half.mnemonic.end_column() : commas[std::min(k, commas.size() - 1)];
      error = {&line, column, "missing operand " + std::to_string(k + 1) + " of " + upper(half.mnemonic.text)};
      return false;
    }
    ParsedOperand parsed;
    EvalError e;
    if (!parse_operand(op, line.text, parsed, e)) {
      error = {&line, e.column ? e.column : op.front().column, e.message};
      return false;
    }
    half.operands.push_back(std::move(parsed));
  }
  return true;
}

}  // namespace

bool parse_statement(const SourceLine& line, Statement& out, StatementError& error) {
  out = Statement{};
  out.line = &line;
  std::vector<Token> tokens;
  LexError lex_error;
  if (!lex_line(line.text, tokens, lex_error)) {
    error = {&line, lex_error.column, lex_error.message};
    return false;
  }
  std::span<const Token> rest(tokens);
  if (rest.empty()) return true;
  if (rest[0].is("||")) {
    out.continuation = true;
    out.bars_column = rest[0].column;
    out.bars_line = &line;
    out.second.emplace();
    return parse_half(line, rest.subspan(1), *out.second, error);
  }
  // Label: column 1, or "name:" anywhere.
  if (rest[0].kind == TokenKind::kIdentifier &&
      ((rest[0].column == 1 && rest[0].text[0] != '.') || (rest.size() > 1 && rest[1].is(":") && rest[1].column == rest[0].end_column()))) {
    out.label = rest[0];
    rest = rest.subspan(1);
    if (!rest.empty() && rest[0].is(":")) rest = rest.subspan(1);
  } else if (rest[0].column == 1 && rest[0].kind != TokenKind::kIdentifier) {
    error = {&line, 1, "expected a label in column 1, got '" + std::string(rest[0].text) + "'"};
    return false;
  }
  if (rest.empty()) return true;
  // A "||" inside the line: both halves of a parallel pair on one line.
  std::size_t bars = rest.size();
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (rest[i].is("||")) {
      bars = i;
      break;
    }
  }
  out.first.emplace();
  if (!parse_half(line, rest.subspan(0, bars), *out.first, error)) return false;
  if (bars < rest.size()) {
    out.bars_column = rest[bars].column;
    out.bars_line = &line;
    out.second.emplace();
    if (!parse_half(line, rest.subspan(bars + 1), *out.second, error)) return false;
  }
  return true;
}

}  // namespace c30::as
