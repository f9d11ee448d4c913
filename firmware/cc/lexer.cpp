// Lexer: preprocessed C text -> tokens. The host `cpp` has already run
// (driver.cpp); its line markers `# N "file" flags` say where each following
// line came from. cpp collapses runs of blanks, so a token's column is found
// again in the original line (read from disk when available): a first guess
// here, searching from the end of the previous token, used for the lexer's own
// errors; columns.cpp then places every token, macro expansions included.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>

#include "cc/cc.hpp"

namespace c30::cc {

int Context::file_index(const std::string& name) {
  for (size_t i = 0; i < files.size(); ++i) if (files[i] == name) return static_cast<int>(i);
  files.push_back(name);
  if (!lines.count(name)) {
    std::ifstream in(name);
    std::vector<std::string> text;
    std::string l;
    while (in && std::getline(in, l)) text.push_back(l);
    lines[name] = std::move(text);
  }
  return static_cast<int>(files.size() - 1);
}

const std::string* Context::line_text(int file, uint32_t line) {
  if (file < 0 || static_cast<size_t>(file) >= files.size()) return nullptr;
  auto it = lines.find(files[static_cast<size_t>(file)]);
  if (it == lines.end() || line == 0 || line > it->second.size()) return nullptr;
  return &it->second[line - 1];
}

uint32_t Context::line_count(int file) {
  if (file < 0 || static_cast<size_t>(file) >= files.size()) return 0;
  auto it = lines.find(files[static_cast<size_t>(file)]);
  return it == lines.end() ? 0 : static_cast<uint32_t>(it->second.size());
}

static SourceLocation where(Context& ctx, Loc at) {
  SourceLocation s;
  if (at.file >= 0 && static_cast<size_t>(at.file) < ctx.files.size()) s.file = ctx.files[static_cast<size_t>(at.file)];
  s.line = at.line;
  s.column = at.col;
  return s;
}

// A diagnostic about a token of a macro expansion points at the invocation and says so.
static std::string with_origin(const Loc& at, std::string message) {
  return at.in_macro ? message + " (in the expansion of the macro here)" : message;
}

void Context::error(Loc at, std::string message) {
  const std::string* l = line_text(at.file, at.line);
  diags.error(where(*this, at), with_origin(at, std::move(message)), l ? *l : std::string());
}

void Context::warning(Loc at, std::string message) {
  const std::string* l = line_text(at.file, at.line);
  diags.warning(where(*this, at), with_origin(at, std::move(message)), l ? *l : std::string());
}

namespace {

const std::set<std::string> kKeywords = {
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
    "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return",
    "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
    "volatile", "while", "_Bool", "_Complex", "__interrupt", "__asm", "asm", "_Noreturn", "_Alignas",
    "_Alignof", "_Atomic", "_Generic", "_Static_assert", "_Thread_local", "__attribute__"};

// Longest first.
const char* const kPuncts[] = {"<<=", ">>=", "...", "->", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&",
                               "||", "+=", "-=", "*=", "/=", "%=", "&=", "|=", "^=", "##"};

class Lexer {
 public:
  Lexer(Context& ctx, const std::string& text, const std::string& name) : ctx_(ctx), s_(text) {
    file_ = ctx.file_index(name);
  }

  std::vector<Token> run() {
    while (pos_ < s_.size()) {
      if (at_line_start_) {
        at_line_start_ = false;
        size_t p = pos_;
        while (p < s_.size() && (s_[p] == ' ' || s_[p] == '\t')) ++p;
        if (p < s_.size() && s_[p] == '#') {
          directive(p + 1, static_cast<uint32_t>(p - pos_ + 1));
          continue;
        }
        line_start_ = pos_;
        search_from_ = 0;
      }
      const char c = s_[pos_];
      if (c == '\n') { newline(); continue; }
      if (std::isspace(static_cast<unsigned char>(c))) { ++pos_; continue; }
      if (c == '/' && peek(1) == '/') { while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_; continue; }
      if (c == '/' && peek(1) == '*') { block_comment(); continue; }
      token();
    }
    Token eof;
    eof.kind = Tok::kEof;
    eof.loc = {file_, line_ > 1 ? line_ - 1 : 1, 1};
    out_.push_back(eof);
    return std::move(out_);
  }

