// The pipeline: host cpp -> lex -> parse -> check -> lower -> allocate ->
// emit; then c30as's library and c30ld's library for objects and executables.
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "asm/assembler.hpp"
#include "asm/object_writer.hpp"
#include "cc/cc.hpp"
#include "cc/compiler.hpp"
#include "cc/ir.hpp"
#include "diag/input_file.hpp"

#ifndef C30CC_INCLUDE_DIR
#define C30CC_INCLUDE_DIR "firmware/include"
#endif

namespace c30::cc {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''";
    else q += c;
  }
  return q + "'";
}

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Line `line` (1-based) of `file` as cpp named it, for the caret excerpt ("" when unknown).
std::string line_of(const std::string& file, unsigned line) {
  std::ifstream in(file);
  std::string l;
  for (unsigned i = 0; i < line && std::getline(in, l); ++i) {
    if (i + 1 == line) return l;
  }
  return {};
}

// One line of cpp's stderr as a diagnostic: "file:line:col: error: text", "file:line: error:
// text" (cpp gives no column for some, e.g. "unterminated #if"), "<command-line>: error: text";
// "fatal error", "warning" and "note" likewise. The excerpt lines that follow each message
// ("    1 | #if 1") and "In file included from ..." are not diagnostics of their own.
bool parse_cpp_message(const std::string& l, Diagnostic& d, std::string& file) {
  if (l.empty() || std::isspace(static_cast<unsigned char>(l[0]))) return false;
  static const std::pair<const char*, Severity> kMarks[] = {{": fatal error: ", Severity::kError},
                                                            {": error: ", Severity::kError},
                                                            {": warning: ", Severity::kWarning},
                                                            {": note: ", Severity::kNote}};
  size_t at = std::string::npos, mark = 0;
  for (const auto& [m, sev] : kMarks) {
    const size_t f = l.find(m);
    if (f != std::string::npos && f < at) { at = f; mark = std::strlen(m); d.severity = sev; }
  }
  if (at == std::string::npos) return false;
  d.message = l.substr(at + mark);
  std::string where = l.substr(0, at);  // file, file:line or file:line:col
  unsigned numbers[2] = {0, 0};
  int found = 0;
  for (; found < 2; ++found) {
    const size_t colon = where.rfind(':');
    if (colon == std::string::npos || colon + 1 == where.size() ||
        where.find_first_not_of("0123456789", colon + 1) != std::string::npos) {
      break;
    }
    numbers[found] = static_cast<unsigned>(std::strtoul(where.c_str() + colon + 1, nullptr, 10));
    where.resize(colon);
  }
  file = where;
  d.where.line = found == 2 ? numbers[1] : found == 1 ? numbers[0] : 0;
  d.where.column = found == 2 ? numbers[0] : 0;
  return true;
}

// Runs `cpp -nostdinc -I firmware/include ...` on `path`; false (and errors) on failure. cpp's
// messages become ours, as "file:line:col: error: text" with the excerpt and caret (`path` is
// shown as `shown_name`); its warnings are kept in `diags` too when it succeeds.
bool preprocess(const std::string& path, const Options& opt, std::string& out, DiagnosticList& diags,
                const std::string& shown_name) {
  char out_name[] = "/tmp/c30cc-cpp-XXXXXX";
  char err_name[] = "/tmp/c30cc-err-XXXXXX";
  const int fo = mkstemp(out_name);
  const int fe = mkstemp(err_name);
  if (fo < 0 || fe < 0) { diags.error({shown_name, 0, 0}, "cannot create a temporary file for cpp"); return false; }
  close(fo);
  close(fe);
  std::string cmd = "cpp -nostdinc -undef -D__C30__=1 -D__c30cc__=1 -I " + shell_quote(C30CC_INCLUDE_DIR);
  for (const auto& d : opt.include_dirs) cmd += " -I " + shell_quote(d);
  for (const auto& d : opt.defines) cmd += " -D" + shell_quote(d);
  cmd += " " + shell_quote(path) + " -o " + shell_quote(out_name) + " 2> " + shell_quote(err_name);
  const int rc = std::system(cmd.c_str());
  out = read_all(out_name);
  std::string err = read_all(err_name);
  std::remove(out_name);
  std::remove(err_name);
  std::istringstream lines(err);
  std::string l;
  bool any_error = false;
  while (std::getline(lines, l)) {
    Diagnostic d;
    std::string file;
    if (!parse_cpp_message(l, d, file)) continue;
    // cpp also warns of an unterminated ' or ": the lexer reports that as an error in code that
    // is compiled, and in a skipped #if 0 block (`don't`) it is no mistake.
    if (d.severity != Severity::kError && d.message.rfind("missing terminating ", 0) == 0) continue;
    if (d.where.line) {
      d.source_line = line_of(file, d.where.line);
      // A directive's error without a column ("unterminated #if") points at its '#'.
      const size_t hash = d.source_line.find_first_not_of(" \t");
      if (!d.where.column && hash != std::string::npos && d.source_line[hash] == '#') {
        d.where.column = static_cast<uint32_t>(hash + 1);
      }
    }
    d.where.file = file == path ? shown_name : file;
    any_error = any_error || d.severity == Severity::kError;
    diags.report(std::move(d));
  }
  if (rc != 0 && !any_error) {
    std::string first;
    std::istringstream again(err);
    std::getline(again, first);
    diags.error({shown_name, 0, 0}, "the preprocessor (cpp) failed" + (first.empty() ? std::string() : ": " + first));
  }
  return rc == 0;
}

