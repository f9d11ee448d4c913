// The condition table (c30-facts.md §4.3; ✔ by `b<cond>` words in §4.3/§4.7).
#include "isa/conditions.hpp"

#include <array>

#include "arith/status.hpp"
#include "isa/text_util.hpp"

namespace c30::isa {
namespace {

using enum ConditionTest;
using namespace c30::st;

// Canonical names are TI's (LO/HS/EQ/NE/LT/GT/GE); GNU's synonyms are aliases
// (BU tic4x.h also accepts "L" for LT).
constexpr std::array<ConditionRow, 20> kConditions = {{
    // code  name    aliases   test      flags          true when
    {0x00, "U",    "",       kNoneSet, 0},            // always
    {0x01, "LO",   "C",      kAnySet,  kC},           // C
    {0x02, "LS",   "",       kAnySet,  kC | kZ},      // C or Z
    {0x03, "HI",   "",       kNoneSet, kC | kZ},      // ~C and ~Z
    {0x04, "HS",   "NC",     kNoneSet, kC},           // ~C
    {0x05, "EQ",   "Z",      kAnySet,  kZ},           // Z
    {0x06, "NE",   "NZ",     kNoneSet, kZ},           // ~Z
    {0x07, "LT",   "N L",    kAnySet,  kN},           // N
    {0x08, "LE",   "",       kAnySet,  kN | kZ},      // N or Z
    {0x09, "GT",   "P",      kNoneSet, kN | kZ},      // ~N and ~Z
    {0x0A, "GE",   "NN",     kNoneSet, kN},           // ~N
    {0x0C, "NV",   "",       kNoneSet, kV},           // ~V
    {0x0D, "V",    "",       kAnySet,  kV},           // V
    {0x0E, "NUF",  "",       kNoneSet, kUF},          // ~UF
    {0x0F, "UF",   "",       kAnySet,  kUF},          // UF
    {0x10, "NLV",  "",       kNoneSet, kLV},          // ~LV
    {0x11, "LV",   "",       kAnySet,  kLV},          // LV
    {0x12, "NLUF", "",       kNoneSet, kLUF},         // ~LUF
    {0x13, "LUF",  "",       kAnySet,  kLUF},         // LUF
    {0x14, "ZUF",  "",       kAnySet,  kZ | kUF},     // Z or UF
}};

}  // namespace

std::span<const ConditionRow> condition_table() { return kConditions; }

const ConditionRow* find_condition(unsigned code) {
  // Code -> row index, built at compile time; -1 marks a reserved code.
  static constexpr auto kIndexByCode = [] {
    std::array<int8_t, 32> index{};
    index.fill(-1);
    for (std::size_t i = 0; i < kConditions.size(); ++i) index[kConditions[i].code] = static_cast<int8_t>(i);
    return index;
  }();
  if (code >= kIndexByCode.size() || kIndexByCode[code] < 0) return nullptr;
  return &kConditions[static_cast<std::size_t>(kIndexByCode[code])];
}

std::optional<uint8_t> condition_from_name(std::string_view name) {
  for (const auto& row : kConditions) {
    if (equals_ignoring_case(row.name, name) || in_word_list(row.aliases, name)) return row.code;
  }
  return std::nullopt;
}

}  // namespace c30::isa
