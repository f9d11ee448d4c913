// Encodings that are not C30 instructions but are instructions of a relative
// (TMS320C4x), named only so that "illegal" can say what the word probably is.
// Facts: c30-facts.md §4.4-§4.7 ("C4x only" rows); BU tic4x.h OP_C4X entries.
#pragma once

#include <cstdint>
#include <string_view>

namespace c30::isa {

// "C4x LDA", ... or "" if the word matches no known foreign pattern.
std::string_view foreign_form(uint32_t word);

}  // namespace c30::isa