CompileResult compile_text(Context& ctx, const std::string& text, const std::string& name, const Options& opt) {
  CompileResult r;
  std::vector<Token> toks = lex(ctx, text, name);
  Program prog;
  if (!ctx.diags.at_limit()) prog = parse(ctx, toks);
  if (!ctx.diags.has_errors()) check(ctx, prog);
  if (!ctx.diags.has_errors()) {
    LowerOptions lo;
    lo.opt_level = opt.opt_level;
    lo.fast_mpyi = opt.fast_mpyi;
    IrUnit unit = lower(ctx, prog, lo);
    std::vector<Allocation> allocs;
    for (auto& f : unit.funcs) {
      optimize(f, opt.opt_level);
      allocs.push_back(allocate(f, opt.opt_level));
    }
    if (!ctx.diags.has_errors()) r.assembly = emit(unit, allocs, {opt.source_comments, opt.line_info});
  }
  r.diagnostics = ctx.diags;
  return r;
}

}  // namespace

CompileResult compile_source(const std::string& text, const std::string& name, const Options& opt) {
  Context ctx;
  {
    std::vector<std::string> lines;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) lines.push_back(l);
    ctx.lines[name] = lines;
  }
  if (!opt.preprocess) return compile_text(ctx, text, name, opt);
  char in_name[] = "/tmp/c30cc-src-XXXXXX";
  const int fd = mkstemp(in_name);
  if (fd < 0) {
    CompileResult r;
    r.diagnostics.error({name, 0, 0}, "cannot create a temporary file");
    return r;
  }
  if (::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size())) {}
  close(fd);
  std::string out;
  DiagnosticList d{50};
  const bool ok = preprocess(in_name, opt, out, d, name);
  std::remove(in_name);
  if (!ok) {
    CompileResult r;
    r.diagnostics = d;
    return r;
  }
  for (const Diagnostic& w : d.all()) ctx.diags.report(w);  // cpp's warnings
  // the temporary file's name in line markers is the source's name
  const std::string tmp = std::string("\"") + in_name + "\"";
  const std::string shown = "\"" + name + "\"";
  for (size_t p = out.find(tmp); p != std::string::npos; p = out.find(tmp, p + shown.size())) out.replace(p, tmp.size(), shown);
  return compile_text(ctx, out, name, opt);
}

CompileResult compile_file(const std::string& path, const Options& opt) {
  Context ctx;
  if (const std::string why = diag::unreadable_reason(path); !why.empty()) {
    CompileResult r;
    r.diagnostics.error({path, 0, 0}, "cannot read the file: " + why);
    return r;
  }
  if (!opt.preprocess) return compile_text(ctx, read_all(path), path, opt);
  std::string out;
  DiagnosticList d{50};
  if (!preprocess(path, opt, out, d, path)) {
    CompileResult r;
    r.diagnostics = d;
    return r;
  }
  for (const Diagnostic& w : d.all()) ctx.diags.report(w);  // cpp's warnings
  return compile_text(ctx, out, path, opt);
}

ObjectResult assemble(const std::string& assembly, const std::string& name) {
  ObjectResult r;
  auto a = as::assemble_source(assembly, name, {});
  r.diagnostics = a.diagnostics;
  if (a.ok()) r.object = as::to_coff(a.program);
  return r;
}

