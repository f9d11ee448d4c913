// The linker carries line numbers into the executable: addresses move with
// their input section, function entries follow their symbols' new indices.
#include <catch2/catch.hpp>

#include "asm/assembler.hpp"
#include "asm/object_writer.hpp"
#include "coff/line_info.hpp"
#include "link/linker.hpp"

namespace coff = c30::coff;

namespace {

coff::File object(const char* source, const char* name) {
  auto r = c30::as::assemble_source(source, name, {});
  for (const auto& d : r.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(r.ok());
  return c30::as::to_coff(r.program);
}

// a.obj: start (no lines, 2 words), then _f with lines 5 and 6.
const char* kA = R"(
        .global start, _f
        .ref    _g
start:  call    _g
        br      $
        .file   "a.c"
        .func   _f
_f:
        .line   5
        ldi     1, r0
        .line   6
        rets
        .endfunc
)";
// b.obj: _g, lines 30 and 31, after a few symbols of its own.
const char* kB = R"(
        .global _g
x:      .set    5
        .file   "b.c"
        .func   _g
_g:
        .line   30
        ldi     x, r1
        nop
        .line   31
        rets
        .endfunc
)";

}  // namespace

TEST_CASE("line entries are relocated and renumbered into the executable", "[link][lines]") {
  auto result = c30::link::link({{"a.obj", object(kA, "a.asm")}, {"b.obj", object(kB, "b.asm")}}, {});
  for (const auto& d : result.diagnostics.all()) UNSCOPED_INFO(c30::format_diagnostic(d));
  REQUIRE(result.executable);
  // Through the file, as c30run sees it.
  const auto read = coff::read(coff::write(*result.executable));
  REQUIRE(read.file);
  CHECK((read.file->flags & coff::kNoLineNumbers) == 0);
  const auto decoded = coff::read_line_table(*read.file);
  INFO(decoded.error);
  REQUIRE(decoded.error.empty());
  const coff::LineTable& t = decoded.table;
  REQUIRE(t.functions.size() == 2);
  // Default map: .text at 0x40; a.obj's 4 words first, then b.obj's.
  CHECK(t.functions[0].name == "_f");
  CHECK(t.functions[0].start == 0x42);
  CHECK(t.files[t.functions[0].file] == "a.c");
  CHECK(t.functions[1].name == "_g");
  CHECK(t.functions[1].start == 0x44);
  CHECK(t.functions[1].end == 0x47);
  CHECK(t.files[t.functions[1].file] == "b.c");
  CHECK(t.at(0x43)->line == 6);
  CHECK(t.at(0x45)->line == 30);
  CHECK(t.at(0x46)->line == 31);
  CHECK(t.at(0x40) == nullptr);
  // The function symbols still are what the entries name.
  const coff::Symbol* g = read.file->find_symbol("_g");
  REQUIRE(g);
  CHECK(g->value == 0x44);
  CHECK(g->type == coff::kTypeFunction);
}

TEST_CASE("a line entry outside its input section is a link error", "[link][lines]") {
  coff::File a = object(kA, "a.asm");
  a.sections[0].line_numbers.back().address_or_symbol = 99;
  auto result = c30::link::link({{"a.obj", a}, {"b.obj", object(kB, "b.asm")}}, {});
  REQUIRE_FALSE(result.executable);
  std::string all;
  for (const auto& d : result.diagnostics.all()) all += d.message + "\n";
  CHECK_THAT(all, Catch::Contains("line-number entry at 0x63 lies outside the section"));
}
