// Linker command files in TI's lnk30 style (the subset c30lab's firmware and
// test programs need; docs/tools.md lists it):
//
//   /* comment */                     -e symbol           (entry point)
//   MEMORY {
//     NAME [(attr)] : origin = expr, length = expr      (also org/o, len/l)
//   }
//   SECTIONS {
//     .name [:] [{ [*(in) ...] }] [> REGION | > expr | load = REGION|expr] [, align = n]
//   }
//
// An output section collects the input sections of the same name (or those
// listed as *(name) inside its braces), in input-file order.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"

namespace c30::link {

struct MemoryRegion {
  std::string name;
  uint32_t origin = 0;
  uint32_t length = 0;
  SourceLocation where;
};

struct SectionRule {
  std::string name;                 // output section
  std::vector<std::string> inputs;  // input section names; empty = {name}
  std::string region;               // "" when placed at a fixed address
  std::optional<uint32_t> address;  // fixed load/run address
  uint32_t align = 1;               // words, a power of two
  SourceLocation where;
};

struct CommandFile {
  std::vector<MemoryRegion> memory;
  std::vector<SectionRule> sections;
  std::string entry;  // from -e, "" if absent

  const MemoryRegion* region(const std::string& name) const;
};

// Parses `text`; problems go to `diags` with file:line:col.
CommandFile parse_command_file(const std::string& text, const std::string& file_name, DiagnosticList& diags);

}  // namespace c30::link
