// The object file (sections, symbols, relocations per link/linker.hpp),
// directives, includes, the listing layout, and assemble -> link -> words.
#include <catch2/catch.hpp>

#include "asm/fuzz.hpp"
#include "asm/listing.hpp"
#include "asm/object_writer.hpp"
#include "asm_test_util.hpp"
#include "coff/coff.hpp"
#include "link/linker.hpp"

using namespace c30::as;
namespace coff = c30::coff;

namespace {

const coff::Symbol& symbol(const coff::File& f, const std::string& name) {
  const coff::Symbol* s = f.find_symbol(name);
  INFO(name);
  REQUIRE(s != nullptr);
  return *s;
}

const coff::Section& section(const coff::File& f, const std::string& name) {
  for (const auto& s : f.sections) {
    if (s.name == name) return s;
  }
  FAIL("no section " << name);
  return f.sections.front();
}

}  // namespace

TEST_CASE("object: sections, flags, symbols and relocations", "[asm][object]") {
  const Result r = test::assemble_text(
      "        .global start, table\n"
      "        .ref    ext\n"
      "start:  ldi     @ext,r0\n"
      "local:  br      local\n"
      "        call    ext\n"
      "        .data\n"
      "table:  .word   start, ext+4\n"
      "        .bss    buf,8\n"
      "        .sect   \"vectors\"\n"
      "        .word   start\n"
      "stack   .usect  \".stack\",0x40,16\n"
      "LIMIT   .set    100\n");
  INFO(test::diagnostics_text(r));
  REQUIRE(r.ok());
  const coff::File f = to_coff(r.program);
  CHECK(f.version == 2);
  CHECK(f.flags == (coff::kLittleEndian | coff::kNoLineNumbers));
  REQUIRE(f.sections.size() == 5);
  CHECK(f.sections[0].name == ".text");
  CHECK(f.sections[0].flags == coff::kStyText);
  CHECK(f.sections[0].size == 3);
  CHECK(f.sections[1].name == ".data");
  CHECK(f.sections[1].flags == coff::kStyData);
  CHECK(f.sections[2].name == ".bss");
  CHECK(f.sections[2].flags == coff::kStyBss);
  CHECK(f.sections[2].size == 8);
  CHECK(f.sections[2].data.empty());
  CHECK(f.sections[3].name == "vectors");
  CHECK(f.sections[4].name == ".stack");
  CHECK(f.sections[4].flags == (coff::kStyBss | (4u << 8)));  // 2^4 = 16-word alignment
  CHECK(f.sections[4].size == 0x40);
  for (const auto& s : f.sections) CHECK(s.run_address == 0);

  CHECK(symbol(f, "start").storage_class == coff::kClassExternal);
  CHECK(symbol(f, "start").section == 1);
  CHECK(symbol(f, "local").storage_class == coff::kClassStatic);
  CHECK(symbol(f, "local").value == 1);
  CHECK(symbol(f, "table").section == 2);
  CHECK(symbol(f, "buf").section == 3);
  CHECK(symbol(f, "stack").section == 5);
  CHECK(symbol(f, "ext").section == coff::kSectionUndefined);
  CHECK(symbol(f, "ext").storage_class == coff::kClassExternal);
  CHECK(symbol(f, "LIMIT").section == coff::kSectionAbsolute);
  CHECK(symbol(f, "LIMIT").value == 100);
  CHECK(symbol(f, ".text").storage_class == coff::kClassStatic);

  // Relocations name the label's own symbol; the field holds the addend.
  const auto& text = f.sections[0];
  REQUIRE(text.relocations.size() == 3);
  CHECK(text.data[0] == 0x08200000);  // ldi @ext,r0 (§4.10)
  CHECK(text.relocations[0].type == coff::kRelPartLs16);
  CHECK(f.symbol_at_index(text.relocations[0].symbol)->name == "ext");
  CHECK(text.data[1] == 0x60000000);
  CHECK(text.relocations[1].type == coff::kRelRel24);
  CHECK(f.symbol_at_index(text.relocations[1].symbol)->name == "local");
  CHECK(text.relocations[2].type == coff::kRelRel24);
  const auto& data = f.sections[1];
  CHECK(data.data == std::vector<uint32_t>{0, 4});
  CHECK(data.relocations[0].type == coff::kRelLong);
  CHECK(f.symbol_at_index(data.relocations[1].symbol)->name == "ext");

  // Survives the COFF writer and reader.
  const auto bytes = coff::write(f);
  const auto back = coff::read(bytes);
  REQUIRE(back.file);
  CHECK(back.file->sections.size() == 5);
  CHECK(back.file->sections[0].data == text.data);
  CHECK(back.file->find_symbol("LIMIT")->value == 100);
}

