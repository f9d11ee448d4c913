#include "asm/lexer.hpp"

namespace c30::as {
namespace {

bool is_ident_start(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == '.' || c == '$';
}
bool is_ident_char(char c) { return is_ident_start(c) || (c >= '0' && c <= '9'); }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alnum(char c) { return is_ident_char(c) && c != '$'; }

// A number: digits, letters, '_' and '.', plus an exponent sign after e/E in a
// decimal float ("1.5e-3"); numbers.cpp decides what the spelling means.
std::size_t number_length(std::string_view s, std::size_t i) {
  const std::size_t start = i;
  const bool hex_prefix = s.size() > i + 1 && s[i] == '0' && (s[i + 1] == 'x' || s[i + 1] == 'X');
  while (i < s.size()) {
    const char c = s[i];
    if (is_alnum(c)) {
      ++i;
      continue;
    }
    if ((c == '+' || c == '-') && !hex_prefix && i > start && (s[i - 1] == 'e' || s[i - 1] == 'E') &&
        i + 1 < s.size() && is_digit(s[i + 1])) {
      // Only a decimal mantissa may carry an exponent sign: 1e-3, 2.5E+4.
      bool decimal = true;
      for (std::size_t k = start; k + 1 < i; ++k) decimal = decimal && (is_digit(s[k]) || s[k] == '.');
      if (decimal) {
        ++i;
        continue;
      }
    }
    break;
  }
  return i - start;
}

}  // namespace

bool same_word(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'a' && x <= 'z') x = static_cast<char>(x - 32);
    if (y >= 'a' && y <= 'z') y = static_cast<char>(y - 32);
    if (x != y) return false;
  }
  return true;
}

std::string upper(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 32);
  }
  return out;
}

bool lex_line(std::string_view line, std::vector<Token>& out, LexError& error) {
  out.clear();
  if (!line.empty() && line[0] == '*') return true;  // column-1 comment (TI)
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    const auto column = static_cast<uint32_t>(i + 1);
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      continue;
    }
    if (c == ';') break;
    if (is_digit(c) || (c == '.' && i + 1 < line.size() && is_digit(line[i + 1]))) {
      const std::size_t n = number_length(line, i);
      out.push_back({TokenKind::kNumber, line.substr(i, n), column});
      i += n;
      continue;
    }
    if (is_ident_start(c)) {
      std::size_t j = i + 1;
      while (j < line.size() && is_ident_char(line[j])) ++j;
      out.push_back({TokenKind::kIdentifier, line.substr(i, j - i), column});
      i = j;
      continue;
    }
    if (c == '"') {
      std::size_t j = i + 1;
      bool closed = false;
      while (j < line.size()) {
        if (line[j] == '\\' && j + 1 < line.size()) {
          j += 2;
          continue;
        }
        if (line[j] == '"') {
          if (j + 1 < line.size() && line[j + 1] == '"') {  // "" inside a string
            j += 2;
            continue;
          }
          closed = true;
          ++j;
          break;
        }
        ++j;
      }
      if (!closed) {
        error = {column, "unterminated string (missing closing '\"')"};
        return false;
      }
      out.push_back({TokenKind::kString, line.substr(i, j - i), column});
      i = j;
      continue;
    }
    if (i + 1 < line.size()) {
      const std::string_view pair = line.substr(i, 2);
      if (pair == "<<" || pair == ">>" || pair == "||") {
        out.push_back({TokenKind::kPunct, pair, column});
        i += 2;
        continue;
      }
    }
    static constexpr std::string_view kPunct = "*+-(),@%~&^|/:#";
    if (kPunct.find(c) != std::string_view::npos) {
      out.push_back({TokenKind::kPunct, line.substr(i, 1), column});
      ++i;
      continue;
    }
    std::string shown = (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F)
                            ? "\\x" + std::string(1, "0123456789ABCDEF"[(static_cast<unsigned char>(c) >> 4) & 15]) +
                                  std::string(1, "0123456789ABCDEF"[static_cast<unsigned char>(c) & 15])
                            : std::string(1, c);
    error = {column, "unexpected character '" + shown + "'"};
    return false;
  }
  return true;
}

std::string string_value(const Token& token) {
  std::string out;
  const std::string_view body = token.text.substr(1, token.text.size() >= 2 ? token.text.size() - 2 : 0);
  for (std::size_t i = 0; i < body.size(); ++i) {
    char c = body[i];
    if (c == '\\' && i + 1 < body.size()) {
      const char e = body[++i];
      switch (e) {
        case 'n': c = '\n'; break;
        case 't': c = '\t'; break;
        case 'r': c = '\r'; break;
        case '0': c = '\0'; break;
        default: c = e; break;
      }
    } else if (c == '"' && i + 1 < body.size() && body[i + 1] == '"') {
      ++i;
    }
    out += c;
  }
  return out;
}

}  // namespace c30::as
