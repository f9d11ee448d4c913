// Spelling rules for mnemonics (c30-facts.md §4.3, §4.7 aliases ✔, §4.10):
//   * "<c>" in a row's mnemonic is the condition: "B<c>D" spells BEQD, BNZD, ...;
//   * an alias with the condition left out means U ("B" = BU, "RETS" = RETSU),
//     but only where the row lists it: LDF, LDI and CALL are other instructions;
//   * parallel rows are spelled "A||B".
#include <algorithm>

#include "isa/conditions.hpp"
#include "isa/instruction_table.hpp"
#include "isa/text_util.hpp"

namespace c30::isa {
namespace {

constexpr std::string_view kConditionMark = "<c>";

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && equals_ignoring_case(text.substr(0, prefix.size()), prefix);
}
bool ends_with_ignoring_case(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && equals_ignoring_case(text.substr(text.size() - suffix.size()), suffix);
}

// `mnemonic` is "first||second" with the two halves spelled as given.
bool is_pair_spelling(std::string_view mnemonic, std::string_view first, std::string_view second) {
  const auto bars = mnemonic.find("||");
  return bars != std::string_view::npos && equals_ignoring_case(mnemonic.substr(0, bars), first) &&
         equals_ignoring_case(mnemonic.substr(bars + 2), second);
}

bool row_is_spelled(const InstructionRow& row, std::string_view mnemonic) {
  if (row.is_parallel()) {
    return is_pair_spelling(mnemonic, row.mnemonic, row.parallel_mnemonic) || in_word_list(row.aliases, mnemonic);
  }
  if (row.has_condition()) return spelled_condition(row, mnemonic).has_value();
  return equals_ignoring_case(row.mnemonic, mnemonic) || in_word_list(row.aliases, mnemonic);
}

}  // namespace

std::optional<uint8_t> spelled_condition(const InstructionRow& row, std::string_view mnemonic) {
  if (!row.has_condition()) return std::nullopt;
  const auto mark = row.mnemonic.find(kConditionMark);
  const std::string_view prefix = row.mnemonic.substr(0, mark);
  const std::string_view suffix = row.mnemonic.substr(mark + kConditionMark.size());
  if (mnemonic.size() < prefix.size() + suffix.size() || !starts_with_ignoring_case(mnemonic, prefix) ||
      !ends_with_ignoring_case(mnemonic, suffix)) {
    return std::nullopt;
  }
  const std::string_view middle = mnemonic.substr(prefix.size(), mnemonic.size() - prefix.size() - suffix.size());
  if (middle.empty()) {
    if (in_word_list(row.aliases, mnemonic)) return uint8_t{0x00};  // condition U
    return std::nullopt;
  }
  return condition_from_name(middle);
}

std::string_view spell_mnemonic(std::string_view pattern, uint8_t condition, std::span<char> buffer) {
  const auto mark = pattern.find(kConditionMark);
  std::string_view cond_name;
  if (mark != std::string_view::npos) {
    const ConditionRow* row = find_condition(condition);
    cond_name = row != nullptr ? row->name : std::string_view("?");
  }
  std::size_t length = 0;
  auto append = [&](std::string_view part) {
    const std::size_t n = std::min(part.size(), buffer.size() - length);
    std::copy_n(part.data(), n, buffer.data() + length);
    length += n;
  };
  if (mark == std::string_view::npos) {
    append(pattern);
  } else {
    append(pattern.substr(0, mark));
    append(cond_name);
    append(pattern.substr(mark + kConditionMark.size()));
  }
  return {buffer.data(), length};
}

std::size_t find_rows(std::string_view mnemonic, std::span<const InstructionRow*> out) {
  std::size_t found = 0;
  for (const auto& row : instruction_table()) {
    if (!row_is_spelled(row, mnemonic)) continue;
    if (found < out.size()) out[found] = &row;
    ++found;
  }
  return found;
}

}  // namespace c30::isa
