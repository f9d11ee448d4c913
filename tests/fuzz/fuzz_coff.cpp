// Fuzz target: the COFF reader and writer (emu/coff/coff.hpp).
//
// For any input bytes:
//   1. c30::coff::read(bytes) must return (a file or an error with a message)
//      without a sanitizer report (out-of-bounds read, overflow, leak, UB);
//   2. if it parsed: W1 = write(file) must read back, and write() of that
//      second parse must be byte-identical to W1 (the writer's output is a
//      fixed point of read+write);
//   3. the second parse must hold the same model as the first: every section
//      (name, addresses, size, flags, page, data, relocations, line numbers),
//      every symbol (name, value, section, type, class, aux entries, file name) and the
//      optional header survive the re-write. Only the COFF version (always
//      written as 2) and the byte-order flag bits may change.
// The File helpers (table_index, symbol_at_index, find_symbol, loadable) and
// the line-table decoder (line_info.hpp) are exercised on the parsed file as well.
//
// Known issue K1 (docs/reliability.md): a section or symbol with an empty name
// is written as eight zero bytes, which the reader takes for a string-table
// reference at offset 0 and rejects. With C30_FUZZ_SKIP_KNOWN=1 in the
// environment such files skip the round trip, so a run can look past it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>

#include "coff/coff.hpp"
#include "coff/line_info.hpp"
#include "fuzz_check.hpp"

namespace coff = c30::coff;

