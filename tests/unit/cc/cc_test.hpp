// Test support for c30cc: compile, link with the runtime, run on the emulator.
#pragma once

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "cc/cc.hpp"
#include "cc/compiler.hpp"
#include "sim/machine.hpp"

namespace c30::cc::test {

// Diagnostics of compiling `src` (no cpp) as one "file:line:col: error: msg" per line.
inline std::string diagnostics_of(const std::string& src, bool preprocess = false) {
  Options o;
  o.preprocess = preprocess;
  auto r = compile_source(src, "t.c", o);
  std::string out;
  for (const auto& d : r.diagnostics.all()) {
    std::string f = format_diagnostic(d);
    out += f.substr(0, f.find('\n')) + "\n";
  }
  return out;
}

inline std::string assembly_of(const std::string& src, int opt_level = 1) {
  Options o;
  o.preprocess = false;
  o.opt_level = opt_level;
  o.source_comments = false;
  auto r = compile_source(src, "t.c", o);
  for (const auto& d : r.diagnostics.all()) UNSCOPED_INFO(format_diagnostic(d));
  REQUIRE(r.ok());
  return r.assembly;
}

struct Outcome {
  bool built = false;
  sim::RunEnd end = sim::RunEnd::kCycleLimit;
  int32_t exit_code = 0;
  std::string log;
};

inline uint32_t symbol_address(const coff::File& exe, const std::string& name) {
  const coff::Symbol* s = exe.find_symbol(name);
  return s ? static_cast<uint32_t>(s->value) & 0xFFFFFFu : 0;
}

// Builds and runs; main's return value is read from __c30_exit_code.
inline Outcome run_c(const std::string& src, int opt_level = 1, sim::Mode mode = sim::Mode::kFunctional,
                     uint64_t max_cycles = 20'000'000, const std::string& name = "t.c") {
  Outcome out;
  Options o;
  o.opt_level = opt_level;
  auto b = build_program({{name, src}}, o);
  for (const auto& d : b.diagnostics.all()) out.log += format_diagnostic(d) + "\n";
  if (!b.executable) {
    if (!b.assembly.empty()) out.log += b.assembly.front();
    return out;
  }
  out.built = true;
  sim::MachineConfig cfg;
  cfg.mode = mode;
  sim::Machine m(cfg);
  std::string error;
  if (!m.load(*b.executable, error)) { out.log += error; out.built = false; return out; }
  out.end = m.run_until(max_cycles);
  const uint32_t v = m.bus().peek(symbol_address(*b.executable, "__c30_exit_code"));
  out.exit_code = static_cast<int32_t>(v);
  return out;
}

// Assembly-text helpers for the optimisation tests.
inline bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
inline int count(const std::string& text, const std::string& part) {
  int n = 0;
  for (size_t p = text.find(part); p != std::string::npos; p = text.find(part, p + 1)) ++n;
  return n;
}
// One function's assembly: from its label to its RETS ("" if not found).
inline std::string function_text(const std::string& a, const std::string& name) {
  const size_t b = a.find("\n" + name + ":");
  const size_t e = a.find("RETS", b);
  return b == std::string::npos || e == std::string::npos ? "" : a.substr(b, e - b);
}
// The program halts with main returning 0 at every level given (cycle mode).
inline void check_runs(const std::string& src, std::initializer_list<int> levels = {1, 2}) {
  for (int level : levels) {
    Outcome o = run_c(src, level, sim::Mode::kCycle, 2'000'000);
    INFO("-O" << level << "\n" << o.log);
    CHECK(o.end == sim::RunEnd::kHalted);
    CHECK(o.exit_code == 0);
  }
}

// "1u,2u,..." for a C initialiser of unsigned words (8 a line).
inline std::string c_words(const std::vector<uint32_t>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? (i % 8 ? "," : ",\n") : "") + std::to_string(v[i]) + "u";
  return s;
}

// Runs `body` once for every i over two arrays of singles given as words
// (fa[i], fb[i]); the body fills the float array q[i]. Returns q as words.
// `decl` comes first (includes, prototypes); functional mode.
inline std::vector<uint32_t> run_over_pairs(const std::string& decl, const std::string& body, const std::vector<uint32_t>& a,
                                            const std::vector<uint32_t>& b, Options o, const std::string& map = "") {
  REQUIRE(a.size() == b.size());
  const std::string n = std::to_string(a.size());
  const std::string src = decl + "\nunsigned a[" + n + "] = {" + c_words(a) + "};\nunsigned b[" + n + "] = {" +
                          c_words(b) + "};\nfloat q[" + n + "];\nint main(void) {\n  int i;\n"
                          "  float *fa = (float *)a, *fb = (float *)b;\n  for (i = 0; i < " + n + "; i++) " + body +
                          "\n  return 0;\n}\n";
  o.preprocess = false;
  auto bp = build_program({{"pairs.c", src}}, o, map);
  for (const auto& d : bp.diagnostics.all()) UNSCOPED_INFO(format_diagnostic(d));
  REQUIRE(bp.executable);
  sim::MachineConfig cfg;
  cfg.mode = sim::Mode::kFunctional;
  sim::Machine m(cfg);
  std::string err;
  REQUIRE(m.load(*bp.executable, err));
  REQUIRE(m.run_until(200'000'000) == sim::RunEnd::kHalted);
  const uint32_t base = symbol_address(*bp.executable, "_q");
  std::vector<uint32_t> out;
  for (size_t i = 0; i < a.size(); ++i) out.push_back(m.bus().peek(base + static_cast<uint32_t>(i)));
  return out;
}

}  // namespace c30::cc::test
