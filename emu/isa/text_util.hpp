// Small text helpers shared by the name tables (registers, conditions, rows).
#pragma once

#include <string_view>

namespace c30::isa {

constexpr char to_upper_ascii(char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; }

constexpr bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (to_upper_ascii(a[i]) != to_upper_ascii(b[i])) return false;
  }
  return true;
}

// True if `name` is one of the space-separated words of `list` (case-insensitive).
constexpr bool in_word_list(std::string_view list, std::string_view name) {
  while (!list.empty()) {
    const auto space = list.find(' ');
    if (equals_ignoring_case(list.substr(0, space), name)) return true;
    if (space == std::string_view::npos) break;
    list.remove_prefix(space + 1);
  }
  return false;
}

}  // namespace c30::isa
