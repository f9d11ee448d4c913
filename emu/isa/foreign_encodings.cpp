// Known C4x-only encodings (diagnostics only; the C30 rows never match them).
#include "isa/foreign_encodings.hpp"

#include <array>

namespace c30::isa {
namespace {

struct ForeignPattern {
  uint32_t match;
  uint32_t mask;
  std::string_view name;
};

constexpr std::array<ForeignPattern, 21> kForeign = {{
    // match       mask        name
    {0x30000000, 0xF0000000, "C4x type-2 three-operand form (immediate / *+ARn(disp) operands)"},
    {0x1B800000, 0xFF800000, "C4x TOIEEE"},
    {0x1C000000, 0xFF800000, "C4x FRIEEE"},
    {0x1C800000, 0xFF800000, "C4x RSQRF"},
    {0x1D000000, 0xFF800000, "C4x RCPF"},
    {0x1D800000, 0xFF800000, "C4x MPYSHI"},
    {0x1E000000, 0xFF800000, "C4x MPYUHI"},
    {0x1E800000, 0xFF800000, "C4x LDA"},
    {0x15600000, 0xFFE00000, "C4x STIK (STI with an immediate)"},
    {0xF0000000, 0xFE000000, "C4x TOIEEE || STF"},
    {0xF2000000, 0xFE000000, "C4x FRIEEE || STF"},
    {0xB0000000, 0xF0000000, "C4x byte/half-word load or merge (LBn, LHn, LWLn, LWRn, MBn, MHn)"},
    {0x63000000, 0xFF000000, "C4x LAJ"},
    {0x65000000, 0xFF000000, "C4x RPTBD"},
    {0x70200000, 0xFDE00000, "C4x LAJcond"},
    {0x74800000, 0xFFE00000, "C4x LATcond"},
    {0x78200000, 0xFFE00000, "C4x RETIcondD"},
    {0x79000000, 0xFF000000, "C4x RPTB/RPTBD with a register"},
    {0x68600000, 0xFDE00000, "C4x BcondAT"},
    {0x68A00000, 0xFDE00000, "C4x BcondAF"},
    {0x76000000, 0xFF000000, "C4x LDEP/LDPE"},
}};

}  // namespace

std::string_view foreign_form(uint32_t word) {
  for (const auto& pattern : kForeign) {
    if ((word & pattern.mask) == pattern.match) return pattern.name;
  }
  return {};
}

}  // namespace c30::isa
