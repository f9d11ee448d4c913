#include "link/command_file.hpp"

#include <cctype>

namespace c30::link {

namespace {

struct Token {
  enum Kind { kName, kNumber, kPunct, kEnd } kind = kEnd;
  std::string text;
  uint64_t number = 0;
  uint32_t line = 1, column = 1;
};

bool name_char(char c, bool first) {
  return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '$' ||
         (!first && std::isdigit(static_cast<unsigned char>(c)));
}

// Splits the text into tokens; numbers are 0x-hex, h-suffixed hex or decimal.
class Lexer {
 public:
  Lexer(const std::string& text, const std::string& file, DiagnosticList& diags)
      : text_(text), file_(file), diags_(diags) {}

  std::vector<Token> run() {
    std::vector<Token> out;
    while (true) {
      skip_space_and_comments();
      Token t;
      t.line = line_;
      t.column = col_;
      if (pos_ >= text_.size()) {
        out.push_back(t);
        return out;
      }
      const char c = text_[pos_];
      if (name_char(c, true)) {
        t.kind = Token::kName;
        while (pos_ < text_.size() && name_char(text_[pos_], false)) t.text += advance();
      } else if (std::isdigit(static_cast<unsigned char>(c))) {
        t.kind = Token::kNumber;
        while (pos_ < text_.size() && std::isalnum(static_cast<unsigned char>(text_[pos_]))) t.text += advance();
        if (!parse_number(t.text, t.number)) {
          diags_.error({file_, t.line, t.column}, "bad number '" + t.text + "'");
        }
      } else {
        t.kind = Token::kPunct;
        t.text = std::string(1, advance());
      }
      out.push_back(t);
    }
  }

 private:
  char advance() {
    const char c = text_[pos_++];
    if (c == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    return c;
  }

  void skip_space_and_comments() {
    while (pos_ < text_.size()) {
      if (std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        advance();
      } else if (text_.compare(pos_, 2, "/*") == 0) {
        const uint32_t l = line_, c = col_;
        while (pos_ < text_.size() && text_.compare(pos_, 2, "*/") != 0) advance();
        if (pos_ >= text_.size()) {
          diags_.error({file_, l, c}, "unterminated /* comment");
          return;
        }
        advance();
        advance();
      } else {
        return;
      }
    }
  }

  static bool parse_number(const std::string& s, uint64_t& v) {
    std::string digits = s;
    int base = 10;
    if (digits.size() > 2 && digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X')) {
      base = 16;
      digits = digits.substr(2);
    } else if (digits.size() > 1 && (digits.back() == 'h' || digits.back() == 'H')) {
      base = 16;
      digits.pop_back();
    }
    if (digits.empty() || digits.size() > 12) return false;
    v = 0;
    for (char c : digits) {
      int d = -1;
      if (std::isdigit(static_cast<unsigned char>(c))) d = c - '0';
      else if (base == 16 && std::isxdigit(static_cast<unsigned char>(c))) d = (c | 0x20) - 'a' + 10;
      if (d < 0 || d >= base) return false;
      v = v * static_cast<uint64_t>(base) + static_cast<uint64_t>(d);
    }
    return true;
  }

  const std::string& text_;
  const std::string& file_;
  DiagnosticList& diags_;
  size_t pos_ = 0;
  uint32_t line_ = 1, col_ = 1;
};

class Parser {
 public:
  Parser(std::vector<Token> tokens, const std::string& file, DiagnosticList& diags)
      : toks_(std::move(tokens)), file_(file), diags_(diags) {}

  CommandFile run() {
    CommandFile cf;
    while (peek().kind != Token::kEnd && !diags_.at_limit()) {
      const Token& t = peek();
      if (t.kind == Token::kName && t.text == "MEMORY") {
        next();
        memory(cf);
      } else if (t.kind == Token::kName && t.text == "SECTIONS") {
        next();
        sections(cf);
      } else if (t.kind == Token::kPunct && t.text == "-") {
        option(cf);
      } else {
        error(t, "expected MEMORY, SECTIONS or an option such as -e, got '" + t.text + "'");
        next();
      }
    }
    return cf;
  }

