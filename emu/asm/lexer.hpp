// Stage 2: one source line -> tokens (c30-facts.md §4.10 syntax; docs/asm.md "Syntax").
//
//   identifier  [A-Za-z_.$][A-Za-z0-9_.$]*   (mnemonics, directives, registers, symbols; "$" alone = here)
//   number      starts with a digit, or '.' + digit: 12, 0x1F, 0FFh, 1010b, 17q, 1.5e-3
//   string      "..." with \" \\ \n \t \0 escapes (or a doubled "")
//   punctuation one of * + - ( ) , @ % ~ & ^ | / : # and the pairs << >> ||
// A ';' outside a string starts a comment; a '*' in column 1 makes the whole
// line a comment. Columns are 1-based byte positions.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace c30::as {

enum class TokenKind : uint8_t { kIdentifier, kNumber, kString, kPunct };

struct Token {
  TokenKind kind = TokenKind::kPunct;
  std::string_view text;   // a view into the line
  uint32_t column = 0;     // 1-based

  bool is(std::string_view punct) const { return kind == TokenKind::kPunct && text == punct; }
  uint32_t end_column() const { return column + static_cast<uint32_t>(text.size()); }
};

struct LexError {
  uint32_t column = 0;
  std::string message;
};

// Tokens of `line` up to its comment. Returns false (with `error`) on an
// unterminated string or a character that starts no token.
bool lex_line(std::string_view line, std::vector<Token>& out, LexError& error);

// The characters of a string token (escapes resolved).
std::string string_value(const Token& token);

// Case-insensitive comparison for mnemonics, directives and register names.
bool same_word(std::string_view a, std::string_view b);
std::string upper(std::string_view text);

}  // namespace c30::as
