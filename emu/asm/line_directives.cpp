// Source-line directives (docs/asm.md "Line information"), for compilers:
//   .file "name.c"   the source file of the .line numbers that follow
//   .func NAME       NAME's code (a label at this address) starts here
//   .line N          the code from here on comes from line N
//   .endfunc         the function's code ends here
// They emit no words, so they run in pass 2 only, when every label is known.
// object_writer.cpp turns them into COFF line-number entries.
#include "asm/assembly.hpp"

namespace c30::as {

bool Assembly::line_directive(const Half& h) {
  const std::string_view d = h.mnemonic.text;
  void (Assembly::*handler)(const Half&) = nullptr;
  if (same_word(d, ".file")) handler = &Assembly::source_file;
  else if (same_word(d, ".func")) handler = &Assembly::function_begin;
  else if (same_word(d, ".line")) handler = &Assembly::source_line;
  else if (same_word(d, ".endfunc")) handler = &Assembly::function_end;
  else return false;
  if (pass_ == 2) (this->*handler)(h);
  return true;
}

void Assembly::source_file(const Half& h) {
  if (h.operand_tokens.size() != 1 || h.operand_tokens[0].size() != 1 ||
      h.operand_tokens[0][0].kind != TokenKind::kString || string_value(h.operand_tokens[0][0]).empty()) {
    error(h.line, operand_column(h, 0), ".file needs the source file's name as a quoted string");
    return;
  }
  const std::string name = string_value(h.operand_tokens[0][0]);
  int32_t index = -1;
  for (std::size_t i = 0; i < line_files_.size(); ++i) {
    if (line_files_[i] == name) index = static_cast<int32_t>(i);
  }
  if (index < 0) {
    index = static_cast<int32_t>(line_files_.size());
    line_files_.push_back(name);
  }
  if (open_function_ >= 0) {
    const FunctionLines& f = functions_[static_cast<std::size_t>(open_function_)];
    if (!f.lines.empty() && f.file != static_cast<uint32_t>(index)) {
      error(h.line, operand_column(h, 0), "a function's lines come from one file: .file \"" + name + "\" inside .func '" +
                                              symbols_[f.symbol].name + "' (lines from \"" + line_files_[f.file] + "\")");
      return;
    }
  }
  line_file_ = index;
}

void Assembly::function_begin(const Half& h) {
  if (h.operand_tokens.size() != 1 || h.operand_tokens[0].size() != 1 ||
      h.operand_tokens[0][0].kind != TokenKind::kIdentifier) {
    error(h.line, operand_column(h, 0), ".func needs the function's label, e.g. .func _main");
    return;
  }
  const Token& name = h.operand_tokens[0][0];
  if (open_function_ >= 0) {
    const FunctionLines& f = functions_[static_cast<std::size_t>(open_function_)];
    error(h.line, name.column, ".func '" + std::string(name.text) + "' inside .func '" + symbols_[f.symbol].name +
                                   "' (end that one with .endfunc first)");
    return;
  }
  const int32_t id = symbols_.find(name.text);
  const Symbol* s = id >= 0 ? &symbols_[id] : nullptr;
  if (!s || s->kind != SymbolKind::kLabel || s->section != current_ || s->offset != pc()) {
    error(h.line, name.column, ".func '" + std::string(name.text) + "': that name must be a label at this address (" +
                                   current().name + " offset " + std::to_string(pc()) + ")");
    return;
  }
  for (const FunctionLines& f : functions_) {
    if (f.symbol == id) {
      error(h.line, name.column, ".func '" + std::string(name.text) + "' appears twice");
      return;
    }
  }
  FunctionLines f;
  f.symbol = id;
  f.section = current_;
  f.start = pc();
  open_function_ = static_cast<int32_t>(functions_.size());
  open_function_line_ = h.line;
  functions_.push_back(std::move(f));
}

void Assembly::source_line(const Half& h) {
  if (open_function_ < 0) {
    error(h.line, h.mnemonic.column, ".line outside a function: put it between .func and .endfunc");
    return;
  }
  FunctionLines& f = functions_[static_cast<std::size_t>(open_function_)];
  if (line_file_ < 0) {
    error(h.line, h.mnemonic.column, ".line needs a .file before it (the source file the line is in)");
    return;
  }
  if (f.section != current_) {
    error(h.line, h.mnemonic.column, ".line in section '" + current().name + "' but .func '" + symbols_[f.symbol].name +
                                         "' is in '" + sections_[static_cast<std::size_t>(f.section)].name + "'");
    return;
  }
  int64_t n = 0;
  if (h.operand_tokens.size() != 1) {
    error(h.line, operand_column(h, 0), ".line takes one line number");
    return;
  }
  if (!constant(h, 0, n, "the .line number")) return;
  if (n < 1 || n > 0xFFFF) {
    error(h.line, operand_column(h, 0), "line number " + std::to_string(n) + " is outside 1-65535 (COFF lines are 16-bit)");
    return;
  }
  if (f.lines.empty()) f.file = static_cast<uint32_t>(line_file_);
  // Code before the first .line (a prologue) counts as that line; a line
  // without code gives way to the next one.
  const uint32_t at = f.lines.empty() ? f.start : pc();
  if (!f.lines.empty() && f.lines.back().first == at) f.lines.back().second = static_cast<uint32_t>(n);
  else f.lines.emplace_back(at, static_cast<uint32_t>(n));
}

void Assembly::function_end(const Half& h) {
  if (!h.operand_tokens.empty()) {
    error(h.line, operand_column(h, 0), ".endfunc takes no operands");
    return;
  }
  if (open_function_ < 0) {
    error(h.line, h.mnemonic.column, ".endfunc without a .func");
    return;
  }
  FunctionLines& f = functions_[static_cast<std::size_t>(open_function_)];
  if (f.section != current_) {
    error(h.line, h.mnemonic.column, ".endfunc in section '" + current().name + "' but .func '" + symbols_[f.symbol].name +
                                         "' is in '" + sections_[static_cast<std::size_t>(f.section)].name + "'");
    return;
  }
  f.end = pc();
  if (!f.lines.empty() && f.lines.back().first >= f.end) f.lines.pop_back();  // a trailing line without code
  open_function_ = -1;
}

void Assembly::check_functions_closed() {
  if (open_function_ < 0) return;
  const FunctionLines& f = functions_[static_cast<std::size_t>(open_function_)];
  report({Severity::kError, where(open_function_line_, 1),
          ".func '" + symbols_[f.symbol].name + "' has no .endfunc", open_function_line_ ? open_function_line_->text : ""},
         statements_.size());
  functions_[static_cast<std::size_t>(open_function_)].lines.clear();
  open_function_ = -1;
}

}  // namespace c30::as
