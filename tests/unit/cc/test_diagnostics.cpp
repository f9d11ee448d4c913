// Every diagnostic class: exact message and location.
#include "cc_test.hpp"

using c30::cc::test::diagnostics_of;

TEST_CASE("diagnostics: out-of-subset constructs", "[diagnostics]") {
  CHECK(diagnostics_of("long long x;") == "t.c:1:1: error: long long is not supported by c30cc\n");
  CHECK(diagnostics_of("long double x;") == "t.c:1:1: error: long double is not supported by c30cc\n");
  CHECK(diagnostics_of("int f(int a, ...);") == "t.c:1:14: error: variadic function is not supported by c30cc\n");
  CHECK(diagnostics_of("int f(void) { goto out; }") == "t.c:1:15: error: goto is not supported by c30cc\n");
  CHECK(diagnostics_of("struct s { int a : 3; };") == "t.c:1:18: error: bit-field is not supported by c30cc\n");
  CHECK(diagnostics_of("union u { int a; };") == "t.c:1:1: error: union is not supported by c30cc\n");
  CHECK(diagnostics_of("struct s { int a; }; int f(struct s v) { return 0; }") ==
        "t.c:1:37: error: passing a struct by value is not supported by c30cc\n");
  // one error for a designated initializer, and the declaration goes on after its list
  CHECK(diagnostics_of("struct p { int x, y; }; struct p a = {.y = 2}; int main(void) { struct p b = {{1}, .x = 1}; "
                       "return b.x; }") ==
        "t.c:1:39: error: designated initializer is not supported by c30cc\n"
        "t.c:1:84: error: designated initializer is not supported by c30cc\n");
  CHECK(diagnostics_of("struct S { int n; int d[]; };") ==
        "t.c:1:23: error: flexible array member 'd[]' is not supported by c30cc: give the array a size\n");
  CHECK(diagnostics_of("__interrupt(64) void isr(void) {}") ==
        "t.c:1:22: error: __interrupt(64): the vector number must be 1-63 (0 is the reset vector; <c30.h> names "
        "them, e.g. C30_VECTOR_INT0 = 1)\n");
  CHECK(diagnostics_of("__interrupt(0) void isr(void) {}").find("__interrupt(0): the vector number must be 1-63") != std::string::npos);
  CHECK(diagnostics_of("__interrupt(4294967295u) void isr(void) {}").find("must be 1-63") != std::string::npos);  // not wrapped to -1 (no vector)
  CHECK(diagnostics_of("int f(int n) { int a[n]; return 0; }") ==
        "t.c:1:22: error: an array size must be an integer constant expression (a variable-length array is not "
        "supported by c30cc)\n");
  CHECK(diagnostics_of("interrupt void c_int09(void) {}") ==
        "t.c:1:1: error: expected a declaration before 'interrupt' (c30cc writes TI's interrupt keyword as "
        "__interrupt or __interrupt(N))\n");
  CHECK(diagnostics_of("extern int n;\nstatic int n;") == "t.c:2:12: error: static declaration of 'n' follows non-static declaration\n");
  CHECK(diagnostics_of("int f(void);\nstatic int f(void) { return 0; }") ==
        "t.c:2:12: error: static declaration of 'f' follows non-static declaration\n");
  CHECK(diagnostics_of("static int m;\nextern int m;\nint g(void) { return m; }").empty());  // extern inherits static
  CHECK(diagnostics_of("__interrupt(1) void a(void) {}\n__interrupt(1) void b(void) {}") ==
        "t.c:2:21: error: __interrupt(1): vector 1 is already taken by 'a' (line 1)\n");
  CHECK(diagnostics_of("#pragma INTERRUPT(isr)\nvoid isr(void) {}") ==
        "t.c:1:1: warning: #pragma INTERRUPT is ignored by c30cc: write the handler as __interrupt(N) void f(void) "
        "(docs/c-subset.md)\n");
  CHECK(diagnostics_of("void f(void) { __asm(\"NOP\"); __asm(\"\\tNOP\"); __asm(\"l1:\"); }") ==
        "t.c:1:22: warning: __asm(\"NOP\") starts in column 1, where the assembler reads 'NOP' as a label: begin "
        "the text with a tab for an instruction (\"\\tNOP\"), or end a label with ':'\n");
  CHECK(diagnostics_of("int x; void f(void) { __asm(\"\\tNOP\" : \"=r\"(x) : \"r\"(x)); }") ==
        "t.c:1:37: error: extended asm (operands after a colon) is not supported by c30cc\n");
  // a struct where the prototype wants an int is a type error, not the subset's limit
  CHECK(diagnostics_of("struct s { int a; }; int f(int); int g(struct s *p) { return f(*p); }") ==
        "t.c:1:64: error: incompatible type for argument 1 of 'f' (have 'struct s', expected 'int')\n");
}