 private:
  char peek(size_t k) const { return pos_ + k < s_.size() ? s_[pos_ + k] : '\0'; }

  void newline() {
    ++pos_;
    ++line_;
    at_line_start_ = true;
  }

  // `# 12 "file.c" 2` (cpp line marker) or `#line 12 "file.c"`; other
  // directives (#pragma) are skipped with a warning.
  void directive(size_t p, uint32_t hash_column) {
    size_t e = s_.find('\n', p);
    if (e == std::string::npos) e = s_.size();
    std::string d = s_.substr(p, e - p);
    size_t i = 0;
    while (i < d.size() && std::isspace(static_cast<unsigned char>(d[i]))) ++i;
    if (d.compare(i, 4, "line") == 0) i += 4;
    while (i < d.size() && std::isspace(static_cast<unsigned char>(d[i]))) ++i;
    if (i < d.size() && std::isdigit(static_cast<unsigned char>(d[i]))) {
      uint32_t n = 0;
      while (i < d.size() && std::isdigit(static_cast<unsigned char>(d[i]))) n = n * 10 + static_cast<uint32_t>(d[i++] - '0');
      while (i < d.size() && std::isspace(static_cast<unsigned char>(d[i]))) ++i;
      if (i < d.size() && d[i] == '"') {
        size_t q = d.find('"', i + 1);
        if (q != std::string::npos) file_ = ctx_.file_index(d.substr(i + 1, q - i - 1));
      }
      line_ = n;
    } else {
      const Loc at{file_, line_, hash_column};  // the '#'
      if (d.compare(i, 6, "pragma") != 0) {
        ctx_.error(at, "unexpected preprocessor directive '#" + d.substr(i) + "'");
      } else {
        // TI's pragmas do nothing here: say so, with what c30cc has instead.
        size_t n = i + 6;
        while (n < d.size() && std::isspace(static_cast<unsigned char>(d[n]))) ++n;
        size_t end = n;
        while (end < d.size() && (std::isalnum(static_cast<unsigned char>(d[end])) || d[end] == '_')) ++end;
        const std::string name = d.substr(n, end - n);
        std::string instead;
        if (name == "INTERRUPT") instead = ": write the handler as __interrupt(N) void f(void) (docs/c-subset.md)";
        else if (name == "CODE_SECTION" || name == "DATA_SECTION") instead = ": place sections with a linker command file (-T)";
        ctx_.warning(at, "#pragma" + (name.empty() ? std::string() : " " + name) + " is ignored by c30cc" + instead);
      }
      ++line_;
    }
    pos_ = e < s_.size() ? e + 1 : e;
    at_line_start_ = true;
  }

  void block_comment() {
    const Loc at = here(pos_, "/*");
    pos_ += 2;
    while (pos_ < s_.size() && !(s_[pos_] == '*' && peek(1) == '/')) {
      if (s_[pos_] == '\n') { ++line_; }
      ++pos_;
    }
    if (pos_ >= s_.size()) { ctx_.error(at, "unterminated comment"); return; }
    pos_ += 2;
  }

  // Column of the token starting at `p` with spelling `spell`: found again in
  // the original line if possible.
  Loc here(size_t p, const std::string& spell) {
    Loc l{file_, line_, static_cast<uint32_t>(p - line_start_ + 1)};
    const std::string* orig = ctx_.line_text(file_, line_);
    if (!orig) return l;
    size_t from = search_from_;
    size_t f = orig->find(spell, from);
    if (f != std::string::npos) {
      search_from_ = f + spell.size();
      l.col = static_cast<uint32_t>(f + 1);
    } else {
      size_t q = from;
      while (q < orig->size() && std::isspace(static_cast<unsigned char>((*orig)[q]))) ++q;
      // skip the macro name it replaced
      size_t r = q;
      while (r < orig->size() && (std::isalnum(static_cast<unsigned char>((*orig)[r])) || (*orig)[r] == '_')) ++r;
      l.col = static_cast<uint32_t>(q + 1);
      if (r > q) search_from_ = r;
    }
    return l;
  }

