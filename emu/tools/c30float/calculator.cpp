#include "calculator.hpp"

#include <istream>
#include <ostream>
#include <sstream>

#include "arith/status.hpp"
#include "eval_ops.hpp"

namespace c30::tools {

namespace {

int hex_digits_of(FloatFormat f) {
  switch (f) {
    case FloatFormat::Short: return 4;
    case FloatFormat::Single: return 8;
    case FloatFormat::Extended: break;
  }
  return 10;
}

const char* format_name(FloatFormat f) {
  switch (f) {
    case FloatFormat::Short: return "short";
    case FloatFormat::Single: return "single";
    case FloatFormat::Extended: break;
  }
  return "extended";
}

Encoded encode_as(double v, FloatFormat f) {
  switch (f) {
    case FloatFormat::Short: return encode_short(v);
    case FloatFormat::Single: return encode_single(v);
    case FloatFormat::Extended: break;
  }
  return encode_extended(v);
}

// What encode tells the user about a value it could not keep (docs/fidelity.md F4).
std::vector<std::string> encode_warnings(const std::string& text, const Encoded& e, FloatFormat f) {
  std::vector<std::string> said;
  const std::string name = format_name(f);
  if (e.overflow) {
    // Saturation keeps the sign: -1e39 becomes the most negative value, not the largest.
    const bool negative = (e.value.mantissa & 0x80000000u) != 0;
    said.push_back(text + " saturated to the most " + (negative ? "negative " : "positive ") + name + " value");
  }
  if (e.underflow) said.push_back(text + " is nearer 0 than any non-zero " + name + " value; encoded as 0");
  if (e.nan) said.push_back(text + " is NaN; encoded as 0");
  return said;
}

std::string flag_text(uint32_t st, bool with_carry) {
  std::ostringstream s;
  s << "N=" << ((st & st::kN) ? 1 : 0) << " Z=" << ((st & st::kZ) ? 1 : 0)
    << " V=" << ((st & st::kV) ? 1 : 0) << " UF=" << ((st & st::kUF) ? 1 : 0);
  if (with_carry) s << " C=" << ((st & st::kC) ? 1 : 0);
  return s.str();
}

// A float operand: 0x + 8 hex digits (single word), ee:mmmmmmmm, or a decimal
// encoded as `encode` does (what it saturated or zeroed is added to `warnings`).
bool parse_float_operand(const std::string& text, Extended& value, std::string& error,
                         std::vector<std::string>& warnings) {
  if (text.find(':') != std::string::npos) {
    if (auto x = parse_extended(text)) {
      value = *x;
      return true;
    }
    error = "bad extended value '" + text + "' (expected ee:mmmmmmmm)";
    return false;
  }
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    if (auto w = parse_hex_word(text, 8, true)) {
      value = from_single(*w);
      return true;
    }
    error = "bad single word '" + text + "' (expected 0x and at most 8 hex digits)";
    return false;
  }
  if (auto d = parse_decimal(text)) {
    const Encoded e = encode_single(*d);
    for (std::string& w : encode_warnings(text, e, FloatFormat::Single)) warnings.push_back(std::move(w));
    value = e.value;
    return true;
  }
  error = "bad float operand '" + text + "' (expected 0xhhhhhhhh, ee:mmmmmmmm, a decimal number, inf or nan)";
  return false;
}

// An integer operand: 0x + up to 8 hex digits, or a decimal in -2^31..2^32-1.
bool parse_int_operand(const std::string& text, uint32_t& value, std::string& error) {
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    if (auto w = parse_hex_word(text, 8, true)) {
      value = *w;
      return true;
    }
    error = "bad integer word '" + text + "' (expected 0x and at most 8 hex digits)";
    return false;
  }
  if (auto v = parse_int_word(text)) {
    value = *v;
    return true;
  }
  error = "bad integer operand '" + text + "' (expected 0xhhhhhhhh or an integer in -2147483648..4294967295)";
  return false;
}

std::string register_result(Extended x) {
  return "result=" + format_extended(x) + " (" + shortest_decimal(x, FloatFormat::Extended) + ")";
}

std::string integer_result(uint32_t w) {
  return "result=" + format_word(w) + " (" + std::to_string(static_cast<int32_t>(w)) + ")";
}

std::vector<std::string> split_words(const std::string& line) {
  std::istringstream s(line);
  std::vector<std::string> words;
  for (std::string w; s >> w;) words.push_back(w);
  return words;
}

}  // namespace

