// .file/.func/.line/.endfunc (docs/asm.md "Line information") -> COFF line
// entries, checked through write + read + decode, and the directives' errors.
#include <catch2/catch.hpp>

#include "asm/object_writer.hpp"
#include "asm_test_util.hpp"
#include "coff/line_info.hpp"

using namespace c30::as;
namespace coff = c30::coff;

namespace {

coff::LineTable lines_of(const Result& r) {
  INFO(test::diagnostics_text(r));
  REQUIRE(r.ok());
  const auto read = coff::read(coff::write(to_coff(r.program)));
  REQUIRE(read.file);
  const auto decoded = coff::read_line_table(*read.file);
  INFO(decoded.error);
  REQUIRE(decoded.error.empty());
  return decoded.table;
}

std::string first_error(const std::string& text) {
  const Result r = test::assemble_text(text);
  REQUIRE_FALSE(r.ok());
  return test::diagnostics_text(r);
}

}  // namespace

TEST_CASE("line directives become line entries at the code that follows them", "[asm][lines]") {
  const Result r = test::assemble_text(
      "        .global _f\n"
      "        nop                 ; offset 0: before the function, no line\n"
      "        .file   \"ctl.c\"\n"
      "        .func   _f\n"
      "_f:     push    ar3         ; 1: a prologue counts as the first line\n"
      "        .line   7\n"
      "        ldi     1, r0       ; 2\n"
      "        .line   8           ; no code: gives way to line 9\n"
      "        .line   9\n"
      "        addi    r0, r0      ; 3\n"
      "        .line   7\n"
      "        rets                ; 4\n"
      "        .line   12          ; no code before .endfunc: dropped\n"
      "        .endfunc\n"
      "        nop\n");
  const coff::LineTable t = lines_of(r);
  REQUIRE(t.files == std::vector<std::string>{"ctl.c"});
  REQUIRE(t.functions.size() == 1);
  CHECK(t.functions[0].name == "_f");
  CHECK(t.functions[0].start == 1);
  CHECK(t.functions[0].end == 5);
  CHECK(t.functions[0].first_line == 7);
  REQUIRE(t.entries.size() == 3);
  CHECK((t.entries[0].address == 1 && t.entries[0].line == 7));
  CHECK((t.entries[1].address == 3 && t.entries[1].line == 9));
  CHECK((t.entries[2].address == 4 && t.entries[2].line == 7));
  CHECK(t.at(2)->line == 7);
  CHECK(t.at(0) == nullptr);
  CHECK(t.at(5) == nullptr);
  CHECK(t.addresses(0, 7) == std::vector<uint32_t>{1, 4});
  // The function symbol is a function with the size in its aux entry; .file comes first.
  const coff::File obj = to_coff(r.program);
  CHECK(obj.symbols[0].storage_class == coff::kClassFile);
  const coff::Symbol* f = obj.find_symbol("_f");
  REQUIRE(f);
  CHECK(f->type == coff::kTypeFunction);
  CHECK((obj.flags & coff::kNoLineNumbers) == 0);
}

TEST_CASE("without line directives an object has no line entries", "[asm][lines]") {
  const Result r = test::assemble_text("        .global _f\n_f:     nop\n        rets\n");
  REQUIRE(r.ok());
  const coff::File obj = to_coff(r.program);
  for (const auto& s : obj.sections) CHECK(s.line_numbers.empty());
  CHECK((obj.flags & coff::kNoLineNumbers) != 0);
  CHECK(obj.find_symbol(".bf") == nullptr);
}

TEST_CASE("functions from two files keep their own .file", "[asm][lines]") {
  const Result r = test::assemble_text(
      "        .file \"a.c\"\n"
      "        .func _a\n_a:\n        .line 3\n        rets\n        .endfunc\n"
      "        .file \"b.h\"\n"
      "        .func _b\n_b:\n        .line 40\n        nop\n        rets\n        .endfunc\n");
  const coff::LineTable t = lines_of(r);
  REQUIRE(t.functions.size() == 2);
  CHECK(t.files[t.functions[0].file] == "a.c");
  CHECK(t.files[t.functions[1].file] == "b.h");
  CHECK(t.at(1)->line == 40);
}

TEST_CASE("relocations still name the right symbols when line symbols come first", "[asm][lines]") {
  const Result r = test::assemble_text(
      "        .ref ext\n        .file \"a.c\"\n        .func _a\n_a:\n        .line 3\n        call ext\n"
      "        .endfunc\n");
  REQUIRE(r.ok());
  const coff::File obj = to_coff(r.program);
  REQUIRE(obj.sections[0].relocations.size() == 1);
  const coff::Symbol* s = obj.symbol_at_index(obj.sections[0].relocations[0].symbol);
  REQUIRE(s);
  CHECK(s->name == "ext");
}

TEST_CASE("line directive errors", "[asm][lines]") {
  CHECK_THAT(first_error("        .func _f\n_f: nop\n        .line 3\n        .endfunc\n"),
             Catch::Contains(".line needs a .file before it"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .line 3\n        nop\n"), Catch::Contains(".line outside a function"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n        nop\n_f: nop\n        .endfunc\n"),
             Catch::Contains("must be a label at this address"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n_f: .line 3\n        nop\n"),
             Catch::Contains("'_f' has no .endfunc"));
  CHECK_THAT(first_error("        .endfunc\n"), Catch::Contains(".endfunc without a .func"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n_f: .line 0\n        .endfunc\n"),
             Catch::Contains("outside 1-65535"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n_f: .line 70000\n        .endfunc\n"),
             Catch::Contains("outside 1-65535"));
  CHECK_THAT(first_error("        .file a.c\n"), Catch::Contains("quoted string"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n_f: .line 3\n        nop\n        .file \"b.c\"\n"
                         "        .endfunc\n"),
             Catch::Contains("a function's lines come from one file"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n_f: .func _g\n_g: .endfunc\n"),
             Catch::Contains("inside .func '_f'"));
  CHECK_THAT(first_error("        .file \"a.c\"\n        .func _f\n_f: .line 3\n        nop\n        .data\n"
                         "        .line 4\n        .text\n        .endfunc\n"),
             Catch::Contains(".line in section '.data'"));
}
