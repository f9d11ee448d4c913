// Reads TI COFF0/1/2 files (TI-COFF coff.h; c30-facts.md §7.2). Every field that
// points into the file is bounds-checked before use; the first problem found is
// reported with its byte offset.
#include <fstream>
#include <iterator>
#include <sstream>

#include "coff/byte_io.hpp"
#include "coff/coff.hpp"
#include "diag/input_file.hpp"

namespace c30::coff {

namespace {

using detail::ByteReader;

constexpr uint64_t kSymbolSize = 18;

std::string hex(uint64_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << v;
  return s.str();
}

class Reader {
 public:
  explicit Reader(std::span<const uint8_t> bytes) : bytes_(bytes), in_(bytes, true) {}

  ReadResult run() {
    File f;
    if (!header(f) || !section_headers(f) || !symbols(f) || !section_contents(f)) {
      return {std::nullopt, error_};
    }
    return {std::move(f), {}};
  }

 private:
  bool fail(uint64_t offset, std::string message) {
    error_ = {std::move(message), offset};
    return false;
  }

  bool header(File& f) {
    if (bytes_.size() < 20) return fail(0, "file too short for a COFF header (" + std::to_string(bytes_.size()) + " bytes)");
    // The header is in the writing host's byte order: recognise the magic either way.
    for (bool little : {true, false}) {
      in_ = ByteReader(bytes_, little);
      const uint16_t magic = in_.u16(0);
      if (magic == kMagicCoff2 || magic == kMagicCoff1 || magic == kTargetC30) {
        f.version = magic == kMagicCoff2 ? 2 : magic == kMagicCoff1 ? 1 : 0;
        break;
      }
      if (!little) return fail(0, "bad magic " + hex(ByteReader(bytes_, true).u16(0)) + " (not a TI COFF file)");
    }
    header_size_ = f.version == 0 ? 20 : 22;
    if (!in_.has(0, header_size_)) return fail(0, "file too short for a COFF" + std::to_string(f.version) + " header");
    nsections_ = in_.u16(2);
    f.timestamp = in_.u32(4);
    symptr_ = in_.u32(8);
    nsyms_ = in_.u32(12);
    opthdr_size_ = in_.u16(16);
    f.flags = in_.u16(18);
    f.target_id = f.version == 0 ? in_.u16(0) : in_.u16(20);
    if (f.target_id != kTargetC30) {
      return fail(20, "target id " + hex(f.target_id) + " is not the TMS320C3x/C4x (0x93)");
    }
    // Flag 0x10 means "C4x code" to binutils but a CPU-generation bit to TI (§9 item 10): not fatal.
    if (opthdr_size_ != 0) {
      if (!in_.has(header_size_, opthdr_size_)) return fail(16, "optional header runs past the end of the file");
      if (opthdr_size_ >= 28) {
        const uint64_t o = header_size_;
        OptionalHeader h;
        h.magic = in_.u16(o);
        h.version = in_.u16(o + 2);
        h.text_size = in_.u32(o + 4);
        h.data_size = in_.u32(o + 8);
        h.bss_size = in_.u32(o + 12);
        h.entry = in_.u32(o + 16);
        h.text_start = in_.u32(o + 20);
        h.data_start = in_.u32(o + 24);
        f.optional_header = h;
      }
    }
    return true;
  }

