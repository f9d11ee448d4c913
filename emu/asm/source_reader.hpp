// Stage 1: source text -> the ordered list of lines to assemble, with `.copy`
// and `.include` expanded in place (TI semantics: the included lines are
// assembled as if written there). Paths are tried relative to the including
// file's directory, then each -I directory, then as given. A file that
// includes itself (directly or through others) is an error naming the chain.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "diag/diagnostic.hpp"

namespace c30::as {

struct SourceLine {
  uint32_t file = 0;     // index into SourceSet::files
  uint32_t number = 0;   // 1-based line number in that file
  uint32_t depth = 0;    // include depth (0 = the main file)
  std::string text;      // without the line ending
};

struct SourceSet {
  std::vector<std::string> files;   // as named in diagnostics
  std::vector<SourceLine> lines;
};

// Reads a whole file; nullopt when it cannot be read.
using FileLoader = std::function<std::optional<std::string>(const std::string& path)>;
FileLoader filesystem_loader();

// The main file `path` (text already loaded in `text`) and everything it includes.
SourceSet read_sources(const std::string& path, std::string_view text, const std::vector<std::string>& include_dirs,
                       const FileLoader& loader, DiagnosticList& diagnostics);

// Splits text into lines (LF, CRLF or CR endings).
std::vector<std::string> split_lines(std::string_view text);

}  // namespace c30::as
