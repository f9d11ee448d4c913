// The TMS320C30 CPU: fetch, decode (address generation), read, execute, with
// delayed branches, repeat modes, interrupts and traps (c30-facts.md §3.7-3.8,
// §4.7-4.9; TI-UG ch. 7, 13).
//
// step() retires one instruction at a time and records what it did
// (StepInfo: the memory accesses, registers written, branch kind); the cycle
// model reads that and charges TI's pipeline rules on top; it never changes
// architectural results. run_fast() retires a batch of instructions without
// the record, for runs nobody observes (functional mode): same handlers,
// same results (tests/unit/core/test_fast_path.cpp).
#pragma once

#include <array>
#include <memory>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/bus.hpp"
#include "core/cpu_state.hpp"
#include "core/predecode.hpp"
#include "isa/decoder.hpp"

namespace c30::core {

class PipelineModel;

// Interrupt flag bits (IF/IE bits 0-10, c30-facts.md §1.4) and vectors (§3.7).
enum InterruptBit : unsigned {
  kInt0 = 0, kInt1, kInt2, kInt3, kXint0, kRint0, kXint1, kRint1, kTint0, kTint1, kDint,
  kInterruptCount
};

enum class StopReason : uint8_t {
  kNone,
  kHalted,          // branch-to-self with GIE = 0, or IDLE that nothing can wake
  kIdle,            // in IDLE, waiting for an interrupt (not a stop: time may pass)
  kIllegal,         // illegal opcode fetched
  kBusFault,        // an unmapped/reserved access with the `stop` policy
  kSoftwareBreak,   // SWI (the emulator-interrupt instruction)
  kBreakpoint,      // debugger breakpoint (set by the caller)
};

enum class UnmappedPolicy : uint8_t { kWarn, kStop };

// What one retired instruction did, for the cycle model, traces and profiles.
struct MemoryAccess {
  uint32_t address = 0;
  uint32_t value = 0;
  bool write = false;
  Access where{};
};

// An access as the cycle model's segment memo keys it (TimingKey::accesses):
// 13 bits, the resource, the direction and the wait states. The CPU packs
// each access as it records it (StepInfo::access_key), so the key needs no
// walk over the log.
struct AccessKey {
  static constexpr unsigned kBits = 13, kWriteBit = 4, kWaitShift = 5;
  static uint64_t of(Access where, bool write) {
    return uint64_t{static_cast<uint8_t>(where.resource)} | (uint64_t{write} << kWriteBit) |
           (uint64_t{where.wait_states} << kWaitShift);
  }
};

struct StepInfo {
  // (Laid out so that the fields a step starts from zero are adjacent: the
  // compiler clears them with a few wide stores, once per instruction.)
  uint32_t pc = 0;
  uint32_t word = 0;
  const isa::InstructionRow* row = nullptr;
  std::array<MemoryAccess, 4> accesses{};
  uint64_t access_key = 0;          // accesses[i] as AccessKey::of() at bit AccessKey::kBits * i
  // TimingKey::batch_head() of a step a cycle-mode batch ran from its record
  // (which keeps the word's part), or 0: the key computes its head itself.
  uint64_t key_word_head = 0;
  uint32_t registers_written = 0;   // bit n = register n, written by the execute stage
  uint32_t decode_writes = 0;       // AR/SP updates made by the decode stage (addressing, PUSH/POP)
  uint32_t address_registers_used = 0;  // registers the decode stage used for addressing
  uint32_t wait_cycles = 0;          // interlocked-handshake waiting
  uint8_t access_count = 0;
  uint8_t interrupt_accesses = 0;   // accesses[0..n) belong to the interrupt entry
  // A write to a bus-control register: it changes how later fetches are
  // timed from a cycle of its own (PipelineModel::fetch_timing), which the
  // segment memo does not cover.
  bool bus_control_write = false;
  bool took_branch = false;          // PC changed by this instruction (not counting delay)
  bool interrupt_taken = false;      // an interrupt was entered before this instruction
  bool repeated = false;             // an RPTS/RPTB iteration re-executed this instruction
  bool fetched = true;              // false for RPTS repetitions (fetched once, UG 7-2)
  bool retired = false;             // false while an interlocked instruction waits
  Access fetch_where{};             // where the instruction word was fetched from (step() only)
};

struct Fault {
  std::string message;
  uint32_t pc = 0;
  uint64_t cycle = 0;
};

class Cpu {
 public:
  explicit Cpu(Bus& bus);
  Cpu(const Cpu&) = delete;  // the predecoded records point into this CPU's registers
  Cpu& operator=(const Cpu&) = delete;

