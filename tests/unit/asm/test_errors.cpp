// Every class of assembler error: its exact message and location
// (file:line:column), and the 20-error limit.
#include <catch2/catch.hpp>

#include "asm_test_util.hpp"

using namespace c30::as;

namespace {

// The first diagnostic of assembling `source`, formatted without the excerpt.
std::string first_diagnostic(const std::string& source, Options options = {}) {
  const Result r = test::assemble_text(source, options);
  for (const auto& d : r.diagnostics.all()) {
    c30::Diagnostic plain = d;
    plain.source_line.clear();
    return c30::format_diagnostic(plain);
  }
  return "(no diagnostics)";
}

struct ErrorCase {
  const char* source;
  const char* expected;
};

}  // namespace

TEST_CASE("each error class: message and location", "[asm][errors]") {
  const ErrorCase cases[] = {
      // lexer and numbers
      {" ldi 5?,r0", "test.asm:1:7: error: unexpected character '?'"},
      {" .string \"abc", "test.asm:1:10: error: unterminated string (missing closing '\"')"},
      {" ldi 0x1G,r0", "test.asm:1:6: error: invalid digit 'G' in hexadecimal number '0x1G'"},
      {" ldi 19q,r0", "test.asm:1:6: error: invalid digit '9' in octal number '19q'"},
      {" ldi 102b,r0", "test.asm:1:6: error: invalid digit '2' in binary number '102b'"},
      {" .word 0x100000000", "test.asm:1:8: error: number '0x100000000' does not fit in 32 bits"},
      {" ldi 1.5.2,r0", "test.asm:1:6: error: invalid number '1.5.2'"},
      // expressions
      {" ldi (1+2,r0", "test.asm:1:10: error: expected ')' to close the '(' at column 6, got ','"},
      {" ldi 4/0,r0", "test.asm:1:7: error: division by zero"},
      {" ldi 1 2,r0", "test.asm:1:8: error: unexpected '2' in operand '1 2'"},
      {"x: nop\n ldi x*2,r0", "test.asm:2:7: error: relocatable value 'x' cannot be used with '*' (only symbol + constant, "
                              "symbol - constant and label - label in one section are allowed)"},
      {"x: nop\n ldi -x,r0", "test.asm:2:6: error: relocatable value 'x' cannot be used with '-' (only symbol + constant, "
                             "symbol - constant and label - label in one section are allowed)"},
      {"x: nop\n .data\ny: .word x-y", "test.asm:3:11: error: cannot subtract 'y' from 'x': only labels of the same section can be subtracted"},
      {" .word 1.5", "test.asm:1:8: error: .word takes integers; use .float for '1.5'"},
      {" .word 1 << 64", "test.asm:1:10: error: shift count 64 is outside 0-63"},
      // operand syntax
      {" ldi *ar8,r0", "test.asm:1:7: error: expected AR0-AR7 in indirect operand '*ar8', got 'ar8'"},
      {" ldi *++ar0++,r0", "test.asm:1:6: error: indirect operand '*++ar0++' has both a pre- and a post-modification"},
      {" ldi *+ar0(ir1)b,r0", "test.asm:1:6: error: '*+ar0(ir1)b' is not a C30 indirect operand: bit-reversed addressing is only *ARn++(IR0)B"},
      {" ldi *+ar0(1)%,r0", "test.asm:1:6: error: '*+ar0(1)%' is not a C30 indirect operand: circular addressing (%) needs a post-modify form: *ARn++(d)% or *ARn--(d)%"},
      {" ldi *ar0(3),r0", "test.asm:1:6: error: '*ar0(3)' is not a C30 indirect operand: a displacement needs + - ++ -- before ARn or ++ -- after it"},
      {" ldi *ar0++x,r0", "test.asm:1:12: error: unexpected 'x' after indirect operand"},
      {" ldi ,r0", "test.asm:1:6: error: missing operand 1 of LDI"},
      // operand kinds, registers, counts, mnemonics
      {" mpyf3 r0,r1,ar1", "test.asm:1:14: error: expected a register R0-R7 for MPYF3's destination, got 'ar1'"},
      {" addf ar0,r1", "test.asm:1:7: error: expected a register R0-R7 for ADDF's source, got 'ar0'"},
      {" sti r0,5", "test.asm:1:9: error: expected @address or an indirect operand for STI's destination, got '5'"},
      {" addi3 5,r1,r2", "test.asm:1:8: error: expected a register or an indirect operand with displacement 0 or 1 or IR0/IR1 "
                         "(e.g. *AR0++, *+AR1(IR0)) for ADDI3's first source, got '5'"},
      {" db r1,0", "test.asm:1:5: error: expected an auxiliary register AR0-AR7 for DB's counter register, got 'r1'"},
      {" addf 300.0", "test.asm:1:2: error: ADDF takes 2 or 3 operands, got 1"},
      {" br r0", "test.asm:1:5: error: expected an address (0-0xFFFFFF or a label) for BR's target, got 'r0'"},
      {" foo r0", "test.asm:1:2: error: unknown instruction 'foo'"},
      {" .foo", "test.asm:1:2: error: unknown directive '.foo'"},
      {" ldi *ar0,r1 || addi *ar1,r2", "test.asm:1:14: error: 'LDI || ADDI' is not a parallel pair of the C30"},
      {"|| stf r0,*ar0", "test.asm:1:1: error: '||' must follow the instruction it runs in parallel with"},
      {" ldi r0,r1 || sti r0,*ar0", "test.asm:1:6: error: expected an indirect operand with displacement 0 or 1 or IR0/IR1 "
                                    "(e.g. *AR0++, *+AR1(IR0)) for LDI's source, got 'r0'"},
      {" idle2", "test.asm:1:2: error: IDLE2 needs C30 silicon revision 7 or later (assemble with --mrev 7)"},
      // immediates and displacements (c30-facts.md §4.10)
      {" ldi 70000,r0", "test.asm:1:6: error: immediate 70000 is out of range for LDI's source (signed: -32768..65535)"},
      {" ldi -32769,r0", "test.asm:1:6: error: immediate -32769 is out of range for LDI's source (signed: -32768..65535)"},
      {" and -1,r0", "test.asm:1:6: error: immediate -1 is out of range for AND's source (unsigned: 0..65535)"},
      {" addf 300.0,r0", "test.asm:1:7: error: short float immediate '300.0' is out of range: the exponent must be -7..+7 "
                         "(magnitude 0.0078125..255.9375, which values from 0.00390625 round to, or 0)"},
      {" addf 0.001,r0", "test.asm:1:7: error: short float immediate '0.001' is out of range: the exponent must be -7..+7 "
                         "(magnitude 0.0078125..255.9375, which values from 0.00390625 round to, or 0)"},
      {" ldi 1.5,r0", "test.asm:1:6: error: expected an integer immediate for LDI's source, got '1.5'"},
      {" ldi *+ar0(256),r0", "test.asm:1:12: error: displacement 256 in '*+ar0(256)' is outside 0-255"},
      {" addi3 *+ar0(2),r1,r2", "test.asm:1:14: error: 3-operand and parallel instructions allow only displacement 0 or 1 "
                                "(or IR0/IR1); '*+ar0(2)' has 2"},
      {" ldi @0x1000000,r0", "test.asm:1:6: error: direct address 16777216 is outside 0-0xFFFFFF"},
      {" br 0x1000000", "test.asm:1:5: error: address 16777216 is outside 0-0xFFFFFF"},
      {" trapu 32", "test.asm:1:8: error: trap number 32 is outside 0-31"},
      {" ldp 0x809800", "test.asm:1:6: error: LDP takes a data-page number (0-255) or a label, got the constant '0x809800'; "
                        "write 'LDP @0x809800' for the page of an address (bits 23-16)"},
      // branches
      {" bu 0x100", "test.asm:1:5: error: PC-relative BU to the absolute address 0x100 needs the final placement of this "
                    "section: branch to a label, or use BR/CALL"},
      {"x: .space 40000\n bu x", "test.asm:2:5: error: branch target 'x' is -40001 words away; a PC-relative displacement "
                                 "reaches -32768..32767"},
      // symbols, sections, directives
      {"a: nop\na: nop", "test.asm:2:1: error: 'a' is already defined at test.asm:1"},
      {"a .set 1\na .set 2", "test.asm:2:1: error: 'a' is already defined at test.asm:1"},
      {" .space n\nn .set 4", "test.asm:1:9: error: the .space size must be known here: it uses a symbol not defined before this line"},
      {" .space nowhere", "test.asm:1:9: error: the .space size must be known here: it uses a symbol not defined before this line"},
      {" .word 1,,2", "test.asm:1:9: error: missing operand 2 of .WORD"},
      {" .def nowhere", "test.asm:1:7: error: 'nowhere' is declared with .def but never defined"},
      {" .bss buf,4\n .sect \".bss\"", "test.asm:2:8: error: '.bss' is an uninitialized section (.usect); .sect cannot switch to it"},
      {"b .usect \"ram\",4\n .sect \"ram\"", "test.asm:2:8: error: 'ram' is an uninitialized section (.usect); .sect cannot switch to it"},
      {" .align 3", "test.asm:1:9: error: .align needs a power of two 1-0x8000, got 3"},
      {" .global 5", "test.asm:1:10: error: expected a symbol name for .global"},
      {"x .set y+1", "test.asm:1:8: error: this .set/.equ value depends on a symbol that is not defined in this file"},
      {" .float x\nx: nop", "test.asm:1:9: error: a float cannot be relocatable ('x')"},
      // includes
      {" .copy \"missing.asm\"", "test.asm:1:8: error: cannot open included file 'missing.asm'"},
  };
  for (const auto& c : cases) {
    INFO(c.source);
    CHECK(first_diagnostic(c.source) == c.expected);
  }
}

