#include "host/trace/replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "arith/formats.hpp"
#include "host/trace/capture.hpp"
#include "host/trace/scara_fields.hpp"
#include "sim/machine.hpp"

namespace c30::trace {
namespace {

std::string seconds_text(uint64_t cycle, uint64_t clkin_hz) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9f s", static_cast<double>(cycle) * 2.0 / static_cast<double>(clkin_hz));
  return buf;
}

std::string describe(const Trace& t, size_t index, const Message& m) {
  std::ostringstream s;
  s << "message " << index << " (line " << (index < t.first_line.size() ? t.first_line[index] : 0) << "), "
    << (m.direction == Direction::kDspToHost ? "DSP->host " : "host->DSP ") << message_type_name(m.direction, m.type)
    << " seq " << m.sequence << ", t = " << seconds_text(m.cycle, t.info.clkin_hz) << ", cycle " << m.cycle;
  return s.str();
}

class Comparer {
 public:
  Comparer(const Trace& t, const ReplayOptions& o, ReplayResult& r) : t_(t), o_(o), r_(r) {
    for (size_t i = 0; i < t.messages.size(); ++i) {
      if (t.messages[i].direction == Direction::kDspToHost) expected_.push_back(i);
    }
    r_.replies_expected = expected_.size();
    for (const Message& m : t.messages) end_cycle_ = std::max(end_cycle_, m.cycle);
    end_cycle_ = std::max(end_cycle_, t.info.end_cycle.value_or(0));
  }

  void diverge(size_t index, const std::string& text) {
    if (!r_.diverged || index < r_.first_message) {  // the earliest in the trace
      r_.diverged = true;
      r_.first_divergence = text;
      r_.first_message = index;
    }
  }
  // The firmware halted or faulted before message `index`: finish() makes it
  // the first divergence if it is the earliest, else says it after that one
  // (the replies it never sent are found missing only at the end).
  void stopped(size_t index, const std::string& text) {
    stop_index_ = index;
    stop_text_ = text;
  }

  // The firmware's replies, in order; compared with the recording at finish().
  void actual(const Message& a) { actual_.push_back(a); }

  // Aligns the firmware's replies with the recorded ones and compares each
  // pair. In step while they are alike (same type and words: only a changed
  // output tells them apart); where they are not, a reply missing or one extra
  // is recognised by the next two being alike again after skipping it (within
  // kResyncWindow), so that one lost or added reply is counted as such and the
  // rest still compare with their own recordings. Otherwise the two are a
  // pair that differs.
  void finish() {
    if (expected_.empty()) {
      r_.replies_unrecorded = actual_.size();  // host messages alone (c30trace map): nothing to compare with
    } else {
      size_t i = 0, j = 0;
      while (i < expected_.size() && j < actual_.size()) {
        if (!alike(i, j)) {
          for (size_t k = 1; k <= kResyncWindow; ++k) {
            if (i + k < expected_.size() && alike(i + k, j) && alike_or_end(i + k + 1, j + 1)) {
              while (k-- > 0) missing(i++);
              break;
            }
            if (j + k < actual_.size() && alike(i, j + k) && alike_or_end(i + 1, j + k + 1)) {
              while (k-- > 0) extra(j++, expected_[i]);
              break;
            }
          }
        }
        compare(expected_[i++], actual_[j++]);
      }
      for (; j < actual_.size(); ++j) {
        if (actual_[j].cycle > end_cycle_) {
          ++r_.replies_after_end;  // the recording had stopped by then
        } else {
          extra(j, t_.messages.size());
        }
      }
      while (i < expected_.size()) missing(i++);
    }
    if (!stop_text_.empty()) {
      if (r_.diverged && r_.first_message < stop_index_) {
        r_.first_divergence += "\nthen " + stop_text_;
      } else {
        r_.diverged = false;  // the stop is the earliest (or ties with a reply it left missing)
        diverge(stop_index_, stop_text_);
      }
    }
    for (auto& [name, st] : signals_) r_.signals.push_back(st);
  }

 private:
  static constexpr size_t kResyncWindow = 8;

