// The TMS320C30 instruction table. Facts: c30-facts.md §4 (encodings, ✔ words
// produced by GNU as -m30), TI-UG chapter 13 (instruction pages), §5.3 (cycles).
//
// Reading a row: `match`/`mask` are the fixed bits; everything outside `mask`
// is an operand field named by the row's operand slots (TI written order) or
// its condition field. A bit that is neither fixed by the mask nor part of an
// operand does not exist: every bit of a C30 word is accounted for, and the
// fields TI shows as 0 (e.g. bits 15-5 of a register source) are checked by the
// decoder so that decode and encode are exact inverses.
#include "isa/instruction_table.hpp"

#include <array>
#include <initializer_list>

#include "arith/status.hpp"
#include "isa/text_util.hpp"

namespace c30::isa {
namespace {

using enum InstructionClass;
using enum TimingClass;
using enum Silicon;
using S = Semantics;
using namespace c30::st;

constexpr auto kAny = RegisterSet::kAny;
constexpr auto kExtended = RegisterSet::kExtended;
constexpr auto kAuxiliary = RegisterSet::kAuxiliary;
constexpr auto kR0R1 = RegisterSet::kR0R1;
constexpr auto kR2R3 = RegisterSet::kR2R3;
constexpr auto kSigned = ImmediateKind::kSigned;
constexpr auto kUnsigned = ImmediateKind::kUnsigned;
constexpr auto kShortFloat = ImmediateKind::kShortFloat;
constexpr auto kNever = FlagRule::kNever;
constexpr auto kWhenDstExtended = FlagRule::kWhenDstExtended;
constexpr auto kAlways = FlagRule::kAlways;

// ---- operand slots -------------------------------------------------------------------------

constexpr OperandSlot general(uint8_t allowed, RegisterSet regs, ImmediateKind imm, bool implicit_r0 = false) {
  return {SlotKind::kGeneralSource, {0, 16}, regs, allowed, imm, 0, 0, implicit_r0};
}
constexpr OperandSlot reg5(uint8_t lsb, RegisterSet regs) { return {SlotKind::kRegister, {lsb, 5}, regs}; }
constexpr OperandSlot reg_offset(uint8_t lsb, uint8_t width, RegisterSet regs) {
  return {SlotKind::kRegisterOffset, {lsb, width}, regs};
}
constexpr OperandSlot t_operand(uint8_t lsb, uint8_t selector_bit, RegisterSet regs) {
  return {SlotKind::kRegisterOrIndirect, {lsb, 8}, regs, 0, ImmediateKind::kNone, selector_bit};
}
constexpr OperandSlot indirect8(uint8_t lsb) { return {SlotKind::kIndirect, {lsb, 8}}; }
constexpr OperandSlot pc_relative(uint8_t pc_offset) {
  return {SlotKind::kPcRelative, {0, 16}, RegisterSet::kNone, 0, ImmediateKind::kNone, 0, pc_offset};
}

// G format (§4.1, §4.2): bits 22-21 select the mode of bits 15-0.
constexpr auto kSrcInt = general(modes::kAll, kAny, kSigned);         // integer source, signed imm16
constexpr auto kSrcUns = general(modes::kAll, kAny, kUnsigned);       // logical source, unsigned imm16
constexpr auto kSrcFlt = general(modes::kAll, kExtended, kShortFloat);  // float source: R0-R7 or short float
constexpr auto kMem = general(modes::kMemory, RegisterSet::kNone, ImmediateKind::kNone);          // direct or indirect only
constexpr auto kNopSrc = general(modes::kRegister | modes::kIndirect, kAny, ImmediateKind::kNone, true);  // NOP [src]
constexpr auto kRegInt = reg5(16, kAny);        // bits 20-16: any register
constexpr auto kRegFlt = reg5(16, kExtended);   // bits 20-16: R0-R7

// T format (§4.5): src2 = bits 7-0 (indirect if bit 22), src1 = bits 15-8 (indirect if bit 21).
constexpr auto kSrc2Int = t_operand(0, 22, kAny);
constexpr auto kSrc1Int = t_operand(8, 21, kAny);
constexpr auto kSrc2Flt = t_operand(0, 22, kExtended);
constexpr auto kSrc1Flt = t_operand(8, 21, kExtended);

// Parallel formats (§4.6): 3-bit R0-R7 fields, 8-bit indirect fields, 1-bit d1/d2.
constexpr auto kR24 = reg_offset(22, 3, kExtended);   // bits 24-22
constexpr auto kR19 = reg_offset(19, 3, kExtended);   // bits 21-19
constexpr auto kR16 = reg_offset(16, 3, kExtended);   // bits 18-16
constexpr auto kInd0 = indirect8(0);                  // bits 7-0
constexpr auto kInd8 = indirect8(8);                  // bits 15-8
constexpr auto kD1 = reg_offset(23, 1, kR0R1);        // bit 23: R0 / R1
constexpr auto kD2 = reg_offset(22, 1, kR2R3);        // bit 22: R2 / R3

// Program control (§4.7).
constexpr OperandSlot kAddr24{SlotKind::kAbsoluteAddress, {0, 24}};
constexpr auto kRel1 = pc_relative(1);               // standard: PC + 1 + disp
constexpr auto kRel3 = pc_relative(3);               // delayed:  PC + 3 + disp
constexpr auto kRegTarget = reg5(0, kAny);           // bits 4-0: branch to register
constexpr auto kArN = reg_offset(22, 3, kAuxiliary); // bits 24-22: DBcond's ARn
constexpr OperandSlot kTrapN{SlotKind::kTrapVector, {0, 5}};

constexpr SlotList ops(std::initializer_list<OperandSlot> slots) {
  SlotList list;
  for (const auto& slot : slots) list.slots[list.count++] = slot;
  list.first_half = list.count;
  return list;
}
// A parallel pair: the first instruction's operands, then the second's.
constexpr SlotList pair(SlotList first, SlotList second) {
  SlotList list = first;
  for (uint8_t i = 0; i < second.count; ++i) list.slots[list.count++] = second.slots[i];
  return list;
}
constexpr SlotList kNoOperands{};

// ---- ST flags written (TI-UG instruction pages; c30-facts.md §4.4 "Flags", §2.4, §2.5) ------
constexpr uint32_t kFlagsIntArith = kN | kZ | kV | kC | kUF | kLV;  // UF cleared, LV latched
constexpr uint32_t kFlagsIntNoC = kN | kZ | kV | kUF | kLV;         // ABSI, MPYI, FIX
constexpr uint32_t kFlagsLogic = kN | kZ | kV | kUF;                // V = UF = 0
constexpr uint32_t kFlagsShift = kN | kZ | kV | kC | kUF;           // C = last bit out, V = UF = 0
constexpr uint32_t kFlagsFloat = kN | kZ | kV | kUF | kLV | kLUF;
constexpr uint32_t kFlagsAbsF = kN | kZ | kV | kUF | kLV;           // UF = 0
constexpr uint32_t kFlagsRnd = kN | kV | kUF | kLV | kLUF;          // Z unaffected (docs/fidelity.md R2)
constexpr uint32_t kFlagsLoad = kN | kZ | kV | kUF;                 // V = UF = 0
constexpr uint32_t kNoFlags = 0;

constexpr uint8_t kNoCond = kNoConditionField;
constexpr uint8_t kCond16 = 16;   // bits 20-16: branches, calls, traps, returns (§4.7)
constexpr uint8_t kCond23 = 23;   // bits 27-23: LDFcond / LDIcond (§4.1)

// ---- the table ---------------------------------------------------------------------------------
// Masks: 0xFF800000 = bits 31-23 (G/T opcode); 0xFF9F0000 also fixes a zero/constant
// dst field; 0xFFE0FFFF fixes all but a register in 20-16; 0xFE000000 = parallel op
// (plus 0x00380000 / 0x00070000 for a parallel field the form does not use).
constexpr std::array kTable = std::to_array<InstructionRow>({
// mnemonic     parallel  aliases             match       mask        class                  operands                                          cond     flags           rule              semantics        timing              silicon
// ---- general 2-operand, bits 31-29 = 000 (§4.4) ----
{"ABSF",        "", "",                    0x00000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsAbsF,     kWhenDstExtended, S::kAbsF,        kSingleCycle,       kAnyC30},
{"ABSI",        "", "",                    0x00800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntNoC,   kWhenDstExtended, S::kAbsI,        kSingleCycle,       kAnyC30},
{"ADDC",        "", "",                    0x01000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kAddC,        kSingleCycle,       kAnyC30},
{"ADDF",        "", "",                    0x01800000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kWhenDstExtended, S::kAddF,        kSingleCycle,       kAnyC30},
{"ADDI",        "", "",                    0x02000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kAddI,        kSingleCycle,       kAnyC30},
{"AND",         "", "",                    0x02800000, 0xFF800000, kGeneral,              ops({kSrcUns, kRegInt}),                          kNoCond, kFlagsLogic,    kWhenDstExtended, S::kAnd,         kSingleCycle,       kAnyC30},
{"ANDN",        "", "",                    0x03000000, 0xFF800000, kGeneral,              ops({kSrcUns, kRegInt}),                          kNoCond, kFlagsLogic,    kWhenDstExtended, S::kAndN,        kSingleCycle,       kAnyC30},
{"ASH",         "", "",                    0x03800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsShift,    kWhenDstExtended, S::kAsh,         kSingleCycle,       kAnyC30},
{"CMPF",        "", "",                    0x04000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kAlways,          S::kCmpF,        kSingleCycle,       kAnyC30},
{"CMPI",        "", "",                    0x04800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kAlways,          S::kCmpI,        kSingleCycle,       kAnyC30},
{"FIX",         "", "",                    0x05000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegInt}),                          kNoCond, kFlagsIntNoC,   kWhenDstExtended, S::kFix,         kSingleCycle,       kAnyC30},
{"FLOAT",       "", "",                    0x05800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegFlt}),                          kNoCond, kFlagsLoad,     kWhenDstExtended, S::kFloat,       kSingleCycle,       kAnyC30},
{"IDLE",        "", "",                    0x06000000, 0xFFFFFFFF, kPowerControl,         kNoOperands,                                      kNoCond, kGIE,           kAlways,          S::kIdle,        kIdle,              kAnyC30},
{"IDLE2",       "", "",                    0x06000001, 0xFFFFFFFF, kPowerControl,         kNoOperands,                                      kNoCond, kGIE,           kAlways,          S::kIdle2,       kIdle,              kRev7},
{"LDE",         "", "",                    0x06800000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kNoFlags,       kNever,           S::kLdE,         kSingleCycle,       kAnyC30},
{"LDF",         "", "",                    0x07000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsLoad,     kWhenDstExtended, S::kLdF,         kSingleCycle,       kAnyC30},
{"LDFI",        "", "",                    0x07800000, 0xFF800000, kInterlocked,          ops({kMem, kRegFlt}),                             kNoCond, kFlagsLoad,     kWhenDstExtended, S::kLdFI,        kInterlockedLoad,   kAnyC30},
{"LDI",         "", "",                    0x08000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsLoad,     kWhenDstExtended, S::kLdI,         kSingleCycle,       kAnyC30},
{"LDII",        "", "",                    0x08800000, 0xFF800000, kInterlocked,          ops({kMem, kRegInt}),                             kNoCond, kFlagsLoad,     kWhenDstExtended, S::kLdII,        kInterlockedLoad,   kAnyC30},
{"LDM",         "", "",                    0x09000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kNoFlags,       kNever,           S::kLdM,         kSingleCycle,       kAnyC30},
{"LSH",         "", "",                    0x09800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsShift,    kWhenDstExtended, S::kLsh,         kSingleCycle,       kAnyC30},
{"MPYF",        "", "",                    0x0A000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kWhenDstExtended, S::kMpyF,        kSingleCycle,       kAnyC30},
{"MPYI",        "", "",                    0x0A800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntNoC,   kWhenDstExtended, S::kMpyI,        kSingleCycle,       kAnyC30},
{"NEGB",        "", "",                    0x0B000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kNegB,        kSingleCycle,       kAnyC30},
{"NEGF",        "", "",                    0x0B800000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kWhenDstExtended, S::kNegF,        kSingleCycle,       kAnyC30},
{"NEGI",        "", "",                    0x0C000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kNegI,        kSingleCycle,       kAnyC30},
{"NOP",         "", "",                    0x0C800000, 0xFF9F0000, kNop,                  ops({kNopSrc}),                                   kNoCond, kNoFlags,       kNever,           S::kNop,         kSingleCycle,       kAnyC30},
{"NORM",        "", "",                    0x0D000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kWhenDstExtended, S::kNorm,        kSingleCycle,       kAnyC30},
{"NOT",         "", "",                    0x0D800000, 0xFF800000, kGeneral,              ops({kSrcUns, kRegInt}),                          kNoCond, kFlagsLogic,    kWhenDstExtended, S::kNot,         kSingleCycle,       kAnyC30},
{"POP",         "", "",                    0x0E200000, 0xFFE0FFFF, kStack,                ops({kRegInt}),                                   kNoCond, kFlagsLoad,     kWhenDstExtended, S::kPop,         kSingleCycle,       kAnyC30},
{"POPF",        "", "",                    0x0EA00000, 0xFFE0FFFF, kStack,                ops({kRegFlt}),                                   kNoCond, kFlagsLoad,     kWhenDstExtended, S::kPopF,        kSingleCycle,       kAnyC30},
{"PUSH",        "", "",                    0x0F200000, 0xFFE0FFFF, kStack,                ops({kRegInt}),                                   kNoCond, kNoFlags,       kNever,           S::kPush,        kSingleCycle,       kAnyC30},
{"PUSHF",       "", "",                    0x0FA00000, 0xFFE0FFFF, kStack,                ops({kRegFlt}),                                   kNoCond, kNoFlags,       kNever,           S::kPushF,       kSingleCycle,       kAnyC30},
{"OR",          "", "",                    0x10000000, 0xFF800000, kGeneral,              ops({kSrcUns, kRegInt}),                          kNoCond, kFlagsLogic,    kWhenDstExtended, S::kOr,          kSingleCycle,       kAnyC30},
{"MAXSPEED",    "", "",                    0x10800000, 0xFFFFFFFF, kPowerControl,         kNoOperands,                                      kNoCond, kNoFlags,       kNever,           S::kMaxSpeed,    kSingleCycle,       kRev7},
{"LOPOWER",     "", "",                    0x10800001, 0xFFFFFFFF, kPowerControl,         kNoOperands,                                      kNoCond, kNoFlags,       kNever,           S::kLoPower,     kSingleCycle,       kRev7},
{"RND",         "", "",                    0x11000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsRnd,      kWhenDstExtended, S::kRnd,         kSingleCycle,       kAnyC30},
{"ROL",         "", "",                    0x11E00001, 0xFFE0FFFF, kRotate,               ops({kRegInt}),                                   kNoCond, kFlagsShift,    kWhenDstExtended, S::kRol,         kSingleCycle,       kAnyC30},
{"ROLC",        "", "",                    0x12600001, 0xFFE0FFFF, kRotate,               ops({kRegInt}),                                   kNoCond, kFlagsShift,    kWhenDstExtended, S::kRolC,        kSingleCycle,       kAnyC30},
{"ROR",         "", "",                    0x12E0FFFF, 0xFFE0FFFF, kRotate,               ops({kRegInt}),                                   kNoCond, kFlagsShift,    kWhenDstExtended, S::kRor,         kSingleCycle,       kAnyC30},
{"RORC",        "", "",                    0x1360FFFF, 0xFFE0FFFF, kRotate,               ops({kRegInt}),                                   kNoCond, kFlagsShift,    kWhenDstExtended, S::kRorC,        kSingleCycle,       kAnyC30},
{"RPTS",        "", "",                    0x139B0000, 0xFF9F0000, kRepeatSingle,         ops({kSrcUns}),                                   kNoCond, kRM,            kAlways,          S::kRptS,        kRepeatSetup,       kAnyC30},
{"STF",         "", "",                    0x14000000, 0xFF800000, kGeneral,              ops({kRegFlt, kMem}),                             kNoCond, kNoFlags,       kNever,           S::kStF,         kSingleCycle,       kAnyC30},
{"STFI",        "", "",                    0x14800000, 0xFF800000, kInterlocked,          ops({kRegFlt, kMem}),                             kNoCond, kNoFlags,       kNever,           S::kStFI,        kInterlockedStore,  kAnyC30},
{"STI",         "", "",                    0x15000000, 0xFF800000, kGeneral,              ops({kRegInt, kMem}),                             kNoCond, kNoFlags,       kNever,           S::kStI,         kSingleCycle,       kAnyC30},
{"STII",        "", "",                    0x15800000, 0xFF800000, kInterlocked,          ops({kRegInt, kMem}),                             kNoCond, kNoFlags,       kNever,           S::kStII,        kInterlockedStore,  kAnyC30},
{"SIGI",        "", "",                    0x16000000, 0xFFFFFFFF, kInterlocked,          kNoOperands,                                      kNoCond, kNoFlags,       kNever,           S::kSigI,        kInterlockedSignal, kAnyC30},
{"SUBB",        "", "",                    0x16800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kSubB,        kSingleCycle,       kAnyC30},
{"SUBC",        "", "",                    0x17000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kNoFlags,       kNever,           S::kSubC,        kSingleCycle,       kAnyC30},
{"SUBF",        "", "",                    0x17800000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kWhenDstExtended, S::kSubF,        kSingleCycle,       kAnyC30},
{"SUBI",        "", "",                    0x18000000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kSubI,        kSingleCycle,       kAnyC30},
{"SUBRB",       "", "",                    0x18800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kSubRB,       kSingleCycle,       kAnyC30},
{"SUBRF",       "", "",                    0x19000000, 0xFF800000, kGeneral,              ops({kSrcFlt, kRegFlt}),                          kNoCond, kFlagsFloat,    kWhenDstExtended, S::kSubRF,       kSingleCycle,       kAnyC30},
{"SUBRI",       "", "",                    0x19800000, 0xFF800000, kGeneral,              ops({kSrcInt, kRegInt}),                          kNoCond, kFlagsIntArith, kWhenDstExtended, S::kSubRI,       kSingleCycle,       kAnyC30},
{"TSTB",        "", "",                    0x1A000000, 0xFF800000, kGeneral,              ops({kSrcUns, kRegInt}),                          kNoCond, kFlagsLogic,    kAlways,          S::kTstB,        kSingleCycle,       kAnyC30},
{"XOR",         "", "",                    0x1A800000, 0xFF800000, kGeneral,              ops({kSrcUns, kRegInt}),                          kNoCond, kFlagsLogic,    kWhenDstExtended, S::kXor,         kSingleCycle,       kAnyC30},
{"IACK",        "", "",                    0x1B000000, 0xFF9F0000, kInterruptAcknowledge, ops({kMem}),                                      kNoCond, kNoFlags,       kNever,           S::kIack,        kSingleCycle,       kAnyC30},
// ---- three-operand, bits 31-29 = 001, T in 22-21 (§4.5); written src2, src1, dst ----
{"ADDC3",       "", "ADDC",                0x20000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsIntArith, kWhenDstExtended, S::kAddC3,       kSingleCycle,       kAnyC30},
{"ADDF3",       "", "ADDF",                0x20800000, 0xFF800000, kThreeOperand,         ops({kSrc2Flt, kSrc1Flt, kRegFlt}),               kNoCond, kFlagsFloat,    kWhenDstExtended, S::kAddF3,       kSingleCycle,       kAnyC30},
{"ADDI3",       "", "ADDI",                0x21000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsIntArith, kWhenDstExtended, S::kAddI3,       kSingleCycle,       kAnyC30},
{"AND3",        "", "AND",                 0x21800000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsLogic,    kWhenDstExtended, S::kAnd3,        kSingleCycle,       kAnyC30},
{"ANDN3",       "", "ANDN",                0x22000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsLogic,    kWhenDstExtended, S::kAndN3,       kSingleCycle,       kAnyC30},
{"ASH3",        "", "ASH",                 0x22800000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsShift,    kWhenDstExtended, S::kAsh3,        kSingleCycle,       kAnyC30},
{"CMPF3",       "", "CMPF",                0x23000000, 0xFF9F0000, kThreeOperand,         ops({kSrc2Flt, kSrc1Flt}),                        kNoCond, kFlagsFloat,    kAlways,          S::kCmpF3,       kSingleCycle,       kAnyC30},
{"CMPI3",       "", "CMPI",                0x23800000, 0xFF9F0000, kThreeOperand,         ops({kSrc2Int, kSrc1Int}),                        kNoCond, kFlagsIntArith, kAlways,          S::kCmpI3,       kSingleCycle,       kAnyC30},
{"LSH3",        "", "LSH",                 0x24000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsShift,    kWhenDstExtended, S::kLsh3,        kSingleCycle,       kAnyC30},
{"MPYF3",       "", "MPYF",                0x24800000, 0xFF800000, kThreeOperand,         ops({kSrc2Flt, kSrc1Flt, kRegFlt}),               kNoCond, kFlagsFloat,    kWhenDstExtended, S::kMpyF3,       kSingleCycle,       kAnyC30},
{"MPYI3",       "", "MPYI",                0x25000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsIntNoC,   kWhenDstExtended, S::kMpyI3,       kSingleCycle,       kAnyC30},
{"OR3",         "", "OR",                  0x25800000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsLogic,    kWhenDstExtended, S::kOr3,         kSingleCycle,       kAnyC30},
{"SUBB3",       "", "SUBB",                0x26000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsIntArith, kWhenDstExtended, S::kSubB3,       kSingleCycle,       kAnyC30},
{"SUBF3",       "", "SUBF",                0x26800000, 0xFF800000, kThreeOperand,         ops({kSrc2Flt, kSrc1Flt, kRegFlt}),               kNoCond, kFlagsFloat,    kWhenDstExtended, S::kSubF3,       kSingleCycle,       kAnyC30},
{"SUBI3",       "", "SUBI",                0x27000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsIntArith, kWhenDstExtended, S::kSubI3,       kSingleCycle,       kAnyC30},
{"TSTB3",       "", "TSTB",                0x27800000, 0xFF9F0000, kThreeOperand,         ops({kSrc2Int, kSrc1Int}),                        kNoCond, kFlagsLogic,    kAlways,          S::kTstB3,       kSingleCycle,       kAnyC30},
{"XOR3",        "", "XOR",                 0x28000000, 0xFF800000, kThreeOperand,         ops({kSrc2Int, kSrc1Int, kRegInt}),               kNoCond, kFlagsLogic,    kWhenDstExtended, S::kXor3,        kSingleCycle,       kAnyC30},
// ---- multiply || add/subtract, bits 31-30 = 10, P in 25-24 (§4.6.1) ----
// P = 00: MPY src4,src3,d1 || ADD src2,src1,d2     P = 01: MPY src3,src1,d1 || ADD src2,src4,d2
// P = 10: MPY src2,src1,d1 || ADD src4,src3,d2     P = 11: MPY src3,src1,d1 || ADD src4,src2,d2
{"MPYF3", "ADDF3", "MPYF||ADDF MPYF3||ADDF MPYF||ADDF3", 0x80000000, 0xFF000000, kParallelMultiply, pair(ops({kInd0, kInd8, kD1}), ops({kR16, kR19, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3AddF3, kSingleCycle, kAnyC30},
{"MPYF3", "ADDF3", "MPYF||ADDF MPYF3||ADDF MPYF||ADDF3", 0x81000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kR16, kInd0, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3AddF3, kSingleCycle, kAnyC30},
{"MPYF3", "ADDF3", "MPYF||ADDF MPYF3||ADDF MPYF||ADDF3", 0x82000000, 0xFF000000, kParallelMultiply, pair(ops({kR16, kR19, kD1}), ops({kInd0, kInd8, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3AddF3, kSingleCycle, kAnyC30},
{"MPYF3", "ADDF3", "MPYF||ADDF MPYF3||ADDF MPYF||ADDF3", 0x83000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kInd0, kR16, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3AddF3, kSingleCycle, kAnyC30},
{"MPYF3", "SUBF3", "MPYF||SUBF MPYF3||SUBF MPYF||SUBF3", 0x84000000, 0xFF000000, kParallelMultiply, pair(ops({kInd0, kInd8, kD1}), ops({kR16, kR19, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3SubF3, kSingleCycle, kAnyC30},
{"MPYF3", "SUBF3", "MPYF||SUBF MPYF3||SUBF MPYF||SUBF3", 0x85000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kR16, kInd0, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3SubF3, kSingleCycle, kAnyC30},
{"MPYF3", "SUBF3", "MPYF||SUBF MPYF3||SUBF MPYF||SUBF3", 0x86000000, 0xFF000000, kParallelMultiply, pair(ops({kR16, kR19, kD1}), ops({kInd0, kInd8, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3SubF3, kSingleCycle, kAnyC30},
{"MPYF3", "SUBF3", "MPYF||SUBF MPYF3||SUBF MPYF||SUBF3", 0x87000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kInd0, kR16, kD2})), kNoCond, kFlagsFloat, kAlways, S::kMpyF3SubF3, kSingleCycle, kAnyC30},
{"MPYI3", "ADDI3", "MPYI||ADDI MPYI3||ADDI MPYI||ADDI3", 0x88000000, 0xFF000000, kParallelMultiply, pair(ops({kInd0, kInd8, kD1}), ops({kR16, kR19, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3AddI3, kSingleCycle, kAnyC30},
{"MPYI3", "ADDI3", "MPYI||ADDI MPYI3||ADDI MPYI||ADDI3", 0x89000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kR16, kInd0, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3AddI3, kSingleCycle, kAnyC30},
{"MPYI3", "ADDI3", "MPYI||ADDI MPYI3||ADDI MPYI||ADDI3", 0x8A000000, 0xFF000000, kParallelMultiply, pair(ops({kR16, kR19, kD1}), ops({kInd0, kInd8, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3AddI3, kSingleCycle, kAnyC30},
{"MPYI3", "ADDI3", "MPYI||ADDI MPYI3||ADDI MPYI||ADDI3", 0x8B000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kInd0, kR16, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3AddI3, kSingleCycle, kAnyC30},
{"MPYI3", "SUBI3", "MPYI||SUBI MPYI3||SUBI MPYI||SUBI3", 0x8C000000, 0xFF000000, kParallelMultiply, pair(ops({kInd0, kInd8, kD1}), ops({kR16, kR19, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3SubI3, kSingleCycle, kAnyC30},
{"MPYI3", "SUBI3", "MPYI||SUBI MPYI3||SUBI MPYI||SUBI3", 0x8D000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kR16, kInd0, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3SubI3, kSingleCycle, kAnyC30},
{"MPYI3", "SUBI3", "MPYI||SUBI MPYI3||SUBI MPYI||SUBI3", 0x8E000000, 0xFF000000, kParallelMultiply, pair(ops({kR16, kR19, kD1}), ops({kInd0, kInd8, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3SubI3, kSingleCycle, kAnyC30},
{"MPYI3", "SUBI3", "MPYI||SUBI MPYI3||SUBI MPYI||SUBI3", 0x8F000000, 0xFF000000, kParallelMultiply, pair(ops({kInd8, kR19, kD1}), ops({kInd0, kR16, kD2})), kNoCond, kFlagsIntNoC, kAlways, S::kMpyI3SubI3, kSingleCycle, kAnyC30},
// ---- op || store, load || load, store || store, bits 31-30 = 11, op in 29-25 (§4.6.2) ----
// fields: d1 = 24-22 (kR24), s1 = 21-19 (kR19), s3 = 18-16 (kR16), D2 = 15-8 (kInd8), S2 = 7-0 (kInd0)
{"STF",   "STF",   "",                     0xC0000000, 0xFE380000, kParallelStoreStore, pair(ops({kR24, kInd0}), ops({kR16, kInd8})),             kNoCond, kNoFlags,       kNever,           S::kStFStF,      kSingleCycle,       kAnyC30},
{"STI",   "STI",   "",                     0xC2000000, 0xFE380000, kParallelStoreStore, pair(ops({kR24, kInd0}), ops({kR16, kInd8})),             kNoCond, kNoFlags,       kNever,           S::kStIStI,      kSingleCycle,       kAnyC30},
{"LDF",   "LDF",   "",                     0xC4000000, 0xFE070000, kParallelLoadLoad,   pair(ops({kInd0, kR24}), ops({kInd8, kR19})),             kNoCond, kNoFlags,       kNever,           S::kLdFLdF,      kSingleCycle,       kAnyC30},
{"LDI",   "LDI",   "",                     0xC6000000, 0xFE070000, kParallelLoadLoad,   pair(ops({kInd0, kR24}), ops({kInd8, kR19})),             kNoCond, kNoFlags,       kNever,           S::kLdILdI,      kSingleCycle,       kAnyC30},
{"ABSF",  "STF",   "",                     0xC8000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsAbsF,     kAlways,          S::kAbsFStF,     kSingleCycle,       kAnyC30},
{"ABSI",  "STI",   "",                     0xCA000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsIntNoC,   kAlways,          S::kAbsIStI,     kSingleCycle,       kAnyC30},
{"ADDF3", "STF",   "ADDF||STF",            0xCC000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsFloat,    kAlways,          S::kAddF3StF,    kSingleCycle,       kAnyC30},
{"ADDI3", "STI",   "ADDI||STI",            0xCE000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsIntArith, kAlways,          S::kAddI3StI,    kSingleCycle,       kAnyC30},
{"AND3",  "STI",   "AND||STI",             0xD0000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsLogic,    kAlways,          S::kAnd3StI,     kSingleCycle,       kAnyC30},
{"ASH3",  "STI",   "ASH||STI",             0xD2000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsShift,    kAlways,          S::kAsh3StI,     kSingleCycle,       kAnyC30},
{"FIX",   "STI",   "",                     0xD4000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsIntNoC,   kAlways,          S::kFixStI,      kSingleCycle,       kAnyC30},
{"FLOAT", "STF",   "",                     0xD6000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsLoad,     kAlways,          S::kFloatStF,    kSingleCycle,       kAnyC30},
{"LDF",   "STF",   "",                     0xD8000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsLoad,     kAlways,          S::kLdFStF,      kSingleCycle,       kAnyC30},
{"LDI",   "STI",   "",                     0xDA000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsLoad,     kAlways,          S::kLdIStI,      kSingleCycle,       kAnyC30},
{"LSH3",  "STI",   "LSH||STI",             0xDC000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsShift,    kAlways,          S::kLsh3StI,     kSingleCycle,       kAnyC30},
{"MPYF3", "STF",   "MPYF||STF",            0xDE000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsFloat,    kAlways,          S::kMpyF3StF,    kSingleCycle,       kAnyC30},
{"MPYI3", "STI",   "MPYI||STI",            0xE0000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsIntNoC,   kAlways,          S::kMpyI3StI,    kSingleCycle,       kAnyC30},
{"NEGF",  "STF",   "",                     0xE2000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsFloat,    kAlways,          S::kNegFStF,     kSingleCycle,       kAnyC30},
{"NEGI",  "STI",   "",                     0xE4000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsIntArith, kAlways,          S::kNegIStI,     kSingleCycle,       kAnyC30},
{"NOT",   "STI",   "",                     0xE6000000, 0xFE380000, kParallelOpStore,    pair(ops({kInd0, kR24}), ops({kR16, kInd8})),             kNoCond, kFlagsLogic,    kAlways,          S::kNotStI,      kSingleCycle,       kAnyC30},
{"OR3",   "STI",   "OR||STI",              0xE8000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsLogic,    kAlways,          S::kOr3StI,      kSingleCycle,       kAnyC30},
{"SUBF3", "STF",   "SUBF||STF",            0xEA000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsFloat,    kAlways,          S::kSubF3StF,    kSingleCycle,       kAnyC30},
{"SUBI3", "STI",   "SUBI||STI",            0xEC000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsIntArith, kAlways,          S::kSubI3StI,    kSingleCycle,       kAnyC30},
{"XOR3",  "STI",   "XOR||STI",             0xEE000000, 0xFE000000, kParallelOpStore,    pair(ops({kR19, kInd0, kR24}), ops({kR16, kInd8})),       kNoCond, kFlagsLogic,    kAlways,          S::kXor3StI,     kSingleCycle,       kAnyC30},
// ---- conditional loads, bits 31-29 = 010, cond in 27-23 (§4.1); flags unchanged (§4.4 LDP) ----
{"LDF<c>",      "", "",                    0x40000000, 0xF0000000, kConditionalLoad,      ops({kSrcFlt, kRegFlt}),                          kCond23, kNoFlags,       kNever,           S::kLdFCond,     kSingleCycle,       kAnyC30},
{"LDI<c>",      "", "",                    0x50000000, 0xF0000000, kConditionalLoad,      ops({kSrcInt, kRegInt}),                          kCond23, kNoFlags,       kNever,           S::kLdICond,     kSingleCycle,       kAnyC30},
// ---- absolute branches, call, block repeat, SWI (§4.7, §4.8) ----
{"BR",          "", "",                    0x60000000, 0xFF000000, kAbsoluteBranch,       ops({kAddr24}),                                   kNoCond, kNoFlags,       kNever,           S::kBr,          kStandardBranch,    kAnyC30},
{"BRD",         "", "",                    0x61000000, 0xFF000000, kAbsoluteBranch,       ops({kAddr24}),                                   kNoCond, kNoFlags,       kNever,           S::kBrD,         kDelayedBranch,     kAnyC30},
{"CALL",        "", "",                    0x62000000, 0xFF000000, kAbsoluteBranch,       ops({kAddr24}),                                   kNoCond, kNoFlags,       kNever,           S::kCall,        kStandardBranch,    kAnyC30},
{"RPTB",        "", "",                    0x64000000, 0xFF000000, kAbsoluteBranch,       ops({kAddr24}),                                   kNoCond, kRM,            kAlways,          S::kRptB,        kRepeatSetup,       kAnyC30},
{"SWI",         "", "",                    0x66000000, 0xFFFFFFFF, kSoftwareInterrupt,    kNoOperands,                                      kNoCond, kNoFlags,       kNever,           S::kSwi,         kSoftwareInterruptEntry, kAnyC30},
// ---- conditional branches: bit 25 = PC-relative, bit 21 = delayed, cond in 20-16 (§4.7) ----
{"B<c>",        "", "B",                   0x68000000, 0xFFE0FFE0, kConditionalBranch,    ops({kRegTarget}),                                kCond16, kNoFlags,       kNever,           S::kBCondReg,    kStandardBranch,    kAnyC30},
{"B<c>",        "", "B",                   0x6A000000, 0xFFE00000, kConditionalBranch,    ops({kRel1}),                                     kCond16, kNoFlags,       kNever,           S::kBCondRel,    kStandardBranch,    kAnyC30},
{"B<c>D",       "", "BD",                  0x68200000, 0xFFE0FFE0, kConditionalBranch,    ops({kRegTarget}),                                kCond16, kNoFlags,       kNever,           S::kBCondDReg,   kDelayedBranch,     kAnyC30},
{"B<c>D",       "", "BD",                  0x6A200000, 0xFFE00000, kConditionalBranch,    ops({kRel3}),                                     kCond16, kNoFlags,       kNever,           S::kBCondDRel,   kDelayedBranch,     kAnyC30},
{"DB<c>",       "", "DB",                  0x6C000000, 0xFE20FFE0, kDecrementBranch,      ops({kArN, kRegTarget}),                          kCond16, kNoFlags,       kNever,           S::kDbCondReg,   kStandardBranch,    kAnyC30},
{"DB<c>",       "", "DB",                  0x6E000000, 0xFE200000, kDecrementBranch,      ops({kArN, kRel1}),                               kCond16, kNoFlags,       kNever,           S::kDbCondRel,   kStandardBranch,    kAnyC30},
{"DB<c>D",      "", "DBD",                 0x6C200000, 0xFE20FFE0, kDecrementBranch,      ops({kArN, kRegTarget}),                          kCond16, kNoFlags,       kNever,           S::kDbCondDReg,  kDelayedBranch,     kAnyC30},
{"DB<c>D",      "", "DBD",                 0x6E200000, 0xFE200000, kDecrementBranch,      ops({kArN, kRel3}),                               kCond16, kNoFlags,       kNever,           S::kDbCondDRel,  kDelayedBranch,     kAnyC30},
{"CALL<c>",     "", "",                    0x70000000, 0xFFE0FFE0, kConditionalCall,      ops({kRegTarget}),                                kCond16, kNoFlags,       kNever,           S::kCallCondReg, kStandardBranch,    kAnyC30},
{"CALL<c>",     "", "",                    0x72000000, 0xFFE00000, kConditionalCall,      ops({kRel1}),                                     kCond16, kNoFlags,       kNever,           S::kCallCondRel, kStandardBranch,    kAnyC30},
{"TRAP<c>",     "", "TRAP",                0x74000020, 0xFFE0FFE0, kConditionalTrap,      ops({kTrapN}),                                    kCond16, kGIE,           kAlways,          S::kTrapCond,    kTrap,              kAnyC30},
{"RETI<c>",     "", "RETI",                0x78000000, 0xFFE0FFFF, kConditionalReturn,    kNoOperands,                                      kCond16, kGIE,           kAlways,          S::kRetICond,    kStandardBranch,    kAnyC30},
{"RETS<c>",     "", "RETS",                0x78800000, 0xFFE0FFFF, kConditionalReturn,    kNoOperands,                                      kCond16, kNoFlags,       kNever,           S::kRetSCond,    kStandardBranch,    kAnyC30},
});

// LDP (§4.4 ✔ `ldp 0x80` = 0x50700080): LDIU imm16, DP — a spelling, not a row.
constexpr std::array<PseudoInstruction, 1> kPseudoInstructions = {{
    {"LDP", S::kLdICond, 0x00, reg::kDP,
     "LDIU page, DP; GNU as keeps the operand's address bits 23-16 (R_PARTMS8) and rejects a 24-bit constant"},
}};

// Semantics keys follow the table order (semantics.hpp); checked here once.
static_assert([] {
  std::size_t key = 0;
  for (std::size_t i = 0; i < kTable.size(); ++i) {
    const auto k = static_cast<std::size_t>(kTable[i].semantics);
    if (k != key && k != key + 1) return false;
    key = k;
  }
  return key + 1 == kSemanticsCount;
}(), "rows must list semantics keys in enum order, each at least once");

}  // namespace

std::span<const InstructionRow> instruction_table() { return kTable; }

std::size_t row_index(const InstructionRow& row) { return static_cast<std::size_t>(&row - kTable.data()); }

std::span<const PseudoInstruction> pseudo_instructions() { return kPseudoInstructions; }

}  // namespace c30::isa