TEST_CASE("diagnostics: C errors, several per run", "[diagnostics]") {
  CHECK(diagnostics_of("int f(void) { return y; }") == "t.c:1:22: error: 'y' undeclared\n");
  // C11 6.5.3.2p1: no & of a register variable (it was accepted silently), nor of its elements.
  CHECK(diagnostics_of("int f(void) { register int r = 1; int *p = &r; return *p; }") ==
        "t.c:1:44: error: address of register variable 'r' requested\n");
  CHECK(diagnostics_of("int f(register int a) { return *&a; }") ==
        "t.c:1:33: error: address of register variable 'a' requested\n");
  CHECK(diagnostics_of("struct s { int v[2]; }; int f(void) { register struct s x; x.v[0] = 1; return *&x.v[1]; }") ==
        "t.c:1:80: error: address of register variable 'x' requested\n");
  CHECK(diagnostics_of("int f(void) { register int r = 1; return r + 1; }").empty());
  // A decimal constant over INT_MAX is unsigned here (no long long): said, since C99 code expects otherwise.
  CHECK(diagnostics_of("int f(void) { return -2147483648 < 0; }") ==
        "t.c:1:23: warning: decimal constant 2147483648 does not fit in int or long (32 bits): it is unsigned here, so "
        "-2147483648 is unsigned too (write 2147483648u, or (-2147483647 - 1) for INT_MIN)\n");
  CHECK(diagnostics_of("unsigned a = 2147483648u, b = 0x80000000; int c = -2147483647 - 1;").empty());
  CHECK(diagnostics_of("int f(void) { int a; a = q; b = 2; return a; }") ==
        "t.c:1:26: error: 'q' undeclared\nt.c:1:29: error: 'b' undeclared\n");
  CHECK(diagnostics_of("int f(void) { return g(1); }") == "t.c:1:22: error: implicit declaration of function 'g'\n");
  CHECK(diagnostics_of("int f(int a) { return a }") == "t.c:1:25: error: expected ';' before '}'\n");
  CHECK(diagnostics_of("int g(int a, int b); int f(void) { return g(1); }") == "t.c:1:44: error: too few arguments to function 'g'\n");
  CHECK(diagnostics_of("int g(int a); int f(void) { return g(1, 2); }") == "t.c:1:41: error: too many arguments to function 'g'\n");
  CHECK(diagnostics_of("int f(float x) { return x % 2; }") ==
        "t.c:1:27: error: invalid operands to binary % (have 'float' and 'int')\n");
  CHECK(diagnostics_of("const int k = 1; int f(void) { k = 2; return k; }") ==
        "t.c:1:32: error: assignment of read-only variable 'k'\n");
  CHECK(diagnostics_of("int f(void) { 3 = 4; return 0; }") == "t.c:1:15: error: lvalue required as left operand of assignment\n");
  CHECK(diagnostics_of("struct s { int a; }; int f(struct s *p) { return p->b; }") ==
        "t.c:1:53: error: 'struct s' has no member named 'b'\n");
  CHECK(diagnostics_of("void f(void) { return 1; }") == "t.c:1:16: error: 'return' with a value, in function returning void\n");
  CHECK(diagnostics_of("int f(void) { return; }") == "t.c:1:15: error: 'return' with no value, in function returning non-void\n");
  CHECK(diagnostics_of("int f(int x) { return *x; }") == "t.c:1:23: error: invalid type argument of unary '*' (have 'int')\n");
  CHECK(diagnostics_of("int f(void) { break; }") == "t.c:1:15: error: 'break' statement not in loop or switch statement\n");
  CHECK(diagnostics_of("int g = 1; int h = g;") == "t.c:1:20: error: initializer element is not constant\n");
  CHECK(diagnostics_of("int a[2] = {1, 2, 3};") == "t.c:1:19: error: excess elements in array initializer\n");
  CHECK(diagnostics_of("int f(int x) { switch (x) { case 1: case 1: return 0; } return 1; }") ==
        "t.c:1:37: error: duplicate case value '1'\n");
  // A redefinition is reported at the second definition, not the first.
  CHECK(diagnostics_of("int main(void) { return 0; }\nint main(void) { return 1; }") ==
        "t.c:2:5: error: redefinition of 'main'\n");
}