  // Recorded reply i and actual reply j carry the same message (cycles aside):
  // bit for bit, or with --tolerance every float within it.
  bool alike(size_t i, size_t j) const {
    const Message& e = t_.messages[expected_[i]];
    const Message& a = actual_[j];
    if (a.type != e.type || a.rejected != e.rejected || a.words.size() != e.words.size()) return false;
    if (a.words == e.words) return true;
    if (!o_.tolerance_mode) return false;
    for (size_t k = 0; k < e.words.size(); ++k) {
      if (a.words[k] == e.words[k]) continue;
      if (message_field(e.direction, e.type, e.words, k).kind != FieldKind::kFloat) return false;
      if (!(std::fabs(single_to_double(a.words[k]) - single_to_double(e.words[k])) <= o_.tolerance)) return false;
    }
    return true;
  }
  bool alike_or_end(size_t i, size_t j) const { return i >= expected_.size() || j >= actual_.size() || alike(i, j); }

  void missing(size_t i) {
    const size_t index = expected_[i];
    ++r_.replies_missing;
    diverge(index, describe(t_, index, t_.messages[index]) + "\n  missing: the firmware sent no such reply");
  }
  // Actual reply j has no recorded counterpart; `before` is the trace index
  // of the recorded reply it came before (the trace's size: after the last).
  void extra(size_t j, size_t before) {
    const Message& a = actual_[j];
    ++r_.replies_extra;
    std::ostringstream s;
    s << "an extra DSP->host " << message_type_name(a.direction, a.type) << " (seq " << a.sequence << ", cycle "
      << a.cycle << ") ";
    if (before < t_.messages.size()) {
      s << "before " << describe(t_, before, t_.messages[before]);
    } else {
      s << "after the last recorded reply";
    }
    diverge(before, s.str());
  }

  void compare(size_t index, const Message& a) {
    const Message& e = t_.messages[index];
    ++r_.replies_compared;
    if (a.cycle != e.cycle) {
      ++r_.reply_cycles_differing;
      const int64_t shift = static_cast<int64_t>(a.cycle) - static_cast<int64_t>(e.cycle);
      if (std::llabs(shift) > std::llabs(r_.max_cycle_shift)) r_.max_cycle_shift = shift;
    }
    // The common case, an identical reply, costs a comparison; the report's
    // text is built only for a reply that differs.
    const bool same_shape = a.type == e.type && a.rejected == e.rejected && a.words.size() == e.words.size();
    if (same_shape && !o_.tolerance_mode && a.words == e.words && !(o_.strict_timing && a.cycle != e.cycle)) {
      ++r_.replies_identical;
      return;
    }
    std::ostringstream s;
    bool differs = false;
    if (!same_shape) {
      differs = true;
      s << "\n  expected " << message_type_name(e.direction, e.type) << (e.rejected ? " (rejected)" : "") << " of "
        << e.words.size() << " words, actual " << message_type_name(a.direction, a.type)
        << (a.rejected ? " (rejected)" : "") << " of " << a.words.size() << " words";
    } else {
      for (size_t k = 0; k < e.words.size(); ++k) {
        const Field f = message_field(e.direction, e.type, e.words, k);
        if (o_.tolerance_mode && f.kind == FieldKind::kFloat) {
          const double x = single_to_double(e.words[k]), y = single_to_double(a.words[k]);
          const double diff = std::fabs(y - x);
          SignalStats& st = signal(message_type_name(e.direction, e.type) + "." + f.name);
          ++st.count;
          st.sum_squares += diff * diff;
          if (diff > st.max_abs || st.count == 1) {
            if (diff > st.max_abs) st.max_message = index;
            st.max_abs = std::max(st.max_abs, diff);
          }
          if (!(diff <= o_.tolerance)) {
            differs = true;
            s << "\n  word " << k << " (" << f.name << "): expected " << format_field_value(f.kind, e.words[k])
              << ", actual " << format_field_value(f.kind, a.words[k]) << ", |difference| " << diff << " > tolerance "
              << o_.tolerance;
          }
        } else if (a.words[k] != e.words[k]) {
          differs = true;
          s << "\n  word " << k << " (" << f.name << "): expected " << format_field_value(f.kind, e.words[k])
            << ", actual " << format_field_value(f.kind, a.words[k]);
        }
      }
    }
    if (!differs && o_.strict_timing && a.cycle != e.cycle) {
      differs = true;
      s << "\n  sent at cycle " << a.cycle << " (" << seconds_text(a.cycle, t_.info.clkin_hz) << "), recorded at cycle "
        << e.cycle;
    }
    if (differs) {
      ++r_.replies_differing;
      diverge(index, describe(t_, index, e) + s.str());
    } else if (same_shape && a.words == e.words) {
      ++r_.replies_identical;
    } else {
      ++r_.replies_within_tolerance;  // (--tolerance: some float differs, by no more than it)
    }
  }

