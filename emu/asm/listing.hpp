// Stage 10: the listing (docs/asm.md "Listing" gives the exact columns).
//
//   columns 1-5   line number in its file, right-aligned (blank on continuation rows)
//   column  6     '+' for a line from a .copy/.include'd file, else ' '
//   columns 8-13  section offset of the first word, 6 hex digits (blank if none)
//   columns 15-22 the word, 8 hex digits (blank if the line emits none)
//   column  23    ''' when the word carries a relocation, else ' '
//   columns 25-   the source text
// A line emitting several words prints one continuation row per further word
// (offset and word only). Lines between .nolist and .list are left out.
#pragma once

#include <string>

#include "asm/assembler.hpp"

namespace c30::as {

std::string render_listing(const Program& program);

}  // namespace c30::as