TEST_CASE("diagnostics: locations survive the preprocessor", "[diagnostics]") {
  CHECK(diagnostics_of("#define N 3\n\nint f(void) {\n    return   N + zz;\n}\n", true) == "t.c:4:18: error: 'zz' undeclared\n");
  CHECK(diagnostics_of("#define T long long\nT v;\n", true) ==
        "t.c:2:1: error: long long is not supported by c30cc (in the expansion of the macro here)\n");
  // An error inside a function-like macro's expansion points at the invocation and
  // says so; the tokens after the invocation keep their own columns.
  CHECK(diagnostics_of("#define F(a) ((a) + yy)\nint f(int v) {\n  return F(v) + zz;\n}\n", true) ==
        "t.c:3:10: error: 'yy' undeclared (in the expansion of the macro here)\nt.c:3:17: error: 'zz' undeclared\n");
  // Comments (also one running over several lines) are not tokens.
  CHECK(diagnostics_of("int f(void) { /* a\n b */ return /* c */ q; }\n", true) == "t.c:2:22: error: 'q' undeclared\n");
  CHECK(diagnostics_of("#define ONE 1\nint f(void) { return ONE + ONE + w; } // w?\n", true) ==
        "t.c:2:34: error: 'w' undeclared\n");
  // cpp's own errors keep their place and lose cpp's wording around it.
  const std::string missing = diagnostics_of("#include \"nothere.h\"\nint x;\n", true);
  CHECK(missing.find(":1:10: error: nothere.h: No such file or directory") != std::string::npos);
  CHECK(missing.find("fatal error") == std::string::npos);
  CHECK(missing.find("<input>") == std::string::npos);
}

TEST_CASE("diagnostics: a missing ';' is reported where it was due, end of input after the last token", "[cc][diag]") {
  CHECK(diagnostics_of("int f(void) {\n  int x = 1\n  return x;\n}\n") ==
        "t.c:2:12: error: expected ';' after declaration, got 'return'\n");
  CHECK(diagnostics_of("void g(void) {\n  g()\n}\n") == "t.c:2:6: error: expected ';' after expression, got '}'\n");
  CHECK(diagnostics_of("int h(void) {\n  return 1;\n") == "t.c:2:12: error: expected '}' before end of input\n");
}

TEST_CASE("diagnostics: at most 20 errors, then a note that it stopped", "[cc][diag]") {
  std::string src;
  for (int i = 0; i < 30; ++i) src += "int f" + std::to_string(i) + "(void) { return y" + std::to_string(i) + "; }\n";
  const std::string out = diagnostics_of(src);
  size_t errors = 0;
  for (size_t at = 0; (at = out.find(": error: ", at)) != std::string::npos; ++at) ++errors;
  CHECK(errors == 20u);  // then a note, not an error
  CHECK(out.find("too many errors (20); stopping") != std::string::npos);
}

