// The COFF model, writer and reader: round trips, the byte layout GNU's tools
// produce (c30-facts.md §7.2 ✔ header), and malformed files rejected with the
// offending offset and never a crash.
#include <catch2/catch.hpp>

#include <cstring>
#include <random>

#include "coff/coff.hpp"

namespace coff = c30::coff;

namespace {

coff::File sample() {
  coff::File f;
  f.timestamp = 0x12345678;
  coff::Section text;
  text.name = ".text";
  text.load_address = text.run_address = 0x40;
  text.data = {0x60000042, 0x0C800000, 0x6A00FFFF};
  text.size = 3;
  text.flags = coff::kStyText;
  text.relocations = {{0x40, 1, coff::kRelRel24}};
  text.line_numbers = {{0, 0}, {0x41, 7}};
  coff::Section bss;
  bss.name = ".bss";
  bss.run_address = bss.load_address = 0x809800;
  bss.size = 16;
  bss.flags = coff::kStyBss;
  coff::Section long_name;
  long_name.name = ".a_section_name_longer_than_8";
  long_name.size = 1;
  long_name.data = {0xDEADBEEF};
  long_name.flags = coff::kStyData;
  f.sections = {text, bss, long_name};
  coff::Symbol file_sym{".file", 0, coff::kSectionDebug, 0, coff::kClassFile, {}, {}};
  file_sym.aux.push_back({});
  file_sym.aux[0][0] = 'a';
  file_sym.file_name = "a";
  f.symbols = {file_sym, {"start", 0x40, 1, 0, coff::kClassExternal, {}, {}},
               {"a_rather_long_symbol_name", 0x809800, 2, 0, coff::kClassStatic, {}, {}},
               {"_ext", 0, coff::kSectionUndefined, 0, coff::kClassExternal, {}, {}}};
  f.optional_header = coff::OptionalHeader{};
  f.optional_header->entry = 0x40;
  return f;
}

coff::Section section_with(const std::string& name, std::vector<uint32_t> data) {
  coff::Section s;
  s.name = name;
  s.size = static_cast<uint32_t>(data.size());
  s.data = std::move(data);
  s.flags = coff::kStyData;
  return s;
}

uint32_t le32(const std::vector<uint8_t>& b, size_t o) {
  return b[o] | (b[o + 1] << 8) | (b[o + 2] << 16) | (static_cast<uint32_t>(b[o + 3]) << 24);
}

}  // namespace

TEST_CASE("write then read returns the same file", "[coff]") {
  const coff::File f = sample();
  const auto bytes = coff::write(f);
  const auto r = coff::read(bytes);
  REQUIRE(r.file);
  const coff::File& g = *r.file;
  CHECK(g.version == 2);
  CHECK(g.timestamp == 0x12345678u);
  REQUIRE(g.sections.size() == 3);
  CHECK(g.sections[0].name == ".text");
  CHECK(g.sections[0].data == f.sections[0].data);
  CHECK(g.sections[0].relocations.size() == 1);
  CHECK(g.sections[0].relocations[0].type == coff::kRelRel24);
  CHECK(g.sections[0].line_numbers.size() == 2);
  CHECK(g.sections[0].line_numbers[1].line == 7);
  CHECK(g.sections[1].data.empty());
  CHECK(g.sections[1].size == 16u);
  CHECK_FALSE(g.sections[1].loadable());
  CHECK(g.sections[2].name == ".a_section_name_longer_than_8");
  REQUIRE(g.symbols.size() == 4);
  CHECK(g.symbols[0].aux.size() == 1);
  CHECK(g.symbols[0].aux[0][0] == 'a');
  CHECK(g.symbols[2].name == "a_rather_long_symbol_name");
  CHECK(g.table_index(1) == 2);  // the aux entry takes a slot
  CHECK(g.symbol_at_index(2)->name == "start");
  CHECK(g.symbol_at_index(1) == nullptr);
  // The index built once (the linker's and c30dis's lookup per relocation) says the same for every slot.
  const coff::SymbolIndex index(g);
  for (int32_t i = -2; i < g.table_index(g.symbols.size()) + 3; ++i) {
    INFO(i);
    CHECK(index.at(i) == g.symbol_at_index(i));
  }
  CHECK(g.find_symbol("_ext")->section == coff::kSectionUndefined);
  REQUIRE(g.optional_header);
  CHECK(g.optional_header->entry == 0x40u);
  CHECK(coff::write(g) == bytes);  // and writing it again is byte-identical
}

TEST_CASE("file header bytes match GNU's layout", "[coff]") {
  // c30-facts.md §7.2 ✔: C2 00 | nscns | timdat | symptr | nsyms | opthdr | flags | 93 00
  coff::File f;
  f.flags = coff::kLittleEndian | coff::kNoLineNumbers;
  coff::Section t;
  t.name = ".text";
  t.size = 2;
  t.data = {1, 2};
  f.sections = {t};
  const auto b = coff::write(f);
  CHECK(b[0] == 0xC2);
  CHECK(b[1] == 0x00);
  CHECK(b[2] == 1);
  CHECK(b[16] == 0);  // no optional header
  CHECK((b[18] | (b[19] << 8)) == 0x0104);
  CHECK(b[20] == 0x93);
  CHECK(b[21] == 0x00);
  // Section header at 22: size in words at +16, raw data pointer at +20.
  CHECK(le32(b, 22 + 16) == 2u);
  const uint32_t data = le32(b, 22 + 20);
  CHECK(data == 22u + 48u);
  CHECK(le32(b, data) == 1u);
  CHECK(le32(b, data + 4) == 2u);
}

