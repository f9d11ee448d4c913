// Helpers shared by the assembler tests.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "asm/assembler.hpp"

namespace c30::as::test {

inline std::string test_dir() { return C30_ASM_TEST_DIR; }

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Assembles in-memory sources: `files` maps names to texts; the first is the main file.
inline Result assemble_files(const std::vector<std::pair<std::string, std::string>>& files, Options options = {}) {
  options.loader = [files](const std::string& path) -> std::optional<std::string> {
    for (const auto& [name, text] : files) {
      if (path == name || path == "./" + name) return text;
    }
    return std::nullopt;
  };
  return assemble_source(files.front().second, files.front().first, options);
}

inline Result assemble_text(const std::string& text, Options options = {}) {
  return assemble_files({{"test.asm", text}}, std::move(options));
}

// All diagnostics, formatted, one per line.
inline std::string diagnostics_text(const Result& r) {
  std::string out;
  for (const Diagnostic& d : r.diagnostics.all()) out += format_diagnostic(d) + "\n";
  return out;
}

// Words of the named section.
inline std::vector<uint32_t> words_of(const Result& r, const std::string& section = ".text") {
  for (const auto& s : r.program.sections) {
    if (s.name == section) return s.words;
  }
  return {};
}

}  // namespace c30::as::test
