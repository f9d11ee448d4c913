#include "call_stack.hpp"

namespace c30::profile {

namespace {

// The first read, or write, among accesses[from..]: an entry's vector word and
// its push of the return address (the entry reads the vector, then pushes:
// Cpu::take_interrupt, Cpu::trap).
const core::MemoryAccess* first_access(const core::StepInfo& info, unsigned from, bool write) {
  for (unsigned i = from; i < info.access_count; ++i) {
    if (info.accesses[i].write == write) return &info.accesses[i];
  }
  return nullptr;
}

uint32_t vector_read(const core::StepInfo& info, unsigned from) {
  const core::MemoryAccess* a = first_access(info, from, false);
  return a ? a->address : 0;
}

}  // namespace

void CallStack::step(const core::StepInfo& info) {
  const CallEffect e = call_effect(info);
  if (e.interrupt) {  // the entry's push holds the preempted PC
    const core::MemoryAccess* push = first_access(info, 0, true);
    const uint32_t preempted = push ? push->value & 0xFFFFFFu : info.pc;
    frames_.push_back({Frame::Kind::kInterrupt, preempted, preempted, vector_read(info, 0)});
  }
  if (e.opens()) {
    // CALL, CALLcond and TRAPcond are one word and push PC + 1.
    const uint32_t back = (info.pc + 1) & 0xFFFFFFu;
    if (e.flow == Flow::kCall) frames_.push_back({Frame::Kind::kCall, info.pc, back, 0});
    else frames_.push_back({Frame::Kind::kTrap, info.pc, back, vector_read(info, info.interrupt_accesses)});
  } else if (e.closes() && !frames_.empty()) {
    frames_.pop_back();
  }
}

}  // namespace c30::profile
