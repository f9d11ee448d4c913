// Cycle attribution per source line (c30run --profile-lines): each retired
// instruction's cost goes to the line-table entry holding its PC, or, outside
// every line (runtime, hand-written assembly), to its function's "(no line)" row.
#include <algorithm>
#include <cstdio>

#include "profiler.hpp"

namespace c30::profile {

void Profiler::set_lines(const coff::LineTable& lines) {
  lines_ = &lines;
  // Entries of one file:line share a slot (a loop line has several).
  std::map<std::pair<uint32_t, uint32_t>, size_t> slot_of;
  entry_slot_.clear();
  slot_entry_.clear();
  for (const coff::LineEntry& e : lines.entries) {
    const auto key = std::make_pair(lines.functions[e.function].file, e.line);
    auto [it, fresh] = slot_of.emplace(key, slot_entry_.size());
    if (fresh) slot_entry_.push_back(&e);
    entry_slot_.push_back(it->second);
  }
  line_stats_.assign(slot_entry_.size(), FunctionStats{});
  line_lo_ = 1, line_hi_ = 0;
}

FunctionStats& Profiler::line_slot(uint32_t pc, const std::string& function) {
  if (pc >= line_lo_ && pc < line_hi_) return *line_slot_;
  const auto& entries = lines_->entries;
  auto next = std::upper_bound(entries.begin(), entries.end(), pc,
                               [](uint32_t a, const coff::LineEntry& e) { return a < e.address; });
  line_hi_ = next == entries.end() ? UINT32_MAX : next->address;
  line_lo_ = 0;
  if (next != entries.begin()) {
    const coff::LineEntry& e = *std::prev(next);
    const uint32_t end = lines_->functions[e.function].end;
    if (pc < end) {
      line_lo_ = e.address;
      line_hi_ = std::min(line_hi_, end);
      line_slot_ = &line_stats_[entry_slot_[static_cast<size_t>(std::prev(next) - entries.begin())]];
      return *line_slot_;
    }
    line_lo_ = end;
  }
  // Outside every line: the row of the function, which may change inside the gap.
  line_lo_ = std::max(line_lo_, range_lo_);
  line_hi_ = std::min(line_hi_, range_hi_);
  line_slot_ = &unlined_[function];
  return *line_slot_;
}

std::vector<LineRow> Profiler::line_rows() const {
  std::vector<LineRow> rows;
  for (size_t k = 0; k < line_stats_.size(); ++k) {
    if (line_stats_[k].instructions == 0) continue;
    const coff::LineEntry& e = *slot_entry_[k];
    rows.push_back({lines_->file_of(e) + ":" + std::to_string(e.line), lines_->functions[e.function].name, line_stats_[k]});
  }
  for (const auto& [name, stats] : unlined_) rows.push_back({"(no line)", name, stats});
  std::sort(rows.begin(), rows.end(), [](const LineRow& a, const LineRow& b) {
    if (a.stats.cycles != b.stats.cycles) return a.stats.cycles > b.stats.cycles;
    return a.line != b.line ? a.line < b.line : a.function < b.function;
  });
  return rows;
}

void Profiler::write_line_profile(std::ostream& out) const {
  const std::vector<LineRow> rows = line_rows();
  uint64_t total = 0;
  for (const LineRow& r : rows) total += r.stats.cycles;
  char text[256];
  std::snprintf(text, sizeof text, "%-24s %-24s %12s %7s %12s %10s\n", "line", "function", "cycles", "%", "instructions",
                "stalls");
  out << text;
  for (const LineRow& r : rows) {
    const FunctionStats& s = r.stats;
    std::snprintf(text, sizeof text, "%-24s %-24s %12llu %6.2f%% %12llu %10llu\n", r.line.c_str(), r.function.c_str(),
                  static_cast<unsigned long long>(s.cycles),
                  total ? 100.0 * static_cast<double>(s.cycles) / static_cast<double>(total) : 0.0,
                  static_cast<unsigned long long>(s.instructions), static_cast<unsigned long long>(s.stalls));
    out << text;
  }
}

}  // namespace c30::profile
