// TI COFF object and executable files for the TMS320C3x (c30-facts.md §7.2;
// TI's coff.h layouts). One in-memory model, one reader that accepts COFF0/1/2
// from TI's and GNU's tools in either byte order, one writer (COFF2,
// little-endian, as TI's PC tools wrote it).
//
// Units: addresses and section sizes count 32-bit target words; raw section
// data is a sequence of target words.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace c30::coff {

inline constexpr uint16_t kTargetC30 = 0x0093;  // TI "MAGIC_C30", shared by C3x and C4x
inline constexpr uint16_t kMagicCoff1 = 0x00C1;
inline constexpr uint16_t kMagicCoff2 = 0x00C2;
inline constexpr uint16_t kAoutMagic = 0x0108;

// File-header flags (f_flags).
inline constexpr uint16_t kRelocsStripped = 0x0001;  // F_RELFLG
inline constexpr uint16_t kExecutable = 0x0002;      // F_EXEC
inline constexpr uint16_t kNoLineNumbers = 0x0004;   // F_LNNO
inline constexpr uint16_t kNoLocalSymbols = 0x0008;  // F_LSYMS
inline constexpr uint16_t kLittleEndian = 0x0100;    // F_LITTLE
inline constexpr uint16_t kBigEndian = 0x0200;       // F_BIG

// Section types (low byte of s_flags).
inline constexpr uint32_t kStyRegular = 0x00;
inline constexpr uint32_t kStyDsect = 0x01;
inline constexpr uint32_t kStyNoload = 0x02;
inline constexpr uint32_t kStyCopy = 0x10;
inline constexpr uint32_t kStyText = 0x20;
inline constexpr uint32_t kStyData = 0x40;
inline constexpr uint32_t kStyBss = 0x80;

// Relocation types used by the C3x (§7.2).
enum RelocType : uint16_t {
  kRelAbs = 0x00,
  kRelRel24 = 0x05,     // 24-bit absolute address in BR/BRD/CALL/RPTB
  kRelByte = 0x0F,
  kRelWord = 0x10,      // 16-bit field
  kRelLong = 0x11,      // 32-bit data word
  kRelPcrWord = 0x13,   // 16-bit PC-relative displacement
  kRelPcr24 = 0x15,
  kRelPartLs16 = 0x20,  // low 16 bits of an address (direct addressing)
  kRelPartMs8 = 0x21,   // bits 23-16 of an address (LDP)
};

// Storage classes.
inline constexpr uint8_t kClassExternal = 2;  // C_EXT
inline constexpr uint8_t kClassStatic = 3;    // C_STAT
inline constexpr uint8_t kClassLabel = 6;     // C_LABEL
inline constexpr uint8_t kClassFunction = 101; // C_FCN: the .bf/.ef markers of a function
inline constexpr uint8_t kClassFile = 103;    // C_FILE

// n_type of a function symbol: derived type DT_FCN (bits 5-4 = 2), no base type.
inline constexpr uint16_t kTypeFunction = 0x20;

inline constexpr int16_t kSectionUndefined = 0;
inline constexpr int16_t kSectionAbsolute = -1;
inline constexpr int16_t kSectionDebug = -2;

struct Relocation {
  uint32_t address = 0;   // word address within the section's run address space
  int32_t symbol = -1;    // symbol-table index; -1 = relative to the containing section
  uint16_t type = kRelAbs;
};

// A line-number entry (6 bytes in the file). Entries come in groups, one per
// function: {function's symbol index, 0}, then {address, line} with the line
// counted from the function's .bf line (1 = that line). line_info.hpp decodes them.
// The function symbol's aux entry points at its group (x_lnnoptr, bytes 8-11):
// a file offset, so the reader clears it in the model and the writer fills it in.
struct LineNumber {
  uint32_t address_or_symbol = 0;  // symbol index when line == 0 (function start)
  uint16_t line = 0;
};

struct Section {
  std::string name;
  uint32_t load_address = 0;  // s_paddr
  uint32_t run_address = 0;   // s_vaddr
  uint32_t size = 0;          // words
  uint32_t flags = 0;         // s_flags
  uint16_t page = 0;
  std::vector<uint32_t> data;  // empty for .bss / NOLOAD, else `size` words
  std::vector<Relocation> relocations;
  std::vector<LineNumber> line_numbers;

  uint32_t type() const { return flags & 0xFF; }
  // Sections a loader places in memory (c30-facts.md §7.2).
  bool loadable() const {
    const uint32_t t = type();
    return !data.empty() && !(t & kStyDsect) && !(t & kStyNoload) && !(t & kStyCopy) && !(t & kStyBss);
  }
};

struct Symbol {
  std::string name;
  int32_t value = 0;
  int16_t section = kSectionUndefined;  // 1-based section number, 0 undefined, -1 absolute
  uint16_t type = 0;
  uint8_t storage_class = kClassExternal;
  std::vector<std::array<uint8_t, 18>> aux;  // auxiliary entries, numeric fields little-endian (coff_reader.cpp)
  // C_FILE only: the file its aux entry names. A name longer than 14 bytes lives
  // in the string table; its aux bytes 0-7 are then zero here (the writer places it).
  std::string file_name;
};

struct OptionalHeader {
  uint16_t magic = kAoutMagic;
  uint16_t version = 0;
  uint32_t text_size = 0;  // bytes, as GNU's ld writes them (c30-facts.md §9 item 11)
  uint32_t data_size = 0;
  uint32_t bss_size = 0;
  uint32_t entry = 0;
  uint32_t text_start = 0;
  uint32_t data_start = 0;
};

struct File {
  int version = 2;  // 0, 1 or 2
  uint16_t flags = kLittleEndian;
  uint16_t target_id = kTargetC30;
  uint32_t timestamp = 0;
  std::optional<OptionalHeader> optional_header;
  std::vector<Section> sections;
  std::vector<Symbol> symbols;  // aux entries are stored inside their symbol

  // Symbol-table index (counting aux entries, as relocations do) of symbols[i].
  int32_t table_index(size_t i) const;
  // The symbol at a symbol-table index, or nullptr (an aux slot or out of range).
  // (A walk of the table: for one lookup per relocation use SymbolIndex.)
  const Symbol* symbol_at_index(int32_t index) const;
  const Symbol* find_symbol(std::string_view name) const;
};

// File::symbol_at_index() for many lookups: the table walked once. It points
// into the file's symbols, which must outlive it unchanged.
class SymbolIndex {
 public:
  explicit SymbolIndex(const File& file);
  const Symbol* at(int32_t index) const {
    return index >= 0 && static_cast<size_t>(index) < by_index_.size() ? by_index_[static_cast<size_t>(index)] : nullptr;
  }

 private:
  std::vector<const Symbol*> by_index_;  // nullptr in the aux entries' slots
};

// A reader error: what is wrong and at which byte offset of the file.
struct Error {
  std::string message;
  uint64_t offset = 0;
  bool in_file = true;  // false: the file could not be read at all (offset means nothing)
  // "MESSAGE (at byte offset N)", or the message alone when the file was not read.
  std::string describe() const {
    return in_file ? message + " (at byte offset " + std::to_string(offset) + ")" : message;
  }
};

struct ReadResult {
  std::optional<File> file;
  Error error;  // set when file is empty
};

ReadResult read(std::span<const uint8_t> bytes);
ReadResult read_file(const std::string& path);

// Writes COFF2, little-endian, with a string table for names longer than 8.
std::vector<uint8_t> write(const File& file);
bool write_file(const std::string& path, const File& file, std::string& error);

}  // namespace c30::coff
