// c30as: the TMS320C30 assembler (TI/GNU C3x syntax -> COFF object), with an
// optional listing and a one-step assemble-and-link mode. See docs/asm.md.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "asm/assembler.hpp"
#include "asm/listing.hpp"
#include "asm/object_writer.hpp"
#include "coff/coff.hpp"
#include "diag/input_file.hpp"
#include "link/linker.hpp"

namespace {

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string with_extension(const std::string& path, const char* extension) {
  return std::filesystem::path(path).replace_extension(extension).string();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30as: assemble TMS320C30 source (TI/GNU C3x syntax) into a COFF object"};
  std::string input, output, listing_file, entry, command_file;
  std::vector<std::string> include_dirs;
  bool object_only = false, listing = false, link = false;
  int mrev = 0;
  app.add_option("FILE", input, "assembly source (.asm)")->required();
  app.add_option("-o,--output", output,
                 "output file (default FILE with .obj); a name ending in .out assembles and links in one step");
  app.add_flag("-c", object_only, "write the object only (never link)");
  app.add_flag("-l", listing, "write a listing next to the input (FILE with .lst)");
  app.add_option("--listing", listing_file, "write the listing to this file");
  app.add_option("-I,--include", include_dirs, "directory searched for .copy/.include files (after the including file's own)");
  app.add_option("--mrev", mrev, "C30 silicon revision; 7 or more enables IDLE2, LOPOWER, MAXSPEED")->check(CLI::Range(0, 99));
  app.add_flag("--link", link, "assemble and link with the default C30 memory map (c30ld's), writing an executable");
  app.add_option("-e,--entry", entry, "entry point symbol when linking (default _c_int00, else start, else .text)");
  app.add_option("-T,--command-file", command_file, "linker command file when linking (default: the C30 map)");
  app.footer("Diagnostics: file:line:column: error|warning: message (at most 20 errors).\n"
             "Exit status: 0 assembled (warnings allowed), 1 assembly or link errors, 2 bad usage or unwritable output.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "c30as: error: " << e.what() << " (see c30as --help)\n";
    return 2;
  }

  if (const std::string why = c30::diag::unreadable_reason(input); !why.empty()) {
    std::cerr << "c30as: error: " << input << ": " << why << "\n";  // bad usage, as in the other tools
    return 2;
  }
  if (listing && listing_file.empty()) listing_file = with_extension(input, ".lst");
  if (output.empty()) output = with_extension(input, link ? ".out" : ".obj");
  const std::vector<c30::diag::NamedPath> reads = {{input, "the source"}, {command_file, "the command file"}};
  for (const auto& [path, others] : {std::pair{output, reads}, std::pair{listing_file, reads}}) {
    if (const std::string clash = c30::diag::same_file_conflict(path, others); !clash.empty()) {
      std::cerr << "c30as: error: " << clash << ": refusing to overwrite it\n";
      return 2;
    }
  }
  if (const std::string clash = c30::diag::same_file_conflict(listing_file, {{output, "the output"}}); !clash.empty()) {
    std::cerr << "c30as: error: " << clash << ": give the listing and the output different names\n";
    return 2;
  }
  c30::as::Options options;
  options.include_dirs = include_dirs;
  options.silicon_revision = mrev;
  c30::as::Result result = c30::as::assemble_file(input, options);
  c30::print_diagnostics(std::cerr, result.diagnostics);

  if (!listing_file.empty()) {
    std::ofstream out(listing_file);
    out << c30::as::render_listing(result.program);
    if (!out) {
      std::cerr << "c30as: error: cannot write listing '" << listing_file << "'\n";
      return 2;
    }
  }
  if (!result.ok()) return 1;

  const bool linking = !object_only && (link || ends_with(output, ".out"));
  c30::coff::File object = c30::as::to_coff(result.program);
  std::string error;
  if (!linking) {
    if (!c30::coff::write_file(output, object, error)) {
      std::cerr << "c30as: error: " << error << "\n";
      return 2;
    }
    return 0;
  }
  c30::link::Options link_options;
  link_options.entry = entry;
  if (!command_file.empty()) {
    std::string why;
    const std::optional<std::string> text = c30::diag::read_input_file(command_file, why);
    if (!text) {
      std::cerr << "c30as: error: cannot read command file '" << command_file << "': " << why << "\n";
      return 2;
    }
    link_options.command_file = *text;
    link_options.command_file_name = command_file;
  }
  c30::link::Result linked = c30::link::link({{input, std::move(object)}}, link_options);
  c30::print_diagnostics(std::cerr, linked.diagnostics);
  if (!linked.executable) return 1;
  if (!c30::coff::write_file(output, *linked.executable, error)) {
    std::cerr << "c30as: error: " << error << "\n";
    return 2;
  }
  return 0;
}
