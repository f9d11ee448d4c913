#include <random>

#include "cc_test.hpp"

using namespace c30::cc;

TEST_CASE("lexer: tokens, numbers, characters, strings", "[lexer]") {
  Context ctx;
  ctx.lines["t.c"] = {"int x = 0x1F + 'a' + 10u; float f = 1.5f; char *s = \"a\\n\" \"b\";"};
  auto t = lex(ctx, ctx.lines["t.c"][0], "t.c");
  REQUIRE_FALSE(ctx.diags.has_errors());
  CHECK(t[0].kind == Tok::kKeyword);
  CHECK(t[1].kind == Tok::kIdent);
  CHECK(t[3].ival == 0x1F);
  CHECK(t[5].kind == Tok::kChar);
  CHECK(t[5].ival == 'a');
  CHECK(t[7].is_unsigned);
  CHECK(t[12].kind == Tok::kFloat);
  CHECK(t[12].is_float_suffix);
  const Token* str = nullptr;
  for (const auto& k : t) if (k.kind == Tok::kString) str = &k;
  REQUIRE(str);
  CHECK(str->text == "a\nb");
  CHECK(t.back().kind == Tok::kEof);
}

TEST_CASE("lexer: columns and line markers map to the original file", "[lexer]") {
  Context ctx;
  ctx.lines["a.c"] = {"", "int   x  =    N;"};
  // what cpp makes of it: blanks collapsed, N expanded
  auto t = lex(ctx, "# 1 \"a.c\"\n\nint x = 3;\n", "<cpp>");
  REQUIRE(t.size() >= 5);
  CHECK(ctx.files[static_cast<size_t>(t[0].loc.file)] == "a.c");
  CHECK(t[0].loc.line == 2);
  CHECK(t[0].loc.col == 1);
  CHECK(t[1].loc.col == 7);   // x
  CHECK(t[2].loc.col == 10);  // =
  CHECK(t[3].loc.col == 15);  // 3 came from N
}

TEST_CASE("lexer: errors", "[lexer]") {
  CHECK(test::diagnostics_of("int x = 1 @ 2;") == "t.c:1:11: error: stray '@' in program\nt.c:1:10: error: expected ';' after declaration, got '2'\n");
  CHECK(test::diagnostics_of("char *s = \"abc;\n") == "t.c:1:11: error: unterminated string literal\nt.c:1:17: error: expected ';' after declaration, got end of input\n");
  CHECK(test::diagnostics_of("int x = 12abc;") == "t.c:1:9: error: invalid suffix 'abc' on integer constant\n");
  CHECK(test::diagnostics_of("/* open") == "t.c:1:1: error: unterminated comment\n");
}