TEST_CASE("assemble then link: every relocation type resolves as linker.hpp says", "[asm][object][link]") {
  const Result r = test::assemble_text(
      "        .global start\n"
      "start:  ldp     value\n"
      "        ldi     @value,r0\n"
      "        ldi     value+1,r1\n"
      "        br      there\n"
      "        b       there\n"
      "        bud     start\n"
      "        callu   far\n"
      "there:  nop\n"
      "        .data\n"
      "value:  .word   there, value\n"
      "        .sect   \"far\"\n"
      "far:    rets\n");
  INFO(test::diagnostics_text(r));
  REQUIRE(r.ok());
  c30::link::Result linked = c30::link::link({{"test.obj", to_coff(r.program)}}, {});
  std::string diagnostics;
  for (const auto& d : linked.diagnostics.all()) diagnostics += c30::format_diagnostic(d) + "\n";
  INFO(diagnostics);
  REQUIRE(linked.executable);
  const coff::File& exe = *linked.executable;
  const coff::Section& text = section(exe, ".text");
  const coff::Section& data = section(exe, ".data");
  const uint32_t t = text.run_address, d = data.run_address, there = t + 7;
  const uint32_t far = section(exe, "far").run_address;
  REQUIRE(text.data.size() == 8);
  CHECK(text.data[0] == (0x50700000u | ((d >> 16) & 0xFF)));            // R_PARTMS8
  CHECK(text.data[1] == (0x08200000u | (d & 0xFFFF)));                  // R_PARTLS16
  CHECK(text.data[2] == (0x08210000u | ((d + 1) & 0xFFFF)));            // R_PARTLS16 with addend
  CHECK(text.data[3] == (0x60000000u | there));                         // R_REL24
  CHECK(text.data[4] == 0x6A000002u);                                   // same section: resolved by c30as
  CHECK(text.data[5] == 0x6A20FFF8u);                                   // 0 - (5 + 3)
  CHECK(text.data[6] == (0x72000000u | ((far - (t + 6 + 1)) & 0xFFFF)));  // R_PCRWORD across sections
  CHECK(data.data == std::vector<uint32_t>{there, d});                  // R_RELLONG
}

TEST_CASE("directives", "[asm][object]") {
  const Result r = test::assemble_text(
      "N       .set    4\n"
      "        .equ    M, N*2\n"
      "K       .equ    L+1\n"            // forward .equ
      "L       .set    M\n"
      "        .word   N, M, K, L, $\n"
      "        .space  2\n"
      "        .align  8\n"
      "a:      .word   a-0\n"
      "        .int    -1\n"
      "        .long   0xFFFFFFFF\n"
      "        .string \"AB\", 10\n"
      "        .ldouble 0.1\n"
      "        .float  -4.0, 1\n"
      "        .end\n"
      "        .word   99\n");
  INFO(test::diagnostics_text(r));
  REQUIRE(r.ok());
  const auto w = test::words_of(r);
  const std::vector<uint32_t> expected = {4, 8, 9, 8, 4, 0, 0, 0,         // 5 words, .space 2, pad to 8
                                          8, 0xFFFFFFFF, 0xFFFFFFFF,      // a = 8 (relocatable: field 0)
                                          'A', 'B', 10,                   // .string one character per word
                                          0xFC4CCCCC, 0x4CCCCCCD,         // .ldouble 0.1 (§2.2)
                                          0x01800000, 0x00000000};        // .float
  CHECK(w[4] == 4);  // $ at offset 4
  CHECK(r.program.sections[0].alignment == 8);
  REQUIRE(w.size() == expected.size());
  for (std::size_t i = 0; i < w.size(); ++i) {
    INFO(i);
    if (i != 4 && i != 8) CHECK(w[i] == expected[i]);
  }
  CHECK(w[8] == 0);  // a-0 is relocatable 'a' + 0: the field holds the addend
}

