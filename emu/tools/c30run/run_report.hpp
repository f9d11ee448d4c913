// c30run's reports: registers, memory dumps, statistics and the per-instruction
// trace (a commit log: what each instruction wrote). Formats: docs/tools.md.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "coff/coff.hpp"
#include "core/cpu.hpp"
#include "sim/machine.hpp"

namespace c30::tools {

struct DumpRequest {
  uint32_t address = 0;
  uint32_t count = 1;
};

// Words in the 24-bit address space: the most a dump or a disassembly can show.
constexpr uint64_t kAddressSpaceWords = 0x1000000;

// A count (--dump's COUNT, the debugger's N): decimal or 0x-hex digits, from 1
// to `max`; nullopt otherwise (a sign, zero, too big, not a number).
std::optional<uint64_t> parse_count(const std::string& text, uint64_t max);
// Why parse_count() refused `text`: "NAME '-1' is not a number from 1 to MAX".
std::string count_error(const std::string& name, const std::string& text, uint64_t max);

// Why `count` words from `address` are no range of the 24-bit address space
// ("words 0xFFFFFF to 0x1000001 run past ..."), or "" when they are one.
std::string range_error(uint32_t address, uint64_t count);

// "ADDR[:COUNT]" (hex address) or "SYMBOL[:COUNT]" (a symbol of the program);
// the words must not run past the end of the address space.
bool parse_dump(const std::string& text, const coff::File& program, DumpRequest& out, std::string& error);

void print_registers(std::ostream& out, const core::CpuState& s);
void print_dump(std::ostream& out, core::Bus& bus, const DumpRequest& r);
void print_stats(std::ostream& out, const sim::Machine& m);

// One line per retired instruction:
//   CYCLE  PC  WORD  DISASSEMBLY  [; REG=VALUE ... [ADDR]=VALUE ...]
class Tracer {
 public:
  Tracer(std::ostream& out, const coff::File& program);
  static void observe(void* self, const core::Cpu& cpu);

 private:
  std::ostream& out_;
  const coff::File& program_;
};

}  // namespace c30::tools
