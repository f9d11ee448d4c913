// Columns: where each token of the preprocessed text stands in the original
// line. cpp collapses blanks and replaces macro invocations by their
// expansions, so the lexer's own columns are only a first guess. For each
// original line the tokens cpp left in place are matched from both ends (the
// text before the first macro invocation and after the last one); the tokens
// in between came from an expansion and point at the invocation, marked so a
// diagnostic can say so. Example: with `#define F(a) ((a) + yy)`, the line
// `return F(v) + zz;` arrives as `return ((v) + yy) + zz;`; `return` and
// `+ zz ;` keep their columns and `( ( v ) + yy` point at `F`.
#include <algorithm>
#include <cctype>
#include <cstring>

#include "cc/cc.hpp"

namespace c30::cc {

namespace {

enum class Kind : uint8_t { kWord, kString, kChar, kPunct };

struct OriginalToken {
  Kind kind;
  std::string spell;
  uint32_t col;  // 1-based
};

constexpr const char* kPuncts3[] = {"<<=", ">>=", "..."};
constexpr const char* kPuncts2[] = {"->", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||",
                                    "*=", "/=", "%=", "+=", "-=", "&=", "^=", "|=", "##"};

bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '$'; }  // as the lexer

// The tokens of one original line, as C sees them (comments and blanks skipped).
std::vector<OriginalToken> tokens_of(const std::string& s, bool& in_comment) {
  std::vector<OriginalToken> out;
  size_t i = 0;
  while (i < s.size()) {
    if (in_comment) {
      const size_t end = s.find("*/", i);
      if (end == std::string::npos) return out;
      in_comment = false;
      i = end + 2;
      continue;
    }
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    if (s.compare(i, 2, "//") == 0) return out;
    if (s.compare(i, 2, "/*") == 0) { in_comment = true; i += 2; continue; }
    const auto col = static_cast<uint32_t>(i + 1);
    if (c == '"' || c == '\'') {
      size_t j = i + 1;
      while (j < s.size() && s[j] != c) j += s[j] == '\\' ? 2 : 1;
      j = std::min(j + 1, s.size());
      out.push_back({c == '"' ? Kind::kString : Kind::kChar, s.substr(i, j - i), col});
      i = j;
      continue;
    }
    if (word_char(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
      // identifiers, and pp-numbers (1e-3, .5e+2 and 0x1p+4 included): only a number goes on
      // over '.' and a sign after an exponent letter (`v.a` is three tokens, `1.5` one)
      const bool number = std::isdigit(static_cast<unsigned char>(c)) || c == '.';
      size_t j = i + 1;
      while (j < s.size() && (word_char(s[j]) ||
                              (number && (s[j] == '.' || ((s[j] == '+' || s[j] == '-') && std::strchr("eEpP", s[j - 1])))))) {
        ++j;
      }
      out.push_back({Kind::kWord, s.substr(i, j - i), col});
      i = j;
      continue;
    }
    size_t n = 1;
    for (const char* p : kPuncts3) if (s.compare(i, 3, p) == 0) n = 3;
    if (n == 1) for (const char* p : kPuncts2) if (s.compare(i, 2, p) == 0) n = 2;
    out.push_back({Kind::kPunct, s.substr(i, n), col});
    i += n;
  }
  return out;
}

bool same(const Token& t, const OriginalToken& o) {
  switch (t.kind) {
    case Tok::kString: return o.kind == Kind::kString;  // its text is the decoded contents
    case Tok::kChar: return o.kind == Kind::kChar;
    case Tok::kPunct: return o.kind == Kind::kPunct && o.spell == t.text;
    default: return o.kind == Kind::kWord && o.spell == t.text;
  }
}

// The tokens [first, last) all come from one original line.
void place_line(const std::vector<OriginalToken>& orig, std::vector<Token>& tokens, size_t first, size_t last) {
  size_t i = 0, j = first;
  while (i < orig.size() && j < last && same(tokens[j], orig[i])) tokens[j++].loc.col = orig[i++].col;
  size_t oi = orig.size(), tj = last;
  while (oi > i && tj > j && same(tokens[tj - 1], orig[oi - 1])) tokens[--tj].loc.col = orig[--oi].col;
  if (j == tj) return;  // every token found
  // What is left came from the expansion of the invocation that starts at orig[i].
  const uint32_t col = i < orig.size() ? orig[i].col : (orig.empty() ? tokens[j].loc.col : orig.back().col);
  for (size_t k = j; k < tj; ++k) {
    tokens[k].loc.col = col;
    tokens[k].loc.in_macro = i < oi;  // nothing of the line is left over: not an expansion, only unmatched
  }
}

}  // namespace

void place_columns(Context& ctx, std::vector<Token>& tokens) {
  // Block comments carry over from line to line: the original lines are read in order per file.
  std::map<int, std::pair<uint32_t, bool>> comment_state;  // file -> (next line to scan, inside a comment)
  size_t first = 0;
  while (first < tokens.size()) {
    const Loc at = tokens[first].loc;
    size_t last = first + 1;
    while (last < tokens.size() && tokens[last].kind != Tok::kEof && tokens[last].loc.file == at.file &&
           tokens[last].loc.line == at.line) {
      ++last;
    }
    if (tokens[first].kind != Tok::kEof && at.line != 0) {
      auto& [next_line, in_comment] = comment_state[at.file];
      if (next_line == 0 || at.line < next_line) {
        next_line = 1;
        in_comment = false;
      }
      // Lines without tokens of their own: only their comments matter. (Only
      // lines the file has: `#line 2147483647` had this count to 2^31.)
      const uint32_t have = std::min(at.line, ctx.line_count(at.file) + 1);
      for (; next_line < have; ++next_line) {
        if (const std::string* skipped = ctx.line_text(at.file, next_line)) tokens_of(*skipped, in_comment);
      }
      next_line = std::max(next_line, at.line);
      if (const std::string* text = ctx.line_text(at.file, at.line)) {
        place_line(tokens_of(*text, in_comment), tokens, first, last);
        next_line = at.line + 1;
      }
    }
    first = last;
  }
}

}  // namespace c30::cc