 private:
  const Token& peek() const { return toks_[pos_]; }
  const Token& next() { return toks_[pos_ < toks_.size() - 1 ? pos_++ : pos_]; }
  SourceLocation at(const Token& t) const { return {file_, t.line, t.column}; }
  void error(const Token& t, const std::string& msg) { diags_.error(at(t), msg); }

  bool is(const char* punct) const { return peek().kind == Token::kPunct && peek().text == punct; }
  bool expect(const char* punct, const char* what) {
    if (is(punct)) {
      next();
      return true;
    }
    error(peek(), std::string("expected '") + punct + "' " + what + ", got '" + peek().text + "'");
    return false;
  }

  // A number, or a sum/difference of numbers (origin = 0x809800 + 0x100).
  // Every number here is an address, a length or an alignment in the 24-bit
  // address space: one outside it (0x40 + 0xFFFFFFFF wrapped to 0x3F) is an error.
  // False on a syntax error; a value out of range is reported, read as 0, and
  // sets *bad, so that the rest of the file is still checked.
  bool number(uint64_t& v, bool* bad = nullptr) {
    if (peek().kind != Token::kNumber) {
      error(peek(), "expected a number, got '" + peek().text + "'");
      return false;
    }
    const Token& first = peek();
    constexpr int64_t kSpace = 0x1000000;
    int64_t sum = 0;
    bool out = false;
    for (bool plus = true;;) {
      const uint64_t w = next().number;
      out |= w > uint64_t{kSpace};
      if (!out) sum = plus ? sum + static_cast<int64_t>(w) : sum - static_cast<int64_t>(w);
      out |= sum < 0 || sum > kSpace;
      if (!is("+") && !is("-")) break;
      plus = next().text == "+";
      if (peek().kind != Token::kNumber) {
        error(peek(), "expected a number, got '" + peek().text + "'");
        return false;
      }
    }
    if (out) error(first, "value outside the 24-bit address space (an address, length or alignment from 0 to 0x1000000)");
    if (bad) *bad = out;
    v = out ? 0 : static_cast<uint64_t>(sum);
    return true;
  }

  void option(CommandFile& cf) {
    const Token& dash = next();
    const Token& name = next();
    if (name.kind == Token::kName && name.text == "e") {
      if (peek().kind != Token::kName) {
        error(peek(), "expected a symbol after -e, got '" + peek().text + "'");
        return;
      }
      cf.entry = next().text;
      return;
    }
    error(dash, "unsupported option '-" + name.text + "' (supported in command files: -e SYMBOL)");
  }

  void memory(CommandFile& cf) {
    if (!expect("{", "after MEMORY")) return;
    while (!is("}") && peek().kind != Token::kEnd && !diags_.at_limit()) {
      const Token& name = next();
      if (name.kind != Token::kName) {
        error(name, "expected a memory region name, got '" + name.text + "'");
        continue;
      }
      MemoryRegion r;
      r.name = name.text;
      r.where = at(name);
      if (is("(")) {  // attributes such as (RWIX): accepted and ignored
        while (!is(")") && peek().kind != Token::kEnd) next();
        next();
      }
      if (!expect(":", "after the region name")) continue;
      bool have_origin = false, have_length = false;
      for (int field = 0; field < 2; ++field) {
        const Token& key = next();
        if (!expect("=", "after the field name")) break;
        uint64_t v = 0;
        if (!number(v)) break;
        if (key.text == "origin" || key.text == "org" || key.text == "o") {
          r.origin = static_cast<uint32_t>(v);
          have_origin = true;
        } else if (key.text == "length" || key.text == "len" || key.text == "l") {
          r.length = static_cast<uint32_t>(v);
          have_length = true;
        } else {
          error(key, "expected origin or length, got '" + key.text + "'");
        }
        if (field == 0 && !expect(",", "between origin and length")) break;
      }
      if (!have_origin || !have_length) {
        error(name, "region '" + r.name + "' needs both origin and length");
      } else if (uint64_t{r.origin} + r.length > 0x1000000) {
        error(name, "region '" + r.name + "' extends past the 24-bit address space");
      } else if (cf.region(r.name)) {
        error(name, "region '" + r.name + "' is defined twice");
      } else {
        cf.memory.push_back(r);
      }
    }
    expect("}", "to close MEMORY");
  }