namespace {

bool skip_known_issues() {
  static const bool skip = [] {
    const char* v = std::getenv("C30_FUZZ_SKIP_KNOWN");
    return v != nullptr && *v != '\0' && *v != '0';
  }();
  return skip;
}

// K1: an empty section or symbol name does not survive write + read.
bool has_empty_name(const coff::File& f) {
  for (const coff::Section& s : f.sections) {
    if (s.name.empty()) return true;
  }
  for (const coff::Symbol& s : f.symbols) {
    if (s.name.empty()) return true;
  }
  return false;
}

std::string where(const char* what, size_t i) { return std::string(what) + " " + std::to_string(i); }

void check_same_model(const coff::File& a, const coff::File& b) {
  constexpr uint16_t kOrderBits = coff::kLittleEndian | coff::kBigEndian;
  FUZZ_CHECK((a.flags & ~kOrderBits) == (b.flags & ~kOrderBits), "file flags changed");
  FUZZ_CHECK(a.target_id == b.target_id, "target id changed");
  FUZZ_CHECK(a.timestamp == b.timestamp, "timestamp changed");
  FUZZ_CHECK(a.optional_header.has_value() == b.optional_header.has_value(), "optional header lost or gained");
  if (a.optional_header) {
    const auto& x = *a.optional_header;
    const auto& y = *b.optional_header;
    FUZZ_CHECK(x.magic == y.magic && x.version == y.version && x.text_size == y.text_size &&
                   x.data_size == y.data_size && x.bss_size == y.bss_size && x.entry == y.entry &&
                   x.text_start == y.text_start && x.data_start == y.data_start,
               "optional header changed");
  }
  FUZZ_CHECK(a.sections.size() == b.sections.size(), "section count changed");
  for (size_t i = 0; i < a.sections.size(); ++i) {
    const coff::Section& s = a.sections[i];
    const coff::Section& t = b.sections[i];
    FUZZ_CHECK(s.name == t.name, where("name changed: section", i) + " '" + s.name + "' -> '" + t.name + "'");
    FUZZ_CHECK(s.load_address == t.load_address && s.run_address == t.run_address, where("addresses changed: section", i));
    FUZZ_CHECK(s.size == t.size && s.flags == t.flags && s.page == t.page, where("size/flags/page changed: section", i));
    FUZZ_CHECK(s.data == t.data, where("raw data changed: section", i));
    FUZZ_CHECK(s.relocations.size() == t.relocations.size(), where("relocation count changed: section", i));
    for (size_t k = 0; k < s.relocations.size(); ++k) {
      const auto& r = s.relocations[k];
      const auto& q = t.relocations[k];
      FUZZ_CHECK(r.address == q.address && r.symbol == q.symbol && r.type == q.type,
                 where("relocation changed: section", i) + where(", relocation", k));
    }
    FUZZ_CHECK(s.line_numbers.size() == t.line_numbers.size(), where("line-number count changed: section", i));
    for (size_t k = 0; k < s.line_numbers.size(); ++k) {
      FUZZ_CHECK(s.line_numbers[k].address_or_symbol == t.line_numbers[k].address_or_symbol &&
                     s.line_numbers[k].line == t.line_numbers[k].line,
                 where("line number changed: section", i));
    }
  }
  FUZZ_CHECK(a.symbols.size() == b.symbols.size(), "symbol count changed");
  for (size_t i = 0; i < a.symbols.size(); ++i) {
    const coff::Symbol& s = a.symbols[i];
    const coff::Symbol& t = b.symbols[i];
    FUZZ_CHECK(s.name == t.name, where("name changed: symbol", i) + " '" + s.name + "' -> '" + t.name + "'");
    FUZZ_CHECK(s.value == t.value && s.section == t.section && s.type == t.type && s.storage_class == t.storage_class,
               where("value/section/type/class changed: symbol", i));
    FUZZ_CHECK(s.aux == t.aux, where("aux entries changed: symbol", i));
    FUZZ_CHECK(s.file_name == t.file_name, where("file name changed: symbol", i));
  }
}

// Touch the File helpers so a bad index or a bad symbol walk shows up.
void exercise_helpers(const coff::File& f) {
  const int32_t total = f.table_index(f.symbols.size());
  for (size_t i = 0; i < f.symbols.size(); ++i) {
    const int32_t index = f.table_index(i);
    FUZZ_CHECK(index >= 0 && index < total, where("table_index out of range for symbol", i));
    FUZZ_CHECK(f.symbol_at_index(index) == &f.symbols[i], where("symbol_at_index(table_index(i)) != &symbols[i], i =", i));
    const coff::Symbol* found = f.find_symbol(f.symbols[i].name);
    FUZZ_CHECK(found != nullptr && found->name == f.symbols[i].name, where("find_symbol misses symbol", i));
  }
  FUZZ_CHECK(f.symbol_at_index(-1) == nullptr && f.symbol_at_index(total) == nullptr, "symbol_at_index out of range");
  for (const coff::Section& s : f.sections) {
    if (s.loadable()) FUZZ_CHECK(!s.data.empty(), "a loadable section without data");
  }
  // The line decoder: an error with a message, or a table whose lookups agree with it.
  const coff::LineTableResult lines = coff::read_line_table(f);
  FUZZ_CHECK(lines.error.empty() || lines.table.empty(), "a line-table error with a table");
  for (const coff::LineEntry& e : lines.table.entries) {
    FUZZ_CHECK(e.function < lines.table.functions.size(), "a line entry names no function");
    FUZZ_CHECK(lines.table.at(e.address) == &e, "LineTable::at misses an entry's own address");
    FUZZ_CHECK(!lines.table.addresses(lines.table.functions[e.function].file, e.line).empty(),
               "LineTable::addresses misses a line");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const coff::ReadResult first = coff::read(std::span<const uint8_t>(data, size));
  if (!first.file) {
    FUZZ_CHECK(!first.error.message.empty(), "read failed without a message");
    FUZZ_CHECK(first.error.offset <= size, "error offset " + std::to_string(first.error.offset) +
                                                            " beyond a " + std::to_string(size) + "-byte file");
    return 0;
  }
  exercise_helpers(*first.file);
  if (skip_known_issues() && has_empty_name(*first.file)) return 0;

  const std::vector<uint8_t> w1 = coff::write(*first.file);
  const coff::ReadResult second = coff::read(w1);
  FUZZ_CHECK(second.file.has_value(), "the writer's output does not read back: " + second.error.message +
                                          " (at byte " + std::to_string(second.error.offset) + " of " +
                                          std::to_string(w1.size()) + ")");
  FUZZ_CHECK(second.file->version == 2, "the writer did not write COFF2");
  check_same_model(*first.file, *second.file);

  const std::vector<uint8_t> w2 = coff::write(*second.file);
  FUZZ_CHECK(w1 == w2, "write(read(write(f))) differs from write(f): " + std::to_string(w1.size()) + " vs " +
                           std::to_string(w2.size()) + " bytes");
  return 0;
}