TEST_CASE("errors fail the assembly, warnings do not", "[asm][errors]") {
  CHECK_FALSE(test::assemble_text(" ldi 70000,r0").ok());
  const Result w = test::assemble_text(" ldf *ar0,r1\n|| ldf *ar1,r1\n stf r0,*ar2 || stf r1,*ar2++\n");
  CHECK(w.ok());
  CHECK(test::diagnostics_text(w) ==
        "test.asm:2:1: warning: both loads of this parallel pair write R1; TI leaves the result undefined\n"
        "    || ldf *ar1,r1\n    ^\n"
        "test.asm:3:14: warning: both stores of this parallel pair write the same address; TI leaves the result undefined\n"
        "     stf r0,*ar2 || stf r1,*ar2++\n                 ^\n");
  CHECK(test::assemble_text(" stf r0,*ar2 || stf r1,*+ar2").diagnostics.all().empty());   // different addresses
  const Result ext = test::assemble_text(" call far");
  CHECK(ext.ok());
  CHECK(first_diagnostic(" call far") ==
        "test.asm:1:7: warning: 'far' is not defined in this file; assuming an external symbol (declare it with .ref or .global)");
  CHECK(test::assemble_text(" .ref far\n call far").diagnostics.all().empty());
}

TEST_CASE("include cycles are reported with the chain", "[asm][errors]") {
  const Result r = test::assemble_files({{"a.asm", " nop\n .copy \"b.asm\"\n"}, {"b.asm", " .include a.asm\n"}});
  REQUIRE(r.diagnostics.all().size() == 1);
  CHECK(c30::format_diagnostic(r.diagnostics.all()[0]).rfind("b.asm:1:11: error: include cycle: a.asm -> b.asm -> a.asm", 0) == 0);
}

