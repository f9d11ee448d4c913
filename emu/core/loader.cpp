#include "core/loader.hpp"

#include <cstdio>

namespace c30::core {

std::string not_runnable(const coff::File& file) {
  // An object file's sections sit at address 0 with their references
  // unresolved: run, its first word would become the reset vector.
  if (!(file.flags & coff::kExecutable)) {
    return "not an executable but an object file (F_EXEC is clear): link it first (c30ld, or c30as -o PROG.out)";
  }
  return "";
}

LoadResult load(const coff::File& file, Bus& bus) {
  LoadResult r;
  r.error = not_runnable(file);
  if (!r.error.empty()) return r;
  // The C30 addresses 24 bits: a section or entry point beyond them is a
  // corrupt or foreign image, not one to load with its addresses masked.
  constexpr uint64_t kAddressSpace = 0x1000000;
  for (const coff::Section& s : file.sections) {
    if (!s.loadable()) continue;
    if (uint64_t{s.load_address} + s.data.size() > kAddressSpace) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "section %s (0x%X, %zu words) lies outside the C30's 24-bit address space",
                    s.name.c_str(), s.load_address, s.data.size());
      r.error = buf;
      return r;
    }
  }
  if (file.optional_header && file.optional_header->entry > 0xFFFFFFu) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "entry point 0x%X lies outside the C30's 24-bit address space",
                  file.optional_header->entry);
    r.error = buf;
    return r;
  }
  for (const coff::Section& s : file.sections) {
    if (!s.loadable()) continue;
    for (uint32_t i = 0; i < s.data.size(); ++i) {
      const uint32_t address = (s.load_address + i) & 0xFFFFFFu;
      if (!bus.poke(address, s.data[i])) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "section %s: word %u at address 0x%06X is not in emulated memory",
                      s.name.c_str(), i, address);
        r.error = buf;
        return r;
      }
      ++r.words;
    }
  }
  if (file.optional_header) {
    r.entry = file.optional_header->entry & 0xFFFFFFu;
    r.has_entry = true;
  }
  r.ok = true;
  return r;
}

}  // namespace c30::core
