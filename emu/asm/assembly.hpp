// Internal: the state of one assembly run, shared by the two-pass driver
// (assembler.cpp) and the directives (directives.cpp). Not part of the API.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "asm/assembler.hpp"
#include "asm/instruction_encoder.hpp"
#include "asm/statement.hpp"

namespace c30::as {

class Assembly final : public SymbolResolver {
 public:
  Assembly(const Options& options, DiagnosticList& diagnostics, SourceSet sources);
  Program run();

  // SymbolResolver
  Value lookup(std::string_view name, uint32_t column) override;
  Value here() override;
  std::optional<std::pair<int32_t, int64_t>> position(int32_t base) override;
  std::string base_name(int32_t base) override;

 private:
  // ---- driver (assembler.cpp) ----
  void parse_all();
  void pass(int number);
  void statement(std::size_t index);
  void define_label(const Statement& st);
  void instruction(const Statement& st);
  void resolve_deferred_sets();
  void finish();

  // ---- directives (directives.cpp) ----
  void directive(const Statement& st);
  bool directive_defines_label(const Statement& st) const;
  void data_words(const Half& h, std::string_view kind);
  void float_words(const Half& h, bool extended);
  void string_words(const Half& h);
  bool set_symbol(const Statement& st, const Half& h);  // false while the value is unknown
  void switch_section(const Half& h, std::string_view name, bool named);
  void reserve_bss(const Half& h);
  void user_section(const Statement& st, const Half& h);
  void space(const Half& h);
  void align(const Half& h);
  void linkage(const Half& h, std::string_view kind);
  void title(const Half& h);

  // ---- line information (line_directives.cpp) ----
  bool line_directive(const Half& h);  // .file/.func/.line/.endfunc; false: not one of them
  void source_file(const Half& h);
  void function_begin(const Half& h);
  void source_line(const Half& h);
  void function_end(const Half& h);
  void check_functions_closed();

  // ---- shared helpers ----
  int32_t section_named(const std::string& name, uint32_t flags, bool uninitialized);
  Section& current() { return sections_[static_cast<std::size_t>(current_)]; }
  uint32_t& pc() { return pcs_[static_cast<std::size_t>(current_)]; }
  void emit(uint32_t word, std::optional<Fix> fix = std::nullopt);
  void advance(uint32_t words);  // reservation: no data (uninitialised) or zero words
  bool expression(const Half& h, std::size_t operand, Value& value, bool report = true);
  bool constant(const Half& h, std::size_t operand, int64_t& value, std::string_view what);
  void error(const SourceLine* line, uint32_t column, std::string message);
  void report(Diagnostic d, std::size_t statement);
  bool at_error_limit(std::size_t statement) const;
  void flush_diagnostics();
  void warning(const SourceLine* line, uint32_t column, std::string message);
  SourceLocation where(const SourceLine* line, uint32_t column) const;
  uint32_t operand_column(const Half& h, std::size_t operand) const;

  const Options& options_;
  DiagnosticList& diagnostics_;
  SourceSet sources_;
  std::vector<Statement> statements_;
  std::vector<bool> failed_;          // statement reported an error in pass 1: skip in pass 2
  std::vector<Section> sections_;
  std::vector<uint32_t> pcs_;
  int32_t current_ = 0;
  SymbolTable symbols_;
  std::vector<std::size_t> deferred_sets_;
  std::vector<ListingRow> listing_;
  // Diagnostics are collected with the statement they belong to and handed to
  // `diagnostics_` in line order at the end (so the first 20 errors are the
  // first 20 in the source, whichever pass found them).
  struct Pending {
    std::size_t statement;
    std::size_t sequence;
    Diagnostic diagnostic;
  };
  std::vector<Pending> pending_;
  std::vector<std::size_t> error_statements_;
  std::string title_;
  std::vector<std::string> line_files_;
  int32_t line_file_ = -1;          // the current .file
  std::vector<FunctionLines> functions_;
  int32_t open_function_ = -1;      // index into functions_ between .func and .endfunc
  const SourceLine* open_function_line_ = nullptr;
  bool listing_on_ = true;
  int pass_ = 1;
  std::size_t statement_index_ = 0;   // the statement being assembled
  bool statement_failed_ = false;
  bool ended_ = false;
};

}  // namespace c30::as
