// c30ld's engine: collect input sections into output sections, place them in
// memory, resolve symbols, apply relocations (convention in linker.hpp).
#include "link/linker.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "coff/line_info.hpp"
#include "link/command_file.hpp"

namespace c30::link {

namespace {

std::string hex(uint64_t v) {
  std::ostringstream s;
  s << "0x" << std::hex << std::uppercase << v;
  return s.str();
}

// One input section and where it ends up.
struct Piece {
  size_t object = 0;
  size_t section = 0;
  size_t output = 0;      // index into the output sections
  uint32_t address = 0;   // final run address
};

struct OutputSection {
  std::string name;
  std::vector<size_t> pieces;  // indexes into the piece list, in placement order
  const SectionRule* rule = nullptr;
  uint32_t address = 0;
  uint32_t size = 0;
  uint32_t flags = 0;
  bool initialized = false;
};

uint32_t align_up(uint32_t v, uint32_t a) { return (v + a - 1) & ~(a - 1); }

class Linker {
 public:
  Linker(const std::vector<InputObject>& inputs, const Options& options, Result& result)
      : in_(inputs), opt_(options), diags_(result.diagnostics), result_(result) {
    for (const InputObject& o : in_) symbol_index_.emplace_back(o.file);
  }

  void run() {
    const std::string& text = opt_.command_file.empty() ? default_command_file() : opt_.command_file;
    const std::string name = opt_.command_file.empty() ? "<default map>" : opt_.command_file_name;
    cmd_ = parse_command_file(text, name, diags_);
    if (diags_.has_errors()) return;
    collect();
    place();
    if (diags_.has_errors()) return;
    define_symbols();
    if (diags_.has_errors()) return;
    relocate();
    if (diags_.has_errors()) return;
    result_.executable = build();
  }

 private:
  const coff::Section& input_section(const Piece& p) const { return in_[p.object].file.sections[p.section]; }

  void collect() {
    for (size_t o = 0; o < in_.size(); ++o) {
      const coff::File& f = in_[o].file;
      if (f.flags & coff::kExecutable && f.flags & coff::kRelocsStripped) {
        diags_.error({in_[o].name, 0, 0}, "is already a linked executable; link object files");
        continue;
      }
      for (size_t s = 0; s < f.sections.size(); ++s) {
        if (f.sections[s].type() & coff::kStyDsect) continue;  // dummy sections take no memory
        pieces_.push_back({o, s, 0, 0});
      }
    }
    std::vector<bool> taken(pieces_.size(), false);
    auto gather = [&](OutputSection& out, const std::vector<std::string>& names) {
      for (const std::string& n : names) {
        for (size_t i = 0; i < pieces_.size(); ++i) {
          if (!taken[i] && input_section(pieces_[i]).name == n) {
            taken[i] = true;
            out.pieces.push_back(i);
          }
        }
      }
    };
    for (const SectionRule& rule : cmd_.sections) {
      OutputSection out;
      out.name = rule.name;
      out.rule = &rule;
      gather(out, rule.inputs.empty() ? std::vector<std::string>{rule.name} : rule.inputs);
      outputs_.push_back(std::move(out));
    }
    // Input sections the command file does not name become output sections of
    // their own name, placed like .text (initialised) or .bss (uninitialised).
    for (size_t i = 0; i < pieces_.size(); ++i) {
      if (taken[i]) continue;
      OutputSection out;
      out.name = input_section(pieces_[i]).name;
      gather(out, {out.name});
      outputs_.push_back(std::move(out));
    }
    for (size_t k = 0; k < outputs_.size(); ++k) {
      OutputSection& out = outputs_[k];
      for (size_t i : out.pieces) {
        pieces_[i].output = k;
        const coff::Section& s = input_section(pieces_[i]);
        if (!s.data.empty()) out.initialized = true;
        if (out.flags == 0) out.flags = s.flags & 0xFF;
      }
    }
  }

  const SectionRule* fallback_rule(const OutputSection& out) const {
    const char* like = out.initialized ? ".text" : ".bss";
    for (const SectionRule& r : cmd_.sections) {
      if (r.name == like) return &r;
    }
    return cmd_.sections.empty() ? nullptr : &cmd_.sections.front();
  }