ObjectResult assemble_generated(const std::string& assembly, const std::string& c_name) {
  const std::string asm_name = c_name + ".asm";
  ObjectResult r = assemble(assembly, asm_name);
  if (r.diagnostics.all().empty()) return r;
  // Per generated line: the C file and line of the last source comment at or above it.
  struct CLine {
    std::string file;
    uint32_t line = 0;
    std::string text;
  };
  std::vector<CLine> at{CLine{}};  // 1-based
  std::vector<std::string> generated{""};
  {
    std::istringstream in(assembly);
    std::string l;
    CLine current;
    while (std::getline(in, l)) {
      // "; file.c:12: source text" (emit.cpp); the file is the base name
      const size_t colon = l.find(':');
      if (l.rfind("; ", 0) == 0 && colon != std::string::npos) {
        const size_t end = l.find(':', colon + 1);
        const std::string number = end == std::string::npos ? "" : l.substr(colon + 1, end - colon - 1);
        if (!number.empty() && number.find_first_not_of("0123456789") == std::string::npos) {
          current.file = l.substr(2, colon - 2);
          current.line = static_cast<uint32_t>(std::stoul(number));
          current.text = end + 2 <= l.size() ? l.substr(end + 2) : "";
        }
      }
      at.push_back(current);
      generated.push_back(l);
    }
  }
  const std::string base = std::filesystem::path(c_name).filename().string();
  DiagnosticList mapped;
  for (Diagnostic d : r.diagnostics.all()) {
    const uint32_t n = d.where.line;
    if (d.where.file == asm_name && n > 0 && n < at.size() && at[n].line > 0) {
      const CLine& c = at[n];
      d.message += " (in the assembly generated for this line: '" + generated[n] + "')";
      d.where.file = c.file == base ? c_name : c.file;  // a header's lines keep its own name
      d.where.line = c.line;
      d.where.column = 0;
      d.source_line = c.text;
    }
    mapped.report(std::move(d));
  }
  r.diagnostics = std::move(mapped);
  return r;
}

namespace {

bool defines(const coff::File& f, const std::string& name) {
  for (const auto& s : f.symbols)
    if (s.storage_class == coff::kClassExternal && s.section != coff::kSectionUndefined && s.name == name) return true;
  return false;
}

// Adds each library module that defines a symbol some object refers to and
// nothing defines yet, until no module is wanted (modules may use each other).
void add_library_modules(std::vector<link::InputObject>& all, DiagnosticList& diags) {
  // assembled once per process: every test program links against the same text
  static const std::vector<ObjectResult> kAssembled = [] {
    std::vector<ObjectResult> v;
    for (const auto& [name, text] : runtime_library_sources()) v.push_back(assemble(text, name));
    return v;
  }();
  std::vector<std::pair<std::string, coff::File>> lib;
  for (size_t i = 0; i < kAssembled.size(); ++i) {
    for (const auto& d : kAssembled[i].diagnostics.all()) diags.report(d);
    if (kAssembled[i].object) lib.emplace_back(runtime_library_sources()[i].first, *kAssembled[i].object);
  }
  std::vector<bool> used(lib.size(), false);
  for (bool more = true; more;) {
    more = false;
    std::set<std::string> defined, wanted;
    for (const auto& o : all)
      for (const auto& s : o.file.symbols)
        if (s.storage_class == coff::kClassExternal)
          (s.section == coff::kSectionUndefined ? wanted : defined).insert(s.name);
    for (size_t i = 0; i < lib.size(); ++i) {
      if (used[i]) continue;
      for (const auto& w : wanted)
        if (!defined.count(w) && defines(lib[i].second, w)) {
          used[i] = more = true;
          all.push_back({lib[i].first, lib[i].second});
          break;
        }
    }
  }
}

}  // namespace

// The linker speaks of assembler symbols; a C programmer wrote `g`, not `_g`.
DiagnosticList in_c_terms(const DiagnosticList& diags) {
  DiagnosticList out;
  const std::string undefined = "undefined symbol '_";
  for (Diagnostic d : diags.all()) {
    if (d.message.rfind(undefined, 0) == 0 && d.message.compare(undefined.size(), 1, "_") != 0) {
      const size_t end = d.message.find('\'', undefined.size());
      const std::string c_name = d.message.substr(undefined.size(), end - undefined.size());
      std::string where = end == std::string::npos ? std::string() : d.message.substr(end + 1);  // " (section ...)"
      if (where.size() > 3 && where.compare(0, 2, " (") == 0 && where.back() == ')') {
        where = ", referenced at " + where.substr(2, where.size() - 3);
      }
      d.message = c_name == "main"
                      ? "the program has no function 'main' (the start-up code calls it)"
                      : "undefined reference to '" + c_name + "': no function or variable of that name is defined in "
                        "any file of the program (assembler symbol '_" + c_name + "'" + where + ")";
    }
    out.report(std::move(d));
  }
  return out;
}