TEST_CASE("big-endian and COFF0/COFF1 headers are read", "[coff]") {
  // A minimal COFF1 file written by a big-endian host: header (22) + one 40-byte section.
  std::vector<uint8_t> b(22 + 40 + 4, 0);
  auto be16 = [&](size_t o, uint16_t v) { b[o] = static_cast<uint8_t>(v >> 8); b[o + 1] = static_cast<uint8_t>(v); };
  auto be32 = [&](size_t o, uint32_t v) { be16(o, static_cast<uint16_t>(v >> 16)); be16(o + 2, static_cast<uint16_t>(v)); };
  be16(0, coff::kMagicCoff1);
  be16(2, 1);
  be16(18, coff::kBigEndian);
  be16(20, coff::kTargetC30);
  std::memcpy(&b[22], ".data", 5);
  be32(22 + 16, 1);      // one word
  be32(22 + 20, 62);     // data at 62
  be16(22 + 36, coff::kStyData);
  be32(62, 0x01020304);
  auto r = coff::read(b);
  REQUIRE(r.file);
  CHECK(r.file->version == 1);
  CHECK(r.file->sections[0].name == ".data");
  CHECK(r.file->sections[0].data == std::vector<uint32_t>{0x01020304});

  // COFF0: the magic is the target id, 20-byte header, 10-byte relocations.
  std::vector<uint8_t> c(20 + 40, 0);
  c[0] = 0x93;
  c[2] = 1;
  std::memcpy(&c[20], ".text", 5);
  auto r0 = coff::read(c);
  REQUIRE(r0.file);
  CHECK(r0.file->version == 0);
}

TEST_CASE("malformed files are rejected with an offset", "[coff]") {
  const auto good = coff::write(sample());
  SECTION("bad magic") {
    auto b = good;
    b[0] = 0x4D;
    b[1] = 0x5A;
    auto r = coff::read(b);
    CHECK_FALSE(r.file);
    CHECK(r.error.message.find("bad magic") != std::string::npos);
    CHECK(r.error.offset == 0u);
  }
  SECTION("wrong target") {
    auto b = good;
    b[20] = 0x99;
    auto r = coff::read(b);
    CHECK_FALSE(r.file);
    CHECK(r.error.offset == 20u);
  }
  SECTION("section table beyond EOF") {
    auto b = good;
    b[2] = 0xFF;
    b[3] = 0x7F;
    auto r = coff::read(b);
    CHECK_FALSE(r.file);
    CHECK(r.error.message.find("section table") != std::string::npos);
  }
  SECTION("section size that overflows") {
    auto b = good;
    const size_t size_field = 22 + 28 + 16;
    b[size_field] = b[size_field + 1] = b[size_field + 2] = b[size_field + 3] = 0xFF;
    auto r = coff::read(b);
    CHECK_FALSE(r.file);
    CHECK(r.error.offset == size_field);
  }
  SECTION("symbol count beyond EOF") {
    auto b = good;
    b[12] = b[13] = b[14] = 0xFF;
    auto r = coff::read(b);
    CHECK_FALSE(r.file);
    CHECK(r.error.offset == 12u);
  }
  SECTION("relocation symbol index out of range") {
    auto b = good;
    const uint32_t relptr = le32(b, 22 + 28 + 24);
    b[relptr + 4] = 99;
    auto r = coff::read(b);
    CHECK_FALSE(r.file);
    CHECK(r.error.offset == relptr + 4u);
    CHECK(r.error.message.find("symbol index 99") != std::string::npos);
  }
}

TEST_CASE("every truncation and random corruption is an error or a file, never a crash", "[coff]") {
  const auto good = coff::write(sample());
  for (size_t n = 0; n < good.size(); ++n) {
    const std::vector<uint8_t> cut(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n));
    const auto r = coff::read(cut);
    if (!r.file) CHECK_FALSE(r.error.message.empty());
  }
  std::mt19937 rng(30);
  for (int i = 0; i < 20000; ++i) {
    auto b = good;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < flips; ++k) b[rng() % b.size()] = static_cast<uint8_t>(rng());
    const auto r = coff::read(b);
    if (!r.file) CHECK_FALSE(r.error.message.empty());
  }
}

TEST_CASE("empty names and long names without symbols survive a round trip", "[coff]") {
  // Found by fuzz_coff (docs/reliability.md K1, K2).
  coff::File f;
  coff::Section unnamed = section_with(".", {1});
  unnamed.name = "";
  coff::Section long_name = section_with(".a_very_long_section_name", {2});
  f.sections = {unnamed, long_name};
  auto r = coff::read(coff::write(f));
  REQUIRE(r.file);
  CHECK(r.file->sections[0].name.empty());
  CHECK(r.file->sections[1].name == ".a_very_long_section_name");
  f.symbols = {{"", 5, 1, 0, coff::kClassStatic, {}, {}}};
  auto r2 = coff::read(coff::write(f));
  REQUIRE(r2.file);
  CHECK(r2.file->symbols[0].name.empty());
}