  void place() {
    std::map<std::string, uint32_t> cursor;  // next free address per region
    for (const MemoryRegion& r : cmd_.memory) cursor[r.name] = r.origin;
    // A rule with a fixed address places its own section there; the sections
    // that go where it goes (unnamed ones) follow it, in order.
    std::map<const SectionRule*, uint32_t> fixed_next;
    std::vector<std::pair<OutputSection*, const SectionRule*>> following;
    const auto lay_out = [&](OutputSection& out) {
      uint32_t at = out.address;
      for (size_t i : out.pieces) {
        const coff::Section& s = input_section(pieces_[i]);
        at = align_up(at, 1u << ((s.flags >> 8) & 0xF));
        pieces_[i].address = at;
        at += s.size;
      }
    };
    for (OutputSection& out : outputs_) {
      // Lay the pieces out contiguously, each at its own alignment.
      uint32_t align = out.rule ? out.rule->align : 1;
      uint32_t size = 0;
      for (size_t i : out.pieces) {
        const coff::Section& s = input_section(pieces_[i]);
        const uint32_t a = 1u << ((s.flags >> 8) & 0xF);
        align = std::max(align, a);
        size = align_up(size, a) + s.size;
      }
      out.size = size;
      if (out.pieces.empty()) continue;  // a rule with nothing to place
      const SectionRule* rule = out.rule ? out.rule : fallback_rule(out);
      if (!rule) {
        diags_.error({}, "no placement for section '" + out.name + "' (the command file has no SECTIONS)");
        continue;
      }
      if (rule->address && rule != out.rule) {
        following.emplace_back(&out, rule);  // after the rule's own section, placed below
        continue;
      }
      if (rule->address) {
        out.address = *rule->address;
        if (out.address % align) diags_.error(rule->where, "section '" + out.name + "' at " + hex(out.address) +
                                                                " is not aligned to " + std::to_string(align));
        fixed_next[rule] = out.address + out.size;
      } else {
        const MemoryRegion* region = cmd_.region(rule->region);
        if (!region) continue;  // reported by the parser
        uint32_t& next = cursor[region->name];
        out.address = align_up(next, align);
        if (uint64_t{out.address} + out.size > uint64_t{region->origin} + region->length) {
          const uint64_t free = uint64_t{region->origin} + region->length - std::min<uint64_t>(next, uint64_t{region->origin} + region->length);
          diags_.error(rule->where, "section '" + out.name + "' (" + std::to_string(out.size) +
                                        " words) does not fit in region '" + region->name + "' (" +
                                        std::to_string(free) + " words free of " + std::to_string(region->length) + ")");
          continue;
        }
        next = out.address + out.size;
      }
      lay_out(out);
    }
    for (auto [out, rule] : following) {
      uint32_t align = 1;
      for (size_t i : out->pieces) align = std::max(align, 1u << ((input_section(pieces_[i]).flags >> 8) & 0xF));
      const auto it = fixed_next.find(rule);
      const uint32_t from = it == fixed_next.end() ? *rule->address : it->second;
      out->address = align_up(from, align);
      fixed_next[rule] = out->address + out->size;
      lay_out(*out);
    }
    // Two sections must not share an address.
    std::vector<const OutputSection*> placed;
    for (const OutputSection& o : outputs_) {
      if (o.size) placed.push_back(&o);
    }
    std::sort(placed.begin(), placed.end(), [](auto* a, auto* b) { return a->address < b->address; });
    for (size_t k = 1; k < placed.size(); ++k) {
      if (uint64_t{placed[k - 1]->address} + placed[k - 1]->size > placed[k]->address) {
        // At the rule that placed the later one (the command file), with the regions involved.
        auto placement = [](const OutputSection& o) {
          return o.rule && !o.rule->region.empty() ? " (in region '" + o.rule->region + "')" : std::string();
        };
        const SourceLocation where = placed[k]->rule ? placed[k]->rule->where
                                     : placed[k - 1]->rule ? placed[k - 1]->rule->where
                                                           : SourceLocation{};
        diags_.error(where, "sections '" + placed[k - 1]->name + "'" + placement(*placed[k - 1]) + " and '" +
                                placed[k]->name + "'" + placement(*placed[k]) + " overlap at " + hex(placed[k]->address));
      }
    }
    if (uint64_t max_end = placed.empty() ? 0 : uint64_t{placed.back()->address} + placed.back()->size;
        max_end > 0x1000000) {
      diags_.error(placed.back()->rule ? placed.back()->rule->where : SourceLocation{},
                   "section '" + placed.back()->name + "' extends past the 24-bit address space");
    }
  }

