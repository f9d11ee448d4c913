// c30_asm's public interface: TI/GNU C3x assembly source -> a Program
// (sections with words and relocations, symbols, listing rows), which
// object_writer.hpp turns into a COFF object and listing.hpp into a listing.
// Syntax, directives and conventions: docs/asm.md.
//
//   auto result = c30::as::assemble_file("fir.asm", {});
//   if (result.ok()) c30::coff::write_file("fir.obj", c30::as::to_coff(result.program), error);
//   c30::print_diagnostics(std::cerr, result.diagnostics);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "asm/source_reader.hpp"
#include "asm/symbols.hpp"
#include "diag/diagnostic.hpp"

namespace c30::as {

struct Options {
  std::vector<std::string> include_dirs;   // -I: searched after the including file's directory
  int silicon_revision = 0;                // --mrev: IDLE2, LOPOWER, MAXSPEED need >= 7 (§4.4)
  // Test aid (not a CLI option): every section starts at this absolute address
  // and labels are plain numbers, so PC-relative branches to constants resolve.
  std::optional<uint32_t> absolute_origin;
  FileLoader loader;                       // default: the filesystem
  std::size_t error_limit = 20;            // stop after this many errors
  uint32_t max_section_words = 0x1000000;  // a section may not outgrow the 24-bit address space
};

struct Relocation {
  uint32_t offset = 0;     // word offset in the section
  int32_t symbol = -1;     // index into Program::symbols
  uint16_t type = 0;       // coff::RelocType (linker.hpp convention)
};

struct Section {
  std::string name;
  uint32_t flags = 0;          // coff kSty* type bits (alignment added by the object writer)
  bool uninitialized = false;  // .bss / .usect: size only
  uint32_t size = 0;           // words
  uint32_t alignment = 1;      // words (a power of two)
  std::vector<uint32_t> words; // `size` words unless uninitialized
  std::vector<Relocation> relocations;
  int32_t symbol = -1;         // the section's own symbol
};

// One row of the listing per source line (listing.hpp prints them).
struct ListingRow {
  uint32_t file = 0;
  uint32_t line = 0;
  std::string text;
  bool listed = true;          // false between .nolist and .list
  bool has_offset = false;
  uint32_t offset = 0;         // of the first word (or of the line, for labels and reservations)
  std::vector<uint32_t> words;
  std::vector<bool> relocated; // per word: carries a relocation
};

// One function's source lines, from .func/.line/.endfunc (docs/asm.md "Line information").
struct FunctionLines {
  int32_t symbol = -1;        // index into Program::symbols (a label)
  int32_t section = 0;
  uint32_t start = 0, end = 0;  // word offsets in the section: [start, end)
  uint32_t file = 0;          // index into Program::line_files
  std::vector<std::pair<uint32_t, uint32_t>> lines;  // (offset, source line), offsets ascending
};

struct Program {
  std::vector<std::string> files;
  std::vector<std::string> line_files;   // .file names
  std::vector<FunctionLines> functions;  // those with at least one .line
  std::vector<Section> sections;
  std::vector<Symbol> symbols;
  std::vector<ListingRow> listing;
  std::string title;
  std::optional<uint32_t> absolute_origin;
};

struct Result {
  Program program;
  DiagnosticList diagnostics;
  bool ok() const { return !diagnostics.has_errors(); }
};

// Assembles the file at `path` (read through options.loader).
Result assemble_file(const std::string& path, const Options& options);
// Assembles `text` as if it were the file `name` (.copy paths are relative to it).
Result assemble_source(std::string_view text, const std::string& name, const Options& options);

// One instruction (or "A || B" pair) at an absolute address; labels are not
// available but '$' is. For round-trip tests and tools that patch code.
struct LineAssembly {
  std::vector<uint32_t> words;
  std::string error;           // the first error, formatted; "" when ok
  bool ok() const { return error.empty(); }
};
LineAssembly assemble_line(std::string_view text, uint32_t address, int silicon_revision = 7);

}  // namespace c30::as