  // Hardware reset: ST = IE = IF = IOF = 0, bus control to reset values,
  // PC = the reset vector mem[0] (c30-facts.md §3.9).
  void reset();

  // Retires one instruction (or takes an interrupt and then retires the first
  // handler instruction). Returns kNone normally.
  StopReason step();
  // Retires instructions until cycle() >= `limit` (at least one), an
  // instruction touched the peripheral bus or made a device access that
  // synchronises (the mailbox's doorbell: Device::synchronises;
  // take_peripheral_touched()), or a step stops (the StopReason step() would
  // return, kIdle included).
  // last_step() keeps only pc, word and row of instructions run this way.
  StopReason run_fast(uint64_t limit);
  // Cycle mode's batch: the instructions run_fast() would run, each recorded
  // as step() records it and timed by `model` at once (cycle() = when it
  // completed), exactly as Machine::step() times a step; the same end
  // conditions as run_fast().
  StopReason run_timed(uint64_t limit, PipelineModel& model);
  // A data access to the peripheral bus, or a device access that synchronises, happened since the last take.
  bool peripheral_touched() const { return peripheral_touched_; }
  bool take_peripheral_touched() {
    const bool t = peripheral_touched_;
    peripheral_touched_ = false;
    return t;
  }
  // IF bits the program set (0 -> 1) since the last take: software-forced
  // interrupts, which can synchronise the DMA as a pin's can.
  uint32_t take_forced_interrupts() {
    const uint32_t f = forced_interrupts_;
    forced_interrupts_ = 0;
    return f;
  }

  CpuState& state() { return s_; }
  const CpuState& state() const { return s_; }
  Bus& bus() { return bus_; }
  uint64_t cycle() const { return cycle_; }
  uint64_t instructions() const { return instructions_; }
  const StepInfo& last_step() const { return info_; }
  const Fault& fault() const { return fault_; }
  size_t predecoded_pages() const { return store_.pages(); }  // at most PredecodeStore::kMaxPages
  std::vector<std::string> take_warnings();
  // Unmapped or reserved accesses are reported once per address, for the first
  // kReportedFaultAddresses addresses (a program running wild would print one
  // line per word of memory); fault_addresses() counts them all.
  static constexpr size_t kReportedFaultAddresses = 32;
  size_t fault_addresses() const { return warned_addresses_.size(); }

  // Time advanced by the caller (the cycle model or an idle fast-forward).
  void add_cycles(uint64_t n) { cycle_ += n; }
  void set_cycle(uint64_t c) { cycle_ = c; }

  // External INT0-3 pins, level-sensitive, active low (TI-UG 7-32).
  void set_interrupt_pin(unsigned n, bool asserted);
  // A peripheral event sets its IF bit.
  void raise_interrupt(unsigned bit) {
    s_.if_ |= 1u << bit;
    attention_ = true;
  }
  // XF0/XF1 input levels (IOF bits 3 and 7 when the pins are inputs).
  void set_xf_input(unsigned n, bool high);
  bool xf_output(unsigned n) const;  // level driven when the pin is an output

  bool idle() const { return idle_; }
  // The cycle at which an interrupt last woke the CPU from IDLE (0: never
  // since reset): a profiler books the wait before it as idle time.
  uint64_t woke_at() const { return woke_at_; }
  // True when an enabled interrupt is pending (what wakes IDLE).
  bool interrupt_pending() const;

  void set_unmapped_policy(UnmappedPolicy p) { unmapped_policy_ = p; }
  // Addresses at which a step that enters an interrupt stops right after the
  // entry, before the handler's first instruction (step() returns
  // kBreakpoint with last_step().interrupt_taken and retired = false); the
  // debugger's breakpoints. nullptr: none.
  void set_entry_breakpoints(const std::vector<uint32_t>* pcs) { entry_breakpoints_ = pcs; }
  void set_silicon(isa::Silicon s) {
    decode_options_.silicon = s;
    invalidate_decode_cache();
  }

