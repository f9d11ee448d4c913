// Diagnostics shared by the assembler, linker and compiler: a severity, a
// location (file:line:column, 1-based; 0 = unknown) and a message, printed as
//   file:line:col: error: message
// with an optional excerpt of the offending source line and a caret.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace c30 {

enum class Severity : uint8_t { kNote, kWarning, kError };

struct SourceLocation {
  std::string file;
  uint32_t line = 0;
  uint32_t column = 0;
};

struct Diagnostic {
  Severity severity = Severity::kError;
  SourceLocation where;
  std::string message;
  std::string source_line;  // the line's text, for the caret excerpt ("" = none)
};

// Collects diagnostics; stops accepting errors after `error_limit` (TI's
// assemblers stop after a screenful; we say so once).
class DiagnosticList {
 public:
  explicit DiagnosticList(size_t error_limit = 20) : error_limit_(error_limit) {}

  void report(Diagnostic d);
  void error(SourceLocation where, std::string message, std::string source_line = {});
  void warning(SourceLocation where, std::string message, std::string source_line = {});

  size_t error_count() const { return errors_; }
  bool has_errors() const { return errors_ != 0; }
  bool at_limit() const { return errors_ >= error_limit_; }
  const std::vector<Diagnostic>& all() const { return list_; }

 private:
  std::vector<Diagnostic> list_;
  size_t errors_ = 0;
  size_t error_limit_;
};

// "file:line:col: error: message" (+ excerpt and caret when the line is known).
// `unlocated` stands where a diagnostic has no file: a tool passes its own
// name (a link error about the whole program is "c30ld: error: ...").
std::string format_diagnostic(const Diagnostic& d, std::string_view unlocated = "<input>");
void print_diagnostics(std::ostream& out, const DiagnosticList& list, std::string_view unlocated = "<input>");

}  // namespace c30
