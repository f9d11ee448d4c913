#include "asm/expression.hpp"

#include <algorithm>
#include <cmath>

#include "asm/numbers.hpp"

namespace c30::as {
namespace {

struct Parser {
  std::span<const Token> tokens;
  std::size_t& pos;
  EvalError& error;

  const Token* peek() const { return pos < tokens.size() ? &tokens[pos] : nullptr; }
  bool at(std::string_view punct) const { return peek() != nullptr && peek()->is(punct); }

  ExprPtr fail(uint32_t column, std::string message) {
    if (error.message.empty()) error = {column, std::move(message)};
    return nullptr;
  }
  uint32_t end_column() const { return tokens.empty() ? 1 : tokens.back().end_column(); }

  ExprPtr too_deep(uint32_t column) {
    return fail(column, "expression more than " + std::to_string(kMaxExpressionDepth) +
                            " levels deep (a chain of operators); split it with .set");
  }
  ExprPtr too_nested(uint32_t column) {
    return fail(column, "expression nested more than " + std::to_string(kMaxExpressionNesting) +
                            " levels deep (parentheses and unary operators)");
  }

  ExprPtr binary(ExprPtr lhs, const Token& op, ExprPtr rhs) {
    const uint32_t depth = std::max(lhs->depth, rhs->depth) + 1;
    if (depth > kMaxExpressionDepth) return too_deep(op.column);
    auto node = std::make_unique<Expr>();
    node->depth = depth;
    node->kind = Expr::Kind::kBinary;
    node->op = op.text;
    node->column = op.column;
    node->lhs = std::move(lhs);
    node->rhs = std::move(rhs);
    return node;
  }

  // One precedence level: operand (ops operand)*.
  template <typename Next>
  ExprPtr level(std::initializer_list<std::string_view> ops, Next next) {
    ExprPtr lhs = (this->*next)();
    while (lhs) {
      const Token* t = peek();
      bool match = false;
      for (auto op : ops) match = match || (t != nullptr && t->is(op));
      if (!match) break;
      const Token op = *t;
      ++pos;
      ExprPtr rhs = (this->*next)();
      if (!rhs) return nullptr;
      lhs = binary(std::move(lhs), op, std::move(rhs));
    }
    return lhs;
  }

  ExprPtr parse_or() { return level({"|"}, &Parser::parse_xor); }
  ExprPtr parse_xor() { return level({"^"}, &Parser::parse_and); }
  ExprPtr parse_and() { return level({"&"}, &Parser::parse_shift); }
  ExprPtr parse_shift() { return level({"<<", ">>"}, &Parser::parse_sum); }
  ExprPtr parse_sum() { return level({"+", "-"}, &Parser::parse_product); }
  ExprPtr parse_product() { return level({"*", "/", "%"}, &Parser::parse_unary); }

  // Parentheses and unary operators recurse while parsing: counted, so that
  // the parser stops before the stack does.
  uint32_t nesting = 0;
  struct Nested {
    uint32_t& n;
    explicit Nested(uint32_t& c) : n(++c) {}
    ~Nested() { --n; }
  };

  ExprPtr parse_unary() {
    const Token* t = peek();
    if (t != nullptr && (t->is("-") || t->is("~") || t->is("+"))) {
      const Token op = *t;
      ++pos;
      const Nested level(nesting);
      if (nesting > kMaxExpressionNesting) return too_nested(op.column);
      ExprPtr operand = parse_unary();
      if (!operand) return nullptr;
      auto node = std::make_unique<Expr>();
      node->depth = operand->depth + 1;
      node->kind = Expr::Kind::kUnary;
      node->op = op.text;
      node->column = op.column;
      node->lhs = std::move(operand);
      return node;
    }
    return parse_primary();
  }

