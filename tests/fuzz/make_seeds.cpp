// Writes the seed corpora of the COFF, decoder and encoder fuzz targets:
//
//   c30_fuzz_seeds <corpus dir>   ->  <dir>/coff/*.coff, <dir>/decode/*.bin, <dir>/encode/*.bin
//
// COFF seeds are files written by c30::coff::write from small hand-built
// programs (plus a big-endian COFF1 and a COFF0 file built byte by byte, as the
// reader also accepts those), and truncated or corrupted variants of them.
// Decoder seeds are the GNU-as-verified (✔) words of c30-facts.md §4, one
// little-endian 4-byte file each; encoder seeds are the same words decoded and
// laid out as fuzz_encode.cpp reads them (row, condition, operands).
// The checked-in corpora were made with this and then minimised by the fuzzer
// (docs/reliability.md); re-run it only to rebuild them from scratch.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coff/coff.hpp"
#include "coff/line_info.hpp"
#include "isa/decoder.hpp"
#include "isa/instruction_table.hpp"

namespace coff = c30::coff;
namespace fs = std::filesystem;

namespace {

// c30-facts.md §4: the ✔ (verified with GNU as -m30) instruction words.
constexpr uint32_t kVerifiedWords[] = {
    0x00020001, 0x00810001, 0x00C02301, 0x01251234, 0x01E00000, 0x0262FFFF, 0x02E3FFFF, 0x03E4FFFD, 0x04E80005,
    0x05620400, 0x05E3FFFB, 0x07410005, 0x07C2C100, 0x08000010, 0x08000011, 0x0800001B, 0x08200000, 0x0860FFFF,
    0x086FFFFF, 0x08A10010, 0x09E00001, 0x0B820002, 0x0C800000, 0x0CC02101, 0x0D830003, 0x0E230000, 0x0EA40000,
    0x0F250000, 0x0FA60000, 0x10670001, 0x11E10001, 0x12610001, 0x12E1FFFF, 0x1361FFFF, 0x139B0009, 0x13FB000A,
    0x14210100, 0x1441C000, 0x14C1C000, 0x15410803, 0x15C1C000, 0x17020001, 0x1B200020, 0x1B40C000, 0x20830201,
    0x21020201, 0x2123C101, 0x214302C0, 0x2160C2C9, 0x2162C1C0, 0x2163C1C0, 0x22830201, 0x23800201, 0x27030201,
    0x50700000, 0x50700080, 0x60123456, 0x61123456, 0x62123456, 0x64123456, 0x66000000, 0x68000000, 0x68050001,
    0x6A00FFF9, 0x6A20FFF6, 0x6CC60000, 0x6E40FFDD, 0x6EA0FFDA, 0x70050001, 0x74000025, 0x7405003B, 0x78000000,
    0x78060000, 0x78800000, 0x78850000, 0x802CC1C0, 0x8525C0C1, 0x862CC1C0, 0x8725C0C1, 0x8CECC1C0, 0xC0422120,
    0xC4502120, 0xC842C1C0, 0xCC5AC1C0, 0xD25AC1C0, 0xEA5AC1C0,
};

void save(const fs::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
}

void put_le(std::vector<uint8_t>& b, uint32_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// A two-instruction object: .text only, no symbols (the smallest useful file).
coff::File minimal() {
  coff::File f;
  f.flags = coff::kLittleEndian | coff::kNoLineNumbers;
  coff::Section t;
  t.name = ".text";
  t.flags = coff::kStyText;
  t.data = {0x08200000, 0x0C800000};  // ldi @0,r0 / nop
  t.size = 2;
  f.sections = {t};
  return f;
}

// An assembler-style object: .text with relocations and line numbers, .data,
// .bss, a long section name, symbols (one with an aux entry, long names, an
// external) and no optional header.
coff::File object() {
  coff::File f;
  f.timestamp = 0x12345678;
  coff::Section text;
  text.name = ".text";
  text.flags = coff::kStyText;
  text.data = {0x50700000, 0x08200000, 0x62000000, 0x6A00FFFF, 0x0C800000};  // ldp x / ldi @x,r0 / call f / bu $ / nop
  text.size = 5;
  text.relocations = {{0, 4, coff::kRelPartMs8}, {1, 4, coff::kRelPartLs16}, {2, 6, coff::kRelRel24}};
  text.line_numbers = {{2, 0}, {1, 3}, {3, 5}};
  coff::Section data;
  data.name = ".data";
  data.flags = coff::kStyData;
  data.data = {0x00000000, 0x01490FDB, 0xDEADBEEF};
  data.size = 3;
  data.relocations = {{0, 4, coff::kRelLong}};
  coff::Section bss;
  bss.name = ".bss";
  bss.flags = coff::kStyBss;
  bss.size = 16;
  coff::Section tables;
  tables.name = ".coefficient_tables";
  tables.flags = coff::kStyData;
  tables.data = {0x3F800000};
  tables.size = 1;
  f.sections = {text, data, bss, tables};
  coff::Symbol file_sym{".file", 0, coff::kSectionDebug, 0, coff::kClassFile, {}, {}};
  file_sym.aux.push_back({});
  std::memcpy(file_sym.aux[0].data(), "prog.asm", 8);
  f.symbols = {file_sym,
               {".text", 0, 1, 0, coff::kClassStatic, {}, {}},
               {".data", 0, 2, 0, coff::kClassStatic, {}, {}},
               {"table_of_coefficients", 0, 4, 0, coff::kClassExternal, {}, {}},
               {"main", 0, 1, 0, coff::kClassExternal, {}, {}},
               {"_external_function", 0, coff::kSectionUndefined, 0, coff::kClassExternal, {}, {}},
               {"CONST", 0x1234, coff::kSectionAbsolute, 0, coff::kClassStatic, {}, {}}};
  return f;
}

// A linked executable: optional header, placed sections, no relocations.
coff::File executable() {
  coff::File f;
  f.flags = coff::kLittleEndian | coff::kExecutable | coff::kRelocsStripped | coff::kNoLineNumbers;
  coff::Section vectors;
  vectors.name = "vectors";
  vectors.flags = coff::kStyData;
  vectors.data = {0x00000040};
  vectors.size = 1;
  coff::Section text;
  text.name = ".text";
  text.flags = coff::kStyText;
  text.load_address = text.run_address = 0x40;
  text.data = {0x08700080, 0x086FFFFF, 0x60000040};  // ldi 0x80,dp... / ldi -1,ar7 / br 0x40
  text.size = 3;
  coff::Section bss;
  bss.name = ".bss";
  bss.flags = coff::kStyBss;
  bss.load_address = bss.run_address = 0x809800;
  bss.size = 0x100;
  coff::Section copy;
  copy.name = ".cinit";
  copy.flags = coff::kStyCopy;
  copy.load_address = copy.run_address = 0x50;
  copy.data = {1, 0x809800, 7};
  copy.size = 3;
  f.sections = {vectors, text, bss, copy};
  f.symbols = {{"_c_int00", 0x40, 2, 0, coff::kClassExternal, {}, {}}};
  coff::OptionalHeader h;
  h.text_size = 12;
  h.data_size = 4;
  h.bss_size = 0x400;
  h.entry = 0x40;
  h.text_start = 0x40;
  f.optional_header = h;
  return f;
}

// An executable with source-line information (docs/coff.md): .file with a
// long name, a function with its aux entry, .bf/.ef, and its line entries.
coff::File with_lines() {
  coff::File f = executable();
  f.flags &= static_cast<uint16_t>(~coff::kNoLineNumbers);
  f.symbols.clear();
  f.symbols.push_back(coff::file_symbol("a_long_directory/loop.c"));
  f.symbols.push_back({"_main", 0x40, 2, coff::kTypeFunction, coff::kClassExternal, {coff::function_aux(3)}, {}});
  f.symbols.push_back({".bf", 0x40, 2, 0, coff::kClassFunction, {coff::line_aux(12)}, {}});
  f.symbols.push_back({".ef", 0x43, 2, 0, coff::kClassFunction, {coff::line_aux(14)}, {}});
  coff::link_debug_symbols(f);
  f.sections[1].line_numbers = {{2, 0}, {0x40, 1}, {0x41, 3}, {0x42, 2}};
  return f;
}

// COFF1 written by a big-endian host: 22-byte header, one 40-byte section header.
std::vector<uint8_t> big_endian_coff1() {
  std::vector<uint8_t> b(22 + 40 + 8, 0);
  auto be16 = [&](size_t o, uint16_t v) { b[o] = static_cast<uint8_t>(v >> 8); b[o + 1] = static_cast<uint8_t>(v); };
  auto be32 = [&](size_t o, uint32_t v) { be16(o, static_cast<uint16_t>(v >> 16)); be16(o + 2, static_cast<uint16_t>(v)); };
  be16(0, coff::kMagicCoff1);
  be16(2, 1);
  be16(18, coff::kBigEndian);
  be16(20, coff::kTargetC30);
  std::memcpy(&b[22], ".data", 5);
  be32(22 + 16, 2);   // two words
  be32(22 + 20, 62);  // at byte 62
  be16(22 + 36, coff::kStyData);
  be32(62, 0x01020304);
  be32(66, 0x0C800000);
  return b;
}

// COFF0: the magic is the target id, a 20-byte header, 40-byte sections, 10-byte relocations.
std::vector<uint8_t> coff0() {
  std::vector<uint8_t> b;
  put_le(b, coff::kTargetC30, 2);
  put_le(b, 1, 2);        // one section
  put_le(b, 0, 4);        // timestamp
  put_le(b, 20 + 40 + 4 + 10, 4);  // symbol table
  put_le(b, 1, 4);        // one symbol
  put_le(b, 0, 2);        // no optional header
  put_le(b, coff::kLittleEndian, 2);
  const char name[8] = {'.', 't', 'e', 'x', 't', 0, 0, 0};
  b.insert(b.end(), name, name + 8);
  put_le(b, 0, 4);        // paddr
  put_le(b, 0, 4);        // vaddr
  put_le(b, 1, 4);        // size: one word
  put_le(b, 60, 4);       // data at 60
  put_le(b, 64, 4);       // relocations at 64
  put_le(b, 0, 4);        // no line numbers
  put_le(b, 1, 2);        // one relocation
  put_le(b, 0, 2);
  put_le(b, coff::kStyText, 2);
  put_le(b, 0, 2);
  put_le(b, 0x62000000, 4);                   // call sym
  put_le(b, 0, 4);                            // r_vaddr
  put_le(b, 0, 2);                            // r_symndx (16 bits in COFF0)
  put_le(b, 0, 2);                            // r_disp
  put_le(b, coff::kRelRel24, 2);              // r_type
  const char sym[8] = {'_', 'f', 0, 0, 0, 0, 0, 0};
  b.insert(b.end(), sym, sym + 8);
  put_le(b, 0, 4);        // value
  put_le(b, 0, 2);        // undefined
  put_le(b, 0, 2);        // type
  b.push_back(coff::kClassExternal);
  b.push_back(0);
  return b;
}

void make_coff(const fs::path& dir) {
  fs::create_directories(dir);
  const std::vector<uint8_t> mini = coff::write(minimal());
  const std::vector<uint8_t> obj = coff::write(object());
  const std::vector<uint8_t> exe = coff::write(executable());
  save(dir / "minimal.coff", mini);
  save(dir / "object.coff", obj);
  save(dir / "executable.coff", exe);
  save(dir / "big_endian_coff1.coff", big_endian_coff1());
  save(dir / "coff0.coff", coff0());
  save(dir / "with_lines.coff", coff::write(with_lines()));

  // Truncations: inside the file header, inside the section table, inside the
  // raw data, inside the symbol table, and the string table's last byte.
  for (size_t cut : {size_t{10}, size_t{21}, size_t{60}, obj.size() / 2, obj.size() - 30, obj.size() - 1}) {
    save(dir / ("object_cut_" + std::to_string(cut) + ".coff"), std::vector<uint8_t>(obj.begin(), obj.begin() + cut));
  }
  // Corruptions of single fields.
  auto corrupt = [&](const std::string& name, const std::vector<uint8_t>& base, size_t offset, std::vector<uint8_t> bytes) {
    std::vector<uint8_t> b = base;
    for (size_t i = 0; i < bytes.size() && offset + i < b.size(); ++i) b[offset + i] = bytes[i];
    save(dir / (name + ".coff"), b);
  };
  corrupt("bad_magic", mini, 0, {0x4C, 0x01});
  corrupt("bad_target", mini, 20, {0x66, 0x00});
  corrupt("many_sections", obj, 2, {0xFF, 0xFF});
  corrupt("symptr_past_end", obj, 8, {0xF0, 0xFF, 0xFF, 0x7F});
  corrupt("nsyms_huge", obj, 12, {0xFF, 0xFF, 0xFF, 0x0F});
  corrupt("opthdr_short", exe, 16, {0x10, 0x00});
  corrupt("section_size_huge", obj, 22 + 16, {0xFF, 0xFF, 0xFF, 0x3F});
  corrupt("data_ptr_past_end", obj, 22 + 20, {0x00, 0x00, 0x01, 0x00});
  corrupt("nreloc_huge", obj, 22 + 32, {0xFF, 0xFF, 0x00, 0x00});
  corrupt("string_offset_bad", obj, obj.size() - 4, {0xFF});
  const auto le32 = [&](size_t o) {
    return static_cast<uint32_t>(obj[o] | obj[o + 1] << 8 | obj[o + 2] << 16 | static_cast<uint32_t>(obj[o + 3]) << 24);
  };
  const size_t strings = le32(8) + 18 * size_t{le32(12)};  // the string table follows the symbols
  corrupt("string_table_length_bad", obj, strings, {0xFF, 0xFF, 0x00, 0x00});
}

void make_words(const fs::path& decode_dir, const fs::path& encode_dir) {
  fs::create_directories(decode_dir);
  fs::create_directories(encode_dir);
  for (uint32_t w : kVerifiedWords) {
    char name[32];
    std::snprintf(name, sizeof name, "%08X.bin", static_cast<unsigned>(w));
    std::vector<uint8_t> word;
    put_le(word, w, 4);
    save(decode_dir / name, word);

    const c30::isa::DecodedInstruction d = c30::isa::decode(w);
    if (!d.legal()) {
      std::fprintf(stderr, "warning: verified word %08X does not decode (%s)\n", static_cast<unsigned>(w),
                   c30::isa::describe_illegal(d).c_str());
      continue;
    }
    std::vector<uint8_t> enc;
    put_le(enc, static_cast<uint32_t>(c30::isa::row_index(*d.row)), 2);
    enc.push_back(d.operands.condition);
    enc.push_back(0);  // the row's own operand count
    for (const auto& op : d.operands.all()) {
      enc.push_back(static_cast<uint8_t>(op.type));
      enc.push_back(op.reg);
      enc.push_back(op.mod);
      enc.push_back(op.ar);
      enc.push_back(op.displacement);
      put_le(enc, op.value, 4);
    }
    save(encode_dir / name, enc);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <corpus dir>\n", argv[0]);
    return 2;
  }
  const fs::path root = argv[1];
  make_coff(root / "coff");
  make_words(root / "decode", root / "encode");
  std::printf("seeds written under %s\n", root.c_str());
  return 0;
}
