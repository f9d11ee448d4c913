#include "asm/symbols.hpp"

namespace c30::as {

int32_t SymbolTable::find(std::string_view name) const {
  const auto it = index_.find(std::string(name));
  return it == index_.end() ? kNoBase : it->second;
}

int32_t SymbolTable::intern(std::string_view name) {
  if (const int32_t id = find(name); id != kNoBase) return id;
  const auto id = static_cast<int32_t>(list_.size());
  list_.push_back({});
  list_.back().name = std::string(name);
  index_.emplace(std::string(name), id);
  return id;
}

int32_t SymbolTable::add_section_symbol(std::string_view name) {
  const auto id = static_cast<int32_t>(list_.size());
  list_.push_back({});
  list_.back().name = std::string(name);
  return id;
}

}  // namespace c30::as
