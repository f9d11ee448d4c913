// c30dis: disassembles C30 COFF files or raw words in TI syntax.
// Line format (stable, scripts parse it; docs/tools.md):
//   AAAAAA  WWWWWWWW  TEXT        an instruction (hex address, hex word, TI syntax)
//   ...  TEXT  ; relocated: T     in an object: the field's relocation target
//   name:                         a label (a symbol at the next address)
//   ; section NAME ...            a section header comment
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <vector>

#include "arith/number_text.hpp"
#include "coff/coff.hpp"
#include "isa/decoder.hpp"
#include "isa/disassembler.hpp"

namespace {

using Labels = std::multimap<uint32_t, std::string>;

void print_line(uint32_t address, uint32_t word, const std::string& text) {
  std::printf("%06X  %08X  %s\n", address & 0xFFFFFFu, word, text.c_str());
}

std::string disassemble_at(uint32_t word, uint32_t address, const Labels* labels) {
  c30::isa::DisassemblyOptions opt;
  opt.address = address;
  if (labels) {
    opt.symbols = [labels](uint32_t a) -> std::string {
      auto it = labels->find(a);
      return it == labels->end() ? std::string() : it->second;
    };
  }
  return c30::isa::disassemble(word, opt);
}

// What a relocated field of an object refers to: the relocation's symbol
// (plus the addend the field holds), or, when the relocation is relative to a
// section, that section's label at the field's value. The disassembly of the
// field alone would name whatever sits at the addend in the word's own section
// (an external call printed as a call of the first label).
std::string relocation_target(const c30::coff::File& f, const c30::coff::SymbolIndex& symbols,
                              const c30::coff::Relocation& r, uint32_t word,
                              const std::vector<Labels>& by_section) {
  namespace coff = c30::coff;
  int64_t addend = 0;
  switch (r.type) {
    case coff::kRelLong: addend = static_cast<int32_t>(word); break;
    case coff::kRelRel24: addend = word & 0xFFFFFFu; break;
    case coff::kRelWord:
    case coff::kRelPartLs16: addend = word & 0xFFFFu; break;
    case coff::kRelPartMs8: addend = static_cast<int16_t>(word & 0xFFFFu); break;
    default: break;  // PC-relative: the field is a displacement, not an offset into the target
  }
  const bool pc_relative = r.type == coff::kRelPcrWord || r.type == coff::kRelPcr24;
  const coff::Symbol* sym = symbols.at(r.symbol);
  const bool section_symbol = sym && sym->section > 0 && static_cast<size_t>(sym->section) <= f.sections.size() &&
                              sym->name == f.sections[static_cast<size_t>(sym->section) - 1].name;
  if (sym && !section_symbol) {
    if (pc_relative || addend == 0) return sym->name;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%+lld", static_cast<long long>(addend));
    return sym->name + buf;
  }
  if (!sym) return "";  // relative to the word's own section: its labels are the right ones
  const Labels& labels = by_section[static_cast<size_t>(sym->section) - 1];
  const auto it = labels.find(static_cast<uint32_t>(addend) & 0xFFFFFFu);
  if (!pc_relative && it != labels.end()) return it->second;
  char buf[32];
  std::snprintf(buf, sizeof buf, "+0x%llX", static_cast<unsigned long long>(addend));
  return sym->name + (pc_relative ? std::string() : std::string(buf));
}

int disassemble_file(const std::string& path) {
  auto r = c30::coff::read_file(path);
  if (!r.file) {
    std::cerr << "c30dis: error: " << path << ": " << r.error.describe() << "\n";
    return 2;
  }
  const c30::coff::File& f = *r.file;
  // Symbols with a section become labels of that section. In an object every
  // section starts at 0, so a label belongs to its own section's words only;
  // in an executable addresses are absolute and a branch may name a label of
  // another section.
  const bool executable = (f.flags & c30::coff::kExecutable) != 0;
  const c30::coff::SymbolIndex symbols(f);
  std::vector<Labels> by_section(f.sections.size());
  Labels all;
  for (const auto& s : f.symbols) {
    if (s.section <= 0 || s.storage_class == c30::coff::kClassFile) continue;
    if (s.storage_class == c30::coff::kClassFunction) continue;  // .bf/.ef line markers
    if (static_cast<size_t>(s.section) > f.sections.size()) continue;
    if (s.name == f.sections[static_cast<size_t>(s.section) - 1].name) continue;  // section symbols
    const uint32_t address = static_cast<uint32_t>(s.value) & 0xFFFFFFu;
    by_section[static_cast<size_t>(s.section) - 1].emplace(address, s.name);
    all.emplace(address, s.name);
  }
  for (size_t k = 0; k < f.sections.size(); ++k) {
    const auto& sec = f.sections[k];
    if (!sec.loadable()) continue;
    const Labels& own = by_section[k];
    const Labels& operands = executable ? all : own;
    std::printf("; section %s at 0x%06X, %u words\n", sec.name.c_str(), sec.run_address, sec.size);
    std::map<uint32_t, const c30::coff::Relocation*> relocated;  // by word address
    for (const auto& rel : sec.relocations) relocated[rel.address] = &rel;
    for (uint32_t i = 0; i < sec.data.size(); ++i) {
      const uint32_t address = sec.run_address + i;
      auto [lo, hi] = own.equal_range(address);
      for (auto it = lo; it != hi; ++it) std::printf("%s:\n", it->second.c_str());
      const auto rel = relocated.find(address);
      const std::string target = rel == relocated.end() ? "" : relocation_target(f, symbols, *rel->second, sec.data[i], by_section);
      if (target.empty()) {
        print_line(address, sec.data[i], disassemble_at(sec.data[i], address, &operands));
      } else {  // the field is only an addend until the link: shown as it is, with what it will be
        print_line(address, sec.data[i], disassemble_at(sec.data[i], address, nullptr) + "  ; relocated: " + target);
      }
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30dis: disassemble TMS320C30 COFF files or raw instruction words (TI syntax)"};
  std::vector<std::string> files, words;
  std::string start_text = "0";
  auto* file_option = app.add_option("FILE", files, "COFF object or executable (.obj, .out)");
  app.add_option("--word", words, "disassemble these raw words instead (hex, e.g. 0x0C800000)")->excludes(file_option);
  app.add_option("--start", start_text, "address of the first --word (hex), for PC-relative targets");
  app.footer("Output: one `AAAAAA  WWWWWWWW  TEXT` line per word; labels as `name:` lines; section\n"
             "headers as `; section ...` comments. Illegal words print as `.word 0x...`.\n"
             "Exit status: 0 ok, 2 bad usage or unreadable input.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "c30dis: error: " << e.what() << " (see c30dis --help)\n";
    return 2;
  }
  if (words.empty() && files.empty()) {
    std::cerr << "c30dis: error: give a FILE or --word WORD... (see c30dis --help)\n";
    return 2;
  }
  if (!words.empty()) {
    const auto start = c30::parse_hex_word(start_text, 6, false);
    if (!start) {
      std::cerr << "c30dis: error: bad --start address '" << start_text << "' (expected up to 6 hex digits)\n";
      return 2;
    }
    uint32_t address = *start;
    for (const std::string& text : words) {
      const auto w = c30::parse_hex_word(text, 8, false);
      if (!w) {
        std::cerr << "c30dis: error: bad word '" << text << "' (expected up to 8 hex digits)\n";
        return 2;
      }
      print_line(address, *w, disassemble_at(*w, address, nullptr));
      ++address;
    }
  }
  int status = 0;
  for (const std::string& f : files) {
    if (files.size() > 1) std::printf("; file %s\n", f.c_str());  // which listing is which
    std::fflush(stdout);
    status = std::max(status, disassemble_file(f));
  }
  return status;
}
