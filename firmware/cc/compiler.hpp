// c30cc's public interface: C source -> C30 assembly -> COFF object ->
// executable linked with the runtime (firmware/runtime). See docs/c-subset.md.
//
//   auto r = c30::cc::compile_file("ctl.c", {});
//   c30::print_diagnostics(std::cerr, r.diagnostics);
//   auto exe = c30::cc::build_program({{"ctl.c", text}}, {});
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coff/coff.hpp"
#include "diag/diagnostic.hpp"
#include "link/linker.hpp"

namespace c30::cc {

struct Options {
  int opt_level = 1;                       // -O0: every variable in memory; -O1: registers
  std::vector<std::string> include_dirs;   // -I (after firmware/include)
  std::vector<std::string> defines;        // -D
  bool preprocess = true;                  // run the host cpp first
  bool source_comments = true;             // C source lines as comments in the assembly
  bool line_info = false;                  // -g: .file/.line directives -> COFF line numbers
  bool fast_mpyi = false;                  // --fast-mpyi: int * int with MPYI (24-bit operands)
};

struct CompileResult {
  std::string assembly;
  DiagnosticList diagnostics{50};
  bool ok() const { return !diagnostics.has_errors(); }
};

CompileResult compile_source(const std::string& text, const std::string& name, const Options& options);
CompileResult compile_file(const std::string& path, const Options& options);

struct ObjectResult {
  std::optional<coff::File> object;
  DiagnosticList diagnostics;
};
ObjectResult assemble(const std::string& assembly, const std::string& name);
// The assembly c30cc generated from the C file `c_name`: its diagnostics (an
// __asm line the assembler refuses, say) are put at the C line that the
// nearest source comment above names ("; file.c:12: ..."), with the generated
// line quoted; without such a comment they stay at `c_name`.asm's line.
ObjectResult assemble_generated(const std::string& assembly, const std::string& c_name);

// The runtime's assembly sources (embedded at build time): crt0 first, crtend last.
const std::vector<std::pair<std::string, std::string>>& runtime_sources();
// Library modules (math.h, string.h: one per function): linked only when referenced.
const std::vector<std::pair<std::string, std::string>>& runtime_library_sources();

// Links user objects with the runtime and a vector table made from the
// `__c30_vector_N` symbols the objects define; a library module joins when an
// object (or another module) refers to a symbol it defines. Empty command file = default map.
link::Result link_with_runtime(const std::vector<link::InputObject>& objects, const std::string& command_file,
                               const std::string& command_file_name);

// Compile + assemble + link in one step (tests, the c30cc driver).
struct BuildResult {
  std::optional<coff::File> executable;
  DiagnosticList diagnostics{50};
  std::vector<std::string> assembly;  // per source
};
BuildResult build_program(const std::vector<std::pair<std::string, std::string>>& sources, const Options& options,
                          const std::string& command_file = "");

}  // namespace c30::cc
