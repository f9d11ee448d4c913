// Lexer, numbers, expressions and statement structure.
#include <catch2/catch.hpp>

#include "asm/expression.hpp"
#include "asm/lexer.hpp"
#include "asm/numbers.hpp"
#include "asm/statement.hpp"
#include "asm_test_util.hpp"

using namespace c30::as;

namespace {

std::vector<std::string> token_texts(std::string_view line) {
  std::vector<Token> tokens;
  LexError e;
  REQUIRE(lex_line(line, tokens, e));
  std::vector<std::string> out;
  for (const auto& t : tokens) out.emplace_back(t.text);
  return out;
}

// Evaluates an absolute expression.
class NoSymbols final : public SymbolResolver {
 public:
  Value lookup(std::string_view, uint32_t) override {
    Value v;
    v.known = false;
    return v;
  }
  Value here() override {
    Value v;
    v.integer = 0x100;
    return v;
  }
  std::optional<std::pair<int32_t, int64_t>> position(int32_t) override { return std::nullopt; }
  std::string base_name(int32_t) override { return "?"; }
};

Value eval(std::string_view text) {
  static std::vector<std::string> keep;  // tokens view into the text
  keep.emplace_back(text);
  std::vector<Token> tokens;
  LexError le;
  REQUIRE(lex_line(keep.back(), tokens, le));
  std::size_t pos = 0;
  EvalError e;
  ExprPtr expr = parse_expression(tokens, pos, e);
  INFO(text << ": " << e.message);
  REQUIRE(expr);
  REQUIRE(pos == tokens.size());
  NoSymbols resolver;
  Value v;
  REQUIRE(evaluate(*expr, resolver, v, e));
  return v;
}

int64_t integer(std::string_view text) {
  const Value v = eval(text);
  REQUIRE_FALSE(v.is_float);
  return v.integer;
}

}  // namespace

TEST_CASE("lexer: tokens, columns, comments", "[asm][lexer]") {
  CHECK(token_texts("loop: ldi *+ar0(5),r0 ; comment, with ; inside") ==
        std::vector<std::string>{"loop", ":", "ldi", "*", "+", "ar0", "(", "5", ")", ",", "r0"});
  CHECK(token_texts("* a comment line").empty());
  CHECK(token_texts("   ; only a comment").empty());
  CHECK(token_texts(" x .set 1<<4|2>>1").size() == 9);
  CHECK(token_texts(" mpyf3 *ar0,*ar1,r0 || addf3 r4,r5,r2")[8] == "||");
  CHECK(token_texts(" .float 1.5e-3, 2E+4, .5") == std::vector<std::string>{".float", "1.5e-3", ",", "2E+4", ",", ".5"});
  CHECK(token_texts(" .string \"a;b\", \"say \"\"hi\"\"\"")[1] == "\"a;b\"");
  CHECK(token_texts(" ldi 0FFh,r0")[1] == "0FFh");
  CHECK(token_texts(" br $+2")[1] == "$");
  std::vector<Token> tokens;
  LexError e;
  REQUIRE(lex_line("lab  ldi  @x,r1", tokens, e));
  CHECK(tokens[0].column == 1);
  CHECK(tokens[1].column == 6);
  CHECK(tokens[2].column == 11);
  CHECK(tokens[2].is("@"));
  CHECK_FALSE(lex_line(" ldi 1?2", tokens, e));
  CHECK(e.column == 7);
  Token s{TokenKind::kString, "\"a\\tb\\\"c\"\"d\"", 1};
  CHECK(string_value(s) == "a\tb\"c\"d");
}

