#include "asm/operand_parser.hpp"

#include "isa/indirect_modes.hpp"
#include "isa/registers.hpp"

namespace c30::as {
namespace {

bool adjacent(const Token& a, const Token& b) { return a.end_column() == b.column; }

// "++" or "--" as two adjacent one-character tokens at tokens[i].
std::string_view double_sign(std::span<const Token> tokens, std::size_t i) {
  if (i + 1 < tokens.size() && adjacent(tokens[i], tokens[i + 1])) {
    if (tokens[i].is("+") && tokens[i + 1].is("+")) return "++";
    if (tokens[i].is("-") && tokens[i + 1].is("-")) return "--";
  }
  return {};
}

bool parse_indirect(std::span<const Token> tokens, ParsedOperand& out, EvalError& error) {
  IndirectSyntax& ind = out.indirect;
  std::size_t i = 1;  // after '*'
  std::string_view prefix, postfix;
  if (!(prefix = double_sign(tokens, i)).empty()) {
    i += 2;
  } else if (i < tokens.size() && (tokens[i].is("+") || tokens[i].is("-"))) {
    prefix = tokens[i].text;
    ++i;
  }
  if (i >= tokens.size() || tokens[i].kind != TokenKind::kIdentifier) {
    error = {i < tokens.size() ? tokens[i].column : tokens.back().end_column(),
             "expected AR0-AR7 in indirect operand '" + out.text + "'" +
                 (i < tokens.size() ? ", got '" + std::string(tokens[i].text) + "'" : std::string())};
    return false;
  }
  const auto reg = isa::register_from_name(tokens[i].text);
  if (!reg || *reg < isa::reg::kAR0 || *reg > isa::reg::kAR0 + 7) {
    error = {tokens[i].column, "expected AR0-AR7 in indirect operand '" + out.text + "', got '" +
                                   std::string(tokens[i].text) + "'"};
    return false;
  }
  ind.ar = static_cast<uint8_t>(*reg - isa::reg::kAR0);
  ++i;
  if (!(postfix = double_sign(tokens, i)).empty()) i += 2;
  std::string index_text;
  if (i < tokens.size() && tokens[i].is("(")) {
    const uint32_t open = tokens[i].column;
    ++i;
    if (i < tokens.size() && tokens[i].kind == TokenKind::kIdentifier && i + 1 < tokens.size() &&
        tokens[i + 1].is(")") && (same_word(tokens[i].text, "IR0") || same_word(tokens[i].text, "IR1"))) {
      ind.index = same_word(tokens[i].text, "IR0") ? IndexKind::kIR0 : IndexKind::kIR1;
      index_text = same_word(tokens[i].text, "IR0") ? "(IR0)" : "(IR1)";
      ++i;
    } else {
      ind.displacement_column = i < tokens.size() ? tokens[i].column : open + 1;
      ind.displacement = parse_expression(tokens, i, error);
      if (!ind.displacement) return false;
      ind.index = IndexKind::kDisplacement;
      index_text = "(d)";
    }
    if (i >= tokens.size() || !tokens[i].is(")")) {
      error = {i < tokens.size() ? tokens[i].column : tokens.back().end_column(),
               "expected ')' to close the displacement opened at column " + std::to_string(open)};
      return false;
    }
    ++i;
  }
  std::string suffix;
  if (i < tokens.size() && tokens[i].is("%")) {
    suffix = "%";
    ++i;
  } else if (i < tokens.size() && tokens[i].kind == TokenKind::kIdentifier && same_word(tokens[i].text, "B")) {
    suffix = "B";
    ++i;
  }
  if (i < tokens.size()) {
    error = {tokens[i].column, "unexpected '" + std::string(tokens[i].text) + "' after indirect operand"};
    return false;
  }
  // Spell the form as the isa table does and look it up there.
  const bool modified = !prefix.empty() || !postfix.empty();
  if (!prefix.empty() && !postfix.empty()) {
    error = {out.column, "indirect operand '" + out.text + "' has both a pre- and a post-modification"};
    return false;
  }
  if (modified && index_text.empty()) index_text = "(d)";  // missing displacement = 1 (§4.2)
  std::string syntax = "*";
  syntax += prefix;
  syntax += "ARn";
  syntax += postfix;
  syntax += index_text;
  syntax += suffix;
  for (const auto& mode : isa::indirect_mode_table()) {
    if (same_word(mode.syntax, syntax)) {
      ind.mode = mode.code;
      return true;
    }
  }
  std::string hint = "expected one of *ARn, *+ARn(d), *-ARn(d), *++ARn(d), *--ARn(d), *ARn++(d), *ARn--(d), "
                     "*ARn++(d)%, *ARn--(d)% (d = a number, IR0 or IR1) or *ARn++(IR0)B";
  if (suffix == "B" && ind.index != IndexKind::kIR0) hint = "bit-reversed addressing is only *ARn++(IR0)B";
  else if (suffix == "%" && postfix.empty()) hint = "circular addressing (%) needs a post-modify form: *ARn++(d)% or *ARn--(d)%";
  else if (!modified && !index_text.empty()) hint = "a displacement needs + - ++ -- before ARn or ++ -- after it";
  error = {out.column, "'" + out.text + "' is not a C30 indirect operand: " + hint};
  return false;
}

}  // namespace

bool parse_operand(std::span<const Token> tokens, std::string_view line, ParsedOperand& out, EvalError& error) {
  if (tokens.empty()) {
    error = {0, "missing operand"};
    return false;
  }
  out.column = tokens.front().column;
  const uint32_t end = tokens.back().end_column();
  out.text = std::string(line.substr(out.column - 1, end - out.column));
  const Token& first = tokens.front();
  if (first.is("*")) {
    out.kind = ParsedOperand::Kind::kIndirect;
    return parse_indirect(tokens, out, error);
  }
  std::size_t pos = 0;
  if (first.is("@")) {
    out.kind = ParsedOperand::Kind::kDirect;
    pos = 1;
  } else if (tokens.size() == 1 && first.kind == TokenKind::kIdentifier) {
    if (const auto reg = isa::register_from_name(first.text)) {
      out.kind = ParsedOperand::Kind::kRegister;
      out.reg = *reg;
      return true;
    }
  }
  if (out.kind != ParsedOperand::Kind::kDirect) out.kind = ParsedOperand::Kind::kExpression;
  out.expr = parse_expression(tokens, pos, error);
  if (!out.expr) return false;
  if (pos < tokens.size()) {
    error = {tokens[pos].column, "unexpected '" + std::string(tokens[pos].text) + "' in operand '" + out.text + "'"};
    return false;
  }
  return true;
}

}  // namespace c30::as