  void sections(CommandFile& cf) {
    if (!expect("{", "after SECTIONS")) return;
    while (!is("}") && peek().kind != Token::kEnd && !diags_.at_limit()) {
      const Token& name = next();
      if (name.kind != Token::kName) {
        error(name, "expected an output section name, got '" + name.text + "'");
        continue;
      }
      SectionRule rule;
      rule.name = name.text;
      rule.where = at(name);
      if (is(":")) next();
      if (is("{")) {
        next();
        while (!is("}") && peek().kind != Token::kEnd) {
          // *(name) or a bare name
          if (is("*")) {
            next();
            if (!expect("(", "after *")) break;
            if (peek().kind == Token::kName) rule.inputs.push_back(next().text);
            if (!expect(")", "after the input section name")) break;
          } else if (peek().kind == Token::kName) {
            rule.inputs.push_back(next().text);
          } else {
            error(peek(), "expected an input section such as *(.text), got '" + peek().text + "'");
            next();
          }
        }
        expect("}", "to close the input list");
      }
      while (is(">") || (peek().kind == Token::kName && (peek().text == "load" || peek().text == "run" ||
                                                          peek().text == "align")) || is(",")) {
        if (is(",")) {
          next();
          continue;
        }
        const Token& key = next();
        if (key.text != ">" && !expect("=", ("after " + key.text).c_str())) break;
        if (key.text == "align") {
          uint64_t a = 0;
          bool bad = false;
          if (number(a, &bad) && !bad) {
            if (a == 0 || (a & (a - 1)) != 0) error(key, "align must be a power of two");
            else rule.align = static_cast<uint32_t>(a);
          }
          continue;
        }
        if (peek().kind == Token::kName) {
          rule.region = next().text;
        } else {
          uint64_t a = 0;
          if (number(a)) rule.address = static_cast<uint32_t>(a);
        }
      }
      if (rule.region.empty() && !rule.address) {
        error(name, "section '" + rule.name + "' needs a placement: > REGION or > address");
      }
      cf.sections.push_back(rule);
    }
    expect("}", "to close SECTIONS");
  }

  std::vector<Token> toks_;
  size_t pos_ = 0;
  const std::string& file_;
  DiagnosticList& diags_;
};

}  // namespace

const MemoryRegion* CommandFile::region(const std::string& name) const {
  for (const MemoryRegion& r : memory) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

CommandFile parse_command_file(const std::string& text, const std::string& file_name, DiagnosticList& diags) {
  Lexer lexer(text, file_name, diags);
  Parser parser(lexer.run(), file_name, diags);
  CommandFile cf = parser.run();
  for (size_t k = 0; k < cf.sections.size(); ++k) {
    const SectionRule& s = cf.sections[k];
    if (!s.region.empty() && !cf.region(s.region)) {
      diags.error(s.where, "section '" + s.name + "' is placed in unknown region '" + s.region + "'");
    }
    for (size_t j = 0; j < k; ++j) {  // one rule per output section: a second would be ignored or conflict
      if (cf.sections[j].name == s.name) {
        diags.error(s.where, "section '" + s.name + "' is already placed at " + cf.sections[j].where.file + ":" +
                                 std::to_string(cf.sections[j].where.line));
        break;
      }
    }
  }
  for (size_t k = 0; k < cf.memory.size(); ++k) {
    for (size_t j = 0; j < k; ++j) {  // two names for the same words: sections placed in both would collide
      const MemoryRegion& a = cf.memory[j];
      const MemoryRegion& b = cf.memory[k];
      if (uint64_t{a.origin} < uint64_t{b.origin} + b.length && uint64_t{b.origin} < uint64_t{a.origin} + a.length) {
        diags.warning(b.where, "region '" + b.name + "' overlaps region '" + a.name + "' (defined at " + a.where.file +
                                   ":" + std::to_string(a.where.line) + ")");
      }
    }
  }
  return cf;
}

}  // namespace c30::link
