#include "link/map_file.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace c30::link {

void write_map(std::ostream& out, const coff::File& exe) {
  char line[160];
  if (exe.optional_header) {
    std::snprintf(line, sizeof line, "ENTRY POINT: 0x%06x\n\n", static_cast<unsigned>(exe.optional_header->entry));
    out << line;
  }
  out << "SECTIONS\n  name                 address   words     end\n";
  for (const coff::Section& s : exe.sections) {
    std::snprintf(line, sizeof line, "  %-20s 0x%06x  %-8u  0x%06x%s\n", s.name.c_str(), s.run_address, s.size,
                  s.run_address + s.size, s.data.empty() ? "  (uninitialised)" : "");
    out << line;
  }
  std::vector<const coff::Symbol*> syms;
  for (const coff::Symbol& s : exe.symbols) {
    if (s.storage_class != coff::kClassFile) syms.push_back(&s);
  }
  std::stable_sort(syms.begin(), syms.end(), [](auto* a, auto* b) {
    return static_cast<uint32_t>(a->value) < static_cast<uint32_t>(b->value);
  });
  out << "\nSYMBOLS\n  address   scope   name\n";
  for (const coff::Symbol* s : syms) {
    std::snprintf(line, sizeof line, "  0x%06x  %-6s  %s\n", static_cast<unsigned>(s->value) & 0xFFFFFFu,
                  s->storage_class == coff::kClassExternal ? "global" : "local", s->name.c_str());
    out << line;
  }
}

}  // namespace c30::link
