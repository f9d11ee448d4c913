// Stage 9: Program -> COFF object (c30-facts.md §7.2; relocation convention in
// link/linker.hpp). COFF2, little-endian, sections at address 0 (.text,
// .data, .bss always, then named sections in order of appearance), section
// sizes in words, STYP_TEXT/DATA/BSS plus 2^n alignment in flag bits 8-11.
// Symbols: each section's own symbol (C_STAT), labels and .set values
// (C_STAT, or C_EXT when .global/.def), externals (C_EXT, section 0).
// With .func/.line: .file, function, .bf and .ef symbols first, and line-number
// entries per section (docs/coff.md).
#pragma once

#include "asm/assembler.hpp"
#include "coff/coff.hpp"

namespace c30::as {

coff::File to_coff(const Program& program);

}  // namespace c30::as
