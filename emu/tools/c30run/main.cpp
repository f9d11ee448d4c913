// c30run: runs a C30 COFF executable on the emulator until it halts.
// Output formats (--regs, --dump, --trace, --stats) are stable: docs/tools.md.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "arith/number_text.hpp"
#include "coff/coff.hpp"
#include "coff/line_info.hpp"
#include "debugger.hpp"
#include "diag/input_file.hpp"
#include "profile/profiler.hpp"
#include "run_report.hpp"
#include "sim/machine.hpp"

namespace {

// Exit statuses (docs/tools.md).
constexpr int kExitHalted = 0;
constexpr int kExitUsage = 2;
constexpr int kExitCycleLimit = 3;
constexpr int kExitFault = 4;

// CLKIN, the range c30lab allows for dsp.clkin_hz (host/lab/config.cpp).
constexpr double kMinClockHz = 1e6, kMaxClockHz = 100e6;

// "40MHz", "33.3MHz", "8000kHz", "40000000Hz": the unit is required, a bare
// number (33 Hz or 33 MHz?) is refused. Returns why `text` is no clock, or "".
std::string parse_clock(const std::string& text, double& hz) {
  std::string t = text;
  double scale = 0;
  auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    if (t.size() > s.size() && t.compare(t.size() - s.size(), s.size(), s) == 0) {
      t.resize(t.size() - s.size());
      return true;
    }
    return false;
  };
  if (ends("MHz") || ends("mhz")) scale = 1e6;
  else if (ends("kHz") || ends("khz")) scale = 1e3;
  else if (ends("Hz") || ends("hz")) scale = 1.0;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size()) return "expected a frequency with its unit, e.g. 40MHz or 33.3MHz";
  if (scale == 0 && v > 0) return "give the unit (Hz, kHz or MHz), e.g. " + text + (v >= kMinClockHz ? "Hz" : "MHz");
  hz = v * scale;
  if (!(hz >= kMinClockHz && hz <= kMaxClockHz)) return "CLKIN must be from 1 MHz to 100 MHz";
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"c30run: run a TMS320C30 COFF executable on the emulator"};
  std::string program, mode = "cycle", clock = "40MHz", on_unmapped = "warn", trace_file, chrome_file, folded_file;
  bool profile = false, profile_lines = false, debug = false;
  uint64_t max_cycles = 100'000'000;
  bool regs = false, stats = false;
  std::vector<std::string> dumps;
  app.add_option("PROGRAM", program, "COFF executable (.out) from c30as/c30ld")->required();
  app.add_option("--max-cycles", max_cycles,
                 "stop after this many cycles (exit 3; checked between instructions, so a run ends up to one "
                 "instruction past it, and a halt that ends past it counts as reaching it); default 100000000")
      ->check(CLI::Validator(
          [](std::string& v) {  // CLI11 would wrap "-5" into a huge unsigned
            const bool digits = !v.empty() && v.find_first_not_of("0123456789") == std::string::npos;
            return digits ? std::string() : "expected a whole number of cycles, got '" + v + "'";
          },
          "CYCLES"));
  app.add_option("--mode", mode, "cycle (pipeline timing) or functional (fastest)")
      ->check(CLI::IsMember({"cycle", "functional"}));
  app.add_option("--clock", clock,
                 "CLKIN for times, with its unit: 40MHz, 33.3MHz, 8000kHz; 1 MHz to 100 MHz (cycle = 2 CLKIN periods)");
  app.add_option("--on-unmapped", on_unmapped, "warn (report once per address) or stop (exit 4)")
      ->check(CLI::IsMember({"warn", "stop"}));
  // The after-run reports and files; the debugger shows its own instead (so --debug excludes them).
  std::vector<CLI::Option*> reports = {
      app.add_flag("--regs", regs, "print every register at the end"),
      app.add_option("--dump", dumps, "print memory after the run: ADDR[:COUNT] or SYMBOL[:COUNT] (repeatable)"),
      app.add_flag("--stats", stats, "print instructions, cycles, CPI and time"),
      app.add_option("--trace", trace_file, "write one line per executed instruction to FILE")};
  CLI::Option* debug_flag = app.add_flag(
      "--debug", debug,
      "interactive debugger: breakpoints, step, continue, registers, memory, watchpoints (not combined with the "
      "after-run reports and files: --regs, --dump, --stats, --trace, --profile, --profile-lines, --chrome-trace, "
      "--folded)");
  reports.push_back(app.add_flag("--profile", profile, "print cycles, instructions and stalls per function (COFF symbols)"));
  reports.push_back(app.add_flag("--profile-lines", profile_lines,
                                 "print cycles, instructions and stalls per source line (needs line numbers: c30cc -g)"));
  reports.push_back(app.add_option("--chrome-trace", chrome_file,
                                   "write function/interrupt spans as Chrome Trace Event JSON (Perfetto)"));
  reports.push_back(app.add_option("--folded", folded_file, "write folded stacks weighted by cycles (flame graphs)"));
  for (CLI::Option* r : reports) debug_flag->excludes(r);
  app.footer(
      "Stops when the program branches to itself with GIE = 0, or idles with no interrupt enabled.\n"
      "Exit status: 0 halted, 2 bad usage or unreadable program, 3 --max-cycles reached,\n"
      "4 illegal instruction, bus fault with --on-unmapped stop, or SWI.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "c30run: error: " << e.what() << " (see c30run --help)\n";
    return kExitUsage;
  }

  c30::sim::MachineConfig config;
  config.mode = mode == "functional" ? c30::sim::Mode::kFunctional : c30::sim::Mode::kCycle;
  config.on_unmapped = on_unmapped == "stop" ? c30::core::UnmappedPolicy::kStop : c30::core::UnmappedPolicy::kWarn;
  if (const std::string why = parse_clock(clock, config.clkin_hz); !why.empty()) {
    std::cerr << "c30run: error: bad --clock '" << clock << "': " << why << "\n";
    return kExitUsage;
  }
  auto file = c30::coff::read_file(program);
  if (!file.file) {
    std::cerr << "c30run: error: " << program << ": " << file.error.describe() << "\n";
    return kExitUsage;
  }
  std::vector<c30::tools::DumpRequest> requests;
  for (const std::string& d : dumps) {
    c30::tools::DumpRequest r;
    std::string error;
    if (!c30::tools::parse_dump(d, *file.file, r, error)) {
      std::cerr << "c30run: error: bad --dump '" << d << "': " << error << "\n";
      return kExitUsage;
    }
    requests.push_back(r);
  }

  // Line numbers are decoded only for the tools that use them.
  c30::coff::LineTable lines;
  if (profile_lines || debug) {
    c30::coff::LineTableResult decoded = c30::coff::read_line_table(*file.file);
    if (!decoded.error.empty()) {
      std::cerr << "c30run: error: " << program << ": bad line-number information: " << decoded.error << "\n";
      return kExitUsage;
    }
    lines = std::move(decoded.table);
    if (profile_lines && lines.empty()) {
      std::cerr << "c30run: warning: " << program << " has no line numbers (compile with c30cc -g); "
                << "--profile-lines shows functions only\n";
    }
  }

  {  // no output over the program, or two outputs into one file
    const std::vector<std::pair<std::string, const char*>> outputs = {
        {trace_file, "the --trace file"}, {chrome_file, "the --chrome-trace file"}, {folded_file, "the --folded file"}};
    std::vector<c30::diag::NamedPath> taken = {{program, "the program"}};
    for (const auto& [path, role] : outputs) {
      if (const std::string clash = c30::diag::same_file_conflict(path, taken); !clash.empty()) {
        std::cerr << "c30run: error: " << clash << ": refusing to overwrite it\n";
        return kExitUsage;
      }
      taken.push_back({path, role});
    }
  }
  c30::sim::Machine machine(config);
  std::string error;
  if (!machine.load(*file.file, error)) {
    std::cerr << "c30run: error: " << program << ": " << error << "\n";
    return kExitUsage;
  }
  if (debug) return c30::tools::run_debugger(machine, *file.file, lines, std::cin, std::cout, max_cycles);
  std::ofstream trace_out;
  c30::tools::Tracer tracer(trace_out, *file.file);
  if (!trace_file.empty()) {
    trace_out.open(trace_file);
    if (!trace_out) {
      std::cerr << "c30run: error: cannot write trace file '" << trace_file << "'\n";
      return kExitUsage;
    }
  }
  const bool profiling = profile || profile_lines || !chrome_file.empty() || !folded_file.empty();
  c30::profile::Profiler profiler(*file.file, machine, !chrome_file.empty());
  if (profile_lines) profiler.set_lines(lines);
  struct Observers {
    c30::tools::Tracer* tracer;
    c30::profile::Profiler* profiler;
  } observers{trace_file.empty() ? nullptr : &tracer, profiling ? &profiler : nullptr};
  if (observers.tracer || observers.profiler) {
    machine.set_observer(
        [](void* user, const c30::core::Cpu& cpu) {
          auto* o = static_cast<Observers*>(user);
          if (o->tracer) c30::tools::Tracer::observe(o->tracer, cpu);
          if (o->profiler) c30::profile::Profiler::observe(o->profiler, cpu);
        },
        &observers);
  }

  const c30::sim::RunEnd end = machine.run_until(max_cycles);
  for (const std::string& w : machine.cpu().take_warnings()) std::cerr << "c30run: warning: " << w << "\n";
  if (machine.cpu().fault_addresses() > c30::core::Cpu::kReportedFaultAddresses) {
    std::cerr << "c30run: warning: unmapped or reserved accesses at " << machine.cpu().fault_addresses()
              << " addresses in all\n";
  }
  int status = kExitHalted;
  const auto& cpu = machine.cpu();
  switch (end) {
    case c30::sim::RunEnd::kHalted:
      if (machine.cycle() > max_cycles) {  // its last instruction ended past the limit: not within it
        std::cerr << "c30run: stopped: --max-cycles " << max_cycles << " reached: the program halted at cycle "
                  << machine.cycle() << ", after the limit\n";
        status = kExitCycleLimit;
        break;
      }
      // crt0 ends at __c30_halt; any other branch to itself with GIE = 0 (a C
      // `for (;;);`) halts too, which the user should hear about.
      if (const c30::coff::Symbol* h = file.file->find_symbol("__c30_halt");
          h && h->section != c30::coff::kSectionUndefined && (h->value & 0xFFFFFFu) != cpu.state().pc) {
        std::cerr << "c30run: note: halted by "
                  << (cpu.idle() ? "IDLE with no interrupt enabled" : "a branch to itself with GIE = 0") << " at PC "
                  << c30::format_word(cpu.state().pc, 6) << ", not at __c30_halt: main did not return\n";
      }
      break;
    case c30::sim::RunEnd::kCycleLimit:
      std::cerr << "c30run: stopped: --max-cycles " << max_cycles << " reached at PC "
                << c30::format_word(cpu.state().pc, 6) << "\n";
      status = kExitCycleLimit;
      break;
    case c30::sim::RunEnd::kIllegal:
    case c30::sim::RunEnd::kBusFault:
      std::cerr << "c30run: error: " << cpu.fault().message << "\n";
      status = kExitFault;
      break;
    case c30::sim::RunEnd::kSoftwareBreak:
      std::cerr << "c30run: stopped: SWI (" << c30::format_word(cpu.last_step().word, 8) << ") at PC "
                << c30::format_word(cpu.last_step().pc, 6) << ", cycle " << cpu.cycle() << "\n";
      status = kExitFault;
      break;
    case c30::sim::RunEnd::kBreakpoint: break;
  }
  if (regs) c30::tools::print_registers(std::cout, cpu.state());
  for (const auto& r : requests) c30::tools::print_dump(std::cout, machine.bus(), r);
  if (stats) c30::tools::print_stats(std::cout, machine);
  if (profile) profiler.write_profile(std::cout);
  if (profile_lines) {
    if (profile) std::cout << "\n";
    profiler.write_line_profile(std::cout);
  }
  auto write_out = [&](const std::string& path, auto&& body) {
    std::ofstream out(path);
    body(out);
    if (!out) {
      std::cerr << "c30run: error: cannot write '" << path << "'\n";
      status = std::max(status, kExitUsage);
    }
  };
  if (!folded_file.empty()) write_out(folded_file, [&](std::ostream& o) { profiler.write_folded(o); });
  if (!chrome_file.empty()) {
    write_out(chrome_file, [&](std::ostream& o) { profiler.write_chrome_trace(o, machine.cycle_seconds() * 1e6, program); });
  }
  return status;
}