int Calculator::encode(const std::vector<std::string>& values, FloatFormat format) {
  int status = 0;
  for (const std::string& text : values) {
    const auto v = parse_decimal(text);
    if (!v) {
      err_ << "c30float: error: '" << text << "' is not a decimal number (nor inf or nan)\n";
      return 2;
    }
    const Encoded e = encode_as(*v, format);
    for (const std::string& w : encode_warnings(text, e, format)) err_ << "c30float: warning: " << w << "\n";
    if (format == FloatFormat::Extended) {
      out_ << format_extended(e.value) << "\n";
    } else {
      out_ << format_word(e.word, hex_digits_of(format)) << "\n";
    }
  }
  return status;
}

int Calculator::decode(const std::vector<std::string>& words, FloatFormat format, bool exact) {
  for (const std::string& text : words) {
    Extended x;
    if (format == FloatFormat::Extended) {
      const auto v = parse_extended(text);
      if (!v) {
        err_ << "c30float: error: '" << text << "' is not an extended value (expected ee:mmmmmmmm)\n";
        return 2;
      }
      x = *v;
    } else {
      const int digits = hex_digits_of(format);
      const auto w = parse_hex_word(text, digits, false);
      if (!w) {
        err_ << "c30float: error: '" << text << "' is not a " << format_name(format)
             << " word (expected at most " << digits << " hex digits)\n";
        return 2;
      }
      x = format == FloatFormat::Short ? from_short(static_cast<uint16_t>(*w)) : from_single(*w);
    }
    out_ << (exact ? exact_decimal(x) : shortest_decimal(x, format)) << "\n";
  }
  return 0;
}

bool Calculator::eval_one(const std::vector<std::string>& args, uint32_t st, std::string& line,
                          std::string& error, std::vector<std::string>& warnings) const {
  if (args.empty()) {
    error = "missing operation";
    return false;
  }
  const EvalOp* op = find_eval_op(args[0]);
  if (!op) {
    error = "unknown operation '" + args[0] + "'";
    return false;
  }
  const auto given = static_cast<int>(args.size()) - 1;
  if (given != op->arity) {
    error = std::string(op->name) + " takes " + std::to_string(op->arity) + " operand" +
            (op->arity == 1 ? "" : "s") + ", got " + std::to_string(given);
    return false;
  }
  // Operands in the chip's order: A = src, B = dst.
  Extended fa, fb;
  uint32_t ia = 0, ib = 0;
  for (int i = 0; i < op->arity; ++i) {
    const std::string& text = args[static_cast<size_t>(i) + 1];
    const bool ok = op->operands == OperandKind::Float
                        ? parse_float_operand(text, i == 0 ? fa : fb, error, warnings)
                        : parse_int_operand(text, i == 0 ? ia : ib, error);
    if (!ok) return false;
  }

  std::string result;
  if (op->float_binary) {
    const Extended r = op->float_binary(fb, fa, st);
    result = register_result(r);
  } else if (op->float_unary) {
    result = register_result(op->float_unary(fa, st));
  } else if (op->int_binary) {
    result = integer_result(op->int_binary(ib, ia, st));
  } else if (op->int_unary) {
    result = integer_result(op->int_unary(ia, st));
  } else if (op->float_to_int) {
    const uint32_t w = op->float_to_int(fa, st);
    result = op->result == ResultKind::SingleWord
                 ? "result=" + format_word(w) + " (" + shortest_decimal(from_single(w), FloatFormat::Single) + ")"
                 : integer_result(w);
  } else if (op->int_to_float) {
    result = register_result(op->int_to_float(ia, st));
  }
  const std::string flags = flag_text(st, op->integer_flags);
  line = op->result == ResultKind::FlagsOnly ? flags : result + " " + flags;
  return true;
}

int Calculator::eval(const std::vector<std::string>& args, const std::string& st_text, std::istream& in) {
  const auto st = parse_hex_word(st_text, 8, false);
  if (!st) {
    err_ << "c30float: error: bad --st value '" << st_text << "' (expected hex, e.g. 0x80)\n";
    return 2;
  }
  std::string line, error;
  std::vector<std::string> warnings;
  if (!(args.size() == 1 && args[0] == "-")) {
    if (!eval_one(args, *st, line, error, warnings)) {
      err_ << "c30float: error: " << error << "\n";
      return 2;
    }
    for (const std::string& w : warnings) err_ << "c30float: warning: " << w << "\n";
    out_ << line << "\n";
    return 0;
  }
  int status = 0;
  int line_number = 0;
  for (std::string input; std::getline(in, input);) {
    ++line_number;
    const auto words = split_words(input);
    warnings.clear();
    const bool ok = eval_one(words, *st, line, error, warnings);
    // Warnings go to stderr with their input line, so stdout keeps one line per input line.
    for (const std::string& w : warnings) err_ << "c30float: warning: line " << line_number << ": " << w << "\n";
    if (!ok) {
      out_ << "error: " << error << "\n";
      status = 2;
      continue;
    }
    out_ << line << "\n";
  }
  return status;
}

}  // namespace c30::tools
