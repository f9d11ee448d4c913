// Stage 8: the two-pass driver.
//   pass 1: define every label (each instruction is one word; directive sizes
//           must be known here), evaluate .set values, defer forward ones;
//   pass 2: encode instructions and data with every symbol known; whatever is
//           still undefined is an external.
// Errors are reported once: a statement that failed in pass 1 is skipped in pass 2.
#include "asm/assembly.hpp"

#include <algorithm>
#include <string_view>
#include <unordered_map>

#include "coff/coff.hpp"

namespace c30::as {

Assembly::Assembly(const Options& options, DiagnosticList& diagnostics, SourceSet sources)
    : options_(options), diagnostics_(diagnostics), sources_(std::move(sources)) {
  section_named(".text", coff::kStyText, false);
  section_named(".data", coff::kStyData, false);
  section_named(".bss", coff::kStyBss, true);
  current_ = 0;
}

SourceLocation Assembly::where(const SourceLine* line, uint32_t column) const {
  if (line == nullptr) return {};
  return {sources_.files[line->file], line->number, column};
}

void Assembly::report(Diagnostic d, std::size_t statement) {
  if (d.severity == Severity::kError) error_statements_.push_back(statement);
  pending_.push_back({statement, pending_.size(), std::move(d)});
}

void Assembly::error(const SourceLine* line, uint32_t column, std::string message) {
  statement_failed_ = true;
  if (pass_ == 1 && statement_index_ < failed_.size()) failed_[statement_index_] = true;
  report({Severity::kError, where(line, column), std::move(message), line ? line->text : std::string()}, statement_index_);
}

void Assembly::warning(const SourceLine* line, uint32_t column, std::string message) {
  report({Severity::kWarning, where(line, column), std::move(message), line ? line->text : std::string()}, statement_index_);
}

// True when `limit` errors are already known at or before `statement`:
// nothing later can be among the first `limit`.
bool Assembly::at_error_limit(std::size_t statement) const {
  if (error_statements_.size() < options_.error_limit) return false;
  std::size_t before = 0;
  for (std::size_t s : error_statements_) before += s <= statement ? 1 : 0;
  return before >= options_.error_limit;
}

void Assembly::flush_diagnostics() {
  std::stable_sort(pending_.begin(), pending_.end(), [](const Pending& a, const Pending& b) {
    return a.statement != b.statement ? a.statement < b.statement : a.sequence < b.sequence;
  });
  for (Pending& p : pending_) {
    if (diagnostics_.at_limit()) break;
    diagnostics_.report(std::move(p.diagnostic));
  }
  pending_.clear();
}

int32_t Assembly::section_named(const std::string& name, uint32_t flags, bool uninitialized) {
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    if (sections_[i].name == name) return static_cast<int32_t>(i);
  }
  const auto index = static_cast<int32_t>(sections_.size());
  Section s;
  s.name = name;
  s.flags = flags;
  s.uninitialized = uninitialized;
  s.symbol = symbols_.add_section_symbol(name);
  Symbol& sym = symbols_[s.symbol];
  sym.kind = SymbolKind::kSection;
  sym.section = index;
  sections_.push_back(std::move(s));
  pcs_.push_back(0);
  return index;
}

// ---- SymbolResolver ------------------------------------------------------------------------------

Value Assembly::lookup(std::string_view name, uint32_t column) {
  const int32_t id = symbols_.intern(name);
  Symbol& s = symbols_[id];
  const Statement& st = statements_[statement_index_];
  if (!s.used) {
    s.first_use = where(st.line, column);
    s.first_use_text = st.line ? &st.line->text : nullptr;
  }
  s.used = true;
  Value v;
  v.address = true;
  switch (s.kind) {
    case SymbolKind::kLabel:
    case SymbolKind::kSection: {
      const uint32_t offset = s.kind == SymbolKind::kLabel ? s.offset : 0;
      if (options_.absolute_origin) {
        v.integer = static_cast<int64_t>(*options_.absolute_origin) + offset;
      } else {
        v.base = id;
      }
      return v;
    }
    case SymbolKind::kValue: return s.value;
    case SymbolKind::kUndefined:
      if (pass_ == 1) {
        v.known = false;
        return v;
      }
      if (!s.declared_ref && !s.warned) {
        s.warned = true;
        warning(st.line, column,
                "'" + s.name + "' is not defined in this file; assuming an external symbol (declare it with .ref or .global)");
      }
      v.base = id;
      return v;
  }
  return v;
}

Value Assembly::here() {
  Value v;
  v.address = true;
  if (options_.absolute_origin) {
    v.integer = static_cast<int64_t>(*options_.absolute_origin) + pc();
  } else {
    v.base = current().symbol;
    v.integer = pc();
  }
  return v;
}

