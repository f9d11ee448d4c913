// The assembler's symbol table: labels, .set/.equ values, section symbols and
// externals, in the order they were first seen (the object keeps that order).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "asm/expression.hpp"
#include "diag/diagnostic.hpp"

namespace c30::as {

enum class SymbolKind : uint8_t {
  kUndefined,  // referenced (or .ref/.global'd) but not defined here: an external
  kLabel,      // section + offset
  kValue,      // .set/.equ: an absolute number, or another symbol + constant
  kSection,    // a section's own symbol (value 0 in its section)
};

struct Symbol {
  std::string name;
  SymbolKind kind = SymbolKind::kUndefined;
  int32_t section = -1;     // kLabel / kSection
  uint32_t offset = 0;      // kLabel
  Value value;              // kValue
  bool global = false;      // .global / .def
  bool declared_ref = false;// .ref / .global without a definition here
  bool must_define = false; // .def
  bool used = false;
  bool warned = false;
  SourceLocation defined_at;
  std::size_t defining_statement = SIZE_MAX;  // the .set/.equ or label line (the assembler's index)
  SourceLocation first_use;
  const std::string* first_use_text = nullptr;  // its source line, for the excerpt of a diagnostic there
};

class SymbolTable {
 public:
  int32_t find(std::string_view name) const;
  // The symbol named `name`, created undefined if new.
  int32_t intern(std::string_view name);
  // A section's own symbol: named like the section but in its own namespace
  // (a label may share a section's name).
  int32_t add_section_symbol(std::string_view name);
  Symbol& operator[](int32_t id) { return list_[static_cast<std::size_t>(id)]; }
  const Symbol& operator[](int32_t id) const { return list_[static_cast<std::size_t>(id)]; }
  const std::vector<Symbol>& all() const { return list_; }
  std::vector<Symbol>& all() { return list_; }

 private:
  std::vector<Symbol> list_;
  std::unordered_map<std::string, int32_t> index_;
};

}  // namespace c30::as
