// Printable names of the table's enumerations (docs, tests, tools).
#include "isa/instruction_row.hpp"
#include "isa/semantics.hpp"
#include "isa/timing.hpp"

#include <array>

namespace c30::isa {

std::string_view semantics_name(Semantics key) {
  static constexpr std::array<std::string_view, kSemanticsCount> kNames = {
#define C30_ISA_NAME_ENTRY(name) #name,
      C30_ISA_SEMANTICS(C30_ISA_NAME_ENTRY)
#undef C30_ISA_NAME_ENTRY
  };
  const auto index = static_cast<std::size_t>(key);
  return index < kNames.size() ? kNames[index] : std::string_view("?");
}

std::string_view timing_class_name(TimingClass timing) {
  switch (timing) {
    case TimingClass::kSingleCycle: return "single-cycle";
    case TimingClass::kStandardBranch: return "standard branch";
    case TimingClass::kDelayedBranch: return "delayed branch";
    case TimingClass::kTrap: return "trap";
    case TimingClass::kRepeatSetup: return "repeat set-up";
    case TimingClass::kSoftwareInterruptEntry: return "software interrupt";
    case TimingClass::kIdle: return "idle";
    case TimingClass::kInterlockedLoad: return "interlocked load";
    case TimingClass::kInterlockedStore: return "interlocked store";
    case TimingClass::kInterlockedSignal: return "interlocked signal";
  }
  return "?";
}

std::string_view instruction_class_name(InstructionClass klass) {
  switch (klass) {
    case InstructionClass::kGeneral: return "general 2-operand";
    case InstructionClass::kThreeOperand: return "3-operand";
    case InstructionClass::kParallelMultiply: return "parallel multiply ∥ add/subtract";
    case InstructionClass::kParallelOpStore: return "parallel operation ∥ store";
    case InstructionClass::kParallelLoadLoad: return "parallel load ∥ load";
    case InstructionClass::kParallelStoreStore: return "parallel store ∥ store";
    case InstructionClass::kConditionalLoad: return "conditional load";
    case InstructionClass::kConditionalBranch: return "conditional branch";
    case InstructionClass::kDecrementBranch: return "decrement and branch";
    case InstructionClass::kConditionalCall: return "conditional call";
    case InstructionClass::kConditionalTrap: return "conditional trap";
    case InstructionClass::kConditionalReturn: return "conditional return";
    case InstructionClass::kAbsoluteBranch: return "absolute branch/call/repeat";
    case InstructionClass::kRepeatSingle: return "repeat single";
    case InstructionClass::kPowerControl: return "idle / power control";
    case InstructionClass::kSoftwareInterrupt: return "software interrupt";
    case InstructionClass::kInterruptAcknowledge: return "interrupt acknowledge";
    case InstructionClass::kNop: return "no operation";
    case InstructionClass::kStack: return "stack";
    case InstructionClass::kRotate: return "rotate";
    case InstructionClass::kInterlocked: return "interlocked";
  }
  return "?";
}

}  // namespace c30::isa
