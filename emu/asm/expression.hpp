// Stage 4: expressions — parsed once into a tree, evaluated in each pass.
//
// Grammar (C precedence, lowest first; all binary operators left-associative):
//   expr    := xor ('|' xor)*
//   xor     := and ('^' and)*
//   and     := shift ('&' shift)*
//   shift   := sum (('<<' | '>>') sum)*
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/' | '%') unary)*
//   unary   := ('-' | '~' | '+') unary | primary
//   primary := number | symbol | '$' | '(' expr ')'
//
// Values are absolute integers (64-bit while computing), floats, or
// relocatable: a base symbol (label, section or external) plus a constant.
// The usual rules: reloc + const, const + reloc, reloc - const, and the
// difference of two labels of one section (an absolute number); anything else
// involving a relocatable value (sym*2, -sym, sym1+sym2) is an error.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "asm/lexer.hpp"

namespace c30::as {

struct Expr {
  enum class Kind : uint8_t { kInteger, kFloat, kSymbol, kHere, kUnary, kBinary };
  Kind kind = Kind::kInteger;
  std::string_view op;        // operator text for kUnary/kBinary
  int64_t integer = 0;
  double real = 0.0;
  std::string_view name;      // kSymbol
  uint32_t column = 0;        // of the token that starts this node (the operator for binary nodes)
  uint32_t depth = 1;         // levels of the tree from here down (bounded: kMaxExpressionDepth)
  std::unique_ptr<Expr> lhs, rhs;
};
// Evaluation recurses over the tree, and parsing over parentheses and unary
// operators (several frames a level): a deeper one (20000 terms of `1+1+...`,
// 10000 nested parentheses) is an error, not a stack overflow.
inline constexpr uint32_t kMaxExpressionDepth = 1000;
inline constexpr uint32_t kMaxExpressionNesting = 256;
using ExprPtr = std::unique_ptr<Expr>;

inline constexpr int32_t kNoBase = -1;

struct Value {
  bool is_float = false;
  double real = 0.0;
  int64_t integer = 0;      // the value, or the addend of a relocatable value
  int32_t base = kNoBase;   // symbol id of a relocatable value's base
  bool address = false;     // derived from a label, an external or '$' (a bare one is a direct operand)
  bool known = true;        // false in pass 1 when it depends on a symbol not yet defined

  bool relocatable() const { return base != kNoBase; }
  bool absolute_integer() const { return known && !is_float && base == kNoBase; }
};

struct EvalError {
  uint32_t column = 0;
  std::string message;
};

// What evaluation needs from the assembler.
class SymbolResolver {
 public:
  virtual ~SymbolResolver() = default;
  // The value of `name` (a label is {base = its symbol, integer = 0}); an
  // undefined symbol gives known = false in pass 1 and an external in pass 2.
  virtual Value lookup(std::string_view name, uint32_t column) = 0;
  virtual Value here() = 0;
  // Section and offset of a base symbol; nullopt for an external.
  virtual std::optional<std::pair<int32_t, int64_t>> position(int32_t base) = 0;
  virtual std::string base_name(int32_t base) = 0;
};

// Parses an expression starting at tokens[pos]; stops before the first token
// that cannot continue it. Returns nullptr with `error` on a syntax error.
ExprPtr parse_expression(std::span<const Token> tokens, std::size_t& pos, EvalError& error);

bool evaluate(const Expr& expr, SymbolResolver& resolver, Value& out, EvalError& error);

// "0x1F", "-3", "1.5", "label+2": for messages.
std::string describe_value(const Value& value, SymbolResolver& resolver);

}  // namespace c30::as