namespace {

std::string hex6(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%06X", v);
  return b;
}

// What compiled code assumes of where the linker put it, which a command file
// can break without the linker seeing why: the vector table at address 0 (the
// C30 takes its reset and interrupt vectors from words 0-63), and the small
// model's one data page (crt0 loads DP once; every global is read through it).
void check_c_placement(const coff::File& exe, const std::string& command_file_name, DiagnosticList& diagnostics) {
  const SourceLocation where{command_file_name, 0, 0};
  for (const coff::Section& s : exe.sections) {
    if (s.name == ".vectors" && s.run_address != 0) {
      diagnostics.error(where, ".vectors is at " + hex6(s.run_address) +
                                   ", not 0: the C30 takes its reset and interrupt vectors from words 0-63 "
                                   "(place it at 0 in SECTIONS, e.g. `.vectors: > VECS` with VECS at origin 0)");
    }
  }
  uint32_t page = UINT32_MAX;
  std::string page_owner;
  for (const char* name : {".data", ".bss"}) {
    for (const coff::Section& s : exe.sections) {
      if (s.name != name || s.size == 0) continue;
      const uint32_t first = s.run_address >> 16, last = (s.run_address + s.size - 1) >> 16;
      if (page == UINT32_MAX) {
        page = first;
        page_owner = name;
      }
      if (first != page || last != page) {
        diagnostics.error(where, std::string("small model: ") + name + " (" + hex6(s.run_address) + "-" +
                                     hex6(s.run_address + s.size - 1) + ") is not all in the 64K-word page " +
                                     hex6(page << 16) + "-" + hex6((page << 16) | 0xFFFF) + " of " + page_owner +
                                     ": .data, .bss and the constant pool must lie in one page, which DP addresses "
                                     "(docs/c-subset.md, Memory model)");
      }
    }
  }
}

}  // namespace

link::Result link_with_runtime(const std::vector<link::InputObject>& objects, const std::string& command_file,
                               const std::string& command_file_name) {
  link::Result fail;
  const auto& rt = runtime_sources();
  std::vector<link::InputObject> all;
  auto add_asm = [&](const std::string& name, const std::string& text) {
    ObjectResult o = assemble(text, name);
    for (const auto& d : o.diagnostics.all()) fail.diagnostics.report(d);
    if (o.object) all.push_back({name, std::move(*o.object)});
  };
  add_asm(rt.front().first, rt.front().second);
  std::set<int> vectors;
  for (const auto& o : objects) {
    all.push_back(o);
    for (const auto& s : o.file.symbols) {
      const std::string p = "__c30_vector_";
      if (s.storage_class == coff::kClassExternal && s.section > 0 && s.name.rfind(p, 0) == 0)
        vectors.insert(std::atoi(s.name.c_str() + p.size()));
    }
  }
  for (size_t i = 1; i + 1 < rt.size(); ++i) add_asm(rt[i].first, rt[i].second);
  add_library_modules(all, fail.diagnostics);
  // vector table: word 0 = reset, words 1-63 = interrupts and traps (TI-UG 6-22)
  std::string vt = "\t.sect\t\".vectors\"\n\t.word\t_c_int00\n";
  for (int v = 1; v < 64; ++v) {
    vt += "\t.word\t" + (vectors.count(v) ? "__c30_vector_" + std::to_string(v) : std::string("__c30_unhandled")) + "\n";
    if (vectors.count(v)) vt = "\t.ref\t__c30_vector_" + std::to_string(v) + "\n" + vt;
  }
  add_asm("vectors.asm", "\t.ref\t_c_int00\n\t.ref\t__c30_unhandled\n" + vt);
  add_asm(rt.back().first, rt.back().second);
  if (fail.diagnostics.has_errors()) return fail;
  link::Options lo;
  lo.command_file = command_file;
  lo.command_file_name = command_file_name;
  link::Result r = link::link(all, lo);
  r.diagnostics = in_c_terms(r.diagnostics);
  if (r.executable) check_c_placement(*r.executable, command_file_name.empty() ? "<default map>" : command_file_name,
                                      r.diagnostics);
  if (r.diagnostics.has_errors()) r.executable.reset();
  return r;
}

BuildResult build_program(const std::vector<std::pair<std::string, std::string>>& sources, const Options& options,
                          const std::string& command_file) {
  BuildResult b;
  std::vector<link::InputObject> objs;
  for (const auto& [name, text] : sources) {
    CompileResult c = compile_source(text, name, options);
    for (const auto& d : c.diagnostics.all()) b.diagnostics.report(d);
    b.assembly.push_back(c.assembly);
    if (!c.ok()) continue;
    ObjectResult o = assemble_generated(c.assembly, name);
    for (const auto& d : o.diagnostics.all()) b.diagnostics.report(d);
    if (o.object) objs.push_back({name, std::move(*o.object)});
  }
  if (b.diagnostics.has_errors()) return b;
  link::Result l = link_with_runtime(objs, command_file, "cmd");
  for (const auto& d : l.diagnostics.all()) b.diagnostics.report(d);
  b.executable = std::move(l.executable);
  return b;
}

}  // namespace c30::cc
