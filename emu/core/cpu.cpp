#include "core/cpu.hpp"

#include <algorithm>
#include <cstdio>

#include "arith/status.hpp"
#include "core/handlers/exec_context.hpp"
#include "core/timing_memo.hpp"
#include "isa/disassembler.hpp"

namespace c30::core {

namespace {

constexpr uint32_t kLow24 = 0x00FFFFFFu;
constexpr uint32_t kStWritable = 0x3DFF;     // C30 ST: bits 13-10 and 8-0 (bit 9 reserved, 14-31 read 0)
constexpr uint32_t kIeWritable = 0x07FF07FF;  // CPU enables 10-0, DMA enables 26-16
constexpr uint32_t kIfWritable = 0x000007FF;  // INT0-3, XINT/RINT 0-1, TINT0-1, DINT
constexpr uint32_t kIofOutputs = 0x66;        // I/OXF0, OUTXF0, I/OXF1, OUTXF1
constexpr uint32_t kInterruptMask = 0x7FF;
constexpr uint32_t kZeroWord = 0;
constexpr Extended kZeroValue = kZero;

std::string hex6(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%06X", v & kLow24);
  return b;
}

}  // namespace

Cpu::Cpu(Bus& bus) : bus_(bus) {}

void Cpu::reset() {
  s_ = CpuState{};
  bus_.reset();
  cycle_ = 0;
  instructions_ = 0;
  delay_slots_ = 0;
  delay_armed_ = false;
  delay_taken_ = false;
  repeat_single_ = false;
  idle_ = false;
  woke_at_ = 0;
  stop_ = StopReason::kNone;
  forced_interrupts_ = 0;
  invalidate_decode_cache();
  // XF input levels show in IOF bits 3 and 7 (c30-facts.md §1.5).
  set_xf_input(0, xf_inputs_[0]);
  set_xf_input(1, xf_inputs_[1]);
  s_.pc = bus_.peek(0) & kLow24;  // the reset vector holds the entry address (§3.7)
}

void Cpu::invalidate_decode_cache() {
  hint_ = nullptr;
  jump_from_ = nullptr;
  held_record_.reset();
  store_.clear();
  store_map_version_ = bus_.map_version();
}

// The store's record for `pc`. A full store is emptied first (every pointer
// into it is dropped with it; the held RPTS record lives apart): a program
// that runs through all of memory costs time, not gigabytes.
Predecoded& Cpu::record_at(uint32_t pc) {
  if (Predecoded* p = store_.existing(pc)) [[likely]] return *p;
  return record_on_new_page(pc);
}

Predecoded& Cpu::record_on_new_page(uint32_t pc) {
  if (store_.full()) {
    hint_ = nullptr;
    jump_from_ = nullptr;
    store_.clear();
  }
  return store_.at(pc);
}

std::vector<std::string> Cpu::take_warnings() {
  std::vector<std::string> out;
  out.swap(warnings_);
  return out;
}

void Cpu::set_interrupt_pin(unsigned n, bool asserted) {
  if (n >= 4) return;
  attention_ = true;
  pin_mask_ = asserted ? (pin_mask_ | (1u << n)) : (pin_mask_ & ~(1u << n));
}

void Cpu::set_xf_input(unsigned n, bool high) {
  if (n > 1) return;
  xf_inputs_[n] = high;
  const uint32_t bit = n == 0 ? 0x08u : 0x80u;
  s_.iof = high ? (s_.iof | bit) : (s_.iof & ~bit);
}

bool Cpu::xf_output(unsigned n) const {
  const uint32_t out_bit = n == 0 ? 0x04u : 0x40u;
  return (s_.iof & out_bit) != 0;
}

// The level on XF1: its output latch when configured as an output, else the pin.
bool Cpu::xf1_blocks() const {
  if (s_.iof & 0x20u) return (s_.iof & 0x40u) != 0;
  return xf_inputs_[1];
}

void Cpu::set_xf0(bool high) { s_.iof = high ? (s_.iof | 0x04u) : (s_.iof & ~0x04u); }

bool Cpu::interrupt_pending() const { return ((s_.if_ | pin_mask_) & s_.ie & kInterruptMask) != 0; }

// Where CpuState::get() finds each register's 32-bit value.
const uint32_t* Cpu::register_value(unsigned reg) const {
  using namespace isa::reg;
  if (reg < kAR0) return &s_.r[reg].mantissa;
  if (reg < kDP) return &s_.ar[reg - kAR0];
  switch (reg) {
    case kDP: return &s_.dp;
    case kIR0: return &s_.ir0;
    case kIR1: return &s_.ir1;
    case kBK: return &s_.bk;
    case kSP: return &s_.sp;
    case kST: return &s_.st;
    case kIE: return &s_.ie;
    case kIF: return &s_.if_;
    case kIOF: return &s_.iof;
    case kRS: return &s_.rs;
    case kRE: return &s_.re;
    case kRC: return &s_.rc;
    default: return &kZeroWord;
  }
}

// Decodes `word` into `p`: the handler and every operand value a handler can
// read without the bus, exactly as ExecContext would find them.
void Cpu::update_fetch_timing(const Predecoded& p, uint32_t pc) const {
  p.fetch_where = bus_.classify(pc);
  p.fetch_version = bus_.timing_version();
  p.key_word_head = TimingKey::word_head(pc, p.decoded.row, p.fetch_where) | TimingKey::kWordHeadKnown;
}

void Cpu::fill(Predecoded& p, uint32_t word, const uint32_t* source) {
  using isa::OperandType;
  p.source = source;
  p.word = word;
  p.filled = true;
  p.fetch_version = 0;  // the fetch timing is the address's, but key_word_head holds the word's timing class
  p.decoded = isa::decode(word, decode_options_);
  const isa::DecodedInstruction& d = p.decoded;
  p.fast = false;
  p.runs_plain = false;
  p.has_memory = false;
  p.may_halt = false;
  p.handler = nullptr;
  p.address_registers = 0;
  p.memory_count = 0;
  p.update_count = 0;
  p.independent_updates = true;
  p.decode_write_mask = 0;
  if (!d.legal()) return;
  const isa::InstructionRow& row = *d.row;
  p.handler = handler_for(row.semantics);
  p.flag_rule = row.flag_rule;
  p.condition = isa::find_condition(d.operands.condition);
  p.base_cycles = static_cast<uint8_t>(isa::base_cycles(row.timing));
  p.single_cycle = row.timing == isa::TimingClass::kSingleCycle;
  using T = isa::TimingClass;
  p.fast = row.timing != T::kInterlockedLoad && row.timing != T::kInterlockedSignal && row.timing != T::kIdle &&
           row.timing != T::kSoftwareInterruptEntry;
  p.runs_plain = p.fast && p.single_cycle;
  p.may_halt = row.semantics == isa::Semantics::kBr ||
               (row.semantics == isa::Semantics::kBCondRel && d.operands.condition == 0);
  for (size_t i = 0; i < isa::kMaxOperands; ++i) {
    const isa::Operand& o = d.operands.list[i];
    p.int_source[i] = &o.value;  // what read_int gives for the other operand kinds
    p.float_source[i] = &kZeroValue;
    if (i >= d.operands.count) continue;
    switch (o.type) {
      case OperandType::kRegister:
        p.int_source[i] = register_value(o.reg);
        p.float_source[i] = &s_.r[o.reg & 7u];
        break;
      case OperandType::kDirect:
      case OperandType::kIndirect:
        p.has_memory = true;
        p.int_source[i] = nullptr;
        p.float_source[i] = nullptr;
        p.address_registers |= address_registers_of(o);
        add_memory_operand(p, i);
        break;
      case OperandType::kImmediate:
        p.immediate_int[i] = row.operands.slots[i].immediate == isa::ImmediateKind::kUnsigned
                                 ? isa::immediate_unsigned(o)
                                 : static_cast<uint32_t>(isa::immediate_signed(o));
        p.immediate_float[i] = from_short(isa::immediate_short_float(o));
        p.int_source[i] = &p.immediate_int[i];
        p.float_source[i] = &p.immediate_float[i];
        break;
      default: break;
    }
  }
  // When two operands modify one ARn the winner's update is written last
  // (docs/fidelity.md G2): the field in bits 15-8 for MPY||ADD (TI-UG 13-26),
  // LD||LD, ST||ST and the T format; the field in bits 7-0 for op||store
  // (MAME's order; TI calls it undefined). A third update is never written.
  for (uint8_t k = 0; k < p.memory_count && p.update_count < 2; ++k) {
    if (updates_ar(p.memory[k])) p.update_order[p.update_count++] = k;
  }
  if (p.update_count == 2) {
    const bool low_field_wins = row.klass == isa::InstructionClass::kParallelOpStore;
    const bool first_is_high = row.operands.slots[p.memory[p.update_order[0]].slot].field.lsb >= 8;
    if (first_is_high != low_field_wins) std::swap(p.update_order[0], p.update_order[1]);  // the winner goes second
  }
  p.decode_write_mask = 0;
  p.independent_updates = true;
  unsigned updating = 0;
  for (uint8_t k = 0; k < p.memory_count; ++k) updating += updates_ar(p.memory[k]);
  if (updating != p.update_count) p.independent_updates = false;  // a third update is dropped: keep the order
  if (p.memory_count > 2) p.independent_updates = false;  // ExecContext::decode_stage() forms two
  // PUSH(F), POP(F) and CALL always move SP in the decode stage (UG 8-2): the
  // record says so once, and their handlers use push_named_sp()/pop_named_sp().
  // (The conditional calls, returns and traps note SP only when taken.)
  using S = isa::Semantics;
  if (row.semantics == S::kPush || row.semantics == S::kPushF || row.semantics == S::kPop ||
      row.semantics == S::kPopF || row.semantics == S::kCall) {
    p.address_registers |= 1u << isa::reg::kSP;
    p.decode_write_mask |= 1u << isa::reg::kSP;
  }
  for (uint8_t u = 0; u < p.update_count; ++u) {
    const Predecoded::MemoryOperand& m = p.memory[p.update_order[u]];
    p.decode_write_mask |= 1u << (isa::reg::kAR0 + m.ar);
    for (uint8_t k = 0; k < p.memory_count; ++k) {
      const Predecoded::MemoryOperand& other = p.memory[k];
      if (&other != &m && other.form != Predecoded::AddressForm::kDirect && other.ar == m.ar) {
        p.independent_updates = false;
      }
    }
  }
}

bool Cpu::updates_ar(const Predecoded::MemoryOperand& m) {
  using F = Predecoded::AddressForm;
  return m.form == F::kPreModify || m.form == F::kPostModify ||
         (m.form == F::kGeneral && m.mode && m.mode->index != isa::IndexSource::kNone &&
          m.mode->modify != isa::Modify::kUnchanged);
}

void Cpu::add_memory_operand(Predecoded& p, size_t slot) {
  using F = Predecoded::AddressForm;
  const isa::Operand& o = p.decoded.operands.list[slot];
  Predecoded::MemoryOperand& m = p.memory[p.memory_count++];
  m = {static_cast<uint8_t>(slot), F::kDirect, static_cast<uint8_t>(o.ar & 7u), 0, 0, 0, nullptr};
  if (o.type == isa::OperandType::kDirect) return;
  m.mode = isa::find_indirect_mode(o.mod);
  m.form = F::kGeneral;
  if (!m.mode || m.mode->index == isa::IndexSource::kNone) {
    m.form = F::kPlain;
  } else if (m.mode->index == isa::IndexSource::kDisplacement) {
    m.step = m.mode->subtract ? -static_cast<int32_t>(o.displacement) : o.displacement;
    switch (m.mode->modify) {
      case isa::Modify::kUnchanged: m.form = F::kOffset; break;
      case isa::Modify::kPre: m.form = F::kPreModify; break;
      case isa::Modify::kPost: m.form = F::kPostModify; break;
      default: break;  // circular: the general computation
    }
  }
  const auto step = static_cast<uint32_t>(m.step);
  if (m.form == F::kOffset || m.form == F::kPreModify) m.address_step = step;
  if (m.form == F::kPreModify || m.form == F::kPostModify) m.ar_step = step;
}

const Predecoded& Cpu::fetch_decoded(uint32_t pc) {
  if (bus_.map_version() != store_map_version_) invalidate_decode_cache();
  if (hint_ && hint_pc_ == pc && hint_->source && *hint_->source == hint_->word) return *hint_;
  Predecoded& p = record_at(pc);
  if (p.source && *p.source == p.word) return p;
  const uint32_t* source = bus_.word_storage(pc);
  const uint32_t word = source ? *source : bus_.read(pc, cycle_);
  if (!p.filled || p.word != word || p.source != source) fill(p, word, source);
  return p;
}

// The caller has checked the bus map version.
const Predecoded* Cpu::fast_lookup_store(uint32_t pc) {
  Predecoded& p = record_at(pc);
  if (!(p.source && *p.source == p.word)) {
    const uint32_t* source = bus_.word_storage(pc);
    if (!source) return nullptr;
    fill(p, *source, source);
  }
  if (jump_from_) {  // a jump's target: remember it in the record jumped from
    jump_from_->jump_hint = &p;
    jump_from_->jump_hint_pc = pc;
    jump_from_ = nullptr;
  }
  return &p;
}

uint32_t Cpu::read_bus(uint32_t address) {
  attention_ = true;
  Access a;
  const uint32_t v = bus_.read(address, cycle_, &a);
  peripheral_touched_ |= a.resource == Resource::kPeripheralBus || a.synchronise;
  record_access(address, v, false, a);
  return v;
}

void Cpu::write_bus(uint32_t address, uint32_t value) {
  attention_ = true;
  Access a;
  bus_.write(address, value, cycle_, &a);
  peripheral_touched_ |= a.resource == Resource::kPeripheralBus || a.synchronise;
  record_access(address, value, true, a);
  info_.bus_control_write |= address == Bus::kPrimaryBusControl || address == Bus::kExpansionBusControl;
}

// The SP update of PUSH/POP/CALL/RETS happens in the decode stage (UG 8-2).
void Cpu::push(uint32_t value) {
  s_.sp += 1;
  note_decode_write(isa::reg::kSP);
  note_address_registers(1u << isa::reg::kSP);
  write_data(s_.sp & kLow24, value);
}

uint32_t Cpu::pop() {
  const uint32_t v = read_data(s_.sp & kLow24);
  s_.sp -= 1;
  note_decode_write(isa::reg::kSP);
  note_address_registers(1u << isa::reg::kSP);
  return v;
}

void Cpu::jump(uint32_t target) {
  next_pc_ = target & kLow24;
  jumped_ = true;
}

void Cpu::delayed_jump(uint32_t target, bool taken) {
  delay_armed_ = true;
  delay_taken_ = taken;
  delay_target_ = target & kLow24;
}

void Cpu::start_repeat_single(uint32_t count) {
  s_.rc = count;
  s_.rs = s_.re = (info_.pc + 1) & kLow24;
  s_.st |= st::kRM;
  repeat_single_ = true;
  note_write(isa::reg::kRC);
  note_write(isa::reg::kRS);
  note_write(isa::reg::kRE);
}

void Cpu::start_repeat_block(uint32_t end) {
  s_.rs = (info_.pc + 1) & kLow24;
  s_.re = end & kLow24;
  s_.st |= st::kRM;
  note_write(isa::reg::kRS);
  note_write(isa::reg::kRE);
}

void Cpu::enter_idle() {
  s_.st |= st::kGIE;  // IDLE sets GIE and waits (c30-facts.md §3.8)
  idle_ = true;
}

// The vector is read before the PC is pushed (its read stage comes before the
// execute stage's push: docs/fidelity.md T6), so a push over the vector table
// (SP still 0 after reset) does not change where the trap goes.
void Cpu::trap(unsigned vector_address) {
  s_.st &= ~st::kGIE;
  const uint32_t vector = read_data(vector_address);
  push(info_.pc + 1);
  jump(vector);
}

void Cpu::write_special_register(unsigned reg, uint32_t value) {
  using namespace isa::reg;
  if (reg == kST || reg == kIE || reg == kIF || reg >= kRS) attention_ = true;  // flow, interrupts, repeats
  switch (reg) {
    case kST: {
      if (value & st::kCC) cache_clear_requested_ = true;  // CC clears the cache and reads as 0
      uint32_t v = value & kStWritable & ~st::kCC;
      // RM cannot be set while RC is 0 or -1 (TI-UG 7-8).
      if ((v & st::kRM) && !(s_.st & st::kRM) && (s_.rc == 0 || s_.rc == 0xFFFFFFFFu)) v &= ~st::kRM;
      s_.st = v;
      return;
    }
    case kIE: s_.ie = value & kIeWritable; return;
    case kIF: {
      // A bit the program sets forces that interrupt (TI-UG 7-32), for the DMA's
      // synchronisation too (docs/peripherals.md): the batch ends so that the
      // machine hands it over at this cycle (take_forced_interrupts).
      const uint32_t v = value & kIfWritable;
      if (const uint32_t forced = v & ~s_.if_) {
        forced_interrupts_ |= forced;
        peripheral_touched_ = true;
      }
      s_.if_ = v;
      return;
    }
    case kIOF: s_.iof = (s_.iof & ~kIofOutputs) | (value & kIofOutputs); return;
    default: s_.set(reg, value); return;
  }
}

// Interrupts are taken at an instruction boundary when GIE, the IE bit and the
// IF bit are all set, outside delay slots and RPTS loops (§3.8). The IF bit
// is cleared, GIE is cleared, the next PC is pushed, PC = mem[vector].
bool Cpu::take_interrupt() {
  s_.if_ |= pin_mask_;  // level-sensitive pins set IF again (UG 7-32)
  if (!(s_.st & st::kGIE)) return false;
  const uint32_t pending = s_.if_ & s_.ie & kInterruptMask;
  if (!pending) return false;
  const unsigned bit = static_cast<unsigned>(std::countr_zero(pending));
  s_.if_ &= ~(1u << bit);
  s_.st &= ~st::kGIE;
  info_.pc = s_.pc;
  // The vector first, then the push (as trap()): with SP = 0 the push lands on INT0's vector.
  const uint32_t vector = read_data(bit + 1) & kLow24;
  s_.sp += 1;
  write_data(s_.sp & kLow24, s_.pc);
  s_.pc = vector;
  cycle_ += 4;  // functional estimate; the cycle model charges the pipeline
  return true;
}

// Program errors TI forbids and whose effect it leaves undefined: stop with
// a message instead of guessing (TI-UG 7-9 delay slots; 7-6 block ends).
// Out of line and cold: building the message must not weigh on step(), which the run loops inline around.
void Cpu::report_forbidden(const isa::DecodedInstruction& d, uint32_t pc, const char* why) {
  isa::DisassemblyOptions options;  // the instruction (CALLEQ 0x000045), not its row (CALL<c>)
  options.address = pc & kLow24;
  char where[64];
  std::snprintf(where, sizeof where, " at PC 0x%06X, cycle %llu: ", pc & kLow24, static_cast<unsigned long long>(cycle_));
  fault_ = {isa::disassemble(d, options) + where + why, pc, cycle_};
}

const char* Cpu::forbidden_here(const isa::DecodedInstruction& d) const {
  if (delay_slots_ == 0 && !(s_.st & st::kRM)) return nullptr;  // the common case
  // Only program-control instructions can break these rules.
  if (d.row->timing == isa::TimingClass::kSingleCycle) return nullptr;
  using C = isa::InstructionClass;
  const C k = d.row->klass;
  const bool changes_flow = k == C::kConditionalBranch || k == C::kDecrementBranch || k == C::kConditionalCall ||
                            k == C::kConditionalTrap || k == C::kConditionalReturn || k == C::kAbsoluteBranch ||
                            k == C::kRepeatSingle || d.row->semantics == isa::Semantics::kIdle ||
                            d.row->semantics == isa::Semantics::kIdle2;
  if (delay_slots_ > 0 && changes_flow) {
    return "a branch, call, return, trap, repeat or IDLE in the delay slots of a delayed branch (TI-UG 7-9)";
  }
  if ((s_.st & st::kRM) && !repeat_single_ && info_.pc == s_.re && changes_flow) {
    return "a branch, call, return, trap, repeat or IDLE as the last instruction of a repeat block (TI-UG 7-6)";
  }
  const bool delayed = d.row->timing == isa::TimingClass::kDelayedBranch;
  if ((s_.st & st::kRM) && !repeat_single_ && delayed && s_.re >= info_.pc && s_.re - info_.pc <= 3) {
    return "a delayed branch whose delay slots reach the end of a repeat block (TI-UG 7-6)";
  }
  return nullptr;
}

bool Cpu::halts_here(const isa::DecodedInstruction& d) const {
  if (s_.st & st::kGIE) return false;
  const auto key = d.row->semantics;
  const bool unconditional = d.operands.condition == 0;
  if (key == isa::Semantics::kBr) return (d.operands.list[0].value & kLow24) == info_.pc;
  if ((key == isa::Semantics::kBCondRel) && unconditional) return next_pc_ == info_.pc && jumped_;
  return false;
}

void Cpu::report_bus_faults() {
  if (!bus_.has_faults()) return;
  for (const BusFault& f : bus_.take_faults()) {
    const std::string what = std::string(f.kind == FaultKind::kReserved ? "reserved" : "unmapped") + " address " +
                             hex6(f.address) + (f.write ? " written" : " read") + " at PC " + hex6(info_.pc) +
                             ", cycle " + std::to_string(cycle_);
    if (unmapped_policy_ == UnmappedPolicy::kStop) {
      if (stop_ == StopReason::kNone) {
        stop_ = StopReason::kBusFault;
        fault_ = {what, info_.pc, cycle_};
      }
      continue;
    }
    if (!warned_addresses_.insert(f.address).second) continue;
    if (warned_addresses_.size() <= kReportedFaultAddresses) warnings_.push_back(what);
    if (warned_addresses_.size() == kReportedFaultAddresses) {
      warnings_.push_back("more unmapped or reserved addresses may follow; only the first " +
                          std::to_string(kReportedFaultAddresses) + " are reported one by one");
    }
  }
}

void Cpu::hold_instruction() { held_ = true; }

// An RPTS repetition executes the word fetched for the first iteration (UG
// 7-2: fetched once), even if memory has changed since (the body or the DMA
// wrote it): the record of that word, decoded again apart if need be.
const Predecoded& Cpu::held_repeat_record(uint32_t pc) {
  if (hint_ && hint_pc_ == pc && hint_->word == held_word_ && hint_->filled) return *hint_;
  Predecoded& p = record_at(pc);
  if (p.filled && p.word == held_word_) return p;
  if (!held_record_) held_record_ = std::make_unique<Predecoded>();
  if (!held_record_->filled || held_record_->word != held_word_) fill(*held_record_, held_word_, nullptr);
  return *held_record_;
}

StopReason Cpu::step() {
  stop_ = StopReason::kNone;
  reset_step_info();
  if (idle_) {
    if (!interrupt_pending()) return (s_.ie & kInterruptMask) ? StopReason::kIdle : StopReason::kHalted;
    idle_ = false;
    woke_at_ = cycle_;
  }
  // (take_interrupt() does nothing unless a pin is asserted or GIE and a pending bit are set.)
  if (delay_slots_ == 0 && !repeat_single_ && (pin_mask_ != 0 || ((s_.st & st::kGIE) && (s_.if_ & s_.ie & kInterruptMask)))) {
    info_.interrupt_taken = take_interrupt();
  }
  info_.interrupt_accesses = info_.access_count;
  // A debugger breakpoint on the handler: stop with the entry done (PC pushed,
  // GIE cleared, PC = the handler) and its first instruction not yet run.
  if (info_.interrupt_taken && entry_breakpoints_ &&
      std::find(entry_breakpoints_->begin(), entry_breakpoints_->end(), s_.pc) != entry_breakpoints_->end()) {
    info_.pc = s_.pc;
    return StopReason::kBreakpoint;
  }
  // An RPTS repetition runs the held word again without a fetch (UG 7-2).
  info_.fetched = !(repeat_single_ && repeat_pending_);
  repeat_pending_ = false;

  const uint32_t pc = s_.pc;
  info_.pc = pc;
  const Predecoded& p = info_.fetched ? fetch_decoded(pc) : held_repeat_record(pc);
  if (repeat_single_ && info_.fetched) held_word_ = p.word;  // RPTS holds the word it fetched
  const uint32_t word = p.word;
  info_.word = word;
  refresh_fetch_timing(p, pc);
  info_.fetch_where = p.fetch_where;
  const isa::DecodedInstruction& d = p.decoded;
  if (!d.legal()) {
    report_bus_faults();
    // (The cycle is the CPU's count when the word is reached: the previous
    // instruction's completion. The reason can be long: not in the buffer.)
    char buf[96];
    std::snprintf(buf, sizeof buf, "illegal instruction 0x%08X at PC 0x%06X, cycle %llu: ", word, pc & kLow24,
                  static_cast<unsigned long long>(cycle_));
    fault_ = {buf + isa::describe_illegal(d), pc, cycle_};
    return StopReason::kIllegal;
  }
  info_.row = d.row;
  if (const char* why = (delay_slots_ == 0 && !(s_.st & st::kRM)) ? nullptr : forbidden_here(d)) {
    report_forbidden(d, pc, why);
    return StopReason::kIllegal;
  }

  // Interlocked loads and SIGI drive XF0 low and wait while XF1 is high
  // (UG 7-13): the instruction does not retire; interrupts may be taken.
  const auto timing = d.row->timing;
  if (timing == isa::TimingClass::kInterlockedLoad || timing == isa::TimingClass::kInterlockedSignal) {
    set_xf0(false);
    if (xf1_blocks()) {
      cycle_ += 1;
      info_.wait_cycles = 1;
      return StopReason::kNone;
    }
  }

  next_pc_ = (pc + 1) & kLow24;
  jumped_ = false;
  held_ = false;
  delay_armed_ = false;
  {
    ExecContext ctx(*this, p);
    p.handler(ctx);
  }
  cycle_ += p.base_cycles;
  ++instructions_;
  info_.retired = true;
  if (bus_.has_faults()) report_bus_faults();
  const bool halted = p.may_halt && halts_here(d);
  if (delay_slots_ != 0 || delay_armed_ || (s_.st & st::kRM)) {
    finish_instruction(next_pc_);
  } else {  // what finish_instruction() does outside delay slots and repeats
    info_.took_branch = jumped_;
    s_.pc = next_pc_;
  }
  if (&p == held_record_.get()) {
    hint_ = nullptr;  // not in the store: the record after it is no neighbour
    jump_from_ = nullptr;
  } else {
    set_hint(p, pc);
  }
  if (stop_ != StopReason::kNone) return stop_;
  return halted ? StopReason::kHalted : StopReason::kNone;
}

// Where execution goes next: a taken standard branch; the end of a delayed
// branch's three slots; the end of a repeat block (RE reached with RM set:
// RC -= 1, back to RS while RC >= 0, c30-facts.md §4.8); else PC + 1.
void Cpu::finish_instruction(uint32_t next_pc) {
  const uint32_t pc = info_.pc;
  info_.took_branch = jumped_;
  if (delay_slots_ > 0) {
    if (--delay_slots_ == 0 && delay_taken_) {
      next_pc = delay_target_;
      info_.took_branch = true;
      jumped_ = true;
    }
  }
  if (delay_armed_) {
    delay_slots_ = 3;
    delay_armed_ = false;
  }
  if (!jumped_ && (s_.st & st::kRM) && pc == s_.re) {
    s_.rc -= 1;
    if (static_cast<int32_t>(s_.rc) >= 0) {
      next_pc = s_.rs;
      info_.repeated = true;
      repeat_pending_ = true;
    } else {
      s_.st &= ~st::kRM;
      repeat_single_ = false;
    }
  }
  s_.pc = next_pc & kLow24;
}

}  // namespace c30::core
