// Test support: assemble a source text, link it, load it into a Machine and
// run it to its halt, in either mode.
#pragma once

#include <catch2/catch.hpp>

#include <string>

#include "asm/assembler.hpp"
#include "asm/object_writer.hpp"
#include "link/linker.hpp"
#include "arith/status.hpp"
#include "sim/machine.hpp"

namespace c30::test {

// Code and data in internal RAM (no wait states): the map most tests want.
inline const char* kRamMap = R"(
MEMORY {
  VECS: origin = 0x000000, length = 0x40
  EXT:  origin = 0x000040, length = 0x7FFFC0
  RAM0: origin = 0x809800, length = 0x400
  RAM1: origin = 0x809C00, length = 0x400
}
SECTIONS {
  .vectors: > VECS
  .text: > RAM0
  .data: > RAM1
  .bss:  > RAM1
  .ext:  > EXT
}
)";

inline coff::File build(const std::string& source, const char* map = kRamMap) {
  auto r = as::assemble_source(source, "test.asm", {});
  for (const auto& d : r.diagnostics.all()) UNSCOPED_INFO(format_diagnostic(d));
  REQUIRE(r.ok());
  link::Options opt;
  opt.command_file = map;
  opt.command_file_name = "test.cmd";
  auto l = link::link({{"test.obj", as::to_coff(r.program)}}, opt);
  for (const auto& d : l.diagnostics.all()) UNSCOPED_INFO(format_diagnostic(d));
  REQUIRE(l.executable);
  return *l.executable;
}

struct Run {
  sim::RunEnd end;
  core::CpuState state;
  uint64_t cycles;
  uint64_t instructions;
};

inline Run run(sim::Machine& m, const coff::File& exe, uint64_t max_cycles = 1'000'000) {
  std::string error;
  REQUIRE(m.load(exe, error));
  const sim::RunEnd end = m.run_until(max_cycles);
  return {end, m.cpu().state(), m.cpu().cycle(), m.cpu().instructions()};
}

inline Run run_source(const std::string& source, sim::Mode mode = sim::Mode::kCycle, const char* map = kRamMap) {
  sim::MachineConfig cfg;
  cfg.mode = mode;
  sim::Machine m(cfg);
  return run(m, build(source, map));
}

}  // namespace c30::test
