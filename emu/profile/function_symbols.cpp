#include "function_symbols.hpp"

#include <iterator>
#include <string_view>
#include <unordered_map>

namespace c30::profile {

FunctionSymbols::FunctionSymbols(const coff::File& program) {
  for (size_t i = 0; i < program.sections.size(); ++i) {
    if (!(program.sections[i].flags & coff::kStyText)) continue;
    for (const coff::Symbol& s : program.symbols) {
      if (s.section != static_cast<int16_t>(i + 1) || s.storage_class == coff::kClassFile) continue;
      if (s.storage_class == coff::kClassFunction) continue;  // .bf/.ef line markers
      if (s.name == program.sections[i].name) continue;
      // At one address prefer a global (a function) over a local label, and a
      // function's own name over the vector alias c30cc adds (__c30_vector_N).
      auto [it, fresh] = symbols_.emplace(static_cast<uint32_t>(s.value) & 0xFFFFFFu, s.name);
      if (!fresh && s.storage_class == coff::kClassExternal && s.name.rfind("__c30_vector_", 0) != 0) it->second = s.name;
    }
  }
  // Where the file has globals, keep only globals and C static functions (a
  // local "_name" with one underscore; runtime labels are "__c30_..." and
  // compiler labels "L1").
  bool has_globals = false;
  for (const coff::Symbol& s : program.symbols) has_globals |= s.storage_class == coff::kClassExternal && s.section > 0;
  auto is_c_static = [](const std::string& name) { return name.size() > 1 && name[0] == '_' && name[1] != '_'; };
  if (has_globals) {
    std::unordered_map<std::string_view, const coff::Symbol*> first;  // find_symbol() for each, without a walk each
    for (const coff::Symbol& s : program.symbols) first.emplace(s.name, &s);
    for (auto it = symbols_.begin(); it != symbols_.end();) {
      const auto found = first.find(it->second);
      const coff::Symbol* s = found == first.end() ? nullptr : found->second;
      const bool keep = !s || s->storage_class == coff::kClassExternal || is_c_static(it->second);
      it = keep ? std::next(it) : symbols_.erase(it);
    }
  }
}

FunctionSymbols::Range FunctionSymbols::at(uint32_t pc) const {
  auto it = symbols_.upper_bound(pc);
  const uint32_t end = it == symbols_.end() ? UINT32_MAX : it->first;
  if (it == symbols_.begin()) return {0, end, &unknown_};
  --it;
  return {it->first, end, &it->second};
}

}  // namespace c30::profile
