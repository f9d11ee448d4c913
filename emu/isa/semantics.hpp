// Semantics keys: the name an emulator attaches its handler to. Every row of
// the instruction table carries exactly one key; every key belongs to exactly
// one row, except the four MPY||ADD/SUB keys, each shared by the four operand
// routings P = 00..11 of its group (c30-facts.md §4.6.1) — the routing is
// data in the row's operand slots, so one handler serves all four.
#pragma once

#include <cstdint>
#include <string_view>

namespace c30::isa {

// X(name): one entry per key, in table order.
#define C30_ISA_SEMANTICS(X)                                                                     \
  /* general 2-operand, c30-facts.md §4.4 */                                                    \
  X(AbsF) X(AbsI) X(AddC) X(AddF) X(AddI) X(And) X(AndN) X(Ash) X(CmpF) X(CmpI) X(Fix)          \
  X(Float) X(Idle) X(Idle2) X(LdE) X(LdF) X(LdFI) X(LdI) X(LdII) X(LdM) X(Lsh) X(MpyF) X(MpyI)  \
  X(NegB) X(NegF) X(NegI) X(Nop) X(Norm) X(Not) X(Pop) X(PopF) X(Push) X(PushF) X(Or)          \
  X(MaxSpeed) X(LoPower) X(Rnd) X(Rol) X(RolC) X(Ror) X(RorC) X(RptS) X(StF) X(StFI) X(StI)     \
  X(StII) X(SigI) X(SubB) X(SubC) X(SubF) X(SubI) X(SubRB) X(SubRF) X(SubRI) X(TstB) X(Xor)     \
  X(Iack)                                                                                       \
  /* three-operand, §4.5 */                                                                     \
  X(AddC3) X(AddF3) X(AddI3) X(And3) X(AndN3) X(Ash3) X(CmpF3) X(CmpI3) X(Lsh3) X(MpyF3)        \
  X(MpyI3) X(Or3) X(SubB3) X(SubF3) X(SubI3) X(TstB3) X(Xor3)                                   \
  /* multiply || add/subtract, §4.6.1 (each shared by four rows) */                              \
  X(MpyF3AddF3) X(MpyF3SubF3) X(MpyI3AddI3) X(MpyI3SubI3)                                       \
  /* op || store, load || load, store || store, §4.6.2 */                                       \
  X(StFStF) X(StIStI) X(LdFLdF) X(LdILdI) X(AbsFStF) X(AbsIStI) X(AddF3StF) X(AddI3StI)         \
  X(And3StI) X(Ash3StI) X(FixStI) X(FloatStF) X(LdFStF) X(LdIStI) X(Lsh3StI) X(MpyF3StF)        \
  X(MpyI3StI) X(NegFStF) X(NegIStI) X(NotStI) X(Or3StI) X(SubF3StF) X(SubI3StI) X(Xor3StI)      \
  /* conditional loads, §4.1 */                                                                 \
  X(LdFCond) X(LdICond)                                                                         \
  /* program control, §4.7 and §4.8 */                                                          \
  X(Br) X(BrD) X(Call) X(RptB) X(Swi) X(BCondReg) X(BCondRel) X(BCondDReg) X(BCondDRel)         \
  X(DbCondReg) X(DbCondRel) X(DbCondDReg) X(DbCondDRel) X(CallCondReg) X(CallCondRel)           \
  X(TrapCond) X(RetICond) X(RetSCond)

enum class Semantics : uint8_t {
#define C30_ISA_ENUM_ENTRY(name) k##name,
  C30_ISA_SEMANTICS(C30_ISA_ENUM_ENTRY)
#undef C30_ISA_ENUM_ENTRY
};

inline constexpr std::size_t kSemanticsCount = 0
#define C30_ISA_COUNT_ENTRY(name) +1
    C30_ISA_SEMANTICS(C30_ISA_COUNT_ENTRY)
#undef C30_ISA_COUNT_ENTRY
    ;

// "AbsF", "MpyF3AddF3", ... (the enumerator without its "k").
std::string_view semantics_name(Semantics key);

// True for the keys documented above as shared by several rows.
constexpr bool is_shared_semantics(Semantics key) {
  return key == Semantics::kMpyF3AddF3 || key == Semantics::kMpyF3SubF3 || key == Semantics::kMpyI3AddI3 ||
         key == Semantics::kMpyI3SubI3;
}

}  // namespace c30::isa