  bool section_headers(File& f) {
    const uint64_t entry = f.version == 2 ? 48 : 40;
    const uint64_t start = header_size_ + opthdr_size_;
    if (!in_.has(start, entry * nsections_)) {
      return fail(start, "section table (" + std::to_string(nsections_) + " headers) runs past the end of the file");
    }
    for (uint32_t i = 0; i < nsections_; ++i) {
      const uint64_t o = start + entry * i;
      Section s;
      // {0, offset} refers to the string table; eight zero bytes are an empty name.
      const bool long_name = f.version == 2 && in_.u32(o) == 0 && in_.u32(o + 4) != 0;
      name_refs_.push_back({o, long_name ? in_.u32(o + 4) : UINT32_MAX});
      s.name = in_.fixed_name(o, 8);
      s.load_address = in_.u32(o + 8);
      s.run_address = in_.u32(o + 12);
      s.size = in_.u32(o + 16);
      RawRefs r;
      r.header = o;
      r.data = in_.u32(o + 20);
      r.relocs = in_.u32(o + 24);
      r.lines = in_.u32(o + 28);
      if (f.version == 2) {
        r.nreloc = in_.u32(o + 32);
        r.nlines = in_.u32(o + 36);
        s.flags = in_.u32(o + 40);
        s.page = in_.u16(o + 46);
      } else {
        r.nreloc = in_.u16(o + 32);
        r.nlines = in_.u16(o + 34);
        s.flags = in_.u16(o + 36);
        s.page = in_.u8(o + 39);
      }
      raw_.push_back(r);
      f.sections.push_back(std::move(s));
    }
    return true;
  }

  bool string_at(uint32_t offset, uint64_t where, std::string& out) {
    if (strings_start_ == 0 || offset < 4 || offset >= strings_size_) {
      return fail(where, "name refers to string-table offset " + std::to_string(offset) + " outside the string table");
    }
    const uint64_t begin = strings_start_ + offset;
    uint64_t end = begin;
    while (end < strings_start_ + strings_size_ && bytes_[end] != 0) ++end;
    if (end == strings_start_ + strings_size_) return fail(begin, "unterminated name in the string table");
    out.assign(reinterpret_cast<const char*>(bytes_.data() + begin), end - begin);
    return true;
  }

  bool symbols(File& f) {
    // The string table follows the symbol table; a file with long section
    // names but no symbols still points symptr at it.
    if (nsyms_ != 0 || symptr_ != 0) {
      if (!in_.has(symptr_, kSymbolSize * uint64_t{nsyms_})) {
        return fail(12, "symbol table (" + std::to_string(nsyms_) + " entries at " + hex(symptr_) +
                            ") runs past the end of the file");
      }
      // The string table follows the symbol table: a 4-byte length, then names.
      const uint64_t st = symptr_ + kSymbolSize * nsyms_;
      if (in_.has(st, 4)) {
        strings_size_ = in_.u32(st);
        if (strings_size_ >= 4) {
          if (!in_.has(st, strings_size_)) return fail(st, "string table runs past the end of the file");
          strings_start_ = st;
        }
      }
    }
    for (size_t i = 0; i < name_refs_.size(); ++i) {
      if (name_refs_[i].string_offset != UINT32_MAX &&
          !string_at(name_refs_[i].string_offset, name_refs_[i].header, f.sections[i].name)) {
        return false;
      }
    }
    for (uint32_t i = 0; i < nsyms_; ++i) {
      const uint64_t o = symptr_ + kSymbolSize * i;
      Symbol s;
      if (in_.u32(o) == 0 && in_.u32(o + 4) != 0) {
        if (!string_at(in_.u32(o + 4), o, s.name)) return false;
      } else {
        s.name = in_.fixed_name(o, 8);
      }
      s.value = static_cast<int32_t>(in_.u32(o + 8));
      s.section = static_cast<int16_t>(in_.u16(o + 12));
      s.type = in_.u16(o + 14);
      s.storage_class = in_.u8(o + 16);
      const uint8_t naux = in_.u8(o + 17);
      if (s.section < kSectionDebug || s.section > static_cast<int>(nsections_)) {
        return fail(o + 12, "symbol '" + s.name + "' names section " + std::to_string(s.section) +
                                " but the file has " + std::to_string(nsections_));
      }
      if (uint64_t{i} + naux >= nsyms_) return fail(o + 17, "symbol '" + s.name + "' has aux entries past the end of the table");
      for (uint8_t a = 0; a < naux; ++a) s.aux.push_back(aux_entry(s, o + kSymbolSize * (a + 1u)));
      if (s.storage_class == kClassFile && naux > 0 && !file_name(s, o + kSymbolSize)) return false;
      i += naux;
      f.symbols.push_back(std::move(s));
    }
    return true;
  }