  // The piece holding section `section` (1-based) of object `o`.
  const Piece* piece_of(size_t o, int section) const {
    for (const Piece& p : pieces_) {
      if (p.object == o && static_cast<int>(p.section) + 1 == section) return &p;
    }
    return nullptr;
  }

  std::optional<uint32_t> local_value(size_t o, const coff::Symbol& s) const {
    if (s.section == coff::kSectionAbsolute) return static_cast<uint32_t>(s.value);
    if (s.section <= 0) return std::nullopt;
    const Piece* p = piece_of(o, s.section);
    if (!p) return std::nullopt;
    const coff::Section& sec = input_section(*p);
    return static_cast<uint32_t>(s.value) - sec.run_address + p->address;
  }

  void define_symbols() {
    for (size_t o = 0; o < in_.size(); ++o) {
      for (const coff::Symbol& s : in_[o].file.symbols) {
        if (s.storage_class != coff::kClassExternal || s.section == coff::kSectionUndefined) continue;
        const auto v = local_value(o, s);
        if (!v) continue;
        auto [it, fresh] = globals_.emplace(s.name, std::make_pair(*v, o));
        if (!fresh) {
          diags_.error({in_[o].name, 0, 0}, "symbol '" + s.name + "' is defined here and in " + in_[it->second.second].name);
        }
      }
    }
  }

  // Final value of symbol-table entry `index` of object `o`, for a relocation.
  std::optional<uint32_t> symbol_value(size_t o, int32_t index, const std::string& where) {
    const coff::Symbol* s = symbol_index_[o].at(index);
    if (!s) {
      diags_.error({in_[o].name, 0, 0}, where + ": relocation names symbol index " + std::to_string(index) +
                                            ", which is not a symbol");
      return std::nullopt;
    }
    if (s->section == coff::kSectionUndefined) {
      auto it = globals_.find(s->name);
      if (it == globals_.end()) {
        diags_.error({in_[o].name, 0, 0}, "undefined symbol '" + s->name + "' (" + where + ")");
        return std::nullopt;
      }
      return it->second.first;
    }
    return local_value(o, *s);
  }

  void relocate() {
    output_data_.resize(outputs_.size());
    for (size_t k = 0; k < outputs_.size(); ++k) {
      if (outputs_[k].initialized) output_data_[k].assign(outputs_[k].size, 0);
    }
    for (const Piece& p : pieces_) {
      const coff::Section& s = input_section(p);
      const OutputSection& out = outputs_[p.output];
      if (s.data.empty()) {
        if (!s.relocations.empty()) diags_.error({in_[p.object].name, 0, 0}, "relocations in uninitialised section '" + s.name + "'");
        continue;
      }
      const uint32_t base = p.address - out.address;  // offset of this piece in the output
      std::vector<uint32_t> words = s.data;
      for (const coff::Relocation& r : s.relocations) {
        const uint32_t offset = r.address - s.run_address;
        const std::string where = "section '" + s.name + "' offset " + hex(offset);
        if (offset >= words.size()) {
          diags_.error({in_[p.object].name, 0, 0}, where + ": relocation outside the section");
          continue;
        }
        uint32_t value = 0;
        if (r.symbol == -1) {
          value = p.address - s.run_address;  // relative to the containing section
        } else {
          const auto v = symbol_value(p.object, r.symbol, where);
          if (!v) continue;
          value = *v;
        }
        uint32_t& w = words[offset];
        const uint32_t field16 = w & 0xFFFFu;
        switch (r.type) {
          case coff::kRelAbs: break;
          case coff::kRelLong: w = w + value; break;
          case coff::kRelRel24: w = (w & 0xFF000000u) | ((w + value) & 0x00FFFFFFu); break;
          case coff::kRelWord:
          case coff::kRelPartLs16: w = (w & 0xFFFF0000u) | ((field16 + value) & 0xFFFFu); break;
          case coff::kRelPartMs8: {
            const auto addend = static_cast<uint32_t>(static_cast<int32_t>(static_cast<int16_t>(field16)));
            w = (w & 0xFFFF0000u) | (((value + addend) >> 16) & 0xFFu);
            break;
          }
          case coff::kRelPcrWord: {
            const int64_t disp = static_cast<int16_t>(field16) + int64_t{value} - int64_t{p.address};
            if (disp < -32768 || disp > 32767) {
              diags_.error({in_[p.object].name, 0, 0}, where + ": PC-relative displacement " + std::to_string(disp) +
                                                           " to " + hex(value) + " does not fit in 16 bits");
              continue;
            }
            w = (w & 0xFFFF0000u) | (static_cast<uint32_t>(disp) & 0xFFFFu);
            break;
          }
          default:
            diags_.error({in_[p.object].name, 0, 0}, where + ": unsupported relocation type " + hex(r.type));
            continue;
        }
      }
      std::copy(words.begin(), words.end(), output_data_[p.output].begin() + base);
    }
  }