  // Predecoded instructions (keyed by address, checked against the word at
  // every fetch, so writes to program memory need no call; core/predecode.hpp).
  void invalidate_decode_cache();
  // ST.CC was written with 1 since the last call (the instruction cache must be cleared).
  bool take_cache_clear() {
    const bool c = cache_clear_requested_;
    cache_clear_requested_ = false;
    return c;
  }

  // ---- used by the instruction handlers (emu/core/handlers/) ----
  // Internal RAM inline (no wait states, no devices); the rest through the bus.
  // (The internal-RAM case inline in every handler, the rest out of line: a
  // call per access cost the lab 2 % of its host instructions, callgrind.)
  [[gnu::always_inline]] uint32_t read_data(uint32_t address) {
    address &= 0x00FFFFFFu;
    if (const uint32_t* ram = bus_.internal_ram(address)) {
      record_access(address, *ram, false, {Bus::ram_block(address), 0});
      return *ram;
    }
    return read_outside_ram(address);
  }
  [[gnu::noinline]] uint32_t read_outside_ram(uint32_t address) {
    Access where;
    if (const uint32_t* w = bus_.plain_external(address, where)) {  // plain memory: no side effects either
      record_access(address, *w, false, where);
      return *w;
    }
    if (const uint32_t* w = bus_.plain_device_word(address, where)) {  // a device's plain words (the mailbox's IN window)
      record_access(address, *w, false, where);
      return *w;
    }
    return read_bus(address);
  }
  [[gnu::always_inline]] void write_data(uint32_t address, uint32_t value) {
    address &= 0x00FFFFFFu;
    if (uint32_t* ram = bus_.internal_ram(address)) {
      *ram = value;
      record_access(address, value, true, {Bus::ram_block(address), 0});
      return;
    }
    write_outside_ram(address, value);
  }
  [[gnu::noinline]] void write_outside_ram(uint32_t address, uint32_t value) {
    Access where;
    if (uint32_t* w = bus_.plain_external(address, where)) {
      *w = value;
      record_access(address, value, true, where);
      return;
    }
    write_bus(address, value);
  }
  void push(uint32_t value);
  uint32_t pop();
  // PUSH(F), POP(F) and CALL, whose predecoded record names SP among its
  // address registers and decode-stage writes (Cpu::fill): the same as
  // push()/pop() without noting SP again per step.
  void push_named_sp(uint32_t value) {
    s_.sp += 1;
    write_data(s_.sp & 0x00FFFFFFu, value);
  }
  uint32_t pop_named_sp() {
    const uint32_t v = read_data(s_.sp & 0x00FFFFFFu);
    s_.sp -= 1;
    return v;
  }
  void jump(uint32_t target);                   // standard: next PC = target
  void delayed_jump(uint32_t target, bool taken);  // after the next three instructions
  void start_repeat_single(uint32_t count);     // RPTS
  void start_repeat_block(uint32_t end);        // RPTB
  void enter_idle();
  void trap(unsigned vector_address);           // push PC+1, GIE = 0, PC = mem[vector]
  void software_break() { stop_ = StopReason::kSoftwareBreak; }
  void write_register(unsigned reg, uint32_t value) {  // integer write with side effects
    note_write(reg);
    if (reg < isa::reg::kDP) {  // R0-R7 (bits 31-0), AR0-AR7: no side effects
      s_.set(reg, value);
      return;
    }
    write_special_register(reg, value);
  }
  void write_float_register(unsigned reg, Extended value) { s_.r[reg] = value; note_write(reg); }
  void note_write(unsigned reg) { info_.registers_written |= 1u << reg; }
  void note_address_registers(uint32_t regs) { info_.address_registers_used |= regs; }
  void note_decode_write(unsigned reg) { info_.decode_writes |= 1u << reg; }
  void note_decode_writes(uint32_t regs) { info_.decode_writes |= regs; }
  // Interlocked handshake (TI-UG 7-13): true while the instruction must wait.
  bool xf1_blocks() const;
  void set_xf0(bool high);
  void hold_instruction();  // the current instruction does not retire this step (waiting)
  uint32_t pc() const { return info_.pc; }