  ExprPtr parse_primary() {
    const Token* t = peek();
    if (t == nullptr) return fail(end_column(), "expected an expression");
    auto node = std::make_unique<Expr>();
    node->column = t->column;
    switch (t->kind) {
      case TokenKind::kNumber: {
        Number number;
        std::string message;
        if (!parse_number(t->text, number, message)) return fail(t->column, message);
        ++pos;
        if (number.is_float) {
          node->kind = Expr::Kind::kFloat;
          node->real = number.real;
        } else {
          node->kind = Expr::Kind::kInteger;
          node->integer = static_cast<int64_t>(number.integer);
        }
        return node;
      }
      case TokenKind::kIdentifier:
        ++pos;
        if (t->text == "$") {
          node->kind = Expr::Kind::kHere;
        } else {
          node->kind = Expr::Kind::kSymbol;
          node->name = t->text;
        }
        return node;
      case TokenKind::kString: {
        // A one- to four-character string is a number (TI: character constants).
        const std::string s = string_value(*t);
        if (s.empty() || s.size() > 4) return fail(t->column, "expected an expression, got string " + std::string(t->text));
        ++pos;
        node->kind = Expr::Kind::kInteger;
        for (char c : s) node->integer = (node->integer << 8) | static_cast<unsigned char>(c);
        return node;
      }
      case TokenKind::kPunct:
        if (t->is("(")) {
          const uint32_t open = t->column;
          ++pos;
          const Nested level(nesting);
          if (nesting > kMaxExpressionNesting) return too_nested(open);
          ExprPtr inner = parse_or();
          if (!inner) return nullptr;
          if (!at(")")) {
            const Token* u = peek();
            return fail(u ? u->column : end_column(),
                        u ? "expected ')' to close the '(' at column " + std::to_string(open) + ", got '" +
                                std::string(u->text) + "'"
                          : "expected ')' to close the '(' at column " + std::to_string(open));
          }
          ++pos;
          return inner;
        }
        return fail(t->column, "expected an expression, got '" + std::string(t->text) + "'");
    }
    return fail(t->column, "expected an expression");
  }
};

std::string relocatable_misuse(SymbolResolver& resolver, const Value& v, std::string_view op) {
  return "relocatable value '" + resolver.base_name(v.base) + "' cannot be used with '" + std::string(op) +
         "' (only symbol + constant, symbol - constant and label - label in one section are allowed)";
}

double as_double(const Value& v) { return v.is_float ? v.real : static_cast<double>(v.integer); }

}  // namespace

ExprPtr parse_expression(std::span<const Token> tokens, std::size_t& pos, EvalError& error) {
  Parser parser{tokens, pos, error};
  return parser.parse_or();
}

bool evaluate(const Expr& e, SymbolResolver& resolver, Value& out, EvalError& error) {
  switch (e.kind) {
    case Expr::Kind::kInteger: out = Value{}; out.integer = e.integer; return true;
    case Expr::Kind::kFloat: out = Value{}; out.is_float = true; out.real = e.real; return true;
    case Expr::Kind::kSymbol: out = resolver.lookup(e.name, e.column); return true;
    case Expr::Kind::kHere: out = resolver.here(); return true;
    case Expr::Kind::kUnary: {
      Value v;
      if (!evaluate(*e.lhs, resolver, v, error)) return false;
      out = v;
      if (e.op == "+") return true;
      if (v.relocatable() && v.known) {
        error = {e.column, relocatable_misuse(resolver, v, e.op)};
        return false;
      }
      if (v.is_float) {
        if (e.op == "~") {
          error = {e.column, "'~' needs an integer operand"};
          return false;
        }
        out.real = -v.real;
        return true;
      }
      if (e.op == "-" && v.integer == INT64_MIN) {
        error = {e.column, "integer overflow: -(" + std::to_string(v.integer) + ") does not fit in 64 bits"};
        return false;
      }
      out.integer = e.op == "-" ? -v.integer : ~v.integer;
      out.address = false;
      return true;
    }
    case Expr::Kind::kBinary: break;
  }
  Value a, b;
  if (!evaluate(*e.lhs, resolver, a, error) || !evaluate(*e.rhs, resolver, b, error)) return false;
  const std::string_view op = e.op;
  out = Value{};
  out.known = a.known && b.known;
  if (!out.known) {
    // Pass 1 with a forward reference: the value is unknown, but keep whether
    // it is address-like so sizes and operand kinds can still be decided.
    out.address = a.address || b.address;
    out.base = a.relocatable() ? a.base : b.base;
    out.is_float = a.is_float || b.is_float;
    return true;
  }
  if (a.relocatable() || b.relocatable()) {
    if (a.is_float || b.is_float) {
      error = {e.column, "a float cannot be combined with relocatable value '" +
                             resolver.base_name(a.relocatable() ? a.base : b.base) + "'"};
      return false;
    }
    if (op == "+" && !(a.relocatable() && b.relocatable())) {
      out = a.relocatable() ? a : b;
      out.integer = a.integer + b.integer;
      return true;
    }
    if (op == "-" && a.relocatable() && !b.relocatable()) {
      out = a;
      out.integer = a.integer - b.integer;
      return true;
    }
    if (op == "-" && a.relocatable() && b.relocatable()) {
      const auto pa = resolver.position(a.base), pb = resolver.position(b.base);
      if (!pa || !pb || pa->first != pb->first) {
        error = {e.column, "cannot subtract '" + resolver.base_name(b.base) + "' from '" + resolver.base_name(a.base) +
                               "': only labels of the same section can be subtracted"};
        return false;
      }
      out.integer = (pa->second + a.integer) - (pb->second + b.integer);
      return true;
    }
    error = {e.column, relocatable_misuse(resolver, a.relocatable() ? a : b, op)};
    return false;
  }
  out.address = false;
  if (a.is_float || b.is_float) {
    const double x = as_double(a), y = as_double(b);
    out.is_float = true;
    if (op == "+") out.real = x + y;
    else if (op == "-") out.real = x - y;
    else if (op == "*") out.real = x * y;
    else if (op == "/") {
      if (y == 0.0) {
        error = {e.column, "division by zero"};
        return false;
      }
      out.real = x / y;
    } else {
      error = {e.column, "'" + std::string(op) + "' needs integer operands"};
      return false;
    }
    return true;
  }
  const int64_t x = a.integer, y = b.integer;
  const auto ux = static_cast<uint64_t>(x);
  // 64-bit arithmetic: a result that does not fit is an error (it wrapped
  // silently: 0x80000000*0x80000000*4+5 assembled as 5).
  bool overflow = false;
  if (op == "+") overflow = __builtin_add_overflow(x, y, &out.integer);
  else if (op == "-") overflow = __builtin_sub_overflow(x, y, &out.integer);
  else if (op == "*") overflow = __builtin_mul_overflow(x, y, &out.integer);
  else if (op == "/" || op == "%") {
    if (y == 0) {
      error = {e.column, op == "/" ? "division by zero" : "remainder by zero"};
      return false;
    }
    if (x == INT64_MIN && y == -1) out.integer = op == "/" ? x : 0;
    else out.integer = op == "/" ? x / y : x % y;
  } else if (op == "<<" || op == ">>") {
    if (y < 0 || y > 63) {
      error = {e.column, "shift count " + std::to_string(y) + " is outside 0-63"};
      return false;
    }
    out.integer = op == "<<" ? static_cast<int64_t>(ux << y) : (x >> y);
    overflow = op == "<<" && (out.integer >> y) != x;  // bits (or the sign) shifted out
  } else if (op == "&") out.integer = x & y;
  else if (op == "^") out.integer = x ^ y;
  else if (op == "|") out.integer = x | y;
  if (overflow) {
    error = {e.column, "integer overflow: " + std::to_string(x) + " " + std::string(op) + " " + std::to_string(y) +
                           " does not fit in 64 bits"};
    return false;
  }
  return true;
}

std::string describe_value(const Value& v, SymbolResolver& resolver) {
  if (v.is_float) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.9g", v.real);
    return buffer;
  }
  if (v.relocatable()) {
    std::string s = resolver.base_name(v.base);
    if (v.integer > 0) s += "+" + std::to_string(v.integer);
    if (v.integer < 0) s += std::to_string(v.integer);
    return s;
  }
  return std::to_string(v.integer);
}

}  // namespace c30::as