  SignalStats& signal(const std::string& name) {
    auto it = signals_.find(name);
    if (it == signals_.end()) {
      it = signals_.emplace(name, SignalStats{}).first;
      it->second.name = name;
    }
    return it->second;
  }
  const Trace& t_;
  const ReplayOptions& o_;
  ReplayResult& r_;
  std::vector<size_t> expected_;  // trace indices of the recorded replies
  std::vector<Message> actual_;
  uint64_t end_cycle_ = 0;
  std::map<std::string, SignalStats> signals_;
  size_t stop_index_ = 0;
  std::string stop_text_;
};

}  // namespace

double SignalStats::rms() const { return count ? std::sqrt(sum_squares / static_cast<double>(count)) : 0.0; }

std::string ReplayResult::totals() const {
  std::ostringstream s;
  s << "posts: " << posts << " fed";
  if (posts_off_cycle) s << ", " << posts_off_cycle << " after their recorded cycle";
  if (posts_waited) {
    s << " (" << posts_waited << " held until the inbound FIFO had room, up to " << max_wait << " cycles)";
  }
  if (replies_expected == 0) {
    s << "\nreplies: none recorded (a trace of host messages alone), " << replies_unrecorded
      << " from the firmware, not compared\n";
    return s.str();
  }
  s << "\nreplies: " << replies_expected << " recorded, " << replies_compared << " compared, " << replies_identical
    << " identical, ";
  if (replies_within_tolerance) s << replies_within_tolerance << " within tolerance, ";
  s << replies_differing << " differing, " << replies_missing << " missing, " << replies_extra << " extra";
  if (replies_after_end) s << ", " << replies_after_end << " after the end of the recording (not compared)";
  s << "\n";
  s << "reply cycles: " << (replies_compared - reply_cycles_differing) << " as recorded, " << reply_cycles_differing
    << " differ";
  if (reply_cycles_differing) s << " (largest shift " << (max_cycle_shift > 0 ? "+" : "") << max_cycle_shift << " cycles)";
  s << "\n";
  return s.str();
}

