#include "asm/object_writer.hpp"

#include <bit>

namespace c30::as {

coff::File to_coff(const Program& program) {
  coff::File file;
  file.version = 2;
  file.flags = coff::kLittleEndian | coff::kNoLineNumbers;
  const uint32_t base = program.absolute_origin.value_or(0);

  // Symbols first: relocations need their table indices.
  std::vector<int32_t> index_of(program.symbols.size(), -1);
  for (std::size_t id = 0; id < program.symbols.size(); ++id) {
    const Symbol& s = program.symbols[id];
    coff::Symbol out;
    out.name = s.name;
    out.storage_class = s.global ? coff::kClassExternal : coff::kClassStatic;
    switch (s.kind) {
      case SymbolKind::kSection:
        out.storage_class = coff::kClassStatic;
        out.section = static_cast<int16_t>(s.section + 1);
        out.value = static_cast<int32_t>(base);
        break;
      case SymbolKind::kLabel:
        out.section = static_cast<int16_t>(s.section + 1);
        out.value = static_cast<int32_t>(base + s.offset);
        break;
      case SymbolKind::kValue: {
        if (!s.value.known || s.value.is_float) continue;
        if (s.value.relocatable()) {
          const Symbol& b = program.symbols[static_cast<std::size_t>(s.value.base)];
          if (b.kind != SymbolKind::kLabel && b.kind != SymbolKind::kSection) continue;
          out.section = static_cast<int16_t>(b.section + 1);
          const int64_t offset = (b.kind == SymbolKind::kLabel ? b.offset : 0) + s.value.integer;
          out.value = static_cast<int32_t>(static_cast<uint32_t>(base + static_cast<uint64_t>(offset)));
        } else {
          out.section = coff::kSectionAbsolute;
          out.value = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint64_t>(s.value.integer)));
        }
        break;
      }
      case SymbolKind::kUndefined:
        if (!s.used && !s.declared_ref) continue;
        out.storage_class = coff::kClassExternal;
        out.section = coff::kSectionUndefined;
        out.value = 0;
        break;
    }
    index_of[id] = static_cast<int32_t>(file.symbols.size());  // no aux entries: index = position
    file.symbols.push_back(std::move(out));
  }

  for (const Section& s : program.sections) {
    coff::Section out;
    out.name = s.name;
    out.load_address = base;
    out.run_address = base;
    out.size = s.size;
    out.flags = s.flags;
    if (s.alignment > 1) out.flags |= static_cast<uint32_t>(std::countr_zero(s.alignment)) << 8;
    if (!s.uninitialized) out.data = s.words;
    for (const Relocation& r : s.relocations) {
      const int32_t symbol = r.symbol >= 0 ? index_of[static_cast<std::size_t>(r.symbol)] : -1;
      out.relocations.push_back({base + r.offset, symbol, r.type});
    }
    file.sections.push_back(std::move(out));
  }
  return file;
}

}  // namespace c30::as
