// The directives (docs/asm.md "Directives"). Each handler runs in both passes:
// sizes and definitions in pass 1, words in pass 2. Sizes never depend on a
// value a later line defines (.space, .bss, .usect and .align need constants
// known when they are reached).
#include <cmath>

#include "arith/formats.hpp"
#include "asm/assembly.hpp"
#include "coff/coff.hpp"

namespace c30::as {
namespace {

bool is(std::string_view directive, std::initializer_list<std::string_view> names) {
  for (auto n : names) {
    if (same_word(directive, n)) return true;
  }
  return false;
}

// An operand as written (its tokens are views into one line), for messages
// that quote it.
std::string written(const Half& h, std::size_t operand) {
  const std::vector<Token>& t = h.operand_tokens[operand];
  if (t.empty()) return "";
  const char* first = t.front().text.data();
  return std::string(first, static_cast<std::size_t>(t.back().text.data() + t.back().text.size() - first));
}

}  // namespace

uint32_t Assembly::operand_column(const Half& h, std::size_t operand) const {
  if (operand < h.operand_tokens.size() && !h.operand_tokens[operand].empty()) {
    return h.operand_tokens[operand].front().column;
  }
  // An empty operand (`.word 1,,2`): the column just after the operand before it, the comma.
  if (operand > 0 && operand - 1 < h.operand_tokens.size() && !h.operand_tokens[operand - 1].empty()) {
    return h.operand_tokens[operand - 1].back().end_column();
  }
  return h.mnemonic.end_column();
}

bool Assembly::expression(const Half& h, std::size_t operand, Value& value, bool report) {
  if (operand >= h.operand_tokens.size() || h.operand_tokens[operand].empty()) {
    if (report) error(h.line, operand_column(h, operand), "missing operand " + std::to_string(operand + 1) + " of " + upper(h.mnemonic.text));
    return false;
  }
  const auto& tokens = h.operand_tokens[operand];
  std::size_t pos = 0;
  EvalError e;
  ExprPtr expr = parse_expression(tokens, pos, e);
  if (expr && pos < tokens.size()) {
    e = {tokens[pos].column, "unexpected '" + std::string(tokens[pos].text) + "' after the expression"};
    expr.reset();
  }
  if (!expr || !evaluate(*expr, *this, value, e)) {
    if (report) error(h.line, e.column ? e.column : operand_column(h, operand), e.message);
    return false;
  }
  return true;
}

// An absolute integer that must be known when the line is reached (sizes).
bool Assembly::constant(const Half& h, std::size_t operand, int64_t& value, std::string_view what) {
  Value v;
  if (!expression(h, operand, v)) return false;
  const uint32_t column = operand_column(h, operand);
  if (!v.known) {
    error(h.line, column, std::string(what) + " must be known here: it uses a symbol not defined before this line");
    return false;
  }
  if (v.is_float || v.relocatable()) {
    error(h.line, column, std::string(what) + " must be an absolute integer");
    return false;
  }
  value = v.integer;
  return true;
}

bool Assembly::directive_defines_label(const Statement& st) const {
  return st.is_directive() && is(st.first->mnemonic.text, {".set", ".equ", ".usect"});
}

void Assembly::directive(const Statement& st) {
  const Half& h = *st.first;
  const std::string_view d = h.mnemonic.text;
  if (is(d, {".text"})) {
    current_ = 0;
  } else if (is(d, {".data"})) {
    current_ = 1;
  } else if (is(d, {".sect"})) {
    switch_section(h, d, true);
  } else if (is(d, {".bss"})) {
    reserve_bss(h);
  } else if (is(d, {".usect"})) {
    user_section(st, h);
  } else if (is(d, {".word", ".int", ".long"})) {
    data_words(h, d);
  } else if (is(d, {".float", ".single"})) {
    float_words(h, false);
  } else if (is(d, {".ldouble", ".ldfloat"})) {
    float_words(h, true);
  } else if (is(d, {".string", ".ascii"})) {
    string_words(h);
  } else if (is(d, {".space"})) {
    space(h);
  } else if (is(d, {".set", ".equ"})) {
    const bool known = set_symbol(st, h);
    if (pass_ == 1 && !known && !statement_failed_) deferred_sets_.push_back(statement_index_);
  } else if (is(d, {".global", ".globl", ".def", ".ref"})) {
    linkage(h, d);
  } else if (is(d, {".align"})) {
    align(h);
  } else if (is(d, {".end"})) {
    ended_ = true;
  } else if (is(d, {".copy", ".include"})) {
    // Expanded by the source reader.
  } else if (is(d, {".title"})) {
    title(h);
  } else if (is(d, {".list"})) {
    listing_on_ = true;
    if (pass_ == 2) listing_[statement_index_].listed = true;
  } else if (line_directive(h)) {
    // .file/.func/.line/.endfunc
  } else if (is(d, {".nolist"})) {
    listing_on_ = false;
    if (pass_ == 2) listing_[statement_index_].listed = false;
  } else {
    error(h.line, h.mnemonic.column, "unknown directive '" + std::string(d) + "'");
  }
}

// .word/.int/.long expr[, expr...]: 32-bit words; a relocatable value gets R_RELLONG.
void Assembly::data_words(const Half& h, std::string_view kind) {
  if (h.operand_tokens.empty()) {
    error(h.line, h.mnemonic.end_column(), std::string(kind) + " needs at least one value");
    return;
  }
  if (pass_ == 1) {
    advance(static_cast<uint32_t>(h.operand_tokens.size()));
    return;
  }
  for (std::size_t i = 0; i < h.operand_tokens.size(); ++i) {
    Value v;
    if (!expression(h, i, v)) {
      emit(0);
      continue;
    }
    const uint32_t column = operand_column(h, i);
    if (v.is_float) {
      error(h.line, column, std::string(kind) + " takes integers; use .float for '" + describe_value(v, *this) + "'");
      emit(0);
    } else if (v.integer < INT32_MIN || v.integer > static_cast<int64_t>(UINT32_MAX)) {
      error(h.line, column, "value " + std::to_string(v.integer) + " does not fit in a 32-bit word");
      emit(0);
    } else if (v.relocatable()) {
      emit(static_cast<uint32_t>(static_cast<uint64_t>(v.integer)), Fix{coff::kRelLong, v.base});
    } else {
      emit(static_cast<uint32_t>(static_cast<uint64_t>(v.integer)));
    }
  }
}

// .float: single-precision words; .ldouble: two words (value truncated to
// single, then the 32-bit extended mantissa word; GNU's layout, §2.2).
void Assembly::float_words(const Half& h, bool extended) {
  const uint32_t per_value = extended ? 2 : 1;
  if (h.operand_tokens.empty()) {
    error(h.line, h.mnemonic.end_column(), upper(h.mnemonic.text) + " needs at least one value");
    return;
  }
  if (pass_ == 1) {
    advance(static_cast<uint32_t>(h.operand_tokens.size()) * per_value);
    return;
  }
  for (std::size_t i = 0; i < h.operand_tokens.size(); ++i) {
    Value v;
    const uint32_t column = operand_column(h, i);
    if (!expression(h, i, v) || v.relocatable()) {
      if (v.relocatable()) error(h.line, column, "a float cannot be relocatable ('" + describe_value(v, *this) + "')");
      for (uint32_t k = 0; k < per_value; ++k) emit(0);
      continue;
    }
    const double value = v.is_float ? v.real : static_cast<double>(v.integer);
    const c30::Encoded e = extended ? c30::encode_extended(value) : c30::encode_single(value);
    if (e.overflow) warning(h.line, column, "'" + written(h, i) + "' is too large for the C30 format; saturated");
    if (e.underflow) warning(h.line, column, "'" + written(h, i) + "' is too small for the C30 format; stored as 0");
    if (extended) {
      emit(c30::to_single(e.value));
      emit(e.value.mantissa);
    } else {
      emit(e.word);
    }
  }
}

// .string "text"[, expr...]: one character per word (TI C3x packing [MEM]).
void Assembly::string_words(const Half& h) {
  uint32_t count = 0;
  for (std::size_t i = 0; i < h.operand_tokens.size(); ++i) {
    const auto& tokens = h.operand_tokens[i];
    if (tokens.size() == 1 && tokens[0].kind == TokenKind::kString) {
      const std::string text = string_value(tokens[0]);
      for (char c : text) {
        if (pass_ == 2) emit(static_cast<unsigned char>(c));
        ++count;
      }
      continue;
    }
    ++count;
    if (pass_ == 2) {
      Value v;
      if (expression(h, i, v) && v.absolute_integer()) {
        emit(static_cast<uint32_t>(static_cast<uint64_t>(v.integer)));
      } else {
        if (!statement_failed_) error(h.line, operand_column(h, i), ".string takes strings and absolute integers");
        emit(0);
      }
    }
  }
  if (pass_ == 1) advance(count);
}

// sym .set expr, sym .equ expr, .set sym, expr
bool Assembly::set_symbol(const Statement& st, const Half& h) {
  std::string name;
  uint32_t column = 0;
  std::size_t value_operand = 0;
  if (st.label) {
    name = std::string(st.label->text);
    column = st.label->column;
    if (h.operand_tokens.size() != 1) {
      error(h.line, h.mnemonic.column, "expected 'name " + std::string(h.mnemonic.text) + " value'");
      return true;
    }
  } else {
    if (h.operand_tokens.size() != 2 || h.operand_tokens[0].size() != 1 ||
        h.operand_tokens[0][0].kind != TokenKind::kIdentifier) {
      error(h.line, h.mnemonic.column,
            "expected 'name " + std::string(h.mnemonic.text) + " value' or '" + std::string(h.mnemonic.text) + " name, value'");
      return true;
    }
    name = std::string(h.operand_tokens[0][0].text);
    column = h.operand_tokens[0][0].column;
    value_operand = 1;
  }
  const int32_t id = symbols_.intern(name);
  {
    Symbol& s = symbols_[id];
    if (pass_ == 1 && s.kind != SymbolKind::kUndefined && s.defining_statement != statement_index_) {
      error(h.line, column,
            "'" + name + "' is already defined" +
                (s.defined_at.line ? " at " + s.defined_at.file + ":" + std::to_string(s.defined_at.line) : std::string()));
      return true;
    }
  }
  Value v;
  if (!expression(h, value_operand, v)) return true;
  Symbol& s = symbols_[id];
  if (v.known && v.relocatable() && !position(v.base)) {
    error(h.line, operand_column(h, value_operand),
          "'" + name + "' cannot be set to the external '" + symbols_[v.base].name + "' (use it directly)");
    return true;
  }
  s.kind = SymbolKind::kValue;
  s.value = v;
  s.defined_at = where(h.line, column);
  s.defining_statement = statement_index_;
  return v.known;
}

void Assembly::switch_section(const Half& h, std::string_view, bool) {
  if (h.operand_tokens.empty() || h.operand_tokens[0].empty()) {
    error(h.line, h.mnemonic.end_column(), ".sect needs a section name, e.g. .sect \"vectors\"");
    return;
  }
  const Token& t = h.operand_tokens[0][0];
  const std::string name = t.kind == TokenKind::kString ? string_value(t) : std::string(t.text);
  if (name.empty()) {
    error(h.line, t.column, "empty section name");
    return;
  }
  const bool text = name.rfind(".text", 0) == 0;
  const int32_t index = section_named(name, text ? coff::kStyText : coff::kStyData, false);
  if (sections_[static_cast<std::size_t>(index)].uninitialized) {
    error(h.line, t.column, "'" + name + "' is an uninitialized section (.usect); .sect cannot switch to it");
    return;
  }
  current_ = index;
}

// .bss sym, size[, alignment]: reserves `size` words of .bss for sym.
void Assembly::reserve_bss(const Half& h) {
  if (h.operand_tokens.size() < 2 || h.operand_tokens[0].size() != 1 ||
      h.operand_tokens[0][0].kind != TokenKind::kIdentifier) {
    error(h.line, h.mnemonic.column, "expected '.bss name, size'");
    return;
  }
  int64_t size = 0, alignment = 1;
  if (!constant(h, 1, size, "the .bss size")) return;
  if (h.operand_tokens.size() > 2 && !constant(h, 2, alignment, "the .bss alignment")) return;
  if (size < 0 || size > 0xFFFFFF) {
    error(h.line, operand_column(h, 1), ".bss size " + std::to_string(size) + " is outside 0-0xFFFFFF");
    return;
  }
  if (alignment < 1 || (alignment & (alignment - 1)) != 0 || alignment > 0x8000) {
    error(h.line, operand_column(h, 2), ".bss alignment must be a power of two up to 0x8000");
    return;
  }
  const Token& name = h.operand_tokens[0][0];
  const int32_t saved = current_;
  current_ = 2;
  const auto a = static_cast<uint32_t>(alignment);
  pc() = (pc() + a - 1) & ~(a - 1);
  current().alignment = std::max(current().alignment, a);
  const int32_t id = symbols_.intern(name.text);
  Symbol& s = symbols_[id];
  if (pass_ == 1) {
    if (s.kind != SymbolKind::kUndefined) {
      current_ = saved;
      error(h.line, name.column, "'" + s.name + "' is already defined");
      return;
    }
    s.kind = SymbolKind::kLabel;
    s.section = current_;
    s.offset = pc();
    s.defined_at = where(h.line, name.column);
    s.defining_statement = statement_index_;
  }
  pc() += static_cast<uint32_t>(size);
  current_ = saved;
}

// sym .usect "name", size[, alignment]: an uninitialized named section.
void Assembly::user_section(const Statement& st, const Half& h) {
  if (h.operand_tokens.size() < 2 || h.operand_tokens[0].size() != 1) {
    error(h.line, h.mnemonic.column, "expected 'name .usect \"section\", size'");
    return;
  }
  const Token& t = h.operand_tokens[0][0];
  const std::string name = t.kind == TokenKind::kString ? string_value(t) : std::string(t.text);
  int64_t size = 0, alignment = 1;
  if (!constant(h, 1, size, "the .usect size")) return;
  if (h.operand_tokens.size() > 2 && !constant(h, 2, alignment, "the .usect alignment")) return;
  if (size < 0 || size > 0xFFFFFF) {
    error(h.line, operand_column(h, 1), ".usect size must be 0-0xFFFFFF, got " + std::to_string(size));
    return;
  }
  if (alignment < 1 || (alignment & (alignment - 1)) != 0 || alignment > 0x8000) {
    error(h.line, operand_column(h, 2),
          ".usect alignment must be a power of two from 1 to 0x8000, got " + std::to_string(alignment));
    return;
  }
  const int32_t index = section_named(name, coff::kStyBss, true);
  if (!sections_[static_cast<std::size_t>(index)].uninitialized) {
    error(h.line, t.column, "'" + name + "' is an initialized section; .usect needs an uninitialized one");
    return;
  }
  const int32_t saved = current_;
  current_ = index;
  const auto a = static_cast<uint32_t>(alignment);
  pc() = (pc() + a - 1) & ~(a - 1);
  current().alignment = std::max(current().alignment, a);
  if (st.label) define_label(st);
  pc() += static_cast<uint32_t>(size);
  current_ = saved;
}

// .space n: n words of zeros (or reserved, in an uninitialized section).
void Assembly::space(const Half& h) {
  int64_t n = 0;
  if (!constant(h, 0, n, "the .space size")) return;
  if (n < 0 || n > 0xFFFFFF) {
    error(h.line, operand_column(h, 0), ".space size " + std::to_string(n) + " is outside 0-0xFFFFFF");
    return;
  }
  advance(static_cast<uint32_t>(n));
}

// .align [n]: next multiple of n words (a power of two; TI's default 64 [MEM]).
void Assembly::align(const Half& h) {
  int64_t n = 64;
  if (!h.operand_tokens.empty() && !constant(h, 0, n, "the .align boundary")) return;
  if (n < 1 || (n & (n - 1)) != 0 || n > 0x8000) {
    error(h.line, operand_column(h, 0), ".align needs a power of two 1-0x8000, got " + std::to_string(n));
    return;
  }
  const auto a = static_cast<uint32_t>(n);
  current().alignment = std::max(current().alignment, a);
  advance(((pc() + a - 1) & ~(a - 1)) - pc());
}

// .global/.def/.ref name[, name...]
void Assembly::linkage(const Half& h, std::string_view kind) {
  if (pass_ == 2) return;
  if (h.operand_tokens.empty()) {
    error(h.line, h.mnemonic.end_column(), std::string(kind) + " needs at least one symbol name");
    return;
  }
  for (std::size_t i = 0; i < h.operand_tokens.size(); ++i) {
    const auto& tokens = h.operand_tokens[i];
    if (tokens.size() != 1 || tokens[0].kind != TokenKind::kIdentifier || tokens[0].text == "$") {
      error(h.line, operand_column(h, i), "expected a symbol name for " + std::string(kind));
      continue;
    }
    Symbol& s = symbols_[symbols_.intern(tokens[0].text)];
    if (!s.used && !s.first_use.line) {
      s.first_use = where(h.line, tokens[0].column);
      s.first_use_text = h.line ? &h.line->text : nullptr;
    }
    if (same_word(kind, ".ref")) {
      s.declared_ref = true;
    } else {
      s.global = true;
      s.declared_ref = true;
      if (same_word(kind, ".def")) s.must_define = true;
    }
  }
}

void Assembly::title(const Half& h) {
  if (h.operand_tokens.size() == 1 && h.operand_tokens[0].size() == 1 && h.operand_tokens[0][0].kind == TokenKind::kString) {
    title_ = string_value(h.operand_tokens[0][0]);
  } else {
    error(h.line, operand_column(h, 0), ".title needs a quoted string");
  }
}

}  // namespace c30::as