TEST_CASE("numbers: every radix and float spelling", "[asm][lexer]") {
  const auto value = [](std::string_view text) {
    Number n;
    std::string error;
    INFO(text);
    REQUIRE(parse_number(text, n, error));
    return n;
  };
  CHECK(value("123").integer == 123);
  CHECK(value("0x7B").integer == 0x7B);
  CHECK(value("0X7b").integer == 0x7B);
  CHECK(value("07Bh").integer == 0x7B);
  CHECK(value("0FFH").integer == 0xFF);
  CHECK(value("1111011b").integer == 0x7B);
  CHECK(value("173q").integer == 0x7B);
  CHECK(value("173Q").integer == 0x7B);
  CHECK(value("0xFFFFFFFF").integer == 0xFFFFFFFFu);
  CHECK(value("1.5").is_float);
  CHECK(value("1.5").real == 1.5);
  CHECK(value(".5").real == 0.5);
  CHECK(value("3.").real == 3.0);
  CHECK(value("1e-3").real == 0.001);
  CHECK(value("2.5E+4").real == 25000.0);
  Number n;
  std::string error;
  CHECK_FALSE(parse_number("0x", n, error));
  CHECK(error == "missing digits in hexadecimal number '0x'");
  CHECK_FALSE(parse_number("4294967296", n, error));
  CHECK(error == "number '4294967296' does not fit in 32 bits");
  CHECK_FALSE(parse_number("1e", n, error));
  CHECK_FALSE(parse_number("12x", n, error));
  CHECK(error == "invalid digit 'x' in decimal number '12x'");
}

TEST_CASE("expressions: precedence, unary operators, floats, here", "[asm][lexer]") {
  CHECK(integer("1+2*3") == 7);
  CHECK(integer("(1+2)*3") == 9);
  CHECK(integer("-3+10") == 7);
  CHECK(integer("~0") == -1);
  CHECK(integer("+5") == 5);
  CHECK(integer("- -5") == 5);
  CHECK(integer("7/2") == 3);
  CHECK(integer("-7/2") == -3);
  CHECK(integer("7%3") == 1);
  CHECK(integer("1<<4|1") == 17);
  CHECK(integer("1+1<<2") == 8);  // + binds tighter than <<
  CHECK(integer("6&3^1") == 3);   // & over ^
  CHECK(integer("4|2^2") == 4);   // ^ over |
  CHECK(integer("0x80000000>>31") == 1);
  CHECK(integer("$+2") == 0x102);
  CHECK(integer("\"AB\"") == 0x4142);  // a short string is a number
  CHECK(eval("1.5*2").is_float);
  CHECK(eval("1.5*2").real == 3.0);
  CHECK(eval("-0.25").real == -0.25);
  CHECK(eval("1/4.0").real == 0.25);
  CHECK_FALSE(eval("undefined+1").known);
}

TEST_CASE("statements: labels, mnemonics, operands, parallel halves", "[asm][lexer]") {
  SourceLine line{0, 1, 0, "start:  ldi  *+ar0(1+2), r0   ; x"};
  Statement st;
  StatementError e;
  REQUIRE(parse_statement(line, st, e));
  REQUIRE(st.label);
  CHECK(st.label->text == "start");
  REQUIRE(st.first);
  CHECK(st.first->mnemonic.text == "ldi");
  REQUIRE(st.first->operands.size() == 2);
  CHECK(st.first->operands[0].kind == ParsedOperand::Kind::kIndirect);
  CHECK(st.first->operands[0].text == "*+ar0(1+2)");
  CHECK(st.first->operands[1].kind == ParsedOperand::Kind::kRegister);

  SourceLine col1{0, 2, 0, "loop nop"};
  REQUIRE(parse_statement(col1, st, e));
  CHECK(st.label->text == "loop");
  CHECK(st.first->mnemonic.text == "nop");

  SourceLine directive{0, 3, 0, ".text"};  // a directive in column 1 is not a label
  REQUIRE(parse_statement(directive, st, e));
  CHECK_FALSE(st.label);
  CHECK(st.is_directive());

  SourceLine indented{0, 4, 0, "   here: .word 1"};
  REQUIRE(parse_statement(indented, st, e));
  CHECK(st.label->text == "here");

  SourceLine pair{0, 5, 0, " mpyf3 *ar0,*ar1,r0 || addf3 r4,r5,r2"};
  REQUIRE(parse_statement(pair, st, e));
  REQUIRE(st.second);
  CHECK(st.second->mnemonic.text == "addf3");
  CHECK(st.bars_column == 21);

  SourceLine bars{0, 6, 0, "||  stf r2,*ar1"};
  REQUIRE(parse_statement(bars, st, e));
  CHECK(st.continuation);
  CHECK(st.second->operands.size() == 2);

  SourceLine bad{0, 7, 0, " ldi r0,,r1"};
  CHECK_FALSE(parse_statement(bad, st, e));
  CHECK(e.message == "missing operand 2 of LDI");
  CHECK(e.column == 9);
}
