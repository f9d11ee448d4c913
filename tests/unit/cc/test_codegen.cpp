// Golden snippets of the code c30cc emits (-O1): the instruction choices that
// matter (3-operand forms, immediates folded, direct addressing, callee saves).
#include "cc_test.hpp"

using c30::cc::test::assembly_of;
using c30::cc::test::has;

TEST_CASE("codegen: leaf arithmetic stays in registers with 3-operand forms", "[codegen]") {
  const std::string a = assembly_of("int f(int a, int b) { return (a + b) - (a & 7); }");
  INFO(a);
  CHECK(has(a, "ADDI\t*-AR3(3),"));  // b read in place (fold_loads), no load into a register
  CHECK(has(a, "AND\t7,"));
  CHECK(has(a, "SUBI3"));
  CHECK_FALSE(has(a, "STI"));
  CHECK(has(a, "RETS"));
}

TEST_CASE("codegen: a three-operand form takes an *ARn operand of displacement 0 or 1", "[codegen]") {
  // `LDF x,d; MPYF *ARn,d` was two words where MPYF3 *ARn,x,d is one (T format: disp 0/1 or IR0/IR1)
  const std::string a =
      assembly_of("float f(const float *p, float x, float *out) { out[0] = x * p[0] + x * p[1] + x * p[2]; return x; }");
  INFO(a);
  CHECK(has(a, "MPYF3\t*AR1,R2,"));
  CHECK(has(a, "MPYF3\t*+AR1(1),R2,"));
  CHECK(has(a, "MPYF\t*+AR1(2),"));  // displacement 2: only the G format has it
  CHECK_FALSE(has(a, "MPYF3\t*+AR1(2)"));
}

TEST_CASE("codegen: globals use direct addressing", "[codegen]") {
  const std::string a = assembly_of("int g; void f(void) { g = g + 1; }");
  INFO(a);
  CHECK(has(a, "LDI\t@_g,"));
  CHECK(has(a, "STI\t"));
  CHECK(has(a, ",@_g"));
}

TEST_CASE("codegen: float constants as short immediates or pool words", "[codegen]") {
  const std::string a = assembly_of("float f(float x) { return x * 0.5 + 0.1; }");
  INFO(a);
  CHECK(has(a, "MPYF\t0.5,"));
  CHECK(has(a, "ADDF\t@LC"));
}

TEST_CASE("codegen: (int)f truncates toward zero around FIX", "[codegen]") {
  const std::string a = assembly_of("int f(float x) { return (int)x; }");
  INFO(a);
  CHECK(has(a, "FIX"));
  CHECK(has(a, "LDILT"));
}

TEST_CASE("codegen: (float) of a float clears the 8 low mantissa bits, as a store does", "[codegen]") {
  const std::string a = assembly_of("float f(float x, float y) { return (float)(x + y); }");
  INFO(a);
  CHECK(has(a, "ANDN\t255,"));
  // a cast of a constant or of a value already single costs nothing more than the value
  CHECK_FALSE(has(assembly_of("float f(void) { return (float)1.5f; }"), "ANDN"));
}

TEST_CASE("codegen: values live across calls use callee-saved registers", "[codegen]") {
  const std::string a = assembly_of("int g(int); int f(int x) { int y = g(x); return y + g(y) + x; }");
  INFO(a);
  CHECK(has(a, "PUSH\tR4"));
  CHECK(has(a, "POP\tR4"));
  CHECK(has(a, "CALL\t_g"));
  CHECK(has(a, "SUBI\t1,SP"));
}

TEST_CASE("codegen: -O0 keeps variables in the frame", "[codegen]") {
  const std::string a = assembly_of("int f(int a) { int b = a + 1; return b; }", 0);
  INFO(a);
  CHECK(has(a, "*+AR3("));
  CHECK(has(a, "*-AR3(2)"));
}

TEST_CASE("codegen: interrupt functions save what they use and return with RETI", "[codegen]") {
  const std::string a = assembly_of("int n; __interrupt(1) void isr(void) { n = n + 1; }");
  INFO(a);
  CHECK(has(a, "__c30_vector_1:"));
  CHECK(has(a, "PUSH\tST"));
  CHECK(has(a, "RETI"));
  CHECK_FALSE(has(a, "RETS"));
  // LDP __c30_exit_code (crt0's symbol) is declared: the assembler has nothing to warn about
  CHECK(has(a, "\t.ref\t__c30_exit_code"));
  const auto o = c30::cc::assemble(a, "isr.asm");
  CHECK(o.object);
  CHECK(o.diagnostics.all().empty());
}

TEST_CASE("codegen: uninitialised floats are 0.0 words in .data, not .bss zero-fill (1.0)", "[codegen]") {
  const std::string a = assembly_of("float g; int n; float v[2] = {1.0}; int main(void) { return n + (int)(g + v[1]); }");
  INFO(a);
  CHECK(has(a, "\t.bss\t_n,1"));
  CHECK_FALSE(has(a, ".bss\t_g"));
  CHECK(has(a, "_g:\n\t.word\t080000000h"));
  CHECK(has(a, "_v:\n\t.word\t000000000h\n\t.word\t080000000h"));
}

TEST_CASE("codegen: a declaration's own initializer sees it; a braced string initialises a char array", "[codegen]") {
  // C11 6.2.1p7: the scope starts at the end of the declarator, before `=`;
  // 6.7.9p14: a string literal for a char array may stand in braces. c30cc
  // had taken the outer `p`, refused `&head` as undeclared and stored the
  // literal's address in s[0] (found by a fuzzing review).
  c30::cc::test::check_runs("int p;\n"
                            "struct L { struct L *next; };\n"
                            "char s[3] = { \"ab\" };\n"
                            "char t[] = { \"xyz\" };\n"
                            "int main(void) { static struct L head = { &head }; void *p = &p;\n"
                            "  if (head.next != &head || p != (void *)&p) return 1;\n"
                            "  if (s[0] != 'a' || s[1] != 'b' || s[2] != 0 || sizeof t != 4 || t[2] != 'z') return 2;\n"
                            "  return 0; }\n",
                            {0, 1, 2});
}
