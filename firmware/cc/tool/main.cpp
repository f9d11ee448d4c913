// c30cc: compile the c30cc C subset for the TMS320C30 (docs/c-subset.md).
//   c30cc -S a.c            assembly (a.asm) with C source lines as comments
//   c30cc -c a.c            object (a.obj)
//   c30cc a.c b.c -o p.out  compile, assemble, link with the runtime
#include <CLI/CLI.hpp>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cc/compiler.hpp"
#include "diag/input_file.hpp"

namespace {
std::string with_extension(const std::string& p, const char* e) { return std::filesystem::path(p).replace_extension(e).string(); }
bool ends_with(const std::string& s, const std::string& x) { return s.size() >= x.size() && s.compare(s.size() - x.size(), x.size(), x) == 0; }
// -D NAME, NAME=VALUE or NAME(ARGS)=VALUE: true when the text starts with a macro name (an identifier).
bool starts_with_macro_name(const std::string& d) {
  auto ident = [](char c, bool first) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' || (!first && std::isdigit(static_cast<unsigned char>(c)));
  };
  size_t i = 0;
  while (i < d.size() && ident(d[i], i == 0)) ++i;
  return i > 0 && (i == d.size() || d[i] == '=' || d[i] == '(');
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30cc: a C-subset cross-compiler for the TMS320C30 (docs/c-subset.md)"};
  std::vector<std::string> inputs, includes, defines;
  std::string output, command_file;
  bool asm_only = false, object_only = false, fast_mpyi = false, no_comments = false, line_info = false;
  app.add_option("FILES", inputs, "C sources (.c), assembly (.asm) or objects (.obj)")->required();
  app.add_option("-o", output, "output file (default a.out when linking)");
  auto* asm_flag = app.add_flag("-S", asm_only, "write assembly (FILE.asm) with C source lines as comments");
  app.add_flag("-c", object_only, "write objects (FILE.obj), do not link")->excludes(asm_flag);
  int level = 1;
  app.add_option("-O", level, "optimisation level: -O0 every variable and temporary in memory, -O1 (default) register allocation, -O2 also RPTB loops")
      ->check(CLI::Range(0, 2));
  // one value per -I/-D (repeatable), so `-I dir file.c` leaves file.c to FILES
  app.add_option("-I", includes, "include directory (after firmware/include); repeatable")->allow_extra_args(false);
  app.add_option("-D", defines, "define a macro (NAME or NAME=VALUE); repeatable")->allow_extra_args(false);
  app.add_option("-T", command_file, "linker command file (default: the C30 map, see c30ld)");
  app.add_flag("--fast-mpyi", fast_mpyi, "int * int with one MPYI (exact only for 24-bit operands)");
  app.add_flag("--no-source-comments", no_comments, "leave C source lines out of the assembly");
  app.add_flag("-g", line_info, "source-line information (COFF line numbers) for c30run --profile-lines and --debug");
  app.footer("Diagnostics: file:line:col: error: message. Exit status: 0 ok, 1 compile/assemble/link errors, 2 bad usage.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "c30cc: error: " << e.what() << " (see c30cc --help)\n";
    return 2;
  }
  for (const auto& d : defines) {  // cpp would say "<command-line>: error: ..." and fail as a compile error
    if (!starts_with_macro_name(d)) {
      std::cerr << "c30cc: error: -D '" << d << "': expected a macro name (-D NAME or -D NAME=VALUE)\n";
      return 2;
    }
  }
  c30::cc::Options opt;
  opt.opt_level = level;
  opt.include_dirs = includes;
  opt.defines = defines;
  opt.fast_mpyi = fast_mpyi;
  opt.source_comments = !no_comments;
  opt.line_info = line_info;
  if ((asm_only || object_only) && !output.empty() && inputs.size() > 1) {
    std::cerr << "c30cc: error: -o with -S or -c takes one input\n";
    return 2;
  }
  {  // every file written (its name as below) must differ from every file read
    std::vector<c30::diag::NamedPath> reads = {{command_file, "the command file"}};
    for (const auto& in : inputs) reads.push_back({in, "an input"});
    std::vector<std::string> writes;
    if (asm_only || object_only) {
      for (const auto& in : inputs) {
        const bool c_source = !(ends_with(in, ".obj") || ends_with(in, ".o") || ends_with(in, ".asm") || ends_with(in, ".s"));
        if (asm_only && c_source) writes.push_back(output.empty() ? with_extension(in, ".asm") : output);
        if (object_only && !(ends_with(in, ".obj") || ends_with(in, ".o"))) {
          writes.push_back(output.empty() ? with_extension(in, ".obj") : output);
        }
      }
    } else {
      writes.push_back(output.empty() ? "a.out" : output);
    }
    for (const std::string& w : writes) {
      if (const std::string clash = c30::diag::same_file_conflict(w, reads); !clash.empty()) {
        std::cerr << "c30cc: error: " << clash << ": refusing to overwrite it\n";
        return 2;
      }
    }
  }
  std::vector<c30::link::InputObject> objects;
  bool failed = false;
  for (const auto& in : inputs) {  // an input that cannot be read is bad usage, as in the other tools
    if (const std::string why = c30::diag::unreadable_reason(in); !why.empty()) {
      std::cerr << "c30cc: error: " << in << ": " << why << "\n";
      return 2;
    }
  }
  for (const auto& in : inputs) {
    std::string error;
    if (ends_with(in, ".obj") || ends_with(in, ".o")) {
      auto r = c30::coff::read_file(in);
      if (!r.file) { std::cerr << "c30cc: error: " << in << ": " << r.error.describe() << "\n"; return 2; }
      objects.push_back({in, std::move(*r.file)});
      continue;
    }
    std::string assembly;
    if (ends_with(in, ".asm") || ends_with(in, ".s")) {
      std::ifstream f(in);
      std::stringstream s;
      s << f.rdbuf();
      assembly = s.str();
    } else {
      auto c = c30::cc::compile_file(in, opt);
      c30::print_diagnostics(std::cerr, c.diagnostics);
      if (!c.ok()) { failed = true; continue; }
      assembly = c.assembly;
      if (asm_only) {
        if (output == "-") {  // -S -o -: the assembly on stdout
          std::cout << assembly;
          continue;
        }
        const std::string out = output.empty() ? with_extension(in, ".asm") : output;
        std::ofstream f(out);
        f << assembly;
        if (!f) { std::cerr << "c30cc: error: cannot write '" << out << "'\n"; return 2; }
        continue;
      }
    }
    // (generated from C: its errors at the C line; an .asm input is its own source)
    const bool generated = !(ends_with(in, ".asm") || ends_with(in, ".s"));
    auto o = generated ? c30::cc::assemble_generated(assembly, in) : c30::cc::assemble(assembly, in);
    c30::print_diagnostics(std::cerr, o.diagnostics);
    if (!o.object) { failed = true; continue; }
    if (object_only) {
      const std::string out = output.empty() ? with_extension(in, ".obj") : output;
      if (!c30::coff::write_file(out, *o.object, error)) { std::cerr << "c30cc: error: " << error << "\n"; return 2; }
      continue;
    }
    objects.push_back({in, std::move(*o.object)});
  }
  if (failed) return 1;
  if (asm_only || object_only) return 0;
  std::string cmd_text;
  if (!command_file.empty()) {
    std::string why;
    const std::optional<std::string> text = c30::diag::read_input_file(command_file, why);
    if (!text) {
      std::cerr << "c30cc: error: cannot read command file '" << command_file << "': " << why << "\n";
      return 2;
    }
    cmd_text = *text;
  }
  auto l = c30::cc::link_with_runtime(objects, cmd_text, command_file);
  c30::print_diagnostics(std::cerr, l.diagnostics);
  if (!l.executable) return 1;
  std::string error;
  const std::string out = output.empty() ? "a.out" : output;
  if (!c30::coff::write_file(out, *l.executable, error)) { std::cerr << "c30cc: error: " << error << "\n"; return 2; }
  return 0;
}