std::optional<std::pair<int32_t, int64_t>> Assembly::position(int32_t base) {
  const Symbol& s = symbols_[base];
  if (s.kind == SymbolKind::kLabel) return std::make_pair(s.section, static_cast<int64_t>(s.offset));
  if (s.kind == SymbolKind::kSection) return std::make_pair(s.section, int64_t{0});
  return std::nullopt;
}

std::string Assembly::base_name(int32_t base) { return symbols_[base].name; }

// ---- emitting --------------------------------------------------------------------------------------

void Assembly::emit(uint32_t word, std::optional<Fix> fix) {
  if (pass_ == 2) {
    Section& s = current();
    if (s.uninitialized) {
      if (!statement_failed_) {
        const Statement& st = statements_[statement_index_];
        error(st.line, st.first ? st.first->mnemonic.column : 1,
              "section '" + s.name + "' is uninitialized (.bss/.usect): it cannot hold code or data");
      }
    } else {
      if (s.words.size() < pc()) s.words.resize(pc(), 0);
      if (s.words.size() > pc()) s.words.resize(pc());
      s.words.push_back(word);
      if (fix) s.relocations.push_back({pc(), fix->symbol, fix->type});
      ListingRow& row = listing_[statement_index_];
      if (!row.has_offset) {
        row.has_offset = true;
        row.offset = pc();
      }
      row.words.push_back(word);
      row.relocated.push_back(fix.has_value());
    }
  }
  ++pc();
}

void Assembly::advance(uint32_t words) {
  if (static_cast<uint64_t>(pc()) + words > options_.max_section_words) {
    if (pass_ == 1) {
      const Statement& st = statements_[statement_index_];
      error(st.line, st.first ? st.first->mnemonic.column : 1,
            "section '" + current().name + "' would grow beyond " + std::to_string(options_.max_section_words) + " words");
    }
    return;
  }
  if (pass_ == 2 && !current().uninitialized) {
    // Zero words, listed as the line's offset only.
    Section& s = current();
    s.words.resize(pc() + words, 0);
  }
  pc() += words;
}

// ---- statements ------------------------------------------------------------------------------------

void Assembly::parse_all() {
  statements_.resize(sources_.lines.size());
  failed_.assign(sources_.lines.size(), false);
  listing_.resize(sources_.lines.size());
  std::size_t last_instruction = SIZE_MAX;
  for (std::size_t i = 0; i < sources_.lines.size(); ++i) {
    statement_index_ = i;
    const SourceLine& line = sources_.lines[i];
    listing_[i].file = line.file;
    listing_[i].line = line.number;
    listing_[i].text = line.text;
    Statement& st = statements_[i];
    StatementError e;
    if (!parse_statement(line, st, e)) {
      st.syntax_error = true;
      failed_[i] = true;
      report({Severity::kError, where(e.line ? e.line : &line, e.column), e.message, line.text}, i);
      if (st.continuation && last_instruction != SIZE_MAX) statements_[last_instruction].syntax_error = true;
      continue;
    }
    if (st.continuation) {
      if (last_instruction == SIZE_MAX || statements_[last_instruction].second) {
        report({Severity::kError, where(&line, st.bars_column),
                "'||' must follow the instruction it runs in parallel with", line.text},
               i);
        st.syntax_error = true;
        continue;
      }
      Statement& prev = statements_[last_instruction];
      prev.second = std::move(st.second);
      prev.bars_column = st.bars_column;
      prev.bars_line = st.bars_line;
      st.second.reset();
      continue;
    }
    if (st.is_instruction()) {
      last_instruction = i;
    } else if (st.first || st.label) {
      last_instruction = SIZE_MAX;
    }
  }
}

void Assembly::define_label(const Statement& st) {
  const int32_t id = symbols_.intern(st.label->text);
  Symbol& s = symbols_[id];
  if (pass_ == 2) return;
  if (s.kind != SymbolKind::kUndefined) {
    const SourceLocation& at = s.defined_at;
    error(st.line, st.label->column,
          "'" + s.name + "' is already defined at " + at.file + ":" + std::to_string(at.line));
    return;
  }
  s.kind = SymbolKind::kLabel;
  s.section = current_;
  s.offset = pc();
  s.defined_at = where(st.line, st.label->column);
  s.defining_statement = statement_index_;
}

