#include "asm/object_writer.hpp"

#include <algorithm>
#include <bit>
#include <optional>
#include <tuple>

#include "coff/line_info.hpp"

namespace c30::as {

coff::File to_coff(const Program& program) {
  coff::File file;
  file.version = 2;
  file.flags = coff::kLittleEndian | coff::kNoLineNumbers;
  const uint32_t base = program.absolute_origin.value_or(0);

  // Symbols first: relocations need their table indices.
  auto convert = [&](std::size_t id) -> std::optional<coff::Symbol> {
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
        if (!s.value.known || s.value.is_float) return std::nullopt;
        if (s.value.relocatable()) {
          const Symbol& b = program.symbols[static_cast<std::size_t>(s.value.base)];
          if (b.kind != SymbolKind::kLabel && b.kind != SymbolKind::kSection) return std::nullopt;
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
        if (!s.used && !s.declared_ref) return std::nullopt;
        out.storage_class = coff::kClassExternal;
        out.section = coff::kSectionUndefined;
        out.value = 0;
        break;
    }
    return out;
  };
  std::vector<int32_t> index_of(program.symbols.size(), -1);  // symbol-table index (aux entries count)
  int32_t next_index = 0;
  auto add = [&](coff::Symbol sym, int32_t id) {
    if (id >= 0) index_of[static_cast<std::size_t>(id)] = next_index;
    next_index += 1 + static_cast<int32_t>(sym.aux.size());
    file.symbols.push_back(std::move(sym));
  };
  // Line information: each .file, then its functions, each followed by .bf and .ef.
  std::vector<bool> placed(program.symbols.size(), false);
  for (uint32_t f = 0; f < program.line_files.size(); ++f) {
    bool file_added = false;
    for (const FunctionLines& fn : program.functions) {
      if (fn.file != f) continue;
      if (!file_added) add(coff::file_symbol(program.line_files[f]), -1);
      file_added = true;
      const auto id = static_cast<std::size_t>(fn.symbol);
      coff::Symbol sym = *convert(id);  // a label
      sym.type = coff::kTypeFunction;
      sym.aux.push_back(coff::function_aux(fn.end - fn.start));
      placed[id] = true;
      add(std::move(sym), fn.symbol);
      uint32_t first = UINT32_MAX, last = 0;
      for (const auto& [offset, line] : fn.lines) {
        first = std::min(first, line);
        last = std::max(last, line);
      }
      for (const auto& [name, value, line] : {std::tuple{".bf", fn.start, first}, std::tuple{".ef", fn.end, last}}) {
        coff::Symbol marker;
        marker.name = name;
        marker.value = static_cast<int32_t>(base + value);
        marker.section = static_cast<int16_t>(fn.section + 1);
        marker.storage_class = coff::kClassFunction;
        marker.aux.push_back(coff::line_aux(static_cast<uint16_t>(line)));
        add(std::move(marker), -1);
      }
    }
  }
  for (std::size_t id = 0; id < program.symbols.size(); ++id) {
    if (placed[id]) continue;
    if (auto sym = convert(id)) add(std::move(*sym), static_cast<int32_t>(id));
  }
  coff::link_debug_symbols(file);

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
  // Line entries, per function: {symbol, 0}, then {address, line - first line + 1}.
  for (const FunctionLines& fn : program.functions) {
    uint32_t first = UINT32_MAX;
    for (const auto& [offset, line] : fn.lines) first = std::min(first, line);
    auto& lines = file.sections[static_cast<std::size_t>(fn.section)].line_numbers;
    lines.push_back({static_cast<uint32_t>(index_of[static_cast<std::size_t>(fn.symbol)]), 0});
    for (const auto& [offset, line] : fn.lines) {
      lines.push_back({base + offset, static_cast<uint16_t>(line - first + 1)});
    }
  }
  if (!program.functions.empty()) file.flags &= static_cast<uint16_t>(~coff::kNoLineNumbers);
  return file;
}

}  // namespace c30::as