 private:
  // The record for `pc`, fetching the word as the fetch stage does.
  const Predecoded& fetch_decoded(uint32_t pc);
  Predecoded& record_at(uint32_t pc);  // the store's record, emptying a full store first
  [[gnu::noinline]] Predecoded& record_on_new_page(uint32_t pc);
  // The record for `pc` if its word is plain memory (no bus access needed), else nullptr.
  // Always inline: the link-time inliner once left it out of the run loop (5 % more host
  // instructions on the branchy kernel, callgrind).
  [[gnu::always_inline]] const Predecoded* fast_lookup(uint32_t pc) {
    if (hint_ && hint_pc_ == pc && hint_->source && *hint_->source == hint_->word) return hint_;
    return fast_lookup_store(pc);
  }
  const Predecoded* fast_lookup_store(uint32_t pc);
  const Predecoded& held_repeat_record(uint32_t pc);
  void fill(Predecoded& p, uint32_t word, const uint32_t* source);
  uint32_t read_bus(uint32_t address);
  void write_bus(uint32_t address, uint32_t value);
  static void add_memory_operand(Predecoded& p, size_t slot);
  static bool updates_ar(const Predecoded::MemoryOperand& m);
  const uint32_t* register_value(unsigned reg) const;
  void write_special_register(unsigned reg, uint32_t value);
  bool take_interrupt();
  void finish_instruction(uint32_t next_pc);
  void report_bus_faults();
  // Clears what step() fills in (the access log is only valid up to access_count).
  // The step's log of its first four accesses (more are not timed: no C30
  // instruction makes more), and their key.
  [[gnu::always_inline]] void record_access(uint32_t address, uint32_t value, bool write, Access where) {
    const uint8_t i = info_.access_count;
    if (i >= info_.accesses.size()) return;
    info_.accesses[i] = {address, value, write, where};
    info_.access_key |= AccessKey::of(where, write) << (AccessKey::kBits * i);
    info_.access_count = static_cast<uint8_t>(i + 1);
  }
  void reset_step_info() { begin_step_info(0, 0, nullptr, true, false, Access{}, 0, 0, 0); }
  // Every field the model reads, each written once (the step's accesses and
  // execute-stage writes start empty; a batch gives the record's address
  // registers and decode-stage writes, which ExecContext would note).
  [[gnu::always_inline]] void begin_step_info(uint32_t pc, uint32_t word, const isa::InstructionRow* row, bool fetched,
                                              bool retired, Access fetch_where, uint64_t key_word_head,
                                              uint32_t address_registers, uint32_t decode_writes) {
    info_.pc = pc;
    info_.word = word;
    info_.row = row;
    info_.access_key = 0;
    info_.key_word_head = key_word_head;
    info_.registers_written = 0;
    info_.decode_writes = decode_writes;
    info_.address_registers_used = address_registers;
    info_.wait_cycles = 0;
    info_.access_count = 0;
    info_.interrupt_accesses = 0;
    info_.bus_control_write = false;
    info_.took_branch = false;
    info_.interrupt_taken = false;
    info_.repeated = false;
    info_.fetched = fetched;
    info_.retired = retired;
    info_.fetch_where = fetch_where;
  }
  bool halts_here(const isa::DecodedInstruction& d) const;
  const char* forbidden_here(const isa::DecodedInstruction& d) const;
  [[gnu::cold, gnu::noinline]] void report_forbidden(const isa::DecodedInstruction& d, uint32_t pc, const char* why);

  Bus& bus_;
  CpuState s_;
  uint64_t cycle_ = 0;
  uint64_t instructions_ = 0;
  StepInfo info_;
  Fault fault_;
  StopReason stop_ = StopReason::kNone;
  std::vector<std::string> warnings_;
  std::unordered_set<uint32_t> warned_addresses_;
  UnmappedPolicy unmapped_policy_ = UnmappedPolicy::kWarn;
  isa::DecodeOptions decode_options_{};