TEST_CASE(".copy/.include: relative paths, -I, listing marks", "[asm][object]") {
  Options options;
  options.include_dirs = {"inc"};
  const Result r = test::assemble_files({{"src/main.asm", " nop\n .copy \"part.asm\"\n .include common.asm\n nop\n"},
                                         {"src/part.asm", " ldi 1,r0\n"},
                                         {"inc/common.asm", " ldi 2,r0\n"}},
                                        options);
  INFO(test::diagnostics_text(r));
  REQUIRE(r.ok());
  CHECK(test::words_of(r) == std::vector<uint32_t>{0x0C800000, 0x08600001, 0x08600002, 0x0C800000});
  const std::string listing = render_listing(r.program);
  CHECK(listing.find("    1+ 000001 08600001   ldi 1,r0\n") != std::string::npos);
}

TEST_CASE("listing: exact layout", "[asm][object]") {
  const Result r = test::assemble_text(
      "        .title  \"demo\"\n"
      "* comment\n"
      "start:  ldi     5,r0\n"
      "        mpyf3   *ar0,*ar1,r0\n"
      "||      addf3   r4,r5,r2\n"
      "        .word   1,start\n"
      "        .nolist\n"
      "        nop\n"
      "        .list\n"
      "        .bss    x,2\n");
  REQUIRE(r.ok());
  CHECK(render_listing(r.program) ==
        "c30as listing of test.asm: demo\n"
        "\n"
        " LINE  OFFSET WORD       SOURCE\n"
        "    1  000000                   .title  \"demo\"\n"
        "    2                   * comment\n"
        "    3  000000 08600005  start:  ldi     5,r0\n"
        "    4  000001 802CC1C0          mpyf3   *ar0,*ar1,r0\n"
        "    5                   ||      addf3   r4,r5,r2\n"
        "    6  000002 00000001          .word   1,start\n"
        "       000003 00000000'\n"
        "    9  000005                   .list\n"
        "   10  000005                   .bss    x,2\n");
}

TEST_CASE("absolute mode and assemble_line", "[asm][object]") {
  Options options;
  options.absolute_origin = 0x809800;
  const Result r = test::assemble_text("loop: nop\n b loop\n ldi loop,r0\n ldp loop\n br $\n", options);
  REQUIRE(r.ok());
  CHECK(test::words_of(r) == std::vector<uint32_t>{0x0C800000, 0x6A00FFFE, 0x08209800, 0x50700080, 0x61000000 - 0x01000000 + 0x809804});
  CHECK(assemble_line("bu 0x809800", 0x809801).words == std::vector<uint32_t>{0x6A00FFFE});
  CHECK(assemble_line("br $", 0x123).words == std::vector<uint32_t>{0x60000123});
  CHECK(assemble_line("ldi x,r0", 0).error.find("'x' is not defined") == std::string::npos);  // a warning, not an error
  CHECK(assemble_line("ldi 70000,r0", 0).error ==
        "<line>:1:5: error: immediate 70000 is out of range for LDI's source (signed: -32768..65535)");
}

TEST_CASE("fuzz entry point survives hostile input", "[asm][object]") {
  const char* inputs[] = {"", "\n\n", "||", " .copy fuzz.asm", "* x\n||\n a: .set a\n", " .space 0xFFFFFF\n .align 0x8000",
                          " mpyf3 *ar0,*ar1,r0 ||", " ldi ((((((((1,r0", "\"", " .word 1<<63, -9223372036854775807-1",
                          " .float 1e999, -1e999, 1e-999", "x .usect \"s\",1\n .sect \"s\"", "\xff\xfe\x00"};
  for (const char* in : inputs) {
    INFO(in);
    CHECK(fuzz_assemble(reinterpret_cast<const uint8_t*>(in), std::string_view(in).size()) == 0);
  }
}