TEST_CASE("at most 20 errors, in source order, then a note", "[asm][errors]") {
  std::string source;
  for (int i = 0; i < 30; ++i) source += (i % 2 ? " ldi 70000,r0\n" : " ldi *ar9,r0\n");  // pass-2 and parse errors interleaved
  const Result r = test::assemble_text(source);
  const auto& all = r.diagnostics.all();
  REQUIRE(all.size() == 21);
  for (std::size_t i = 0; i < 20; ++i) {
    CHECK(all[i].severity == c30::Severity::kError);
    CHECK(all[i].where.line == i + 1);
  }
  CHECK(all[20].severity == c30::Severity::kNote);
  CHECK(all[20].message == "too many errors (20); stopping");
}

TEST_CASE("includes that fan out stop with an error instead of hanging", "[asm][errors]") {
  // Found by fuzz_asm (docs/reliability.md A1): every file includes two copies
  // of itself under new names, doubling the tree at every level.
  const std::string text = " .copy \"a/x.asm\"\n .copy \"b/x.asm\"\n";
  c30::as::Options options;
  options.loader = [&](const std::string&) -> std::optional<std::string> { return text; };
  // Without the bound on included files this would read ~2^32 files.
  const auto r = c30::as::assemble_source(text, "x.asm", options);
  CHECK_FALSE(r.ok());
  CHECK(r.program.files.size() <= 1001u);
}