void Assembly::instruction(const Statement& st) {
  if (pass_ == 1) {
    if (current().uninitialized) {
      error(st.line, st.first->mnemonic.column,
            "section '" + current().name + "' is uninitialized (.bss/.usect): it cannot hold instructions");
      return;
    }
    ++pc();
    return;
  }
  EncoderContext context{*this, current_, pc(), options_.absolute_origin, options_.silicon_revision};
  EncodedInstruction encoded;
  std::vector<Report> reports;
  const bool ok = encode_instruction(st, context, encoded, reports);
  for (auto& r : reports) {
    const SourceLine* line = r.line ? r.line : st.line;
    if (r.warning) warning(line, r.column, std::move(r.message));
    else error(line, r.column, std::move(r.message));
  }
  emit(ok ? encoded.word : 0, ok ? encoded.fix : std::nullopt);
}

void Assembly::statement(std::size_t index) {
  statement_index_ = index;
  statement_failed_ = false;
  const Statement& st = statements_[index];
  ListingRow& row = listing_[index];
  if (pass_ == 2) row.listed = listing_on_;
  if (st.syntax_error || st.continuation) return;
  if (pass_ == 2 && failed_[index]) return;
  if (st.label && !directive_defines_label(st)) define_label(st);
  if (pass_ == 2 && (st.label || st.first)) {
    row.has_offset = true;
    row.offset = pc();
  }
  if (!st.first) return;
  if (st.is_directive()) {
    if (st.second) {
      error(st.bars_line, st.bars_column, "a directive cannot run in parallel");
      return;
    }
    directive(st);
  } else {
    instruction(st);
  }
}

void Assembly::pass(int number) {
  pass_ = number;
  std::fill(pcs_.begin(), pcs_.end(), 0u);
  current_ = 0;
  ended_ = false;
  listing_on_ = true;
  line_file_ = open_function_ = -1;
  line_files_.clear();
  functions_.clear();
  for (std::size_t i = 0; i < statements_.size() && !ended_; ++i) {
    if (at_error_limit(i)) return;
    statement(i);
  }
}

void Assembly::resolve_deferred_sets() {
  // A .set may depend on a later .set. Each one is tried again only when a
  // name its value mentions becomes known, so a chain of any length (or
  // order) settles in time linear in it (sweeping the list until nothing
  // changed was quadratic: 20000 chained .sets took minutes).
  std::unordered_map<std::string_view, std::vector<std::size_t>> waiting;  // name -> .sets mentioning it
  for (std::size_t k = 0; k < deferred_sets_.size(); ++k) {
    const Half& h = *statements_[deferred_sets_[k]].first;
    for (const std::vector<Token>& operand : h.operand_tokens) {
      for (const Token& t : operand) {
        if (t.kind == TokenKind::kIdentifier) waiting[t.text].push_back(k);
      }
    }
  }
  std::vector<bool> settled(deferred_sets_.size(), false);
  std::vector<std::size_t> queue(deferred_sets_.size());
  for (std::size_t k = 0; k < queue.size(); ++k) queue[k] = queue.size() - 1 - k;  // popped in source order
  while (!queue.empty()) {
    const std::size_t k = queue.back();
    queue.pop_back();
    if (settled[k]) continue;
    statement_index_ = deferred_sets_[k];
    const Statement& st = statements_[deferred_sets_[k]];
    if (!set_symbol(st, *st.first)) continue;  // still unknown: retried when a name it needs is
    settled[k] = true;
    const std::string_view name = st.label ? st.label->text : st.first->operand_tokens[0][0].text;
    if (const auto it = waiting.find(name); it != waiting.end()) {
      for (auto d = it->second.rbegin(); d != it->second.rend(); ++d) {
        if (!settled[*d]) queue.push_back(*d);
      }
    }
  }
  std::vector<std::size_t> unresolved;
  for (std::size_t k = 0; k < deferred_sets_.size(); ++k) {
    if (!settled[k]) unresolved.push_back(deferred_sets_[k]);
  }
  deferred_sets_ = std::move(unresolved);
  // What is left depends on a name defined nowhere (said so), or on another
  // .set left here (a circle, or a chain to such a name): said apart.
  std::unordered_map<std::string_view, bool> unsettled;
  for (std::size_t index : deferred_sets_) {
    const Statement& st = statements_[index];
    unsettled[st.label ? st.label->text : st.first->operand_tokens[0][0].text] = true;
  }
  for (std::size_t index : deferred_sets_) {
    statement_index_ = index;
    const Statement& st = statements_[index];
    const std::size_t value_operand = st.first->operand_tokens.size() > 1 && !st.label ? 1 : 0;
    std::string_view circular;  // (or a chain: the message says both)
    for (const Token& t : st.first->operand_tokens[value_operand]) {
      if (t.kind == TokenKind::kIdentifier && unsettled.count(t.text)) {
        circular = t.text;
        break;
      }
    }
    error(st.line, operand_column(*st.first, value_operand),
          circular.empty() ? "this .set/.equ value depends on a symbol that is not defined in this file"
                           : "this .set/.equ value depends on '" + std::string(circular) +
                                 "', a .set whose value is never known either (the .sets refer to each other in a "
                                 "circle, or the chain ends in an undefined symbol)");
  }
}

