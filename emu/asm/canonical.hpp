// The word c30as produces for what the disassembler prints of `d`. Two word
// families cannot be written in assembly under GNU's rules, which c30as follows
// (docs/asm.md "Canonical forms"):
//   * a G-format indirect operand with a displacement mode and d = 0: GNU emits
//     displacement 0 as mode 0x18, *ARn (c30-facts.md §4.2);
//   * a short-float immediate with exponent -8 other than 0x8000: every such
//     pattern reads as 0.0 (docs/fidelity.md F2), which assembles to 0x8000.
// For every other legal word the result is the word itself.
#pragma once

#include <cstdint>

#include "isa/decoder.hpp"

namespace c30::as {

uint32_t canonical_word(const isa::DecodedInstruction& d);

}  // namespace c30::as
