// Cycle attribution (c30run --profile, c30lab budget): which function (from the COFF symbols) each
// retired instruction's cycles belong to, the call stack (call_stack.hpp:
// CALL/CALLcond/TRAP and interrupts push, RETS/RETI pop), and three outputs:
//   --profile       a table per function: cycles, instructions, stalls, sorted by cycles
//   --chrome-trace  Chrome Trace Event JSON (function and interrupt spans; exact cycles in args)
//   --folded        folded stacks weighted by cycles, for flame graphs
// and, given the COFF line table (c30cc -g), the same costs per source line
// (--profile-lines).
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <array>

#include "coff/coff.hpp"
#include "coff/line_info.hpp"
#include "core/cpu.hpp"
#include "core/pipeline_model.hpp"
#include "profile/call_stack.hpp"
#include "profile/function_symbols.hpp"
#include "sim/machine.hpp"

namespace c30::profile {

// Self cost of one function (cycles of the instructions whose PC lies in it).
struct FunctionStats {
  uint64_t cycles = 0, instructions = 0, stalls = 0;
  std::array<uint64_t, static_cast<size_t>(core::StallCause::kCount)> stalls_by_cause{};
};

// One row of the per-line profile: "FILE:LINE" or "(no line)", and the function.
struct LineRow {
  std::string line, function;
  FunctionStats stats;
};

class Profiler {
 public:
  Profiler(const coff::File& program, const sim::Machine& machine, bool chrome);
  static void observe(void* self, const core::Cpu& cpu);

  // Attribute costs to source lines too (the table must outlive the profiler).
  void set_lines(const coff::LineTable& lines);
  void write_profile(std::ostream& out) const;
  // One row per source line (file:line) and one per function without lines,
  // by cycles (then by name); write_line_profile prints them.
  std::vector<LineRow> line_rows() const;
  void write_line_profile(std::ostream& out) const;
  void write_folded(std::ostream& out) const;
  // Chrome/Perfetto JSON: metadata naming the process (`process`, e.g. the
  // program) and its one thread (the CPU), then the function spans.
  void write_chrome_trace(std::ostream& out, double cycle_us, const std::string& process);

  const std::map<std::string, FunctionStats>& functions() const { return functions_; }
  const std::map<std::string, uint64_t>& folded() const { return folded_; }
  // Chrome events for a window of a long run: start (the current function
  // opens a span) and stop (open spans end there).
  void start_chrome_events();
  void stop_chrome_events() {
    chrome_ = false;
    chrome_end_ = last_cycle_;
  }
  // The CPU waited in IDLE until `cycle` (fast-forwarded): book the time to
  // "(idle)" so that the next instruction is not charged for it.
  void book_idle(uint64_t cycle);
  // Forgets the counts so far (e.g. boot and configuration), keeps the call stack.
  void reset_counts() {
    functions_.clear();
    folded_.clear();
    std::fill(line_stats_.begin(), line_stats_.end(), FunctionStats{});
    unlined_.clear();
    line_lo_ = 1, line_hi_ = 0;  // the cached slot may point into unlined_
    ++frame_version_;  // the cached counter slots pointed into the maps
  }
  size_t chrome_event_count() const { return events_.size(); }

 private:
  struct Event {
    bool begin;
    std::string name;
    uint64_t cycle;
    bool interrupt;
  };

  const std::string& function_at(uint32_t pc) const;
  FunctionStats& line_slot(uint32_t pc, const std::string& function);
  void step(const core::Cpu& cpu);

  const sim::Machine& machine_;
  bool chrome_;
  FunctionSymbols symbols_;
  std::map<std::string, FunctionStats> functions_;
  std::map<std::string, uint64_t> folded_;
  std::vector<std::string> stack_;  // callers of the current function
  std::string current_;
  // The symbol-table string current_ was last found equal to: most steps stay
  // in one function, and comparing addresses spares a string compare per step.
  mutable const std::string* current_symbol_ = nullptr;
  bool is_current(const std::string& fn) const {
    if (&fn == current_symbol_) return true;
    if (fn != current_) return false;
    current_symbol_ = &fn;
    return true;
  }
  void set_current(const std::string& fn) {
    current_ = fn;
    current_symbol_ = nullptr;
  }
  uint64_t last_cycle_ = 0;
  bool started_ = false;
  uint64_t chrome_end_ = UINT64_MAX;  // spans still open then end here
  // Caches (hot path: one step per retired instruction).
  mutable uint32_t range_lo_ = 1, range_hi_ = 0;  // [lo, hi): the symbol range of range_name_
  mutable const std::string* range_name_ = nullptr;
  uint64_t frame_version_ = 0, slot_version_ = UINT64_MAX;  // current_/stack_ changes
  FunctionStats* stats_slot_ = nullptr;
  uint64_t* folded_slot_ = nullptr;
  std::vector<Event> events_;
  // Per source line (lines_ set): entry k of the table counts in line_stats_[entry_slot_[k]].
  const coff::LineTable* lines_ = nullptr;
  std::vector<size_t> entry_slot_;
  std::vector<const coff::LineEntry*> slot_entry_;  // a representative entry per slot
  std::vector<FunctionStats> line_stats_;
  std::map<std::string, FunctionStats> unlined_;  // code outside any line, by function
  uint32_t line_lo_ = 1, line_hi_ = 0;            // [lo, hi): the range of line_slot_
  FunctionStats* line_slot_ = nullptr;
};

}  // namespace c30::profile
