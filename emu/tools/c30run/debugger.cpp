#include "debugger.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "arith/number_text.hpp"
#include "backtrace.hpp"
#include "isa/disassembler.hpp"
#include "profile/call_stack.hpp"
#include "profile/function_symbols.hpp"
#include "run_report.hpp"
#include "source_view.hpp"

namespace c30::tools {

namespace {

// The most instructions or lines one `s N` or `n N` runs.
constexpr uint64_t kMaxSteps = 0xFFFFFFFFu;

struct Watch {
  uint32_t address;
  uint32_t value;
};

bool resolve(const std::string& text, const coff::File& program, uint32_t& address) {
  if (const coff::Symbol* s = program.find_symbol(text); s && s->section != coff::kSectionUndefined) {
    address = static_cast<uint32_t>(s->value) & 0xFFFFFFu;
    return true;
  }
  if (auto a = parse_hex_word(text, 6, false)) {
    address = *a;
    return true;
  }
  return false;
}

// Why resolve() refused `text`: a hex number too big for an address, or not an address at all.
std::string unresolved(const std::string& text) {
  const size_t digits = text.rfind("0x", 0) == 0 || text.rfind("0X", 0) == 0 ? 2 : 0;
  const bool hex = text.size() > digits && text.find_first_not_of("0123456789abcdefABCDEF", digits) == std::string::npos;
  if (hex) return "'" + text + "' is beyond the 24-bit address space (0 to FFFFFF)";
  return "'" + text + "' is neither a symbol nor a hex address";
}

void show_stop(std::ostream& out, sim::Machine& m, const SourceView& source) {
  const uint32_t pc = m.cpu().state().pc;
  isa::DisassemblyOptions opt;
  opt.address = pc;
  char line[64];
  std::snprintf(line, sizeof line, "cycle %llu  PC %06X  ", static_cast<unsigned long long>(m.cycle()), pc);
  out << line << isa::disassemble(m.bus().peek(pc), opt) << "\n";
  source.show_location(out, pc);
}

}  // namespace

int run_debugger(sim::Machine& m, const coff::File& program, const coff::LineTable& lines, std::istream& in,
                 std::ostream& out, uint64_t max_cycles) {
  std::vector<Watch> watches;
  std::optional<sim::RunEnd> ended;  // the program halted or faulted: s, n and c refuse
  const SourceView source(lines);
  const profile::FunctionSymbols functions(program);
  // Every step is watched from reset on, so the stack holds every frame entered.
  profile::CallStack calls;
  m.set_observer(&profile::CallStack::observe, &calls);
  out << "c30run debugger: `help` lists the commands\n";
  show_stop(out, m, source);
  std::string line;
  while (out << "(c30) " << std::flush, std::getline(in, line)) {
    std::istringstream words(line);
    std::string cmd, a, b, extra;
    words >> cmd >> a >> b >> extra;
    if (cmd.empty()) continue;
    // gdb's long names for the one-letter commands.
    static const std::map<std::string, std::string> kLong = {
        {"break", "b"}, {"step", "s"}, {"stepi", "s"}, {"continue", "c"}, {"regs", "r"},
        {"registers", "r"}, {"watch", "w"}, {"examine", "x"}, {"disassemble", "d"}, {"bt", "where"},
        {"backtrace", "where"}};
    if (const auto it = kLong.find(cmd); it != kLong.end()) cmd = it->second;
    // What each command takes after its name: more is an error, not ignored (`c 5`, `x _x 3 junk`).
    static const std::map<std::string, std::pair<int, const char*>> kArguments = {
        {"q", {0, "q"}}, {"quit", {0, "quit"}}, {"help", {0, "help"}}, {"h", {0, "help"}},
        {"where", {0, "where"}}, {"r", {0, "r"}}, {"c", {0, "c"}}, {"list", {1, "list [FILE:LINE|LINE]"}},
        {"l", {1, "list [FILE:LINE|LINE]"}}, {"b", {1, "b ADDR|SYMBOL|FILE:LINE"}},
        {"delete", {1, "delete ADDR|SYMBOL|FILE:LINE"}}, {"w", {1, "w ADDR|SYMBOL"}},
        {"unwatch", {1, "unwatch ADDR|SYMBOL"}}, {"s", {1, "s [N]"}}, {"n", {1, "n [N]"}}, {"next", {1, "n [N]"}},
        {"x", {2, "x ADDR|SYMBOL [N]"}}, {"d", {2, "d [ADDR|SYMBOL] [N]"}}};
    if (const auto it = kArguments.find(cmd); it != kArguments.end()) {
      const int given = a.empty() ? 0 : b.empty() ? 1 : extra.empty() ? 2 : 3;
      if (given > it->second.first) {
        const std::string& unexpected = given == 1 ? a : given == 2 ? b : extra;
        out << "error: unexpected '" << unexpected << "': the command is `" << it->second.second << "`\n";
        continue;
      }
    }
    if (cmd == "q" || cmd == "quit") return 0;
    if (cmd == "help" || cmd == "h") {
      out << "b ADDR|SYM|FILE:LINE  delete ADDR|FILE:LINE  s [N]  n [N]  c  r  x ADDR|SYM [N]  d [ADDR|SYM] [N]"
             "  w ADDR|SYM  unwatch ADDR|SYM  where  list [FILE:LINE|LINE]  q\n"
             "(also: break, step, continue, regs, watch, examine, disassemble, bt, backtrace, quit)\n";
      continue;
    }
    if (cmd == "where") {
      print_backtrace(out, m.cpu().state().pc, calls, functions, source);
      continue;
    }
    if (cmd == "list" || cmd == "l") {
      source.list(out, m.cpu().state().pc, a);
      continue;
    }
    uint32_t address = 0;
    if ((cmd == "b" || cmd == "delete") && a.find(':') != std::string::npos) {
      std::string error;
      const auto at = source.resolve(a, error);
      if (at.addresses.empty()) {
        out << "error: " << error << "\n";
        continue;
      }
      std::vector<uint32_t> done;  // the addresses given a breakpoint, or relieved of one
      for (uint32_t pc : at.addresses) {
        // one per address: setting it again changes nothing, and says so below
        if (cmd == "b" ? !m.add_breakpoint(pc) : !m.remove_breakpoint(pc)) continue;
        done.push_back(pc);
      }
      if (!at.note.empty()) out << at.note << "\n";
      const std::vector<uint32_t>& shown = done.empty() ? at.addresses : done;
      if (cmd == "b") out << "breakpoint at ";
      else out << (done.empty() ? "error: no breakpoint at " : "breakpoint removed at ");
      out << at.name << " (";
      for (size_t i = 0; i < shown.size(); ++i) out << (i ? " " : "") << format_word(shown[i], 6);
      out << ")" << (cmd == "b" && done.empty() ? " (already set)" : "") << "\n";
      continue;
    }
    if (cmd == "b" || cmd == "delete" || cmd == "w" || cmd == "unwatch") {
      if (!resolve(a, program, address)) {
        out << "error: " << unresolved(a) << "\n";
        continue;
      }
      const auto watched = std::find_if(watches.begin(), watches.end(), [&](const Watch& w) { return w.address == address; });
      if (cmd == "b") {
        out << "breakpoint at " << format_word(address, 6) << (m.add_breakpoint(address) ? "" : " (already set)") << "\n";
      } else if (cmd == "delete") {
        if (m.remove_breakpoint(address)) out << "breakpoint at " << format_word(address, 6) << " removed\n";
        else out << "error: no breakpoint at " << format_word(address, 6) << "\n";
      } else if (cmd == "w") {
        const bool fresh = watched == watches.end();
        if (fresh) watches.push_back({address, m.bus().peek(address)});  // (invalidates `watched`)
        out << "watching " << format_word(address, 6) << (fresh ? "" : " (already)") << "\n";
      } else if (watched != watches.end()) {
        watches.erase(watched);
        out << "no longer watching " << format_word(address, 6) << "\n";
      } else {
        out << "error: no watchpoint at " << format_word(address, 6) << "\n";
      }
      continue;
    }
    if (cmd == "r") {
      print_registers(out, m.cpu().state());
      continue;
    }
    if (cmd == "x" || cmd == "d") {
      uint32_t n = cmd == "x" ? 1 : 8;
      address = cmd == "d" ? (m.cpu().state().pc >= 2 ? m.cpu().state().pc - 2 : 0) : 0;
      if (!a.empty() && !resolve(a, program, address)) {
        out << "error: " << unresolved(a) << "\n";
        continue;
      }
      if (!b.empty()) {
        const auto count = parse_count(b, kAddressSpaceWords);
        if (!count) {
          out << "error: " << count_error("count", b, kAddressSpaceWords) << "\n";
          continue;
        }
        n = static_cast<uint32_t>(*count);
        if (const std::string why = range_error(address, n); !why.empty()) {
          out << "error: " << why << "\n";
          continue;
        }
      } else {
        n = static_cast<uint32_t>(std::min<uint64_t>(n, kAddressSpaceWords - address));  // d's window ends there
      }
      if (cmd == "x") {
        print_dump(out, m.bus(), {address, n});
        continue;
      }
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t pc = address + i;
        isa::DisassemblyOptions opt;
        opt.address = pc;
        char head[40];
        std::snprintf(head, sizeof head, "%s%06X  %08X  ", pc == m.cpu().state().pc ? "=> " : "   ", pc,
                      m.bus().peek(pc));
        out << head << isa::disassemble(m.bus().peek(pc), opt) << "\n";
      }
      continue;
    }
    const bool by_line = cmd == "n" || cmd == "next";
    if (by_line && lines.empty()) {
      out << "error: the program has no line numbers (compile it with c30cc -g)\n";
      continue;
    }
    if ((cmd == "s" || cmd == "c" || by_line) && ended) {
      // A halted (or faulted) program stays where it ended: stepping on would
      // run the branch-to-itself and count cycles the program never has.
      out << "the program " << (*ended == sim::RunEnd::kHalted ? "has halted" : "has stopped") << " at PC "
          << format_word(m.cpu().state().pc, 6) << ", cycle " << m.cycle()
          << ": nothing more to run (r, x, d still inspect it; q quits)\n";
      continue;
    }
    if (cmd == "s" || cmd == "c" || by_line) {
      uint64_t count = cmd == "c" ? UINT64_MAX : 1;
      if (cmd != "c" && !a.empty()) {
        const auto n = parse_count(a, kMaxSteps);
        if (!n) {
          out << "error: " << count_error("count", a, kMaxSteps) << "\n";
          continue;
        }
        count = *n;
      }
      // `n`: to the start of a source line, not inside a call or interrupt
      // entered meanwhile, also after returning to a caller that calls again.
      size_t depth = calls.depth();
      sim::RunEnd end = sim::RunEnd::kCycleLimit;
      uint64_t done = 0;  // instructions, or lines with `n`
      // Each command moves on from PC, also from a breakpoint that the last
      // step ended on without stopping there (as `c` from a breakpoint does).
      m.step_over_breakpoint();
      while (done < count && m.cycle() < max_cycles) {
        end = m.step();
        if (end == sim::RunEnd::kBreakpoint || end == sim::RunEnd::kIllegal) calls.follow_stop(m.cpu().last_step());
        depth = std::min(depth, calls.depth());
        if (!by_line) {
          ++done;
        } else if (end == sim::RunEnd::kCycleLimit && calls.depth() <= depth &&
                   source.is_line_start(m.cpu().state().pc)) {
          ++done;
        }
        bool watched = false;
        for (Watch& w : watches) {
          const uint32_t now = m.bus().peek(w.address);
          if (now != w.value) {
            out << "watchpoint " << format_word(w.address, 6) << ": " << format_word(w.value) << " -> "
                << format_word(now) << "\n";
            w.value = now;
            watched = true;
          }
        }
        if (end != sim::RunEnd::kCycleLimit || watched) break;
      }
      if (end == sim::RunEnd::kHalted || end == sim::RunEnd::kIllegal || end == sim::RunEnd::kBusFault ||
          end == sim::RunEnd::kSoftwareBreak) {
        ended = end;
      }
      if (end == sim::RunEnd::kIllegal || end == sim::RunEnd::kBusFault) out << "stopped: " << m.cpu().fault().message << "\n";
      else if (end != sim::RunEnd::kCycleLimit) out << "stopped: " << sim::run_end_name(end) << "\n";
      else if (m.cycle() >= max_cycles) out << "stopped: --max-cycles reached\n";
      show_stop(out, m, source);
      continue;
    }
    out << "error: unknown command '" << cmd << "' (help lists them)\n";
  }
  return 0;
}

}  // namespace c30::tools