  uint32_t entry_point() {
    std::string name = !opt_.entry.empty() ? opt_.entry : cmd_.entry;
    if (!name.empty()) {
      auto it = globals_.find(name);
      if (it != globals_.end()) return it->second.first;
      // A local label works too when it is unique.
      for (size_t o = 0; o < in_.size(); ++o) {
        const coff::Symbol* s = in_[o].file.find_symbol(name);
        if (s && s->section > 0) return local_value(o, *s).value_or(0);
      }
      diags_.error({}, "entry point symbol '" + name + "' is not defined");
      return 0;
    }
    for (const char* fallback : {"_c_int00", "start"}) {
      auto it = globals_.find(fallback);
      if (it != globals_.end()) return it->second.first;
      for (size_t o = 0; o < in_.size(); ++o) {
        const coff::Symbol* s = in_[o].file.find_symbol(fallback);
        if (s && s->section > 0) return local_value(o, *s).value_or(0);
      }
    }
    for (const OutputSection& out : outputs_) {
      if (out.name == ".text" && out.size) return out.address;
    }
    // Linked, but there is nothing to run: the CPU would start at word 0 and
    // walk through whatever memory holds (c30run would report every unmapped word).
    diags_.warning({in_.empty() ? std::string() : in_.front().name, 0, 0}, "the program has no code: no entry point (_c_int00 or start) and an empty .text; it would start at 0");
    return 0;
  }

  coff::File build() {
    coff::File exe;
    exe.flags = coff::kExecutable | coff::kRelocsStripped | coff::kLittleEndian | coff::kNoLineNumbers;
    std::vector<int16_t> number(outputs_.size(), 0);
    coff::OptionalHeader aout;
    for (size_t k = 0; k < outputs_.size(); ++k) {
      const OutputSection& out = outputs_[k];
      if (out.pieces.empty()) continue;
      coff::Section s;
      s.name = out.name;
      s.load_address = s.run_address = out.address;
      s.size = out.size;
      s.flags = out.flags;
      s.data = output_data_[k];
      exe.sections.push_back(std::move(s));
      number[k] = static_cast<int16_t>(exe.sections.size());
      if (out.flags & coff::kStyText) {
        aout.text_size += 4 * out.size;  // bytes, as GNU's ld writes them
        if (!aout.text_start) aout.text_start = out.address;
      } else if (out.flags & coff::kStyBss) {
        aout.bss_size += 4 * out.size;
      } else if (out.initialized) {
        aout.data_size += 4 * out.size;
        if (!aout.data_start) aout.data_start = out.address;
      }
    }
    std::vector<std::map<int32_t, int32_t>> new_index(in_.size());  // per object: old -> new table index
    int32_t next_index = 0;
    for (size_t o = 0; o < in_.size(); ++o) {
      const std::set<int32_t> functions = line_functions(in_[o].file);
      int32_t old_index = 0;
      for (const coff::Symbol& s : in_[o].file.symbols) {
        const int32_t this_index = old_index;
        old_index += 1 + static_cast<int32_t>(s.aux.size());
        const bool file = s.storage_class == coff::kClassFile;
        if (s.section == coff::kSectionUndefined || (s.section == coff::kSectionDebug && !file)) continue;
        coff::Symbol out = s;
        // Aux entries survive only where the line information needs them (docs/coff.md).
        if (!file && s.storage_class != coff::kClassFunction && !functions.count(this_index)) out.aux.clear();
        if (s.section > 0) {
          const Piece* p = piece_of(o, s.section);
          if (!p) continue;
          out.value = static_cast<int32_t>(local_value(o, s).value_or(0));
          out.section = number[p->output];
        }
        new_index[o][this_index] = next_index;
        next_index += 1 + static_cast<int32_t>(out.aux.size());
        exe.symbols.push_back(std::move(out));
      }
    }
    relocate_lines(exe, number, new_index);
    coff::link_debug_symbols(exe);
    aout.entry = entry_point();
    exe.optional_header = aout;
    return exe;
  }