  void push(Token t) { out_.push_back(std::move(t)); }

  // The value of the escape sequence at s_[p] == '\\' (C 6.4.4.4); p moves past it.
  // A character is a 32-bit word on the C30, so an escape may give up to 0xFFFFFFFF.
  uint32_t escape(size_t& p, Loc at) {
    ++p;
    if (p >= s_.size()) return 0;
    char c = s_[p++];
    switch (c) {
      case 'n': return '\n';
      case 't': return '\t';
      case 'r': return '\r';
      case '0': case '1': case '2': case '3': case '4': case '5': case '6': case '7': {
        uint32_t v = static_cast<uint32_t>(c - '0');
        for (int k = 0; k < 2 && p < s_.size() && s_[p] >= '0' && s_[p] <= '7'; ++k) v = v * 8 + static_cast<uint32_t>(s_[p++] - '0');
        return v;
      }
      case 'x': {
        const size_t first = p;
        uint64_t v = 0;
        while (p < s_.size() && std::isxdigit(static_cast<unsigned char>(s_[p]))) {
          const char h = s_[p++];
          if (v <= 0xFFFFFFFFull) v = v * 16 + static_cast<uint64_t>(std::isdigit(static_cast<unsigned char>(h)) ? h - '0' : (std::tolower(h) - 'a' + 10));
        }
        if (p == first) { ctx_.error(at, "\\x used with no following hex digits"); return 0; }
        if (v > 0xFFFFFFFFull) {
          ctx_.error(at, "hex escape sequence '\\" + s_.substr(first - 1, p - first + 1) + "' does not fit in 32 bits");
          return 0;
        }
        return static_cast<uint32_t>(v);
      }
      case 'a': return 7;
      case 'b': return 8;
      case 'f': return 12;
      case 'v': return 11;
      case '\\': case '\'': case '"': case '?': return static_cast<unsigned char>(c);
      default: ctx_.error(at, std::string("unknown escape sequence '\\") + c + "'"); return static_cast<unsigned char>(c);
    }
  }

  void token() {
    const size_t start = pos_;
    const char c = s_[pos_];
    Token t;
    const bool prev_string = last_was_string_;
    last_was_string_ = false;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '$') {
      while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' || s_[pos_] == '$')) ++pos_;
      t.text = s_.substr(start, pos_ - start);
      t.kind = kKeywords.count(t.text) ? Tok::kKeyword : Tok::kIdent;
      t.loc = here(start, t.text);
      push(std::move(t));
      return;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || (c == '.' && std::isdigit(static_cast<unsigned char>(peek(1))))) {
      number(start);
      return;
    }
    if (c == '\'') {  // one character or escape between quotes; the value is a 32-bit word
      size_t p = pos_ + 1;
      t.loc = here(start, "'");
      uint32_t v = 0;
      int count = 0;
      while (p < s_.size() && s_[p] != '\'' && s_[p] != '\n') {
        const uint32_t ch = s_[p] == '\\' ? escape(p, t.loc) : static_cast<unsigned char>(s_[p++]);
        if (count++ == 0) v = ch;
      }
      if (p >= s_.size() || s_[p] != '\'') ctx_.error(t.loc, "unterminated character constant");  // the newline stays
      else if (++p, count == 0) ctx_.error(t.loc, "empty character constant");
      else if (count > 1) ctx_.unsupported(t.loc, "multi-character character constant " + s_.substr(start, p - start));
      pos_ = p;
      t.kind = Tok::kChar;
      t.ival = v;
      t.text = s_.substr(start, pos_ - start);
      push(std::move(t));
      return;
    }
    if (c == '"') {
      size_t p = pos_ + 1;
      t.loc = here(start, "\"");
      std::string v;
      while (p < s_.size() && s_[p] != '"' && s_[p] != '\n') {
        if (s_[p] == '\\') {
          const size_t from = p;
          const uint32_t ch = escape(p, t.loc);
          if (ch > 0xFF) {  // the literal's text is kept in 8-bit characters (one word each when emitted)
            ctx_.unsupported(t.loc, "a string literal character above 0xFF ('" + s_.substr(from, p - from) + "')");
          }
          v.push_back(static_cast<char>(ch));
        } else {
          v.push_back(s_[p++]);
        }
      }
      if (p >= s_.size() || s_[p] != '"') ctx_.error(t.loc, "unterminated string literal");
      else ++p;
      pos_ = p;
      // adjacent literals concatenate
      if (!out_.empty() && out_.back().kind == Tok::kString && prev_string) {
        out_.back().text += v;
        last_was_string_ = true;
        return;
      }
      t.kind = Tok::kString;
      t.text = v;
      push(std::move(t));
      last_was_string_ = true;
      return;
    }
    for (const char* p : kPuncts) {
      const size_t n = std::char_traits<char>::length(p);
      if (s_.compare(pos_, n, p) == 0) {
        t.kind = Tok::kPunct;
        t.text = p;
        t.loc = here(start, t.text);
        pos_ += n;
        push(std::move(t));
        return;
      }
    }
    if (std::string("+-*/%&|^~!<>=?:;,.(){}[]#").find(c) != std::string::npos) {
      t.kind = Tok::kPunct;
      t.text = std::string(1, c);
      t.loc = here(start, t.text);
      ++pos_;
      push(std::move(t));
      return;
    }
    const Loc at = here(start, std::string(1, c));
    ctx_.error(at, std::string("stray '") + c + "' in program");
    ++pos_;
  }