  // An aux entry as File holds it: its numeric fields little-endian, whatever
  // the file's byte order (line_info.cpp and the writer read them that way).
  // The layout follows from the symbol (docs/coff.md): C_FILE's is a name; a
  // function's x_fsize is one 32-bit field where other entries have
  // x_lnno/x_size; an array's x_dimen are four 16-bit fields.
  std::array<uint8_t, 18> aux_entry(const Symbol& s, uint64_t at) const {
    std::array<uint8_t, 18> raw{};
    for (size_t k = 0; k < raw.size(); ++k) raw[k] = bytes_[at + k];
    if (in_.little() || s.storage_class == kClassFile) return raw;
    std::array<uint8_t, 18> le{};
    auto put = [&](size_t field, size_t width) {
      const uint32_t v = width == 4 ? in_.u32(at + field) : in_.u16(at + field);
      for (size_t i = 0; i < width; ++i) le[field + i] = static_cast<uint8_t>(v >> (8 * i));
    };
    const unsigned derived = (s.type >> 4) & 3u;  // DT_FCN = 2, DT_ARY = 3
    put(0, 4);  // x_tagndx / x_scnlen
    if (derived == 2) {
      put(4, 4);  // x_fsize
    } else {
      put(4, 2);  // x_lnno / x_nreloc
      put(6, 2);  // x_size / x_nlinno
    }
    if (derived == 3) {
      for (size_t d = 8; d < 16; d += 2) put(d, 2);  // x_dimen[4]
    } else {
      put(8, 4);   // x_lnnoptr
      put(12, 4);  // x_endndx (.bf: the next .bf)
    }
    put(16, 2);  // x_tvndx
    return le;
  }

  // C_FILE's aux entry: 14 name bytes, or {0, string-table offset} for a longer name.
  bool file_name(Symbol& s, uint64_t aux) {
    if (in_.u32(aux) == 0 && in_.u32(aux + 4) != 0) {
      if (!string_at(in_.u32(aux + 4), aux + 4, s.file_name)) return false;
      for (size_t k = 4; k < 8; ++k) s.aux[0][k] = 0;  // the writer places the name again
    } else {
      s.file_name = in_.fixed_name(aux, 14);
    }
    return true;
  }

  bool section_contents(File& f) {
    const uint64_t reloc_size = f.version == 0 ? 10 : 12;
    for (size_t i = 0; i < f.sections.size(); ++i) {
      Section& s = f.sections[i];
      const RawRefs& r = raw_[i];
      const bool has_data = r.data != 0 && s.size != 0 && (s.type() & kStyBss) == 0 && (s.type() & kStyNoload) == 0;
      if (has_data) {
        if (!in_.has(r.data, uint64_t{s.size} * 4)) {
          return fail(r.header + 16, "section '" + s.name + "' data (" + std::to_string(s.size) + " words at " +
                                         hex(r.data) + ") runs past the end of the file");
        }
        s.data.resize(s.size);
        for (uint32_t w = 0; w < s.size; ++w) s.data[w] = in_.u32(r.data + 4ull * w);
      }
      if (r.nreloc != 0) {
        if (!in_.has(r.relocs, reloc_size * r.nreloc)) {
          return fail(r.header + 24, "section '" + s.name + "' relocations run past the end of the file");
        }
        for (uint32_t k = 0; k < r.nreloc; ++k) {
          const uint64_t o = r.relocs + reloc_size * k;
          Relocation rel;
          rel.address = in_.u32(o);
          if (f.version == 0) {
            rel.symbol = static_cast<int16_t>(in_.u16(o + 4));
            rel.type = in_.u16(o + 8);
          } else {
            rel.symbol = static_cast<int32_t>(in_.u32(o + 4));
            rel.type = in_.u16(o + 10);
          }
          if (rel.symbol < -1 || rel.symbol >= static_cast<int64_t>(nsyms_)) {
            return fail(o + 4, "relocation in section '" + s.name + "' names symbol index " +
                                   std::to_string(rel.symbol) + " but the table has " + std::to_string(nsyms_));
          }
          s.relocations.push_back(rel);
        }
      }
      if (r.nlines != 0) {
        if (!in_.has(r.lines, 6ull * r.nlines)) {
          return fail(r.header + 28, "section '" + s.name + "' line numbers run past the end of the file");
        }
        for (uint32_t k = 0; k < r.nlines; ++k) {
          const uint64_t o = r.lines + 6ull * k;
          const LineNumber l{in_.u32(o), in_.u16(o + 4)};
          if (l.line == 0 && !function_entry(f, s, l, o)) return false;
          s.line_numbers.push_back(l);
        }
      }
    }
    return true;
  }

