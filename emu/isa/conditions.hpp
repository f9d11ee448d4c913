// Condition codes of the 5-bit condition field (c30-facts.md §4.3; TI-UG
// condition-code table; MAME's precomputed table agrees on LS = C or Z).
//
// Each condition is a test on ST: either "at least one flag of `flags` is set"
// or "no flag of `flags` is set". U is "none of {} set", i.e. always true.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace c30::isa {

enum class ConditionTest : uint8_t { kAnySet, kNoneSet };

struct ConditionRow {
  uint8_t code;                 // value of the 5-bit field
  std::string_view name;        // canonical spelling (printed by the disassembler)
  std::string_view aliases;     // space-separated synonyms accepted by assemblers
  ConditionTest test;
  uint32_t flags;               // ST bits the test looks at
};

// The 20 defined conditions, in code order. Codes 0x0B and 0x15-0x1F are reserved.
std::span<const ConditionRow> condition_table();

// The row for `code`, or nullptr for a reserved code.
const ConditionRow* find_condition(unsigned code);
// The code spelled `name` (canonical or alias, case-insensitive).
std::optional<uint8_t> condition_from_name(std::string_view name);

constexpr bool condition_holds(const ConditionRow& row, uint32_t st) {
  const bool any = (st & row.flags) != 0;
  return row.test == ConditionTest::kAnySet ? any : !any;
}

}  // namespace c30::isa
