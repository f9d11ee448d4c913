#include "run_report.hpp"

#include <cstdio>

#include "arith/number_text.hpp"
#include "isa/disassembler.hpp"
#include "isa/registers.hpp"

namespace c30::tools {

std::optional<uint64_t> parse_count(const std::string& text, uint64_t max) {
  const bool hex = text.rfind("0x", 0) == 0 || text.rfind("0X", 0) == 0;
  const std::string digits = hex ? text.substr(2) : text;
  const unsigned base = hex ? 16 : 10;
  if (digits.empty()) return std::nullopt;
  uint64_t n = 0;
  for (const char c : digits) {
    unsigned d = 0;
    if (c >= '0' && c <= '9') d = static_cast<unsigned>(c - '0');
    else if (hex && c >= 'a' && c <= 'f') d = static_cast<unsigned>(c - 'a' + 10);
    else if (hex && c >= 'A' && c <= 'F') d = static_cast<unsigned>(c - 'A' + 10);
    else return std::nullopt;
    if (d > max || n > (max - d) / base) return std::nullopt;  // n * base + d > max
    n = n * base + d;
  }
  if (n == 0) return std::nullopt;
  return n;
}

std::string count_error(const std::string& name, const std::string& text, uint64_t max) {
  return name + " '" + text + "' is not a number from 1 to " + std::to_string(max);
}

std::string range_error(uint32_t address, uint64_t count) {
  if (address < kAddressSpaceWords && count <= kAddressSpaceWords - address) return "";
  char text[96];
  std::snprintf(text, sizeof text, "words 0x%06llX to 0x%06llX run past the 24-bit address space (0 to FFFFFF)",
                static_cast<unsigned long long>(address), static_cast<unsigned long long>(address + count - 1));
  return text;
}

bool parse_dump(const std::string& text, const coff::File& program, DumpRequest& out, std::string& error) {
  std::string where = text;
  out.count = 1;
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    where = text.substr(0, colon);
    const std::string count = text.substr(colon + 1);
    const auto n = parse_count(count, kAddressSpaceWords);
    if (!n) {
      error = count_error("COUNT", count, kAddressSpaceWords);
      return false;
    }
    out.count = static_cast<uint32_t>(*n);
  }
  if (const coff::Symbol* s = program.find_symbol(where); s && s->section != coff::kSectionUndefined) {
    out.address = static_cast<uint32_t>(s->value) & 0xFFFFFFu;
  } else if (const auto a = parse_hex_word(where, 6, false)) {
    out.address = *a;
  } else {
    error = "'" + where + "' is neither a symbol of the program nor a hex address of up to 6 digits";
    // C names carry a leading underscore in the object (c30cc: main -> _main).
    if (const coff::Symbol* c = program.find_symbol("_" + where); c && c->section != coff::kSectionUndefined)
      error += " (did you mean the C name '_" + where + "'?)";
    return false;
  }
  error = range_error(out.address, out.count);
  return error.empty();
}

void print_registers(std::ostream& out, const core::CpuState& s) {
  char line[96];
  for (unsigned i = 0; i < 8; ++i) {
    // Both views: an integer result leaves the exponent byte alone, so its float reading is often 0.
    std::snprintf(line, sizeof line, "R%u = %s (%s; int %d)\n", i, format_extended(s.r[i]).c_str(),
                  shortest_decimal(s.r[i], FloatFormat::Extended).c_str(), static_cast<int32_t>(s.r[i].mantissa));
    out << line;
  }
  for (unsigned reg = isa::reg::kAR0; reg < isa::reg::kCount; ++reg) {
    std::snprintf(line, sizeof line, "%s = 0x%08X\n", std::string(isa::register_name(reg)).c_str(), s.get(reg));
    out << line;
  }
  std::snprintf(line, sizeof line, "PC = 0x%06X\n", s.pc);
  out << line;
}

void print_dump(std::ostream& out, core::Bus& bus, const DumpRequest& r) {
  char line[48];
  for (uint32_t i = 0; i < r.count; ++i) {
    const uint32_t a = (r.address + i) & 0xFFFFFFu;
    if (bus.is_device_register(a)) {  // not a silent 0: the register's state is the device's
      std::snprintf(line, sizeof line, "0x%06X: (device register)\n", a);
    } else {
      std::snprintf(line, sizeof line, "0x%06X: 0x%08X\n", a, bus.peek(a));
    }
    out << line;
  }
}

void print_stats(std::ostream& out, const sim::Machine& m) {
  const auto& cpu = m.cpu();
  const double cycles = static_cast<double>(cpu.cycle());
  const double instructions = static_cast<double>(cpu.instructions());
  char line[128];
  std::snprintf(line, sizeof line, "instructions: %llu\n", static_cast<unsigned long long>(cpu.instructions()));
  out << line;
  std::snprintf(line, sizeof line, "cycles: %llu\n", static_cast<unsigned long long>(cpu.cycle()));
  out << line;
  std::snprintf(line, sizeof line, "CPI: %.3f\n", instructions > 0 ? cycles / instructions : 0.0);
  out << line;
  std::snprintf(line, sizeof line, "time: %.3f us at CLKIN %.3f MHz\n", cycles * m.cycle_seconds() * 1e6,
                m.config().clkin_hz / 1e6);
  out << line;
  if (m.config().mode != sim::Mode::kCycle) {
    out << "mode: functional (base cycles only; no stalls modelled)\n";
    return;
  }
  const core::CycleStats& cs = m.pipeline().stats();
  std::snprintf(line, sizeof line, "stalls: %llu\n", static_cast<unsigned long long>(cs.total_stalls()));
  out << line;
  for (size_t i = 0; i < cs.stalls.size(); ++i) {
    std::snprintf(line, sizeof line, "stalls.%s: %llu\n", core::stall_cause_name(static_cast<core::StallCause>(i)),
                  static_cast<unsigned long long>(cs.stalls[i]));
    out << line;
  }
  std::snprintf(line, sizeof line, "cache.hits: %llu\ncache.misses: %llu\n",
                static_cast<unsigned long long>(cs.cache_hits), static_cast<unsigned long long>(cs.cache_misses));
  out << line;
}

Tracer::Tracer(std::ostream& out, const coff::File& program) : out_(out), program_(program) {}

void Tracer::observe(void* self, const core::Cpu& cpu) {
  auto& t = *static_cast<Tracer*>(self);
  const core::StepInfo& info = cpu.last_step();
  const core::CpuState& s = cpu.state();
  isa::DisassemblyOptions opt;
  opt.address = info.pc;
  char head[64];
  std::snprintf(head, sizeof head, "%llu %06X %08X ", static_cast<unsigned long long>(cpu.cycle()), info.pc,
                info.word);
  std::string line = head + isa::disassemble(info.word, opt);
  std::string effects;
  for (unsigned reg = 0; reg < isa::reg::kCount; ++reg) {
    if (!((info.registers_written | info.decode_writes) & (1u << reg))) continue;
    effects += " " + std::string(isa::register_name(reg)) + "=";
    effects += reg < 8 ? format_extended(s.r[reg]) : format_word(s.get(reg));
  }
  for (unsigned i = 0; i < info.access_count; ++i) {
    const core::MemoryAccess& a = info.accesses[i];
    if (!a.write) continue;
    char w[40];
    std::snprintf(w, sizeof w, " [%06X]=%08X", a.address, a.value);
    effects += w;
  }
  if (!effects.empty()) line += " ;" + effects;
  t.out_ << line << "\n";
  (void)t.program_;
}

}  // namespace c30::tools
