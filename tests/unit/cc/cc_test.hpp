// Test support for c30cc: compile, link with the runtime, run on the emulator.
#pragma once

#include <catch2/catch.hpp>

#include <string>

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

}  // namespace c30::cc::test
