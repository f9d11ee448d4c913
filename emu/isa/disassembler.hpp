// TI-syntax disassembly of decoded instructions.
//
// Canonical spelling (docs/isa.md "Disassembly"):
//   * TI's uppercase mnemonics and register names; conditions by their TI names
//     (LO, HS, EQ, NE, LT, GT, GE ...; U written out: BU, RETSU, LDIU);
//   * operands in TI written order, separated by "," without spaces; for
//     3-operand forms the first written operand is bits 7-0 (c30-facts.md §4.5);
//   * parallel pairs as "first || second" (or the two halves separately);
//   * indirect operands as TI writes them, "(d)" left out when d = 1:
//     *+AR3(5), *AR3++, *AR1++(IR0)%, *AR0++(IR0)B, *+AR0(0);
//   * direct operands "@0x1234"; signed immediates in decimal; unsigned ones in
//     decimal below 10, else 0x-hex; short floats per FloatStyle (always with '.');
//   * branch targets as absolute 24-bit addresses "0x00ABCD" (PC-relative ones
//     resolved from the instruction's address), or a symbol's name;
//   * an illegal word as ".word 0x12345678".
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "isa/decoder.hpp"
#include "isa/short_float_text.hpp"

namespace c30::isa {

// Address -> label; return "" when there is none.
using SymbolLookup = std::function<std::string(uint32_t address)>;

struct DisassemblyOptions {
  uint32_t address = 0;       // where the instruction sits (PC-relative targets)
  SymbolLookup symbols;       // optional
  FloatStyle floats = FloatStyle::kShortestRoundTrip;
  DecodeOptions decode{};     // for the word-taking overload
};

struct DisassembledParts {
  std::string first;          // the whole instruction, or the first of a parallel pair
  std::string second;         // the second of a pair ("" otherwise)

  std::string joined() const { return second.empty() ? first : first + " || " + second; }
};

DisassembledParts disassemble_parts(const DecodedInstruction& decoded, const DisassemblyOptions& options = {});
std::string disassemble(const DecodedInstruction& decoded, const DisassemblyOptions& options = {});
std::string disassemble(uint32_t word, const DisassemblyOptions& options = {});

// One operand as the disassembler writes it ("" for NOP's implicit R0).
std::string format_operand(const OperandSlot& slot, const Operand& operand, const DisassemblyOptions& options);

}  // namespace c30::isa
