// The shape of one row of the instruction table (instruction_table.cpp).
//
// A row describes one instruction form: its fixed bits (match under mask), its
// operands in TI's written order (each an OperandSlot naming its bit field and
// what it may hold), the condition field if any, the ST flags it writes, the
// semantics key the emulator dispatches on and the timing class the cycle
// model charges. Decoder, encoder and disassembler read only these rows.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "isa/bits.hpp"
#include "isa/registers.hpp"
#include "isa/semantics.hpp"
#include "isa/timing.hpp"

namespace c30::isa {

// Instruction classes (c30-facts.md §4.1, §4.4-§4.9).
enum class InstructionClass : uint8_t {
  kGeneral,              // G format: op src, dst (incl. loads/stores, LDE/LDM, RND, NORM...)  §4.4
  kThreeOperand,         // T format: op3 src2, src1, dst                                      §4.5
  kParallelMultiply,     // MPYx3 || ADDx3/SUBx3                                               §4.6.1
  kParallelOpStore,      // op || STF/STI                                                      §4.6.2
  kParallelLoadLoad,     // LDF || LDF, LDI || LDI                                             §4.6.2
  kParallelStoreStore,   // STF || STF, STI || STI                                             §4.6.2
  kConditionalLoad,      // LDFcond, LDIcond                                                   §4.1
  kConditionalBranch,    // Bcond, BcondD                                                      §4.7
  kDecrementBranch,      // DBcond, DBcondD                                                    §4.7
  kConditionalCall,      // CALLcond                                                           §4.7
  kConditionalTrap,      // TRAPcond                                                           §4.7
  kConditionalReturn,    // RETIcond, RETScond                                                 §4.7
  kAbsoluteBranch,       // BR, BRD, CALL, RPTB (24-bit absolute address)                      §4.7
  kRepeatSingle,         // RPTS                                                               §4.8
  kPowerControl,         // IDLE, IDLE2, LOPOWER, MAXSPEED                                     §4.4
  kSoftwareInterrupt,    // SWI                                                                §4.7
  kInterruptAcknowledge, // IACK                                                               §4.4
  kNop,                  // NOP                                                                §4.4
  kStack,                // PUSH, PUSHF, POP, POPF                                             §4.4
  kRotate,               // ROL, ROLC, ROR, RORC                                               §4.4
  kInterlocked,          // LDFI, LDII, STFI, STII, SIGI                                       §4.9
};

// Where an operand lives in the word and how it is read.
enum class SlotKind : uint8_t {
  kGeneralSource,    // G field (bits 22-21) selects register / direct / indirect / immediate in bits 15-0
  kRegister,         // a 5-bit register number in `field`
  kRegisterOffset,   // a 1- or 3-bit field added to the first register of `registers` (R0, R2, AR0)
  kRegisterOrIndirect, // an 8-bit T-format field; bit `selector_bit` = 1 means indirect
  kIndirect,         // an 8-bit indirect field (mod in 7-3, ARn in 2-0), displacement implied 1
  kAbsoluteAddress,  // bits 23-0
  kPcRelative,       // signed 16-bit displacement from PC + `pc_offset`
  kTrapVector,       // bits 4-0: trap number N (vector at 0x20 + N)
};

// Interpretation of a 16-bit immediate (c30-facts.md §4.2 "Immediate").
enum class ImmediateKind : uint8_t { kNone, kSigned, kUnsigned, kShortFloat };

// Addressing modes allowed in a G-format source (bit set; value = the G code).
namespace modes {
inline constexpr uint8_t kRegister = 1u << 0;   // G = 00
inline constexpr uint8_t kDirect = 1u << 1;     // G = 01
inline constexpr uint8_t kIndirect = 1u << 2;   // G = 10
inline constexpr uint8_t kImmediate = 1u << 3;  // G = 11
inline constexpr uint8_t kAll = kRegister | kDirect | kIndirect | kImmediate;
inline constexpr uint8_t kMemory = kDirect | kIndirect;
}  // namespace modes

struct OperandSlot {
  SlotKind kind = SlotKind::kRegister;
  BitField field{};                       // the operand's bits (for kGeneralSource: bits 15-0)
  RegisterSet registers = RegisterSet::kNone;  // registers allowed in register mode
  uint8_t modes = 0;                      // kGeneralSource: allowed G modes (modes::)
  ImmediateKind immediate = ImmediateKind::kNone;
  uint8_t selector_bit = 0;               // kRegisterOrIndirect: the T bit of this operand
  uint8_t pc_offset = 0;                  // kPcRelative: 1 (standard) or 3 (delayed)
  bool implicit_r0 = false;               // NOP: register R0 is written as no operand at all
};

inline constexpr std::size_t kMaxOperands = 6;   // MPY||ADD: 3 + 3
inline constexpr uint8_t kNoConditionField = 0xFF;

// The operand list of a row, in TI written order; for parallel rows the first
// `first_half` slots belong to the instruction written first.
struct SlotList {
  std::array<OperandSlot, kMaxOperands> slots{};
  uint8_t count = 0;
  uint8_t first_half = 0;

  constexpr std::span<const OperandSlot> all() const { return {slots.data(), count}; }
};

// How the ST condition flags are affected (c30-facts.md §1.2, TI-UG 13-28).
enum class FlagRule : uint8_t {
  kNever,             // no ST bit changes
  kWhenDstExtended,   // `flags` are written only when the destination is R0-R7
  kAlways,            // compares/tests and control bits (RM, GIE): always
};

// Silicon needed: some instructions exist only on later C30 revisions (§4.4).
enum class Silicon : uint8_t {
  kAnyC30,     // every TMS320C30
  kRev7,       // C30 silicon revision >= 7.0 (GNU as: -mrev=7, -midle2, -mlowpower)
};

struct InstructionRow {
  std::string_view mnemonic;           // TI spelling; "<c>" marks where the condition goes
  std::string_view parallel_mnemonic;  // second instruction of a parallel pair, else ""
  std::string_view aliases;            // other spellings (space-separated; "A||B" for pairs)
  uint32_t match = 0;                  // fixed bits ...
  uint32_t mask = 0;                   // ... and which bits are fixed
  InstructionClass klass = InstructionClass::kGeneral;
  SlotList operands{};
  uint8_t condition_lsb = kNoConditionField;  // 5-bit condition field, or kNoConditionField
  uint32_t flags = 0;                  // ST bits possibly written (arith/status.hpp masks)
  FlagRule flag_rule = FlagRule::kNever;
  Semantics semantics{};
  TimingClass timing = TimingClass::kSingleCycle;
  Silicon silicon = Silicon::kAnyC30;

  constexpr bool has_condition() const { return condition_lsb != kNoConditionField; }
  constexpr bool is_parallel() const { return !parallel_mnemonic.empty(); }
  constexpr bool matches(uint32_t word) const { return (word & mask) == match; }
};

std::string_view instruction_class_name(InstructionClass klass);

}  // namespace c30::isa
