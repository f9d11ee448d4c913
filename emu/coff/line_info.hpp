// Source-line information in TI COFF (docs/coff.md): the standard line-number
// entries of each section plus the symbols they lean on:
//   .file  (C_FILE, aux: file name)       the source file of the functions after it
//   NAME   (function, aux: size, x_lnnoptr, end index)
//   .bf    (C_FCN, aux: the function's first line, the next .bf)
//   .ef    (C_FCN, aux: the function's last line)
// Builders for the assembler and linker, and a checked decoder into a lookup
// table for the profiler and debugger.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "coff/coff.hpp"

namespace c30::coff {

using AuxEntry = std::array<uint8_t, 18>;

AuxEntry function_aux(uint32_t size_words);   // x_fsize; indices filled by link_debug_symbols
AuxEntry line_aux(uint16_t line);             // .bf/.ef: x_lnno
AuxEntry file_aux(const std::string& name);   // inline when it fits 14 bytes, else left to the writer
Symbol file_symbol(const std::string& name);  // a complete .file symbol

// Fills the index fields that depend on symbol order: .file values (the next
// .file), a function's end index (past its .ef) and each .bf's next .bf.
void link_debug_symbols(File& file);

struct LineFunction {
  std::string name;
  uint32_t start = 0, end = 0;  // [start, end) word addresses
  uint32_t file = 0;            // index into LineTable::files
  uint32_t first_line = 0;      // the .bf line
};

struct LineEntry {
  uint32_t address = 0;
  uint32_t line = 0;       // absolute, 1-based
  uint32_t function = 0;   // index into LineTable::functions
};

struct LineTable {
  std::vector<std::string> files;
  std::vector<LineFunction> functions;
  std::vector<LineEntry> entries;  // sorted by address; one per address

  bool empty() const { return entries.empty(); }
  // The entry whose code holds `address` (the last entry at or before it, in
  // the same function), or nullptr.
  const LineEntry* at(uint32_t address) const;
  // Where the code of LINE of FILE starts (one address per entry of that line).
  std::vector<uint32_t> addresses(uint32_t file, uint32_t line) const;
  // A file by its name as recorded, or by its last path component.
  std::optional<uint32_t> find_file(std::string_view name) const;
  const std::string& file_of(const LineEntry& e) const { return files[functions[e.function].file]; }
};

struct LineTableResult {
  LineTable table;
  std::string error;  // non-empty: the line information is inconsistent
};

// Decodes every section's line entries; a file without any gives an empty table.
LineTableResult read_line_table(const File& file);

}  // namespace c30::coff
