#include "profiler.hpp"

#include <algorithm>
#include <cstdio>

namespace c30::profile {

namespace {

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

Profiler::Profiler(const coff::File& program, const sim::Machine& machine, bool chrome)
    : machine_(machine), chrome_(chrome), symbols_(program) {}

const std::string& Profiler::function_at(uint32_t pc) const {
  // Most steps stay in the function of the step before: check its range first.
  if (pc >= range_lo_ && pc < range_hi_) return *range_name_;
  const FunctionSymbols::Range r = symbols_.at(pc);
  range_lo_ = r.start;
  range_hi_ = r.end;
  range_name_ = r.name;
  return *range_name_;
}

void Profiler::observe(void* self, const core::Cpu& cpu) { static_cast<Profiler*>(self)->step(cpu); }

void Profiler::step(const core::Cpu& cpu) {
  const core::StepInfo& info = cpu.last_step();
  const std::string& fn = function_at(info.pc);
  const CallEffect effect = call_effect(info);
  // An interrupt that woke the CPU from IDLE in this step: the wait is idle
  // time, not the handler's (a host that posts books it itself, book_idle()).
  if (effect.interrupt && cpu.woke_at() > last_cycle_) book_idle(cpu.woke_at());
  if (!started_) {
    started_ = true;
    set_current(fn);
    ++frame_version_;
    if (chrome_) events_.push_back({true, fn, 0, false});
  }
  if (effect.interrupt) {  // the ISR's first instruction: a new frame
    stack_.push_back(current_);
    set_current(fn);
    ++frame_version_;
    if (chrome_) events_.push_back({true, fn, last_cycle_, true});
  } else if (!is_current(fn) && stack_.empty()) {
    // Straight-line flow into another symbol (no call): a new top-level span.
    if (chrome_) {
      events_.push_back({false, current_, last_cycle_, false});
      events_.push_back({true, fn, last_cycle_, false});
    }
    set_current(fn);
    ++frame_version_;
  } else if (!is_current(fn)) {
    set_current(fn);  // a jump between labels inside a callee: keep the stack
    ++frame_version_;
  }
  const uint64_t cycles = cpu.cycle() - last_cycle_;
  last_cycle_ = cpu.cycle();
  if (slot_version_ != frame_version_) {  // the frame changed: find its counters once
    slot_version_ = frame_version_;
    stats_slot_ = &functions_[current_];
    std::string key;
    for (const std::string& frame : stack_) key += frame + ";";
    folded_slot_ = &folded_[key + current_];
  }
  FunctionStats& f = *stats_slot_;
  FunctionStats* line = lines_ ? &line_slot(info.pc, fn) : nullptr;
  f.cycles += cycles;
  f.instructions += 1;
  if (line) {
    line->cycles += cycles;
    line->instructions += 1;
  }
  if (machine_.config().mode == sim::Mode::kCycle) {
    const auto& stalls = machine_.pipeline().last_stalls();
    for (size_t c = 0; c < stalls.size(); ++c) {
      f.stalls += stalls[c];
      f.stalls_by_cause[c] += stalls[c];
      if (line) {
        line->stalls += stalls[c];
        line->stalls_by_cause[c] += stalls[c];
      }
    }
  }
  *folded_slot_ += cycles;

  if (effect.opens()) {
    stack_.push_back(current_);
    set_current(function_at(cpu.state().pc));
    ++frame_version_;
    if (chrome_) events_.push_back({true, current_, last_cycle_, false});
  } else if (effect.closes() && !stack_.empty()) {
    if (chrome_) events_.push_back({false, current_, last_cycle_, effect.flow == Flow::kInterruptReturn});
    set_current(stack_.back());
    stack_.pop_back();
    ++frame_version_;
  }
}

void Profiler::start_chrome_events() {
  if (chrome_) return;
  chrome_ = true;
  chrome_end_ = UINT64_MAX;
  events_.push_back({true, started_ ? current_ : symbols_.unknown(), last_cycle_, false});
}

void Profiler::book_idle(uint64_t cycle) {
  if (cycle <= last_cycle_) return;
  functions_["(idle)"].cycles += cycle - last_cycle_;  // a map insert keeps the slots valid
  if (lines_) unlined_["(idle)"].cycles += cycle - last_cycle_;
  last_cycle_ = cycle;
}

void Profiler::write_profile(std::ostream& out) const {
  std::vector<std::pair<std::string, FunctionStats>> rows(functions_.begin(), functions_.end());
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) {
    return a.second.cycles != b.second.cycles ? a.second.cycles > b.second.cycles : a.first < b.first;
  });
  uint64_t total = 0;
  for (const auto& r : rows) total += r.second.cycles;
  char line[160];
  std::snprintf(line, sizeof line, "%-24s %12s %7s %12s %10s\n", "function", "cycles", "%", "instructions", "stalls");
  out << line;
  for (const auto& [name, s] : rows) {
    std::snprintf(line, sizeof line, "%-24s %12llu %6.2f%% %12llu %10llu\n", name.c_str(),
                  static_cast<unsigned long long>(s.cycles), total ? 100.0 * static_cast<double>(s.cycles) / static_cast<double>(total) : 0.0,
                  static_cast<unsigned long long>(s.instructions), static_cast<unsigned long long>(s.stalls));
    out << line;
  }
}

void Profiler::write_folded(std::ostream& out) const {
  for (const auto& [stack, cycles] : folded_) out << stack << " " << cycles << "\n";
}

void Profiler::write_chrome_trace(std::ostream& out, double cycle_us, const std::string& process) {
  // Close whatever is still open at the end of the run.
  std::vector<std::string> open;
  for (const Event& e : events_) {
    if (e.begin) open.push_back(e.name);
    else if (!open.empty()) open.pop_back();
  }
  while (!open.empty()) {
    events_.push_back({false, open.back(), std::min(last_cycle_, chrome_end_), false});
    open.pop_back();
  }
  out << "{\"displayTimeUnit\":\"ns\",\"traceEvents\":[\n";
  // Metadata events ("ph":"M"): the names Perfetto shows for the track.
  out << "{\"name\":\"process_name\",\"ph\":\"M\",\"pid\":1,\"tid\":1,\"args\":{\"name\":\"" << json_escape(process)
      << "\"}},\n{\"name\":\"thread_name\",\"ph\":\"M\",\"pid\":1,\"tid\":1,\"args\":{\"name\":\"TMS320C30 CPU\"}}"
      << (events_.empty() ? "\n" : ",\n");
  for (size_t i = 0; i < events_.size(); ++i) {
    const Event& e = events_[i];
    char ts[64];
    std::snprintf(ts, sizeof ts, "%.4f", static_cast<double>(e.cycle) * cycle_us);
    out << "{\"name\":\"" << json_escape(e.name) << "\",\"cat\":\"" << (e.interrupt ? "interrupt" : "function")
        << "\",\"ph\":\"" << (e.begin ? "B" : "E") << "\",\"ts\":" << ts << ",\"pid\":1,\"tid\":1,\"args\":{\"cycle\":"
        << e.cycle << "}}" << (i + 1 < events_.size() ? ",\n" : "\n");
  }
  out << "]}\n";
}

}  // namespace c30::profile