TEST_CASE("an expression too deep to evaluate is an error, not a stack overflow", "[asm][errors]") {
  // 10000 nested parentheses and a 20000-term sum crashed c30as (SIGSEGV, found
  // by a fuzzing review): parsing and evaluating recurse once per level.
  const auto repeat = [](const std::string& s, int n) {
    std::string r;
    for (int i = 0; i < n; ++i) r += s;
    return r;
  };
  const std::string nested = "error: expression nested more than 256 levels deep (parentheses and unary operators)";
  const std::string deep = "error: expression more than 1000 levels deep (a chain of operators); split it with .set";
  // The 257th '(' is at column 264 (" .word " is 7 columns).
  CHECK(first_diagnostic(" .word " + repeat("(", 10000) + "1" + repeat(")", 10000)) == "test.asm:1:264: " + nested);
  CHECK(first_diagnostic(" .word " + repeat("-", 100000) + "1") == "test.asm:1:264: " + nested);
  // A flat sum is a tree as deep as it is long: the 1000th '+' (column 7 + 2 * 1000) is the 1001st level.
  CHECK(first_diagnostic(" .word 1" + repeat("+1", 20000)) == "test.asm:1:2007: " + deep);
  CHECK(first_diagnostic(" .word 1" + repeat("+1", 998)) == "(no diagnostics)");
  CHECK(first_diagnostic(" .word " + repeat("(", 250) + "1" + repeat(")", 250)) == "(no diagnostics)");
}

TEST_CASE("integer arithmetic that leaves 64 bits is an error, not a wrapped value", "[asm][errors]") {
  // 0x80000000*0x80000000*4+5 assembled as the word 5.
  CHECK(first_diagnostic(" .word 0x80000000*0x80000000*4+5") ==
        "test.asm:1:29: error: integer overflow: 4611686018427387904 * 4 does not fit in 64 bits");
  CHECK(first_diagnostic(" .word 0xffffffff*0xffffffff") ==
        "test.asm:1:18: error: integer overflow: 4294967295 * 4294967295 does not fit in 64 bits");
  CHECK(first_diagnostic(" .word (0x80000000*0x80000000)+(0x80000000*0x80000000)") ==
        "test.asm:1:31: error: integer overflow: 4611686018427387904 + 4611686018427387904 does not fit in 64 bits");
  CHECK(first_diagnostic(" .word 3<<62") == "test.asm:1:9: error: integer overflow: 3 << 62 does not fit in 64 bits");
  CHECK(first_diagnostic(" .word (-1<<31)>>31") == "(no diagnostics)");  // -1, as before
  CHECK(first_diagnostic(" .word 0xFFFFFFFF*1+0") == "(no diagnostics)");
}