TEST_CASE("diagnostics: warnings for code C leaves undefined or the C30 cannot hold", "[cc][diag]") {
  const std::string reach = "warning: control can reach the end of non-void function 'f' (the caller then reads whatever R0 holds)\n";
  CHECK(diagnostics_of("int f(int x) { if (x) return 1; }") == "t.c:1:14: " + reach);
  CHECK(diagnostics_of("int f(int x) { while (x) return 1; }") == "t.c:1:14: " + reach);
  CHECK(diagnostics_of("int f(int x) { for (;;) { if (x) break; } }") == "t.c:1:14: " + reach);
  CHECK(diagnostics_of("int f(int x) { switch (x) { case 1: return 1; } }") == "t.c:1:14: " + reach);
  CHECK(diagnostics_of("int f(int x) { switch (x) { case 1: return 1; default: break; } }") == "t.c:1:14: " + reach);
  // Every path returns, or never ends: no warning.
  CHECK(diagnostics_of("int f(int x) { if (x) return 1; else return 2; }").empty());
  CHECK(diagnostics_of("int f(int x) { switch (x) { case 1: return 1; default: return 2; } }").empty());
  CHECK(diagnostics_of("int f(int x) { switch (x) { case 1: x = 2; default: return x; } }").empty());
  CHECK(diagnostics_of("int f(int x) { for (;;) { if (x) return 1; } }").empty());
  CHECK(diagnostics_of("int f(int x) { while (1) { x++; continue; } }").empty());
  CHECK(diagnostics_of("int f(int x) { do { return x; } while (x); }").empty());
  CHECK(diagnostics_of("int f(int x) { do { if (x) continue; return 0; } while (1); }").empty());
  CHECK(diagnostics_of("void g(void) { } int f(void) { g(); return 0; }").empty());
  // Constants.
  CHECK(diagnostics_of("int f(int x) { return x / 0; }") ==
        "t.c:1:25: warning: division by zero (undefined in C; the C30 runtime's quotient is not a number you want)\n");
  CHECK(diagnostics_of("int f(int x) { return x % (2 - 2); }").find("t.c:1:25: warning: division by zero") == 0);
  CHECK(diagnostics_of("int f(int x) { return x << 40; }") == "t.c:1:28: warning: shift count 40 is outside 0..31 (undefined in C)\n");
  CHECK(diagnostics_of("int f(int x) { return x >> -1; }") == "t.c:1:28: warning: shift count -1 is outside 0..31 (undefined in C)\n");
  CHECK(diagnostics_of("int f(int x) { return x << 31; }").empty());
  CHECK(diagnostics_of("float f(void) { return 1e40; }") ==
        "t.c:1:24: warning: floating constant 1e+40 is beyond the C30's single-precision range: it saturates to the largest value\n");
  CHECK(diagnostics_of("float f(void) { return 1e-45; }") ==
        "t.c:1:24: warning: floating constant 1e-45 is below the C30's smallest single: it becomes 0\n");
  CHECK(diagnostics_of("float f(void) { return 3.4e38; }").empty());
}

TEST_CASE("diagnostics: a member after '.' is found in its line, and only a macro gets the macro note", "[cc][diag]") {
  // `v.b` was read as one word of the original line, so `v . b` looked like an expansion.
  CHECK(diagnostics_of("struct s {int a;} v;\nint main(void){ return v.a + v.b; }\n", true) ==
        "t.c:2:32: error: 'struct s' has no member named 'b'\n");
  CHECK(diagnostics_of("struct s {int a;} v;\nint main(void){ return v . b; }\n", true) ==
        "t.c:2:28: error: 'struct s' has no member named 'b'\n");
  CHECK(diagnostics_of("struct s {int a;} *p;\nint main(void){ return p->a + p->zz; }\n", true) ==
        "t.c:2:34: error: 'struct s' has no member named 'zz'\n");
  // Numbers with a sign in the exponent, and '$' in names (as the lexer takes them), are one token too.
  CHECK(diagnostics_of("float f(void) { return .5e+3 + 1.5E-2f + zz; }\n", true) == "t.c:1:42: error: 'zz' undeclared\n");
  CHECK(diagnostics_of("int a$b;\nint f(void) { return a$b + zz; }\n", true) == "t.c:2:28: error: 'zz' undeclared\n");
  // A real macro still says so.
  CHECK(diagnostics_of("#define M(x) x.b\nstruct s {int a;} v;\nint main(void){ return M(v); }\n", true) ==
        "t.c:3:24: error: 'struct s' has no member named 'b' (in the expansion of the macro here)\n");
}