ReplayResult replay(const Trace& trace, const coff::File& firmware, const ReplayOptions& options) {
  ReplayResult result;
  sim::MachineConfig config;
  config.clkin_hz = static_cast<double>(trace.info.clkin_hz);
  config.mode = trace.info.mode == "functional" ? sim::Mode::kFunctional : sim::Mode::kCycle;
  config.mailbox.inbound_depth = trace.info.inbound_depth;
  config.mailbox.outbound_depth = trace.info.outbound_depth;
  config.mailbox.interrupt_pin = trace.info.interrupt_pin;
  if (const auto& m = trace.info.setup) {  // the recorded memory system (older sidecars: the defaults)
    config.bus.microcomputer_mode = m->microcomputer_mode;
    config.bus.primary_memory.clear();
    config.bus.expansion_memory.clear();
    for (const AddressSpan& r : m->primary_memory) config.bus.primary_memory.push_back({r.first, r.last});
    for (const AddressSpan& r : m->expansion_memory) config.bus.expansion_memory.push_back({r.first, r.last});
    config.bus.primary_ready_wait_states = static_cast<uint8_t>(m->primary_ready_wait_states);
    config.bus.expansion_ready_wait_states = static_cast<uint8_t>(m->expansion_ready_wait_states);
    config.on_unmapped = m->on_unmapped == "stop" ? core::UnmappedPolicy::kStop : core::UnmappedPolicy::kWarn;
    config.peripherals.timer_match =
        m->timer_match == "match" ? periph::TimerMatch::kResetOnMatch : periph::TimerMatch::kResetOnNextIncrement;
  }
  sim::Machine machine(config);
  std::string error;
  if (!machine.load(firmware, error)) {
    result.load_error = error;
    return result;
  }
  Comparer cmp(trace, options, result);
  MachineCapture cap(machine, options.record);
  auto collect = [&]() {
    for (const Message& m : cap.take_events()) cmp.actual(m);
  };
  auto run_to = [&](uint64_t cycle, size_t index) {
    const sim::RunEnd end = machine.run_until(cycle);
    if (end == sim::RunEnd::kHalted || end == sim::RunEnd::kIllegal || end == sim::RunEnd::kBusFault ||
        end == sim::RunEnd::kSoftwareBreak) {
      // It stopped before the first message recorded after this cycle (a
      // reply it owed may come before the post being run to).
      const auto later = std::upper_bound(trace.messages.begin(), trace.messages.begin() + static_cast<std::ptrdiff_t>(index),
                                          machine.cycle(), [](uint64_t c, const Message& m) { return c < m.cycle; });
      index = static_cast<size_t>(later - trace.messages.begin());
    }
    if (end == sim::RunEnd::kHalted) {  // it will never answer again: say so rather than count missing replies
      result.halted = true;
      char pc[16];
      std::snprintf(pc, sizeof pc, "0x%06X", machine.cpu().state().pc);
      cmp.stopped(index, "the firmware halted at cycle " + std::to_string(machine.cycle()) + " (PC " + pc + ") before " +
                             (index < trace.messages.size() ? describe(trace, index, trace.messages[index])
                                                            : std::string("the end")) +
                             ": a branch to itself or IDLE with interrupts disabled");
      return false;
    }
    if (end == sim::RunEnd::kIllegal || end == sim::RunEnd::kBusFault || end == sim::RunEnd::kSoftwareBreak) {
      result.fault = true;
      std::string what = end == sim::RunEnd::kSoftwareBreak ? "SWI" : machine.cpu().fault().message;
      cmp.stopped(index, "the firmware stopped at cycle " + std::to_string(machine.cycle()) + " before " +
                             (index < trace.messages.size() ? describe(trace, index, trace.messages[index])
                                                            : std::string("the end")) +
                             ": " + run_end_name(end) + " " + what);
      return false;
    }
    return true;
  };
  auto inbound_has_room = [&]() { return machine.mailbox().inbound_pending() < config.mailbox.inbound_depth; };
  uint64_t last_cycle = trace.info.end_cycle.value_or(0);  // where the recording stopped watching
  for (size_t i = 0; i < trace.messages.size() && !result.fault && !result.halted; ++i) {
    const Message& m = trace.messages[i];
    last_cycle = std::max(last_cycle, m.cycle);
    if (m.direction != Direction::kHostToDsp) continue;
    if (machine.cycle() < m.cycle && !run_to(m.cycle, i)) break;
    collect();
    // The recorded post went in; if this firmware has not taken the message
    // before, post this one once it has, as a host would wait for room, and
    // count it late (a divergence only with --strict-timing).
    if (!m.rejected && !options.strict_timing && !inbound_has_room()) {
      const uint64_t from = machine.cycle();
      while (!inbound_has_room() && machine.cycle() - from < options.wait_cycles && machine.cycle() != UINT64_MAX) {
        if (!run_to(machine.cycle() + 1, i)) break;
      }
      if (result.fault || result.halted) break;
      collect();
      ++result.posts_waited;
      result.max_wait = std::max(result.max_wait, machine.cycle() - from);
    }
    if (machine.cycle() != m.cycle) {
      ++result.posts_off_cycle;
      if (options.strict_timing) {
        cmp.diverge(i, describe(trace, i, m) + "\n  posted at cycle " + std::to_string(machine.cycle()) +
                           ": the DSP was already past the recorded cycle");
      }
    }
    const auto r = cap.post(m.type, m.words);
    ++result.posts;  // (counted once posted: a firmware that halts while a post waits did not get it)
    const bool rejected = r != sim::Mailbox::PostResult::kAccepted;
    if (rejected != m.rejected) {
      cmp.diverge(i, describe(trace, i, m) + (rejected ? "\n  the mailbox rejected the post (inbound FIFO full), the recording has it accepted"
                                                       : "\n  the mailbox accepted the post, the recording has it rejected"));
    }
  }
  if (!result.fault && !result.halted) {
    // Through the last recorded cycle (a reply stamped with it included), then
    // the tail: for late or missing replies, and so that replies after the end
    // are counted whatever the options (a recording, or not).
    if (run_to(std::max(last_cycle + 1, machine.cycle()), trace.messages.size())) {
      collect();
      const uint64_t tail = std::min(options.tail_cycles, UINT64_MAX - machine.cycle());
      if (tail != 0 && run_to(machine.cycle() + tail, trace.messages.size())) collect();
    }
  }
  if (options.record) options.record->set_end_cycle(machine.cycle());
  cmp.finish();
  result.bus_warnings = machine.cpu().take_warnings();
  result.fault_addresses = machine.cpu().fault_addresses();
  return result;
}

}  // namespace c30::trace