  // Control flow of the instruction being executed. (jumped_, delay_armed_
  // and repeat_pending_ side by side: every instruction clears the three,
  // and the compiler merges adjacent stores into one.)
  uint32_t next_pc_ = 0;
  bool jumped_ = false;
  bool delay_armed_ = false;  // set by the branch itself; slots count from the next instruction
  bool repeat_pending_ = false;  // the next instruction is a repeat iteration
  bool held_ = false;
  // Delayed branch: slots still to run and where to go after them.
  int delay_slots_ = 0;
  bool delay_taken_ = false;
  uint32_t delay_target_ = 0;
  bool repeat_single_ = false;  // an RPTS loop is running (not interruptible)
  bool idle_ = false;
  uint32_t pin_mask_ = 0;  // INT0-3 pins asserted (bit n = INTn)
  std::array<bool, 2> xf_inputs_{};

  const std::vector<uint32_t>* entry_breakpoints_ = nullptr;
  PredecodeStore store_;
  uint32_t held_word_ = 0;                   // the word an RPTS loop repeats
  std::unique_ptr<Predecoded> held_record_;  // its record when memory no longer holds it
  // Set by whatever may end a plain run in run_fast(): a write to ST, IE, IF,
  // RS, RE or RC, a data access other than internal RAM or plain external
  // memory (Bus::plain_external), an interrupt request.
  bool attention_ = false;
  template <bool kTimed>
  uint64_t run_repeat_single(uint64_t limit, PipelineModel* model);
  template <bool kTimed>
  StopReason run_batch(uint64_t limit, PipelineModel* model);  // batch_run.cpp
  void begin_timed_record(const Predecoded& p, uint32_t pc, bool fetched);
  void begin_plain_record(const Predecoded& p, uint32_t pc);
  void complete_plain_record(const Predecoded& p);
  template <bool kTimed>
  void execute_checked(const Predecoded& p, uint32_t pc, bool fetched);
  void run_checked(const Predecoded& p, uint32_t pc);
  void time_step(PipelineModel& model, uint32_t st_at_fetch);
  // The record of the next PC when the last instruction went on sequentially
  // or repeated itself (saves the page lookup); checked like any record.
  const Predecoded* hint_ = nullptr;
  uint32_t hint_pc_ = 0;
  void set_hint(const Predecoded& p, uint32_t pc) {
    constexpr uint32_t kPageMask = (1u << PredecodeStore::kPageBits) - 1;
    jump_from_ = nullptr;
    if (s_.pc == pc + 1 && (pc & kPageMask) != kPageMask) {
      hint_ = &p + 1;
    } else if (s_.pc == pc) {
      hint_ = &p;
    } else if (p.jump_hint_pc == s_.pc && p.jump_hint) {
      hint_ = p.jump_hint;
    } else {
      hint_ = nullptr;
      jump_from_ = &p;  // the next store lookup tells it where it went
    }
    hint_pc_ = s_.pc;
  }
  // The record's fetch timing and its memo key head (Predecoded::fetch_where,
  // key_word_head), brought up to the bus's timing_version(): both together.
  void refresh_fetch_timing(const Predecoded& p, uint32_t pc) const {
    if (p.fetch_version != bus_.timing_version()) [[unlikely]] update_fetch_timing(p, pc);
  }
  [[gnu::noinline]] void update_fetch_timing(const Predecoded& p, uint32_t pc) const;
  // The store's record after `p` if the instruction just run from `p` went on
  // in sequence and that record still holds the word there (checked as
  // fast_lookup() checks a hint); else nullptr. (The runs of run_batch's
  // plain path. A page's last record is followed by an empty sentinel,
  // PredecodeStore, so the page's end needs no test.)
  [[gnu::always_inline]] const Predecoded* sequential_neighbour(const Predecoded& p) const {
    if (jumped_) return nullptr;  // (single-cycle instructions do not jump: a safety net)
    const Predecoded* n = &p + 1;
    return n->source && *n->source == n->word ? n : nullptr;
  }
  // The record the last instruction jumped from, while its jump_hint is unknown.
  const Predecoded* jump_from_ = nullptr;
  uint32_t store_map_version_ = 0;  // the bus map the store was filled under
  bool peripheral_touched_ = false;
  uint32_t forced_interrupts_ = 0;  // take_forced_interrupts()
  uint64_t woke_at_ = 0;
  bool cache_clear_requested_ = false;  // ST.CC written: the cycle model clears the instruction cache
};

}  // namespace c30::core