TEST_CASE("lexer: a malformed number is an error at its first character, never a silent value", "[lexer]") {
  using test::diagnostics_of;
  // These compiled (exit 0) as a = 0, b = 0, c = 1.
  CHECK(diagnostics_of("int a = 0x; int b = 08; int c = 019;") ==
        "t.c:1:9: error: missing digits in hexadecimal constant '0x'\n"
        "t.c:1:21: error: invalid digit '8' in octal constant '08'\n"
        "t.c:1:33: error: invalid digit '9' in octal constant '019'\n");
  CHECK(diagnostics_of("int a = 0xg;") == "t.c:1:9: error: missing digits in hexadecimal constant '0xg'\n");
  CHECK(diagnostics_of("int a = 1x2;") == "t.c:1:9: error: invalid suffix 'x2' on integer constant\n");
  CHECK(diagnostics_of("int a = 0x1g;") == "t.c:1:9: error: invalid suffix 'g' on integer constant\n");
  CHECK(diagnostics_of("int a = 0b101;") == "t.c:1:9: error: invalid suffix 'b101' on integer constant\n");
  // Suffixes: u and l or ll (one case) in either order, once each.
  CHECK(diagnostics_of("int a = 1uu;") == "t.c:1:9: error: invalid suffix 'uu' on integer constant\n");
  CHECK(diagnostics_of("int a = 1lL;") == "t.c:1:9: error: invalid suffix 'lL' on integer constant\n");
  CHECK(diagnostics_of("int a = 1ulu;") == "t.c:1:9: error: invalid suffix 'ulu' on integer constant\n");
  CHECK(diagnostics_of("int a = 1LLu;") == "t.c:1:9: error: long long is not supported by c30cc\n");
  // A sign after e is part of a number (C 6.4.8), so 0x1e+1 is one malformed constant.
  CHECK(diagnostics_of("int a = 0x1e+1;") ==
        "t.c:1:9: error: invalid suffix '+1' on integer constant (C reads '0x1e+1' as one number: write '0x1e + 1')\n");
  CHECK(diagnostics_of("int a = 4294967296;") == "t.c:1:9: error: integer constant '4294967296' does not fit in 32 bits\n");
  CHECK(diagnostics_of("int a = 0x100000000u;") == "t.c:1:9: error: integer constant '0x100000000u' does not fit in 32 bits\n");
  CHECK(diagnostics_of("int a = 99999999999999999999999;") ==
        "t.c:1:9: error: integer constant '99999999999999999999999' does not fit in 32 bits\n");
  // Floating constants.
  CHECK(diagnostics_of("float a = 1e;") == "t.c:1:11: error: missing digits in the exponent of floating constant '1e'\n");
  CHECK(diagnostics_of("float a = 1.5e+;") == "t.c:1:11: error: missing digits in the exponent of floating constant '1.5e+'\n");
  CHECK(diagnostics_of("float a = 1.2.3;") == "t.c:1:11: error: too many decimal points in number '1.2.3'\n");
  CHECK(diagnostics_of("float a = 1.5q;") == "t.c:1:11: error: invalid suffix 'q' on floating constant\n");
  CHECK(diagnostics_of("float a = 1.5ff;") == "t.c:1:11: error: invalid suffix 'ff' on floating constant\n");
  CHECK(diagnostics_of("float a = 0x1.8;") ==
        "t.c:1:11: error: missing exponent in hexadecimal floating constant '0x1.8' (C requires 'p', as in 0x1.8p0)\n");
  CHECK(diagnostics_of("float a = 0x.p1;") == "t.c:1:11: error: missing digits in hexadecimal constant '0x.p1'\n");
  CHECK(diagnostics_of("float a = 0x1p;") == "t.c:1:11: error: missing digits in the exponent of floating constant '0x1p'\n");
}

TEST_CASE("lexer: every valid form of constant keeps its C value", "[lexer]") {
  Context ctx;
  ctx.lines["t.c"] = {"0 00 017 0x1F 0XaBu 4294967295 0xFFFFFFFF 10L 7ul 7LU 08.5 09e1 1. .5 .5e+3f 1e-2L 0x1p3 "
                      "0x1.8p1f 0x.4P+2 2147483648"};
  const auto t = lex(ctx, ctx.lines["t.c"][0], "t.c");
  for (const auto& d : ctx.diags.all()) UNSCOPED_INFO(format_diagnostic(d));
  REQUIRE_FALSE(ctx.diags.has_errors());
  REQUIRE(t.size() == 21u);  // 20 constants and the end
  const int64_t ints[] = {0, 0, 017, 0x1F, 0xAB, 4294967295, 0xFFFFFFFF, 10, 7, 7};
  for (size_t i = 0; i < 10; ++i) {
    INFO(t[i].text);
    CHECK(t[i].kind == Tok::kInt);
    CHECK(t[i].ival == ints[i]);
  }
  CHECK(t[4].is_unsigned);
  CHECK(t[5].is_unsigned);  // does not fit int
  CHECK(t[7].is_long);
  CHECK((t[8].is_unsigned && t[8].is_long && t[9].is_unsigned && t[9].is_long));
  const double floats[] = {8.5, 90, 1, 0.5, 500, 0.01, 8, 3, 1};
  for (size_t i = 0; i < 9; ++i) {
    INFO(t[10 + i].text);
    CHECK(t[10 + i].kind == Tok::kFloat);
    CHECK(t[10 + i].fval == floats[i]);
  }
  CHECK(t[14].is_float_suffix);
  CHECK(t[15].is_long);
  CHECK(t[17].is_float_suffix);
  CHECK(t[19].kind == Tok::kInt);
  CHECK(t[19].ival == 2147483648);
  CHECK(t[19].is_unsigned);
}