  // A number is a pp-number (C 6.4.8): a digit, or '.' and a digit, then digits, letters,
  // '_', '.', and a sign after e E p P. cpp has made these tokens already; each must be one
  // whole constant (C 6.4.4.1 integer: decimal, octal, hex, suffix u/l/ll; 6.4.4.2 floating:
  // decimal or hexadecimal, suffix f/l), else it is an error here, never a silent value.
  void number(size_t start) {
    auto digit = [](char ch) { return ch >= '0' && ch <= '9'; };
    auto xdigit = [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)) != 0; };
    size_t p = start + 1;
    while (p < s_.size()) {
      const char ch = s_[p];
      const char prev = s_[p - 1];
      if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.') ++p;
      else if ((ch == '+' || ch == '-') && (prev == 'e' || prev == 'E' || prev == 'p' || prev == 'P')) ++p;
      else break;
    }
    Token t;
    t.text = s_.substr(start, p - start);
    pos_ = p;
    t.loc = here(start, t.text);
    const std::string& s = t.text;
    const size_t n = s.size();
    auto fail = [&](const std::string& message, Tok kind) {
      ctx_.error(t.loc, message);
      t.kind = kind;
      push(std::move(t));
    };
    size_t i = 0;
    bool is_float = false;
    const bool hex = n >= 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
    if (std::count(s.begin(), s.end(), '.') > 1) return fail("too many decimal points in number '" + s + "'", Tok::kFloat);
    if (hex) {
      i = 2;
      while (i < n && xdigit(s[i])) ++i;
      bool digits = i > 2;
      if (i < n && (s[i] == '.' || s[i] == 'p' || s[i] == 'P')) {  // hexadecimal floating constant: 0x1.8p3
        is_float = true;
        if (s[i] == '.') {
          const size_t f = ++i;
          while (i < n && xdigit(s[i])) ++i;
          digits = digits || i > f;
        }
        if (!digits) return fail("missing digits in hexadecimal constant '" + s + "'", Tok::kFloat);
        if (i >= n || (s[i] != 'p' && s[i] != 'P'))
          return fail("missing exponent in hexadecimal floating constant '" + s + "' (C requires 'p', as in 0x1.8p0)", Tok::kFloat);
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        const size_t e = i;
        while (i < n && digit(s[i])) ++i;
        if (i == e) return fail("missing digits in the exponent of floating constant '" + s + "'", Tok::kFloat);
      } else if (!digits) {
        return fail("missing digits in hexadecimal constant '" + s + "'", Tok::kInt);
      }
    } else {
      while (i < n && digit(s[i])) ++i;
      if (i < n && s[i] == '.') {
        is_float = true;
        ++i;
        while (i < n && digit(s[i])) ++i;
      }
      if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        size_t e = i + 1;
        if (e < n && (s[e] == '+' || s[e] == '-')) ++e;
        if (e >= n || !digit(s[e])) return fail("missing digits in the exponent of floating constant '" + s + "'", Tok::kFloat);
        is_float = true;
        i = e;
        while (i < n && digit(s[i])) ++i;
      }
    }
    const std::string body = s.substr(0, i);
    const std::string suffix = s.substr(i);
    if (is_float) {
      t.kind = Tok::kFloat;
      t.fval = std::strtod(body.c_str(), nullptr);  // decimal and hexadecimal forms alike
      if (suffix == "f" || suffix == "F") t.is_float_suffix = true;
      else if (suffix == "l" || suffix == "L") t.is_long = true;  // long double: rejected by the parser
      else if (!suffix.empty()) return fail("invalid suffix '" + suffix + "' on floating constant", Tok::kFloat);
      push(std::move(t));
      return;
    }
    t.kind = Tok::kInt;
    const bool octal = !hex && n > 1 && s[0] == '0';
    if (octal) {
      for (size_t k = 1; k < i; ++k)
        if (s[k] == '8' || s[k] == '9') return fail(std::string("invalid digit '") + s[k] + "' in octal constant '" + s + "'", Tok::kInt);
    }
    // u/U, then l/L or ll/LL (one case), or the other order; nothing else (C 6.4.4.1).
    size_t k = 0;
    bool u = false, l = false, ll = false;
    auto take_u = [&] {
      if (!u && k < suffix.size() && (suffix[k] == 'u' || suffix[k] == 'U')) { u = true; ++k; }
    };
    take_u();
    if (k < suffix.size() && (suffix[k] == 'l' || suffix[k] == 'L')) {
      if (k + 1 < suffix.size() && suffix[k + 1] == suffix[k]) { ll = true; k += 2; }
      else { l = true; ++k; }
    }
    take_u();
    if (k != suffix.size()) {
      std::string message = "invalid suffix '" + suffix + "' on integer constant";
      if (suffix[0] == '+' || suffix[0] == '-')  // 0x1e+1: e is a hex digit, and the sign is part of the number
        message += " (C reads '" + s + "' as one number: write '" + body + " " + suffix[0] + " " + suffix.substr(1) + "')";
      return fail(message, Tok::kInt);
    }
    const unsigned base = hex ? 16 : octal ? 8 : 10;
    uint64_t v = 0;
    for (size_t d = hex ? 2 : 0; d < i && v <= 0xFFFFFFFFull; ++d) {
      const char ch = s[d];
      v = v * base + static_cast<uint64_t>(digit(ch) ? ch - '0' : std::tolower(static_cast<unsigned char>(ch)) - 'a' + 10);
    }
    if (v > 0xFFFFFFFFull) return fail("integer constant '" + s + "' does not fit in 32 bits", Tok::kInt);
    t.ival = static_cast<int64_t>(v);
    t.is_unsigned = u;
    t.is_long = l;
    t.is_long_long = ll;
    // C: a decimal constant too big for int is long (here: 32 bits, so unsigned);
    // a hex/octal one that does not fit int is unsigned.
    if (v > 0x7FFFFFFFull) {
      // C99 would make it a long long, which c30cc does not have: say so, as
      // `-2147483648 < 0` is then false (GCC warns the same way).
      if (base == 10 && !u) {
        ctx_.warning(t.loc, "decimal constant " + body + " does not fit in int or long (32 bits): it is unsigned here, "
                            "so -" + body + " is unsigned too (write " + body + "u, or (-2147483647 - 1) for INT_MIN)");
      }
      t.is_unsigned = true;
    }
    push(std::move(t));
  }

  Context& ctx_;
  const std::string& s_;
  size_t pos_ = 0;
  int file_ = 0;
  uint32_t line_ = 1;
  size_t line_start_ = 0;
  size_t search_from_ = 0;
  bool at_line_start_ = true;
  bool last_was_string_ = false;
  std::vector<Token> out_;
};

}  // namespace

std::vector<Token> lex(Context& ctx, const std::string& text, const std::string& name) {
  std::vector<Token> tokens = Lexer(ctx, text, name).run();
  place_columns(ctx, tokens);
  return tokens;
}

}  // namespace c30::cc