TEST_CASE("diagnostics: sizeof and pointer steps need a complete type", "[cc][diag]") {
  // sizeof(struct nosuch) was 0.
  CHECK(diagnostics_of("int f(void) { return sizeof(struct nosuch); }") ==
        "t.c:1:22: error: invalid application of 'sizeof' to incomplete type 'struct nosuch'\n");
  CHECK(diagnostics_of("extern struct nosuch v; int f(void) { return sizeof v; }") ==
        "t.c:1:46: error: invalid application of 'sizeof' to incomplete type 'struct nosuch'\n");
  CHECK(diagnostics_of("int f(void) { return sizeof(struct nosuch[4]); }") ==
        "t.c:1:22: error: invalid application of 'sizeof' to incomplete type 'struct nosuch[4]'\n");
  CHECK(diagnostics_of("extern int q[]; int f(void) { return sizeof q; }") ==
        "t.c:1:38: error: invalid application of 'sizeof' to incomplete type 'int[]'\n");
  // Incomplete where the sizeof stands, even if defined further down (C 6.2.5).
  CHECK(diagnostics_of("int f(void) { return sizeof(struct s); }\nstruct s { int a; };") ==
        "t.c:1:22: error: invalid application of 'sizeof' to incomplete type 'struct s'\n");
  CHECK(diagnostics_of("int n[sizeof(struct nosuch)];") ==
        "t.c:1:7: error: invalid application of 'sizeof' to incomplete type 'struct nosuch'\n");
  CHECK(diagnostics_of("int f(void) { return sizeof(void); }") == "t.c:1:22: error: invalid application of 'sizeof' to a void type\n");
  CHECK(diagnostics_of("int g(void); int f(void) { return sizeof g; }") ==
        "t.c:1:35: error: invalid application of 'sizeof' to a function type\n");
  CHECK(diagnostics_of("struct s; struct s { int a, b; }; int f(void) { return sizeof(struct s); }").empty());
  // Objects and members of an array of an incomplete struct had no size either.
  CHECK(diagnostics_of("struct nosuch a[3];") == "t.c:1:15: error: storage size of 'a' isn't known\n");
  CHECK(diagnostics_of("int f(void) { struct nosuch a[3]; return 0; }") == "t.c:1:29: error: storage size of 'a' isn't known\n");
  CHECK(diagnostics_of("struct t { struct nosuch m[2]; };") == "t.c:1:26: error: field 'm' has incomplete type\n");
  // A step of a pointer to one was a step of 0 words.
  const std::string step = "error: arithmetic on a pointer to an incomplete type 'struct nosuch'\n";
  CHECK(diagnostics_of("struct nosuch *p; struct nosuch *f(void) { return p + 1; }") == "t.c:1:53: " + step);
  CHECK(diagnostics_of("struct nosuch *p; struct nosuch *f(void) { return 2 + p; }") == "t.c:1:53: " + step);
  CHECK(diagnostics_of("struct nosuch *p, *q; int f(void) { return p - q; }") == "t.c:1:46: " + step);
  CHECK(diagnostics_of("struct nosuch *p; void f(void) { p++; }") == "t.c:1:35: " + step);
  CHECK(diagnostics_of("struct nosuch *p; void f(void) { p += 2; }") == "t.c:1:36: " + step);
  CHECK(diagnostics_of("struct s *p; struct s { int a; }; void f(void) { p++; }").empty());
}