TEST_CASE("a long chain of .set forward references settles, in either order", "[asm][errors]") {
  // s_i .set s_(i+1) + 1, the last one 0: resolving one link per sweep of the
  // list took minutes at 20000 (found by a fuzzing review).
  const int n = 20000;
  std::string forward, backward;
  for (int i = 0; i < n; ++i) forward += "s" + std::to_string(i) + " .set s" + std::to_string(i + 1) + "+1\n";
  forward += "s" + std::to_string(n) + " .set 0\n .word s0, s" + std::to_string(n / 2) + "\n";
  const Result f = test::assemble_text(forward);
  INFO(test::diagnostics_text(f));
  CHECK(test::words_of(f) == std::vector<uint32_t>{static_cast<uint32_t>(n), static_cast<uint32_t>(n / 2)});
  // the same values defined in the other order, ending in a label defined after them all
  for (int i = n; i > 0; --i) backward += "t" + std::to_string(i) + " .set t" + std::to_string(i - 1) + "+2\n";
  backward += " .word t" + std::to_string(n) + "\nt0: .word 7\n";
  const Result b = test::assemble_text(backward);
  INFO(test::diagnostics_text(b));
  // (t_n is t0 + 2n, relocatable: the word holds the addend, the relocation adds t0's address)
  CHECK(test::words_of(b) == std::vector<uint32_t>{static_cast<uint32_t>(2 * n), 7u});
  // what never settles is still one error per .set, in source order
  CHECK(first_diagnostic("a .set b+1\nb .set a+1\n").find("test.asm:1:8: error: this .set/.equ value depends on 'b'") == 0);
}

TEST_CASE(".set values that never settle say whether another .set or an undefined name is why", "[asm][errors]") {
  // 'x .set x' said it depended on a symbol not defined in this file.
  CHECK(first_diagnostic("x .set x\n") ==
        "test.asm:1:8: error: this .set/.equ value depends on 'x', a .set whose value is never known either (the .sets "
        "refer to each other in a circle, or the chain ends in an undefined symbol)");
  const Result r = test::assemble_text("a .set b+1\nb .set zz\n");
  const std::string d = test::diagnostics_text(r);
  CHECK(d.find("test.asm:1:8: error: this .set/.equ value depends on 'b', a .set whose value is never known") != std::string::npos);
  CHECK(d.find("test.asm:2:8: error: this .set/.equ value depends on a symbol that is not defined in this file") != std::string::npos);
  // .usect: the bad alignment is named at its own column, apart from the size
  CHECK(first_diagnostic("x .usect \"u\",5,3\n") ==
        "test.asm:1:16: error: .usect alignment must be a power of two from 1 to 0x8000, got 3");
  CHECK(first_diagnostic("x .usect \"u\",0x1000000\n") == "test.asm:1:14: error: .usect size must be 0-0xFFFFFF, got 16777216");
}

TEST_CASE("a float below even a double's range warns as any C30 underflow does", "[asm][errors]") {
  // .float 1e-400 stored 0 without a word: strtod had already made it 0.
  CHECK(first_diagnostic(" .float 1e-400") == "test.asm:1:9: warning: '1e-400' is too small for the C30 format; stored as 0");
  CHECK(first_diagnostic(" .float 1e-46") == "test.asm:1:9: warning: '1e-46' is too small for the C30 format; stored as 0");
  const Result r = test::assemble_text(" .float 1e-400, -1e-400, 0e-400, 0.000e5");
  CHECK(test::words_of(r) == std::vector<uint32_t>{0x80000000u, 0x80000000u, 0x80000000u, 0x80000000u});
  CHECK(r.diagnostics.all().size() == 2u);  // the true zeros do not warn
}

TEST_CASE("a .def never defined is reported with its line's excerpt, as other errors are", "[asm][errors]") {
  const Result r = test::assemble_text(" nop\n .def foo\n");
  CHECK(test::diagnostics_text(r) == "test.asm:2:7: error: 'foo' is declared with .def but never defined\n"
                                     "     .def foo\n          ^\n");
}
