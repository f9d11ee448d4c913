// c30ld's engine: links COFF objects (from c30as, or TI/GNU tools) into a C30
// executable, placing sections by a linker command file in TI's lnk30 style
// (MEMORY and SECTIONS blocks; see docs/tools.md) or by the default C30 map.
//
// Relocation convention (what c30as writes and this linker applies; docs/tools.md):
// every relocation names a symbol-table entry S (a label, an external, or a
// section's own symbol) and the field holds the addend A:
//   R_RELLONG   word            = S + A                     (A = the 32-bit word)
//   R_REL24     bits 23-0       = (S + A) & 0xFFFFFF        (A = bits 23-0)
//   R_RELWORD   bits 15-0       = (S + A) & 0xFFFF          (A = bits 15-0)
//   R_PARTLS16  bits 15-0       = (S + A) & 0xFFFF          (A = bits 15-0)
//   R_PARTMS8   bits 15-0       = ((S + A) >> 16) & 0xFF    (A = bits 15-0, sign-extended)
//   R_PCRWORD   bits 15-0       = A + S - base              (base = final address of the section
//                                  holding the instruction; c30as stores A = -(offset + 1 or 3));
//                                  the result must fit a signed 16-bit displacement
// A symbol's S is its final address (section symbols: the section's run address).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "coff/coff.hpp"
#include "diag/diagnostic.hpp"

namespace c30::link {

struct InputObject {
  std::string name;  // for diagnostics
  coff::File file;
};

struct Options {
  // Linker command file text (lnk30 style) and its name for diagnostics;
  // empty text = the default C30 memory map (docs/tools.md).
  std::string command_file;
  std::string command_file_name;
  // Entry point symbol; empty = `_c_int00` if defined, else `start`, else the
  // first word of .text.
  std::string entry;
};

struct Result {
  std::optional<coff::File> executable;  // empty when there were errors
  DiagnosticList diagnostics;
};

Result link(const std::vector<InputObject>& inputs, const Options& options);

// The default command file: vectors at 0, .text in external memory after the
// vector area, .data/.bss/.stack in RAM0/RAM1 (c30-facts.md §3.1).
const std::string& default_command_file();

}  // namespace c30::link