  // A {symbol, 0} entry must name a symbol; that symbol's x_lnnoptr is a file
  // offset, cleared here (the writer recomputes it).
  bool function_entry(File& f, const Section& s, const LineNumber& l, uint64_t offset) {
    if (symbol_positions_.empty() && nsyms_ != 0) {  // table index -> symbols[] position, once
      symbol_positions_.assign(nsyms_, -1);
      uint64_t at = 0;
      for (size_t i = 0; i < f.symbols.size(); ++i) {
        symbol_positions_[at] = static_cast<int32_t>(i);
        at += 1 + f.symbols[i].aux.size();
      }
    }
    const uint32_t index = l.address_or_symbol;
    const int32_t position = index < symbol_positions_.size() ? symbol_positions_[index] : -1;
    if (position < 0) {
      return fail(offset, "line-number entry in section '" + s.name + "' names symbol index " +
                              std::to_string(l.address_or_symbol) + ", which is not a symbol of the " +
                              std::to_string(nsyms_) + "-entry table");
    }
    Symbol& sym = f.symbols[static_cast<size_t>(position)];
    if (!sym.aux.empty() && sym.storage_class != kClassFile) {
      for (size_t k = 8; k < 12; ++k) sym.aux[0][k] = 0;
    }
    return true;
  }

  struct RawRefs {
    uint64_t header = 0;
    uint32_t data = 0, relocs = 0, lines = 0, nreloc = 0, nlines = 0;
  };
  struct NameRef {
    uint64_t header;
    uint32_t string_offset;  // UINT32_MAX: the name is inline
  };

  std::span<const uint8_t> bytes_;
  ByteReader in_;
  Error error_;
  uint64_t header_size_ = 22;
  uint32_t nsections_ = 0, symptr_ = 0, nsyms_ = 0, opthdr_size_ = 0;
  uint64_t strings_start_ = 0, strings_size_ = 0;
  std::vector<RawRefs> raw_;
  std::vector<NameRef> name_refs_;
  std::vector<int32_t> symbol_positions_;  // per table index: position in File::symbols, -1 = aux slot
};

}  // namespace

ReadResult read(std::span<const uint8_t> bytes) { return Reader(bytes).run(); }

ReadResult read_file(const std::string& path) {
  std::string why;
  const std::optional<std::string> text = diag::read_input_file(path, why);
  if (!text) return {std::nullopt, {why, 0, false}};  // the callers name the path
  return read(std::span(reinterpret_cast<const uint8_t*>(text->data()), text->size()));
}

int32_t File::table_index(size_t i) const {
  int32_t index = 0;
  for (size_t k = 0; k < i && k < symbols.size(); ++k) index += 1 + static_cast<int32_t>(symbols[k].aux.size());
  return index;
}

const Symbol* File::symbol_at_index(int32_t index) const {
  int32_t at = 0;
  for (const Symbol& s : symbols) {
    if (at == index) return &s;
    at += 1 + static_cast<int32_t>(s.aux.size());
    if (at > index) return nullptr;
  }
  return nullptr;
}

SymbolIndex::SymbolIndex(const File& file) {
  for (const Symbol& s : file.symbols) {
    by_index_.push_back(&s);
    by_index_.resize(by_index_.size() + s.aux.size(), nullptr);
  }
}

const Symbol* File::find_symbol(std::string_view name) const {
  for (const Symbol& s : symbols) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace c30::coff