TEST_CASE("diagnostics: cpp's messages come out once, as ours", "[cc][diag]") {
  // Was "<input>: error: t.c:1: error: unterminated #if": cpp gives no column; its '#' is it.
  CHECK(diagnostics_of("#if 1\nint x;\n", true) == "t.c:1:1: error: unterminated #if\n");
  CHECK(diagnostics_of("int x;\n  #ifdef A\n", true) == "t.c:2:3: error: unterminated #ifdef\n");
  // cpp's excerpt line ("    1 | #error boom") was a second error.
  CHECK(diagnostics_of("#error boom\nint x;\n", true) == "t.c:1:2: error: #error boom\n");
  CHECK(diagnostics_of("#define F(a) a\nint x = F(1;\n", true) == "t.c:2:13: error: unterminated argument list invoking macro \"F\"\n");
  // Its warnings were dropped; now they are shown, with their notes.
  CHECK(diagnostics_of("#define X 1\n#define X 2\nint x = X;\n", true) ==
        "t.c:2:1: warning: \"X\" redefined\nt.c:1:1: note: this is the location of the previous definition\n");
  CHECK(diagnostics_of("#warning look\nint x;\n", true) == "t.c:1:2: warning: #warning look [-Wcpp]\n");
  // An apostrophe in a skipped block is no mistake; an unterminated literal is the lexer's error, once.
  CHECK(diagnostics_of("#if 0\ndon't\n#endif\nint x;\n", true).empty());
  CHECK(diagnostics_of("char *s = \"abc;\nint x;\n", true) ==
        "t.c:1:11: error: unterminated string literal\nt.c:1:17: error: expected ';' after declaration, got 'int'\n");
  // A bad -D given to the library (the tool refuses it first, exit 2).
  c30::cc::Options o;
  o.defines = {"=5"};
  auto r = c30::cc::compile_source("int x;\n", "t.c", o);
  REQUIRE(r.diagnostics.all().size() == 1u);
  CHECK(c30::format_diagnostic(r.diagnostics.all()[0]) == "<command-line>: error: macro names must be identifiers");
}

TEST_CASE("diagnostics: a #line near 2^31 is placed at once, not after counting to it", "[cc][diag]") {
  // The column pass visited every line number up to the directive's (20 s; found by fuzzing).
  CHECK(diagnostics_of("#line 2147483647\nint x;\nint y = ;\n") == "t.c:2147483648:9: error: expected an expression before ';'\n");
}

TEST_CASE("diagnostics: a struct member that does not start with a type is one error, not a hang", "[cc][diag]") {
  // The member loop did not advance on such a token and ran forever (found by fuzzing).
  CHECK(diagnostics_of("struct S { 1 }; int x;") == "t.c:1:12: error: expected a member declaration (a type, then a name)\n");
  CHECK(diagnostics_of("struct S { int a; { int b; }; int c; }; struct S s; int f(void) { return s.c; }") ==
        "t.c:1:19: error: expected a member declaration (a type, then a name)\n");
  CHECK(diagnostics_of("struct S { {") ==
        "t.c:1:12: error: expected a member declaration (a type, then a name)\n"
        "t.c:1:13: error: expected '}' before end of input\n");
}

