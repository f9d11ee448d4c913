// Batches of instructions nobody observes: Cpu::run_fast (functional mode)
// and Cpu::run_timed (cycle mode). Both retire what step() would, with the
// same handlers and results; the common instructions skip step()'s checks
// for interrupts, delay slots, repeats, interlocks and breakpoints when the
// state says none can apply, and everything else goes through step() itself.
// run_timed records each instruction as step() does (what the pipeline
// model reads) and has the model time it at once, as Machine::step() does.
// Equality with step-by-step running: tests/unit/core/test_fast_path.cpp.
#include "arith/status.hpp"
#include "core/cpu.hpp"
#include "core/handlers/exec_context.hpp"
#include "core/pipeline_model.hpp"

namespace c30::core {

namespace {
constexpr uint32_t kLow24 = 0x00FFFFFFu;
constexpr uint32_t kInterruptMask = 0x7FF;
}  // namespace

// What step() records of an instruction that retires without an interrupt
// entry or a wait: the fields the pipeline model reads, none left from the
// previous step.
[[gnu::always_inline]] inline void Cpu::begin_timed_record(const Predecoded& p, uint32_t pc, bool fetched) {
  refresh_fetch_timing(p, pc);
  begin_step_info(pc, p.word, p.decoded.row, fetched, true, p.fetch_where, TimingKey::batch_head(p.key_word_head, fetched),
                  p.address_registers, p.decode_write_mask);
}

// The record of a plain run's instruction after its first (run_batch): a
// plain instruction leaves the fields its run's first begin_timed_record()
// set alike for all (no interrupt entry, wait or bus-control write: whatever
// would set one sets attention_ and ends the run; the branch after a delayed
// branch's last slot sets took_branch and ends the run itself), so only the
// fields that differ per instruction are written. Of those, the ones the
// memo's key takes from the record rather than from the step (word, row,
// fetch timing and key head: TimingKey::known_head) wait for
// complete_plain_record().
[[gnu::always_inline]] inline void Cpu::begin_plain_record(const Predecoded& p, uint32_t pc) {
  refresh_fetch_timing(p, pc);
  info_.pc = pc;  // handlers read it (Cpu::pc())
  info_.access_key = 0;
  info_.registers_written = 0;
  info_.decode_writes = p.decode_write_mask;
  info_.address_registers_used = p.address_registers;
  info_.access_count = 0;
}

// The rest of begin_plain_record()'s record: before anything but the memo
// reads it (PipelineModel::retire, last_step()).
[[gnu::always_inline]] inline void Cpu::complete_plain_record(const Predecoded& p) {
  info_.word = p.word;
  info_.row = p.decoded.row;
  info_.fetch_where = p.fetch_where;
  info_.key_word_head = TimingKey::batch_head(p.key_word_head, true);
}

// Executes a record the batch has checked (no interrupt, interlock or
// special case applies), recorded for the pipeline model in cycle mode.
template <bool kTimed>
[[gnu::always_inline]] inline void Cpu::execute_checked(const Predecoded& p, uint32_t pc, bool fetched) {
  if constexpr (kTimed) {
    begin_timed_record(p, pc, fetched);
  } else {
    info_.pc = pc;  // handlers read it (Cpu::pc())
    info_.word = p.word;
    info_.row = p.decoded.row;
  }
  run_checked(p, pc);
}

// execute_checked() after the record.
[[gnu::always_inline]] inline void Cpu::run_checked(const Predecoded& p, uint32_t pc) {
  repeat_pending_ = false;
  next_pc_ = (pc + 1) & kLow24;
  jumped_ = false;
  delay_armed_ = false;
  ExecContext ctx(*this, p, false);  // noted above; a functional run reads no notes
  p.handler(ctx);
}

// As Machine::step() times a step: the cache cleared first if ST.CC was
// written, then the pipeline model says when the instruction completed.
[[gnu::always_inline]] inline void Cpu::time_step(PipelineModel& model, uint32_t st_at_fetch) {
  if (take_cache_clear()) model.clear_cache();
  cycle_ = model.retire(info_, st_at_fetch);
}

// The repetitions of an RPTS loop (no interrupt is taken inside one, UG 7-2):
// the same single-cycle record again and again, RC counted down as
// finish_instruction() does at RE; in cycle mode each one recorded as step()
// records it (fetched only the first time) and timed. Returns the
// instructions retired.
template <bool kTimed>
uint64_t Cpu::run_repeat_single(uint64_t limit, PipelineModel* model) {
  const uint32_t pc = s_.pc;
  if (!repeat_single_ || idle_ || delay_slots_ != 0 || !(s_.st & st::kRM) || pc != s_.re || pc != s_.rs) return 0;
  const Predecoded* p = fast_lookup(pc);
  if (!p || !p->fast || !p->single_cycle) return 0;
  if (!repeat_pending_) {
    held_word_ = p->word;  // the first iteration fetches it
  } else if (p->word != held_word_) {
    return 0;  // memory changed under the loop: step() runs the held word
  }
  attention_ = false;
  uint64_t n = 0;
  for (;;) {  // p decodes the held word: what memory holds now does not matter (UG 7-2)
    const uint32_t st_at_fetch = s_.st;
    execute_checked<kTimed>(*p, pc, !repeat_pending_);  // fetched the first time only
    ++cycle_;
    ++instructions_;
    ++n;
    if (attention_) {
      if (bus_.has_faults()) report_bus_faults();  // at the cycle step() reports them
      finish_instruction(next_pc_);
      if constexpr (kTimed) time_step(*model, st_at_fetch);
      break;
    }
    s_.rc -= 1;  // finish_instruction() at RE with RM set (RS = RE = this PC)
    if (static_cast<int32_t>(s_.rc) < 0) {
      s_.st &= ~st::kRM;
      repeat_single_ = false;
      s_.pc = next_pc_;
      if constexpr (kTimed) time_step(*model, st_at_fetch);
      break;
    }
    if constexpr (kTimed) {
      info_.repeated = true;
      time_step(*model, st_at_fetch);
    }
    repeat_pending_ = true;
    if (cycle_ >= limit) break;
  }
  set_hint(*p, pc);
  return n;
}

template <bool kTimed>
StopReason Cpu::run_batch(uint64_t limit, PipelineModel* model) {
  stop_ = StopReason::kNone;
  if (bus_.map_version() != store_map_version_) invalidate_decode_cache();
  // `plain`: known not idle, no pin asserted, no interrupt GIE would take, RM
  // clear. A single-cycle instruction cannot change that without setting
  // attention_ (it neither branches nor repeats), so a run of them skips the
  // checks below. (A run may fill a delayed branch's slots: it counts them
  // down as finish_instruction() does and follows the branch after the last.)
  bool plain = false;
  // The record at s_.pc when a plain run ended at one it may not run itself
  // (a branch, say), already checked: the next iteration needs no lookup.
  const Predecoded* following = nullptr;
  do {
    // RPTS repetitions: a tight loop.
    if (repeat_single_ && run_repeat_single<kTimed>(limit, model) != 0) {
      if (bus_.has_faults()) report_bus_faults();  // as after each instruction below
      if (stop_ != StopReason::kNone) return stop_;
      if (cycle_ >= limit || peripheral_touched_) break;
    }
    const uint32_t pc = s_.pc;
    const Predecoded* p = nullptr;
    if (!plain) {
      const bool may_interrupt = pin_mask_ != 0 || ((s_.st & st::kGIE) && (s_.if_ & s_.ie & kInterruptMask));
      plain = !idle_ && !may_interrupt && !(s_.st & st::kRM);
      attention_ = false;
      // An RPTS iteration the tight loop did not run (memory changed under
      // the loop, say) goes through step(), which holds the word.
      if (!idle_ && !may_interrupt && !repeat_single_) p = fast_lookup(pc);
    } else {
      p = following ? following : fast_lookup(pc);
      following = nullptr;
    }
    if (plain && p && p->runs_plain && !peripheral_touched_) {
      // A run of single-cycle records in sequence: none branches, so the next
      // one is the store's neighbour, checked as fast_lookup() checks a hint,
      // and the state stays plain until one sets attention_ (as whatever
      // touches a peripheral does: the run need not test that flag).
      uint32_t at = pc;
      bool first = true;
      for (;;) {
        const uint32_t st_at_fetch = s_.st;
        if (!kTimed || first) {
          execute_checked<kTimed>(*p, at, true);
          first = false;
        } else {
          begin_plain_record(*p, at);
          run_checked(*p, at);
        }
        ++cycle_;  // base_cycles(kSingleCycle)
        ++instructions_;
        if (attention_) {  // the general finish: faults, and ST, RS, RE or RC may have changed
          plain = false;
          if constexpr (kTimed) complete_plain_record(*p);
          if (bus_.has_faults()) report_bus_faults();
          finish_instruction(next_pc_);
          if constexpr (kTimed) time_step(*model, st_at_fetch);
          if (stop_ != StopReason::kNone) return stop_;
          break;
        }
        s_.pc = next_pc_;
        // No attention_: ST was not written, so no cache clear is pending (time_step()).
        if constexpr (kTimed) {
          const TimingKey key =
              TimingKey::known_head(TimingKey::batch_head(p->key_word_head, true), st_at_fetch, info_.access_count,
                                    info_.access_key, info_.address_registers_used, info_.registers_written);
          if (model->replay_known(key)) [[likely]] {
            cycle_ = model->now();
          } else {
            complete_plain_record(*p);
            cycle_ = model->retire(info_, st_at_fetch);
          }
        }
        if (delay_slots_ != 0 && --delay_slots_ == 0 && delay_taken_) {  // the last slot: the branch (finish_instruction())
          s_.pc = delay_target_;
          jumped_ = true;
          if constexpr (kTimed) info_.took_branch = true;  // (the run ends: the next record's begin_timed_record() clears it)
          break;
        }
        if (cycle_ >= limit) break;
        const Predecoded* next = sequential_neighbour(*p);
        if (!next) break;
        if (!next->runs_plain) {
          following = next;  // the state is still plain: the loop's next iteration takes it
          break;
        }
        p = next;
        at = s_.pc;
      }
      if constexpr (kTimed) complete_plain_record(*p);  // last_step() of the run's last instruction
      if (following) {
        jump_from_ = nullptr;  // no hint needed: the next iteration takes `following`
      } else {
        set_hint(*p, at);
      }
      continue;
    }
    plain = false;
    if (!p || !p->fast || (!p->single_cycle && (delay_slots_ != 0 || (s_.st & st::kRM)))) {
      const uint32_t st_at_fetch = s_.st;
      const StopReason why = step();
      if constexpr (kTimed) {  // as Machine::step()
        if (info_.retired) {
          time_step(*model, st_at_fetch);
        } else {
          if (take_cache_clear()) model->clear_cache();
          if (why == StopReason::kNone) model->idle_until(cycle_);  // an interlocked instruction waited a cycle
        }
      }
      if (why != StopReason::kNone) return why;
      continue;
    }
    const uint32_t st_at_fetch = s_.st;
    execute_checked<kTimed>(*p, pc, true);
    cycle_ += p->base_cycles;
    ++instructions_;
    if (bus_.has_faults()) report_bus_faults();
    const bool halted = p->may_halt && halts_here(p->decoded);
    if (delay_slots_ != 0 || delay_armed_ || (s_.st & st::kRM)) {
      finish_instruction(next_pc_);
    } else {  // what finish_instruction() does outside delay slots and repeats
      if constexpr (kTimed) info_.took_branch = jumped_;
      s_.pc = next_pc_;
    }
    if constexpr (kTimed) {  // time_step(), with the memo's answer inline
      TimingKey key;
      if (take_cache_clear()) model->clear_cache();
      if (TimingKey::of(info_, st_at_fetch, key) && model->replay_known(key)) [[likely]] {
        cycle_ = model->now();
      } else {
        cycle_ = model->retire(info_, st_at_fetch);
      }
    }
    if (stop_ != StopReason::kNone) return stop_;
    if (halted) return StopReason::kHalted;
    set_hint(*p, pc);
    // An IDLE ends the batch: the machine fast-forwards the wait (to the next
    // event) instead of spinning here a cycle at a time.
  } while (cycle_ < limit && !peripheral_touched_ && !idle_);
  return StopReason::kNone;
}

StopReason Cpu::run_fast(uint64_t limit) { return run_batch<false>(limit, nullptr); }

StopReason Cpu::run_timed(uint64_t limit, PipelineModel& model) { return run_batch<true>(limit, &model); }

}  // namespace c30::core
