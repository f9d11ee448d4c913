// c30ld: links C30 COFF objects into an executable with a TI lnk30-style
// command file (or the default C30 memory map). See docs/tools.md.
#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

#include "coff/coff.hpp"
#include "diag/input_file.hpp"
#include "link/linker.hpp"
#include "link/map_file.hpp"

int main(int argc, char** argv) {
  CLI::App app{"c30ld: link TMS320C30 COFF objects into an executable"};
  std::vector<std::string> inputs;
  std::string output = "a.out", command_file, entry, map_file;
  bool print_default = false;
  app.add_option("OBJECT", inputs, "object files (.obj); a file ending in .cmd is taken as the command file");
  app.add_option("-o,--output", output, "executable to write (default a.out)");
  app.add_option("-T,--command-file", command_file, "linker command file (MEMORY/SECTIONS); default: the C30 map");
  app.add_option("-e,--entry", entry, "entry point symbol (default _c_int00, else start, else .text)");
  app.add_option("-m,--map", map_file, "write a map file: section placement and symbol addresses");
  app.add_flag("--print-default-map", print_default, "print the default command file and exit");
  app.footer("Exit status: 0 linked, 1 link errors, 2 bad usage or unreadable input.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "c30ld: error: " << e.what() << " (see c30ld --help)\n";
    return 2;
  }
  if (print_default) {
    std::cout << c30::link::default_command_file();
    return 0;
  }
  std::vector<c30::link::InputObject> objects;
  for (const std::string& path : inputs) {
    if (path.size() > 4 && path.substr(path.size() - 4) == ".cmd" && command_file.empty()) {
      command_file = path;
      continue;
    }
    auto r = c30::coff::read_file(path);
    if (!r.file) {
      std::cerr << "c30ld: error: " << path << ": " << r.error.describe() << "\n";
      return 2;
    }
    objects.push_back({path, std::move(*r.file)});
  }
  if (objects.empty()) {
    std::cerr << "c30ld: error: no object files given (see c30ld --help)\n";
    return 2;
  }
  std::vector<c30::diag::NamedPath> reads = {{command_file, "the command file"}};
  for (const auto& o : objects) reads.push_back({o.name, "an input object"});
  for (const std::string& path : {output, map_file}) {
    if (const std::string clash = c30::diag::same_file_conflict(path, reads); !clash.empty()) {
      std::cerr << "c30ld: error: " << clash << ": refusing to overwrite it\n";
      return 2;
    }
  }
  if (const std::string clash = c30::diag::same_file_conflict(map_file, {{output, "the output"}}); !clash.empty()) {
    std::cerr << "c30ld: error: " << clash << ": give the map and the executable different names\n";
    return 2;
  }
  c30::link::Options options;
  options.entry = entry;
  if (!command_file.empty()) {
    std::string why;
    const std::optional<std::string> text = c30::diag::read_input_file(command_file, why);
    if (!text) {
      std::cerr << "c30ld: error: cannot read command file '" << command_file << "': " << why << "\n";
      return 2;
    }
    options.command_file = *text;
    options.command_file_name = command_file;
  }
  c30::link::Result result = c30::link::link(objects, options);
  c30::print_diagnostics(std::cerr, result.diagnostics, "c30ld");
  if (!result.executable) return 1;
  std::string error;
  if (!c30::coff::write_file(output, *result.executable, error)) {
    std::cerr << "c30ld: error: " << error << "\n";
    return 2;
  }
  if (!map_file.empty()) {
    std::ofstream map(map_file);
    c30::link::write_map(map, *result.executable);
    if (!map) {
      std::cerr << "c30ld: error: cannot write map file '" << map_file << "'\n";
      return 2;
    }
  }
  return 0;
}