void Assembly::finish() {
  for (Symbol& s : symbols_.all()) {
    if (s.must_define && s.kind == SymbolKind::kUndefined) {
      report({Severity::kError, s.first_use, "'" + s.name + "' is declared with .def but never defined",
              s.first_use_text ? *s.first_use_text : std::string()},
             statements_.size());
    }
  }
}

Program Assembly::run() {
  parse_all();
  pass(1);
  resolve_deferred_sets();
  pass(2);
  check_functions_closed();
  finish();
  flush_diagnostics();
  Program program;
  program.files = sources_.files;
  program.title = title_;
  program.absolute_origin = options_.absolute_origin;
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    Section s = std::move(sections_[i]);
    s.size = pcs_[i];
    if (!s.uninitialized) s.words.resize(s.size, 0);
    program.sections.push_back(std::move(s));
  }
  program.symbols = symbols_.all();
  program.line_files = line_files_;
  for (FunctionLines& f : functions_) {
    if (!f.lines.empty()) program.functions.push_back(std::move(f));
  }
  program.listing = std::move(listing_);
  return program;
}

// ---- entry points ----------------------------------------------------------------------------------

Result assemble_source(std::string_view text, const std::string& name, const Options& options) {
  Result result{{}, DiagnosticList(options.error_limit)};
  const FileLoader loader = options.loader ? options.loader : filesystem_loader();
  SourceSet sources = read_sources(name, text, options.include_dirs, loader, result.diagnostics);
  Assembly assembly(options, result.diagnostics, std::move(sources));
  result.program = assembly.run();
  return result;
}

Result assemble_file(const std::string& path, const Options& options) {
  const FileLoader loader = options.loader ? options.loader : filesystem_loader();
  const auto text = loader(path);
  if (!text) {
    Result result{{}, DiagnosticList(options.error_limit)};
    result.diagnostics.error({path, 0, 0}, "cannot read '" + path + "'");
    return result;
  }
  return assemble_source(*text, path, options);
}

namespace {

// The fast path of assemble_line: no symbols, so no symbol table.
class LineResolver final : public SymbolResolver {
 public:
  explicit LineResolver(uint32_t address) : address_(address) {}
  bool needs_symbols = false;
  Value lookup(std::string_view, uint32_t) override {
    needs_symbols = true;
    return {};
  }
  Value here() override {
    Value v;
    v.integer = address_;
    v.address = true;
    return v;
  }
  std::optional<std::pair<int32_t, int64_t>> position(int32_t) override { return std::nullopt; }
  std::string base_name(int32_t) override { return "?"; }

 private:
  uint32_t address_;
};

}  // namespace

LineAssembly assemble_line(std::string_view text, uint32_t address, int silicon_revision) {
  LineAssembly out;
  SourceLine line{0, 1, 0, std::string(" ") + std::string(text)};  // indented: never a label
  Statement st;
  StatementError e;
  if (parse_statement(line, st, e) && st.is_instruction() && !st.label) {
    LineResolver resolver(address);
    EncoderContext context{resolver, 0, 0, address, silicon_revision};
    EncodedInstruction encoded;
    std::vector<Report> reports;
    const bool ok = encode_instruction(st, context, encoded, reports);
    if (!resolver.needs_symbols) {
      for (const Report& r : reports) {
        if (r.warning) continue;
        Diagnostic d;
        d.where.file = "<line>";
        d.where.line = 1;
        d.where.column = r.column ? r.column - 1 : 0;
        d.message = r.message;
        out.error = format_diagnostic(d);
        break;
      }
      if (ok) out.words.push_back(encoded.word);
      return out;
    }
  }
  // Anything else (directives, symbols, errors in the line itself) goes through the whole assembler.
  Options options;
  options.absolute_origin = address;
  options.silicon_revision = silicon_revision;
  options.loader = [](const std::string&) -> std::optional<std::string> { return std::nullopt; };
  std::string source = " ";
  source += text;
  Result result = assemble_source(source, "<line>", options);
  for (const Diagnostic& d : result.diagnostics.all()) {
    if (d.severity == Severity::kError) {
      Diagnostic shifted = d;
      shifted.source_line.clear();
      if (shifted.where.column) --shifted.where.column;
      out.error = format_diagnostic(shifted);
      return out;
    }
  }
  for (const auto& s : result.program.sections) {
    out.words.insert(out.words.end(), s.words.begin(), s.words.end());
  }
  return out;
}

}  // namespace c30::as
