// c30float: the TMS320C30 number calculator. Encodes and decodes the chip's
// float formats and evaluates any ALU operation with the chip's flags.
// The output formats are stable (scripts parse them): see docs/tools.md.

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "arith/number_text.hpp"
#include "calculator.hpp"

namespace {

constexpr const char* kEvalHelp = R"(Operands: 0x + up to 8 hex digits is a single-precision word for float operations,
a 32-bit integer for FLOAT and integer operations; ee:mmmmmmmm is a 40-bit
extended register value (exponent byte : mantissa word); a decimal number (or
inf, -inf, nan) is converted as `encode` does: nearest single, out-of-range values
saturated and NaN as 0 with a warning on stderr; integers for integer operations.

Operand order is the chip's: `OP src dst` as in `OP src, dst`, so
`eval SUBF 1.0 3.0` computes 3.0 - 1.0 and `eval ASH 3 0x1` shifts 1 by 3.

Output, one line per operation:
  result=R (DECIMAL) N=n Z=z V=v UF=u [C=c]
R is ee:mmmmmmmm for a float register result, 0x + 8 hex digits for integer
results and for STF's single word. CMPF, CMPI and TSTB print only the flags.
C= is printed for integer operations. With `eval -` one `OP A [B]` is read per
input line; a bad line prints `error: ...` and the run continues (exit 2).

Operations: ADDF SUBF SUBRF MPYF CMPF NEGF ABSF NORM RND LDF LDE LDM FIX STF
FLOAT ADDI ADDC SUBI SUBB SUBRI SUBRB SUBC MPYI CMPI NEGI NEGB ABSI AND ANDN OR
XOR NOT TSTB ASH LSH ROL ROLC ROR RORC)";

c30::FloatFormat pick_format(bool short_fmt, bool extended) {
  if (short_fmt) return c30::FloatFormat::Short;
  if (extended) return c30::FloatFormat::Extended;
  return c30::FloatFormat::Single;
}

bool is_subcommand(CLI::App& app, const std::string& name) {
  try {
    app.get_subcommand(name);
    return true;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}

// The first argument before any `--` that reads as a negative non-finite value
// (-inf, -nan): CLI11 takes it for an option, so a parse error should say so.
std::string negative_non_finite(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    const auto v = c30::parse_decimal(a);
    if (a.size() > 1 && a[0] == '-' && !(a[1] >= '0' && a[1] <= '9') && a[1] != '.' && v && !std::isfinite(*v))
      return a;
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30float: TMS320C30 floating-point and ALU calculator (exact to TI's rules)"};
  app.require_subcommand(1);
  app.footer("Run `c30float SUBCOMMAND --help` for each subcommand. Exit status: 0 ok, 2 bad input.");

  bool short_fmt = false, extended = false, single = false, exact = false;
  std::vector<std::string> values;
  std::string st_text = "0";

  auto* encode = app.add_subcommand("encode", "print the C30 word of each decimal VALUE");
  encode->add_flag("--short", short_fmt, "16-bit short-immediate format (0xhhhh)");
  encode->add_flag("--single", single, "32-bit single format (0xhhhhhhhh, the default)");
  encode->add_flag("--extended", extended, "40-bit extended register format (ee:mmmmmmmm)");
  encode->add_option("VALUE", values, "decimal numbers, e.g. 1.0 -0.1 3.4e38, or inf, -inf, nan")->required();
  encode->footer("Rounds to nearest, ties away from zero. Out-of-range values and +-inf saturate to\n"
                 "the most positive or most negative value, values nearer 0 than the least positive\n"
                 "become 0, NaN becomes 0: each with a warning on stderr, exit status 0. Write\n"
                 "-inf and -nan after --, or CLI11 reads them as options: c30float encode -- -inf.");

  auto* decode = app.add_subcommand("decode", "print the exact value of each C30 word HEX");
  decode->add_flag("--short", short_fmt, "16-bit short-immediate format");
  decode->add_flag("--single", single, "32-bit single format (the default)");
  decode->add_flag("--extended", extended, "40-bit extended format, written ee:mmmmmmmm");
  decode->add_flag("--exact", exact, "print every digit instead of the shortest round-trip decimal");
  decode->add_option("HEX", values, "words, e.g. 0x00000000 or 0xFC4CCCCD (ee:mmmmmmmm with --extended)")
      ->required();
  decode->footer("Exit status: 0 ok, 2 bad input.");  // (else CLI11 shows the top level's footer)

  auto* eval = app.add_subcommand("eval", "evaluate OP A [B] as the C30 ALU does, or `eval -` for stdin");
  eval->add_option("--st", st_text, "initial status register (hex), e.g. 0x81 for C and OVM set");
  eval->add_option("OP_AND_OPERANDS", values, "OP A [B], or - to read one OP A [B] per line")->required();
  eval->footer(kEvalHelp);

  for (CLI::App* sub : {encode, decode}) {
    auto* s = sub->get_option("--short");
    auto* x = sub->get_option("--extended");
    auto* g = sub->get_option("--single");
    s->excludes(x)->excludes(g);
    x->excludes(g);
  }
  for (CLI::App* sub : {encode, decode, eval}) {
    sub->positionals_at_end();
    sub->group("Subcommands");
  }
  if (argc > 1 && argv[1][0] != '-' && !is_subcommand(app, argv[1])) {
    std::cerr << "c30float: error: unknown subcommand '" << argv[1] << "' (expected encode, decode or eval)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string value = negative_non_finite(argc, argv);
    if (!value.empty()) {
      std::cerr << "c30float: error: " << value << " reads as an option; write such values after --, e.g. "
                << "c30float " << argv[1] << " -- " << value << "\n";
      return 2;
    }
    std::cerr << "c30float: error: " << e.what() << " (see c30float --help)\n";
    return 2;
  }

  // After a first positional, CLI11 passes a `--` on as a value: it is the
  // separator wherever it stands (`c30float eval ADDF 1.0 -- -inf`).
  std::erase(values, "--");
  c30::tools::Calculator calc(std::cout, std::cerr);
  const c30::FloatFormat format = pick_format(short_fmt, extended);
  if (*encode) return calc.encode(values, format);
  if (*decode) return calc.decode(values, format, exact);
  return calc.eval(values, st_text, std::cin);
}
