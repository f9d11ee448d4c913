#include "diag/diagnostic.hpp"

#include <sstream>
#include <string_view>

namespace c30 {

void DiagnosticList::report(Diagnostic d) {
  if (d.severity == Severity::kError) {
    if (errors_ >= error_limit_) return;
    ++errors_;
    list_.push_back(std::move(d));
    if (errors_ == error_limit_) {
      list_.push_back({Severity::kNote, list_.back().where,
                       "too many errors (" + std::to_string(error_limit_) + "); stopping", {}});
    }
    return;
  }
  list_.push_back(std::move(d));
}

void DiagnosticList::error(SourceLocation where, std::string message, std::string source_line) {
  report({Severity::kError, std::move(where), std::move(message), std::move(source_line)});
}

void DiagnosticList::warning(SourceLocation where, std::string message, std::string source_line) {
  report({Severity::kWarning, std::move(where), std::move(message), std::move(source_line)});
}

std::string format_diagnostic(const Diagnostic& d, std::string_view unlocated) {
  // Built with a stream: GCC 12 warns falsely (-Wrestrict) on chained string +.
  std::ostringstream s;
  s << (d.where.file.empty() ? unlocated : std::string_view(d.where.file));
  if (d.where.line) {
    s << ':' << d.where.line;
    if (d.where.column) s << ':' << d.where.column;
  }
  switch (d.severity) {
    case Severity::kNote: s << ": note: "; break;
    case Severity::kWarning: s << ": warning: "; break;
    case Severity::kError: s << ": error: "; break;
  }
  s << d.message;
  if (!d.source_line.empty()) {
    s << "\n    " << d.source_line;
    if (d.where.column) {
      s << "\n    ";
      // Keep tabs so the caret lines up under the offending character.
      for (size_t i = 0; i + 1 < d.where.column; ++i) s << (i < d.source_line.size() && d.source_line[i] == '\t' ? '\t' : ' ');
      s << '^';
    }
  }
  return s.str();
}

void print_diagnostics(std::ostream& out, const DiagnosticList& list, std::string_view unlocated) {
  for (const Diagnostic& d : list.all()) out << format_diagnostic(d, unlocated) << "\n";
}

}  // namespace c30