TEST_CASE("lexer: character constants and escapes that C does not define are errors", "[lexer]") {
  using test::diagnostics_of;
  CHECK(diagnostics_of("int c = '';") == "t.c:1:9: error: empty character constant\n");
  CHECK(diagnostics_of("int c = '\\q';") == "t.c:1:9: error: unknown escape sequence '\\q'\n");
  CHECK(diagnostics_of("int c = 'ab';") == "t.c:1:9: error: multi-character character constant 'ab' is not supported by c30cc\n");
  // These gave 0 and 0x23456789 without a word.
  CHECK(diagnostics_of("int c = '\\x';") == "t.c:1:9: error: \\x used with no following hex digits\n");
  CHECK(diagnostics_of("int c = '\\x123456789';") == "t.c:1:9: error: hex escape sequence '\\x123456789' does not fit in 32 bits\n");
  CHECK(diagnostics_of("char *s = \"a\\x\";") == "t.c:1:11: error: \\x used with no following hex digits\n");
  // A string keeps 8-bit characters: "\x141" became "A".
  CHECK(diagnostics_of("char *s = \"\\x141\";") ==
        "t.c:1:11: error: a string literal character above 0xFF ('\\x141') is not supported by c30cc\n");
  CHECK(diagnostics_of("int c = 'a;\nint x;") ==
        "t.c:1:9: error: unterminated character constant\nt.c:1:12: error: expected ';' after declaration, got 'int'\n");
  // A character is a word: every 32-bit value is one.
  Context ctx;
  ctx.lines["t.c"] = {"'\\xFFFFFFFF' '\\377' '\\'' '\"'"};
  const auto t = lex(ctx, ctx.lines["t.c"][0], "t.c");
  REQUIRE_FALSE(ctx.diags.has_errors());
  REQUIRE(t.size() == 5u);
  CHECK(t[0].ival == 0xFFFFFFFF);
  CHECK(t[1].ival == 0377);
  CHECK(t[2].ival == '\'');
  CHECK(t[3].ival == '"');
}

TEST_CASE("lexer: columns stay inside their line for any original text and expansion", "[lexer][columns]") {
  // Random original lines (comments, strings with escapes, unterminated ones, punctuation,
  // macro-like words) against random preprocessed text: every token keeps a column within
  // its original line (or 1 past its end), and nothing reads out of bounds (ASan in CI).
  std::mt19937 rng(20261214);
  const std::vector<std::string> pieces = {"F(", "x", ")", " ", "  ", "/*", "*/", "//", "\"s\\\"", "'c'", "'",
                                           "\"", "+=", "<<=", "...", "1e-3", "0x1p+4", ".5", "\\", "(", ",",
                                           "return", ";", "{", "}", "yy", "#", "\t"};
  auto random_text = [&](size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i) s += pieces[rng() % pieces.size()];
    return s;
  };
  for (int iter = 0; iter < 2000; ++iter) {
    Context ctx;
    std::vector<std::string> lines;
    const size_t nlines = 1 + rng() % 4;
    for (size_t i = 0; i < nlines; ++i) lines.push_back(random_text(rng() % 12));
    ctx.lines["r.c"] = lines;
    std::string cpp = "# 1 \"r.c\"\n";
    for (size_t i = 0; i < nlines; ++i) cpp += random_text(rng() % 12) + "\n";
    const auto tokens = lex(ctx, cpp, "<cpp>");
    for (const Token& t : tokens) {
      if (t.kind == Tok::kEof || t.loc.line == 0 || t.loc.line > nlines) continue;
      INFO("original line: " << lines[t.loc.line - 1] << "\ncpp text: " << cpp);
      CHECK(t.loc.col >= 1);
      CHECK(t.loc.col <= std::max<size_t>(lines[t.loc.line - 1].size() + 1, cpp.size() + 1));
    }
  }
}
