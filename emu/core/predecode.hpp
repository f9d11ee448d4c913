// The predecoded instruction store: each program word is decoded once into a
// record that holds its handler, its condition, and every operand the
// handler can read without the bus (registers, immediates) as a pointer to
// the value, so executing it needs no table lookups.
//
// Validity: a record keeps the word it was decoded from and, for plain
// memory (internal RAM, ROM, external memory without a device), a pointer to
// the word's storage. A record is used only while that storage still holds
// the same word, so a write by the CPU, the DMA, the loader or a debugger
// (self-modifying code, overlays) is seen at the next fetch without any
// invalidation hook. Words fetched through a device are read through the bus
// at every fetch and compared. The store is cleared when the bus's device map
// changes or the decode options do.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "arith/formats.hpp"
#include "core/bus.hpp"
#include "isa/conditions.hpp"
#include "isa/decoder.hpp"
#include "isa/indirect_modes.hpp"

namespace c30::core {

class ExecContext;
using Handler = void (*)(ExecContext&);

struct Predecoded {
  Predecoded() = default;
  Predecoded(const Predecoded&) = delete;  // operand pointers may point into the record itself
  Predecoded& operator=(const Predecoded&) = delete;

  const uint32_t* source = nullptr;  // the word's storage; nullptr: fetched through the bus
  uint32_t word = 0;                 // the word decoded
  bool filled = false;
  // Cpu::run_fast may execute it directly: legal, and not an instruction the
  // full step treats specially (interlocked, IDLE, SWI).
  bool fast = false;
  bool has_memory = false;  // a direct or indirect operand: the decode stage forms addresses
  bool may_halt = false;    // BR / unconditional Bcond: a branch to itself halts with GIE = 0
  bool single_cycle = false;
  bool runs_plain = false;  // fast and single_cycle: run_batch's plain runs execute it directly
  uint8_t base_cycles = 1;
  isa::FlagRule flag_rule = isa::FlagRule::kNever;
  Handler handler = nullptr;
  const isa::ConditionRow* condition = nullptr;  // nullptr for a reserved code
  // Registers the decode stage addresses with (DP, ARn, IR0/IR1/BK; SP for
  // PUSH(F), POP(F) and CALL): static per word.
  uint32_t address_registers = 0;
  // Integer / float source values of register and immediate operands
  // (nullptr: a memory operand, read through the CPU).
  std::array<const uint32_t*, isa::kMaxOperands> int_source{};
  std::array<const Extended*, isa::kMaxOperands> float_source{};
  // The memory operands in slot order. `form` picks the decode-stage address
  // computation: the displacement modes with their signed step precomputed,
  // everything else (IR0/IR1 index, circular, bit-reversed) the general one.
  enum class AddressForm : uint8_t { kDirect, kPlain, kOffset, kPreModify, kPostModify, kGeneral };
  struct MemoryOperand {
    uint8_t slot = 0;
    AddressForm form = AddressForm::kDirect;
    uint8_t ar = 0;
    int32_t step = 0;
    // The displacement forms (kPlain, kOffset, kPre/PostModify) as two steps,
    // so the decode stage forms them alike without a branch: the address is
    // ARn + address_step, ARn becomes ARn + ar_step (24-bit arithmetic).
    uint32_t address_step = 0;
    uint32_t ar_step = 0;
    const isa::IndirectModeRow* mode = nullptr;
  };
  std::array<MemoryOperand, isa::kMaxOperands> memory{};
  uint8_t memory_count = 0;
  // Indices into `memory` of the operands whose AR update is written, in the
  // order written (the winner of two updates of one ARn last: docs/fidelity.md G2).
  std::array<uint8_t, 2> update_order{};
  uint8_t update_count = 0;
  // No ARn is both updated by one operand and used by another (the usual
  // case): the updates may be written as each address is formed.
  bool independent_updates = true;
  uint32_t decode_write_mask = 0;  // the ARs (and the SP of PUSH/POP/CALL) the decode stage writes (StepInfo::decode_writes), in either order
  std::array<uint32_t, isa::kMaxOperands> immediate_int{};
  std::array<Extended, isa::kMaxOperands> immediate_float{};
  isa::DecodedInstruction decoded{};
  // How fetching this word is timed (the cycle model's resource and wait
  // states), valid while the bus's timing_version() is `fetch_version`.
  mutable Access fetch_where{};
  mutable uint32_t fetch_version = 0;
  // TimingKey::word_head() of this record with fetch_where, kWordHeadKnown
  // set (timing_memo.hpp); valid with fetch_where. (Cpu::fill() makes both
  // stale: the word's timing class is part of it.)
  mutable uint64_t key_word_head = 0;
  // The record execution went to last time from here when it did not go on
  // in sequence (a taken branch's target), and its address: a hint the CPU
  // checks like any record before use (Cpu::set_hint).
  mutable const Predecoded* jump_hint = nullptr;
  mutable uint32_t jump_hint_pc = 0;
};

// Records by 24-bit address, in pages allocated on the first fetch. A page
// holds 1K records (~512 KB) and one more, never filled, after its last: the
// sentinel that ends a run of neighbours (Cpu::sequential_neighbour). At most
// kMaxPages are kept (128K words of code, far more than a C30 program has), so
// a program running wild through memory cannot take gigabytes: the CPU clears
// the store when it is full (Cpu::record_at).
class PredecodeStore {
 public:
  static constexpr uint32_t kPageBits = 10;
  static constexpr size_t kMaxPages = 128;

  PredecodeStore() : pages_(1u << (24 - kPageBits)) {}

  // The record if its page exists (the common case), else nullptr.
  Predecoded* existing(uint32_t address) {
    Page* page = pages_[(address & 0xFFFFFFu) >> kPageBits].get();
    return page ? &(*page)[address & ((1u << kPageBits) - 1)] : nullptr;
  }
  bool full() const { return allocated_ >= kMaxPages; }
  Predecoded& at(uint32_t address) {
    std::unique_ptr<Page>& page = pages_[(address & 0xFFFFFFu) >> kPageBits];
    if (!page) {
      page = std::make_unique<Page>();
      ++allocated_;
    }
    return (*page)[address & ((1u << kPageBits) - 1)];
  }
  void clear() {
    for (auto& p : pages_) p.reset();
    allocated_ = 0;
  }
  size_t pages() const { return allocated_; }

 private:
  using Page = std::array<Predecoded, (1u << kPageBits) + 1>;  // + the sentinel
  std::vector<std::unique_ptr<Page>> pages_;
  size_t allocated_ = 0;
};

}  // namespace c30::core
