// A program in three files, each assembled on its own, linked with a command
// file, and checked word by word (words worked out by hand from c30-facts.md
// §4.4/§4.7 and the placement the command file asks for).
#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/object_writer.hpp"
#include "link/linker.hpp"

namespace {

c30::coff::File object(const char* source, const char* name) {
  auto r = c30::as::assemble_source(source, name, {});
  for (const auto& d : r.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(r.ok());
  return c30::as::to_coff(r.program);
}

const c30::coff::Section& section(const c30::coff::File& f, const std::string& name) {
  for (const auto& s : f.sections) {
    if (s.name == name) return s;
  }
  FAIL("no section " << name);
  return f.sections.front();
}

}  // namespace

TEST_CASE("three objects linked by a command file, word by word", "[link][multifile]") {
  const auto a = object(R"(
        .global start, helper, table
        .text
start:  call  helper          ; R_REL24 into b.obj
        ldp   table           ; R_PARTMS8 into c.obj
        ldi   @table, r0      ; R_PARTLS16
        callu helper          ; R_PCRWORD across objects
        br    $               ; R_REL24 to its own section
)", "a.asm");
  const auto b = object(R"(
        .global helper
        .text
helper: ldi   5, r1
        rets
)", "b.asm");
  const auto c = object(R"(
        .global table
        .data
table:  .word 1, 2, table     ; R_RELLONG
)", "c.asm");
  c30::link::Options opt;
  opt.command_file = R"(
MEMORY {
  PROG: origin = 0x1000, length = 0x100
  RAM1: origin = 0x809C00, length = 0x400
}
SECTIONS {
  .text: > PROG
  .data: > RAM1
}
)";
  auto l = c30::link::link({{"a.obj", a}, {"b.obj", b}, {"c.obj", c}}, opt);
  for (const auto& d : l.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(l.executable);
  const auto& text = section(*l.executable, ".text");
  const auto& data = section(*l.executable, ".data");
  CHECK(text.run_address == 0x1000u);
  // a.obj's five words at 0x1000-0x1004, b.obj's two at 0x1005: helper = 0x1005.
  const std::vector<uint32_t> want_text = {
      0x62001005,  // CALL 0x001005
      0x50700080,  // LDP: bits 23-16 of 0x809C00
      0x08209C00,  // LDI @0x9C00,R0
      0x72000001,  // CALLU: 0x1005 - (0x1003 + 1) = 1
      0x60001004,  // BR 0x001004
      0x08610005,  // LDI 5,R1
      0x78800000,  // RETSU
  };
  CHECK(text.data == want_text);
  CHECK(data.run_address == 0x809C00u);
  CHECK(data.data == std::vector<uint32_t>{1, 2, 0x809C00});
  CHECK(l.executable->optional_header->entry == 0x1000u);
}
