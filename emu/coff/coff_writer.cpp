// Writes COFF2, little-endian (TI's PC tools' layout; c30-facts.md §7.2):
// file header, optional header, section headers, raw data, relocations,
// line numbers, symbol table, string table.
#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

#include "coff/byte_io.hpp"
#include "coff/coff.hpp"

namespace c30::coff {

namespace {

using detail::ByteWriter;

constexpr size_t kFileHeader = 22;
constexpr size_t kOptionalHeader = 28;
constexpr size_t kSectionHeader = 48;
constexpr size_t kRelocation = 12;
constexpr size_t kLineNumber = 6;

class StringTable {
 public:
  // Returns the offset of `name` in the table (from the table start, which holds the length).
  uint32_t add(const std::string& name) {
    const auto off = static_cast<uint32_t>(4 + data_.size());
    data_.insert(data_.end(), name.begin(), name.end());
    data_.push_back(0);
    return off;
  }
  void write(ByteWriter& w) const {
    w.u32(static_cast<uint32_t>(4 + data_.size()));
    w.bytes(reinterpret_cast<const uint8_t*>(data_.data()), data_.size());
  }

 private:
  std::vector<char> data_;
};

// An 8-byte name field: inline when it fits (an empty name is eight zero
// bytes), else {0, string-table offset}.
void write_name(ByteWriter& w, const std::string& name, StringTable& strings) {
  if (name.size() <= 8) {
    uint8_t buf[8] = {};
    std::memcpy(buf, name.data(), name.size());
    w.bytes(buf, 8);
  } else {
    w.u32(0);
    w.u32(strings.add(name));
  }
}

void put_u32(std::array<uint8_t, 18>& aux, size_t at, uint32_t v) {
  for (size_t i = 0; i < 4; ++i) aux[at + i] = static_cast<uint8_t>(v >> (8 * i));
}

}  // namespace

std::vector<uint8_t> write(const File& file) {
  ByteWriter w;
  StringTable strings;
  const size_t nsyms = static_cast<size_t>(file.table_index(file.symbols.size()));

  // Layout: compute where each section's data, relocations and lines go.
  size_t offset = kFileHeader + (file.optional_header ? kOptionalHeader : 0) + kSectionHeader * file.sections.size();
  struct Place {
    size_t data = 0, relocs = 0, lines = 0;
  };
  std::vector<Place> places(file.sections.size());
  for (size_t i = 0; i < file.sections.size(); ++i) {
    const Section& s = file.sections[i];
    if (!s.data.empty()) {
      places[i].data = offset;
      offset += 4 * s.data.size();
    }
  }
  for (size_t i = 0; i < file.sections.size(); ++i) {
    const Section& s = file.sections[i];
    if (!s.relocations.empty()) {
      places[i].relocs = offset;
      offset += kRelocation * s.relocations.size();
    }
    if (!s.line_numbers.empty()) {
      places[i].lines = offset;
      offset += kLineNumber * s.line_numbers.size();
    }
  }
  bool long_names = false;
  for (const Section& s : file.sections) long_names |= s.name.size() > 8;
  for (const Symbol& s : file.symbols) long_names |= s.name.size() > 8;
  // The string table sits right after the symbols, so with long names symptr
  // must point there even when there are no symbols.
  const size_t symptr = (nsyms || long_names) ? offset : 0;

  w.u16(kMagicCoff2);
  w.u16(static_cast<uint16_t>(file.sections.size()));
  w.u32(file.timestamp);
  w.u32(static_cast<uint32_t>(symptr));
  w.u32(static_cast<uint32_t>(nsyms));
  w.u16(file.optional_header ? static_cast<uint16_t>(kOptionalHeader) : 0);
  w.u16(static_cast<uint16_t>((file.flags & ~kBigEndian) | kLittleEndian));
  w.u16(kTargetC30);
  if (const auto& h = file.optional_header) {
    w.u16(h->magic);
    w.u16(h->version);
    w.u32(h->text_size);
    w.u32(h->data_size);
    w.u32(h->bss_size);
    w.u32(h->entry);
    w.u32(h->text_start);
    w.u32(h->data_start);
  }
  for (size_t i = 0; i < file.sections.size(); ++i) {
    const Section& s = file.sections[i];
    write_name(w, s.name, strings);
    w.u32(s.load_address);
    w.u32(s.run_address);
    w.u32(s.size);
    w.u32(static_cast<uint32_t>(places[i].data));
    w.u32(static_cast<uint32_t>(places[i].relocs));
    w.u32(static_cast<uint32_t>(places[i].lines));
    w.u32(static_cast<uint32_t>(s.relocations.size()));
    w.u32(static_cast<uint32_t>(s.line_numbers.size()));
    w.u32(s.flags);
    w.u16(0);  // reserved
    w.u16(s.page);
  }
  for (const Section& s : file.sections) {
    for (uint32_t word : s.data) w.u32(word);
  }
  for (const Section& s : file.sections) {
    for (const Relocation& r : s.relocations) {
      w.u32(r.address);
      w.u32(static_cast<uint32_t>(r.symbol));
      w.u16(0);
      w.u16(r.type);
    }
    for (const LineNumber& l : s.line_numbers) {
      w.u32(l.address_or_symbol);
      w.u16(l.line);
    }
  }
  // A function's aux entry points at its line-number group (x_lnnoptr).
  std::map<int32_t, uint32_t> line_pointer;  // symbol-table index -> file offset
  for (size_t i = 0; i < file.sections.size(); ++i) {
    const auto& lines = file.sections[i].line_numbers;
    for (size_t k = 0; k < lines.size(); ++k) {
      if (lines[k].line == 0) {
        line_pointer.emplace(static_cast<int32_t>(lines[k].address_or_symbol),
                             static_cast<uint32_t>(places[i].lines + kLineNumber * k));
      }
    }
  }
  int32_t index = 0;
  for (const Symbol& s : file.symbols) {
    write_name(w, s.name, strings);
    w.u32(static_cast<uint32_t>(s.value));
    w.u16(static_cast<uint16_t>(s.section));
    w.u16(s.type);
    w.u8(s.storage_class);
    w.u8(static_cast<uint8_t>(s.aux.size()));
    for (size_t a = 0; a < s.aux.size(); ++a) {
      std::array<uint8_t, 18> aux = s.aux[a];
      if (a == 0 && s.storage_class == kClassFile && !s.file_name.empty() &&
          std::all_of(aux.begin(), aux.begin() + 8, [](uint8_t b) { return b == 0; })) {
        put_u32(aux, 4, strings.add(s.file_name));  // {0, offset}: a name too long for the 14 bytes
      } else if (a == 0 && s.storage_class != kClassFile) {
        if (auto it = line_pointer.find(index); it != line_pointer.end()) put_u32(aux, 8, it->second);
      }
      w.bytes(aux.data(), aux.size());
    }
    index += 1 + static_cast<int32_t>(s.aux.size());
  }
  if (nsyms || long_names) strings.write(w);
  return w.take();
}

bool write_file(const std::string& path, const File& file, std::string& error) {
  const std::vector<uint8_t> bytes = write(file);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    error = "cannot write '" + path + "'";
    return false;
  }
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    error = "error writing '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace c30::coff