  // Symbol-table indices that start a function's line entries.
  static std::set<int32_t> line_functions(const coff::File& f) {
    std::set<int32_t> out;
    for (const coff::Section& s : f.sections) {
      for (const coff::LineNumber& l : s.line_numbers) {
        if (l.line == 0) out.insert(static_cast<int32_t>(l.address_or_symbol));
      }
    }
    return out;
  }

  // Each piece's line entries, in placement order: addresses moved with the
  // piece, function entries renumbered to the output symbol table.
  void relocate_lines(coff::File& exe, const std::vector<int16_t>& number,
                      const std::vector<std::map<int32_t, int32_t>>& new_index) {
    for (const Piece& p : pieces_) {
      const coff::Section& s = input_section(p);
      if (s.line_numbers.empty() || number[p.output] <= 0) continue;
      auto& out = exe.sections[static_cast<size_t>(number[p.output] - 1)].line_numbers;
      for (const coff::LineNumber& l : s.line_numbers) {
        if (l.line == 0) {
          const auto it = new_index[p.object].find(static_cast<int32_t>(l.address_or_symbol));
          if (it == new_index[p.object].end()) {
            diags_.error({in_[p.object].name, 0, 0}, "section '" + s.name + "': a line-number entry names symbol index " +
                                                         std::to_string(l.address_or_symbol) + ", which the link drops");
            continue;
          }
          out.push_back({static_cast<uint32_t>(it->second), 0});
          continue;
        }
        if (l.address_or_symbol < s.run_address || l.address_or_symbol - s.run_address >= s.size) {
          diags_.error({in_[p.object].name, 0, 0}, "section '" + s.name + "': line-number entry at " +
                                                       hex(l.address_or_symbol) + " lies outside the section");
          continue;
        }
        out.push_back({l.address_or_symbol - s.run_address + p.address, l.line});
      }
    }
    for (const coff::Section& s : exe.sections) {
      if (!s.line_numbers.empty()) exe.flags &= static_cast<uint16_t>(~coff::kNoLineNumbers);
    }
  }

  const std::vector<InputObject>& in_;
  std::vector<coff::SymbolIndex> symbol_index_;  // per input, for the relocations
  const Options& opt_;
  DiagnosticList& diags_;
  Result& result_;
  CommandFile cmd_;
  std::vector<Piece> pieces_;
  std::vector<OutputSection> outputs_;
  std::vector<std::vector<uint32_t>> output_data_;
  std::map<std::string, std::pair<uint32_t, size_t>> globals_;  // name -> (value, defining object)
};

}  // namespace

Result link(const std::vector<InputObject>& inputs, const Options& options) {
  Result result;
  Linker(inputs, options, result).run();
  if (result.diagnostics.has_errors()) result.executable.reset();
  return result;
}

const std::string& default_command_file() {
  // c30-facts.md §3.1: vectors at 0 (microprocessor mode: external memory),
  // primary-bus memory above them, the two 1K internal RAM blocks.
  static const std::string kDefault = R"(/* c30lab default memory map */
MEMORY
{
  VECS:  origin = 0x000000, length = 0x000040   /* reset, interrupt and trap vectors */
  EXT:   origin = 0x000040, length = 0x7FFFC0   /* primary bus, STRB */
  RAM0:  origin = 0x809800, length = 0x000400   /* internal RAM block 0 */
  RAM1:  origin = 0x809C00, length = 0x000400   /* internal RAM block 1 */
}
SECTIONS
{
  .vectors: > VECS
  .text:    > EXT
  .cinit:   > EXT
  .const:   > EXT
  .data:    > RAM0
  .bss:     > RAM1
  .stack:   > RAM1
}
)";
  return kDefault;
}

}  // namespace c30::link