TEST_CASE("diagnostics: nesting beyond 256 levels is one error, not a stack overflow", "[cc][diag]") {
  // 2000 nested parentheses crashed c30cc (SIGSEGV): each level is a level of
  // recursion in the parser and in the passes after it.
  const auto nested = [](int n, const char* open, const char* close) {
    std::string s = "int f(int x) { return ";
    for (int i = 0; i < n; ++i) s += open;
    s += "x";
    for (int i = 0; i < n; ++i) s += close;
    return s + "; }";
  };
  const std::string msg = ": error: nested more than 256 levels deep (parentheses, operators or statements); "
                          "the rest of the file is not read\n";
  // The return statement is level 1, the first '(' (column 23) level 2: the
  // 256th '(' (column 278) is level 257. With "-(" pairs, the 128th '(' is.
  CHECK(diagnostics_of(nested(2000, "(", ")")) == "t.c:1:278" + msg);
  CHECK(diagnostics_of(nested(3000, "-(", ")")) == "t.c:1:278" + msg);
  CHECK(diagnostics_of(nested(200, "(", ")")).empty());  // C asks for 63; the bound is well above that
  // Right-recursive chains recurse in the parser without unary(): bounded the same way.
  const auto chain = [](int n, const std::string& link) {
    std::string s = "int f(int x) { return x";
    for (int i = 0; i < n; ++i) s += link;
    return s + "; }";
  };
  for (const char* link : {"=x", "?x:x"}) {
    INFO(link);
    const std::string d = diagnostics_of(chain(3000, link));
    CHECK(d.find(msg.substr(2)) != std::string::npos);
    CHECK(std::count(d.begin(), d.end(), '\n') == 1);
  }
  CHECK(diagnostics_of("int f(int x) { return " + [] { std::string c; for (int i = 0; i < 3000; ++i) c += "(int)"; return c; }() +
                       "x; }").find(msg.substr(2)) != std::string::npos);
  // Left-associative chains are loops in the parser but recursion in the passes after it
  // (5000 `+ x` overflowed the checker's stack, found by fuzzing): the tree's depth is bounded.
  CHECK(diagnostics_of(chain(5000, "+x")) ==
        "t.c:1:25: error: an expression or statement 5003 levels deep (at most 512: split it, e.g. into partial sums)\n");
  CHECK(diagnostics_of(chain(400, "+x")).empty());
  std::string blocks = "void f(void) { ";
  for (int i = 0; i < 1000; ++i) blocks += "{ ";
  CHECK(diagnostics_of(blocks).find("nested more than 256 levels deep") != std::string::npos);
}

TEST_CASE("diagnostics: an object larger than the C30's address space is one error, not a hang", "[cc][diag]") {
  // int a[65536][65536] multiplied out to 2^32 words in a 32-bit int and then
  // hung in the lowering's per-word walk (found by a fuzzing review).
  const std::string msg = " words (at most 0xFFFFFF: the C30 addresses 16M words)\n";
  CHECK(diagnostics_of("int a[65536][65536];") == "t.c:1:6: error: object too large: 4294967296" + msg);
  CHECK(diagnostics_of("float m[4096][4096];") == "t.c:1:8: error: object too large: 16777216" + msg);
  CHECK(diagnostics_of("int a[16777216];") == "t.c:1:7: error: object too large: 16777216" + msg);
  CHECK(diagnostics_of("struct S { int a[10000000]; int b[10000000]; } s;") ==
        "t.c:1:33: error: object too large: 20000000" + msg);
  CHECK(diagnostics_of("int f(void) { int a[4096][4097]; return a[1][2]; }") ==
        "t.c:1:20: error: object too large: 16781312" + msg);
  CHECK(diagnostics_of("int a[16777215];").empty());  // the bound itself (the linker then says where it does not fit)
}

TEST_CASE("diagnostics: an initialiser that leaves out inner braces fills the aggregate; its excess is one error", "[cc][diag]") {
  // Brace elision (C11 6.7.9p20) was refused with one 'invalid initializer' per entry.
  CHECK(diagnostics_of("int a[2][2] = {1, 2, 3, 4};\nstruct P { int x, y; } ps[2] = {1, 2, 3, 4};").empty());
  CHECK(diagnostics_of("int a[2][2] = {1, 2, 3, 4, 5};") == "t.c:1:28: error: excess elements in array initializer\n");
  CHECK(diagnostics_of("struct P { int x, y; };\nstruct P ps[1] = {1, 2, 3};") ==
        "t.c:2:25: error: excess elements in array initializer\n");
  // For a struct element only constants elide (the parser does not know an expression's type yet):
  // a variable stands for the whole struct, as a struct value would.
  CHECK(diagnostics_of("struct P { int x, y; };\nint f(int u) { struct P ps[1] = {u}; return ps[0].x; }") ==
        "t.c:2:34: error: incompatible types in initialization ('struct P' from 'int')\n");
}
