// Interrupts: IE/IF/GIE, the vector table, priorities, RETI, IDLE, and the
// places where interrupts are held off (c30-facts.md §3.7, §3.8; TI-UG 7-32).
#include "run_program.hpp"

using c30::test::build;
namespace st = c30::st;

namespace {

const char* kIsrProgram = R"(
        .sect ".vectors"
        .word start              ; reset
        .word isr0               ; INT0
        .word isr1               ; INT1
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   3, ie              ; EINT0, EINT1
        or    2000h, st          ; GIE
        idle                     ; wait for an interrupt
        ldi   r5, r6             ; after the ISR returns
        andn  2000h, st
        br    $
isr0:   addi  1, r5
        ldi   if, r7             ; the INT0 flag was cleared on entry
        reti
isr1:   addi  100, r5
        reti
stk:    .word 0809f00h
)";

}  // namespace

TEST_CASE("an interrupt wakes IDLE, runs its ISR and returns", "[core][interrupts]") {
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(build(kIsrProgram), error));
  m.run_until(200);
  CHECK(m.cpu().idle());
  m.cpu().raise_interrupt(c30::core::kInt0);
  const auto end = m.run_until(2000);
  CHECK(end == c30::sim::RunEnd::kHalted);
  CHECK(m.cpu().state().r[6].mantissa == 1u);
  CHECK((m.cpu().state().r[7].mantissa & 1u) == 0u);
}

TEST_CASE("a breakpoint on a handler stops after the entry, before its first instruction", "[core][interrupts]") {
  const auto exe = build(kIsrProgram);
  const uint32_t isr0 = static_cast<uint32_t>(exe.find_symbol("isr0")->value);
  for (auto mode : {c30::sim::Mode::kCycle, c30::sim::Mode::kFunctional}) {
    INFO((mode == c30::sim::Mode::kCycle ? "cycle" : "functional"));
    c30::sim::MachineConfig cfg;
    cfg.mode = mode;
    c30::sim::Machine plain(cfg), debugged(cfg);
    std::string error;
    REQUIRE(plain.load(exe, error));
    REQUIRE(debugged.load(exe, error));
    for (auto* m : {&plain, &debugged}) {
      m->run_until(200);
      m->cpu().raise_interrupt(c30::core::kInt0);
    }
    debugged.add_breakpoint(isr0);
    REQUIRE(debugged.run_until(10'000) == c30::sim::RunEnd::kBreakpoint);
    const auto& s = debugged.cpu().state();
    CHECK(s.pc == isr0);
    CHECK(s.r[5].mantissa == 0u);         // `addi 1, r5` has not run
    CHECK((s.st & st::kGIE) == 0u);       // the entry cleared GIE
    CHECK(s.sp == 0x809F01u);             // and pushed the return address
    debugged.clear_breakpoints();
    REQUIRE(debugged.run_until(10'000) == c30::sim::RunEnd::kHalted);
    REQUIRE(plain.run_until(10'000) == c30::sim::RunEnd::kHalted);
    CHECK(debugged.cpu().state().r[6].mantissa == 1u);
    CHECK(debugged.cycle() == plain.cycle());  // stopping inside the entry costs no cycle
    CHECK(debugged.cpu().instructions() == plain.cpu().instructions());
  }
}

TEST_CASE("the lowest-numbered pending interrupt is taken first", "[core][interrupts]") {
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(build(kIsrProgram), error));
  m.run_until(200);
  m.cpu().raise_interrupt(c30::core::kInt1);
  m.cpu().raise_interrupt(c30::core::kInt0);
  m.run_until(3000);
  // INT0 first; RETI re-enables GIE, then INT1 is taken before IDLE's successor.
  CHECK(m.cpu().state().r[6].mantissa == 101u);
}

TEST_CASE("a level-triggered pin sets IF again while it stays asserted", "[core][interrupts]") {
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(build(kIsrProgram), error));
  m.run_until(200);
  m.cpu().set_interrupt_pin(0, true);
  m.run_until(260);
  m.cpu().set_interrupt_pin(0, false);
  m.run_until(3000);
  CHECK(m.cpu().state().r[5].mantissa >= 2u);  // serviced more than once
}

TEST_CASE("no interrupt is taken inside the slots of a delayed branch or an RPTS loop", "[core][interrupts]") {
  const char* src = R"(
        .sect ".vectors"
        .word start
        .word isr0
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   1, ie
        or    2000h, st
        ldi   0, r0
        rpts  99
        addi  1, r0
        ldi   r0, r1             ; the ISR copies r0 here: 100 if the loop was atomic
        andn  2000h, st
        br    $
isr0:   ldi   r0, r2
        reti
stk:    .word 0809f00h
)";
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(build(src), error));
  m.run_until(40);  // inside the RPTS loop
  m.cpu().raise_interrupt(c30::core::kInt0);
  m.run_until(5000);
  CHECK(m.cpu().state().r[0].mantissa == 100u);
  CHECK(m.cpu().state().r[2].mantissa == 100u);  // taken only after the loop
}

TEST_CASE("IDLE with no interrupt enabled halts", "[core][interrupts]") {
  const auto r = c30::test::run_source(R"(
        .text
        idle
)");
  CHECK(r.end == c30::sim::RunEnd::kHalted);
}

TEST_CASE("an interrupt pending at a delayed branch waits for its three slots", "[core][interrupts]") {
  // The ISR records R0: the slots add 1, 2, 4; if the interrupt came inside
  // the slots R0 would be seen as 1 or 3 instead of 7.
  const char* src = R"(
        .sect ".vectors"
        .word start
        .word isr0
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   1, ie
        ldi   0, r0
        or    2000h, st
        brd   done
        addi  1, r0
        addi  2, r0
        addi  4, r0
done:   andn  2000h, st
        br    $
isr0:   ldi   r0, r2
        reti
stk:    .word 0809f00h
)";
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(build(src), error));
  // Step to the BRD, raise INT0 there, and finish.
  while (m.cpu().last_step().row == nullptr || m.cpu().last_step().row->semantics != c30::isa::Semantics::kBrD) {
    REQUIRE(m.step() == c30::sim::RunEnd::kCycleLimit);
  }
  m.cpu().raise_interrupt(c30::core::kInt0);
  m.run_until(10'000);
  CHECK(m.cpu().state().r[2].mantissa == 7u);
}

// The vector is read (read stage) before the PC is pushed (execute stage;
// docs/fidelity.md T6). With SP left at 0 after reset, INT0's push lands on
// INT0's own vector word: the entry must still go to the handler, and the
// word then holds the pushed PC. TRAP alike, with SP one below its vector.
TEST_CASE("an interrupt or trap whose push overwrites its vector still goes to the handler", "[core][interrupts]") {
  for (const auto mode : {c30::sim::Mode::kFunctional, c30::sim::Mode::kCycle}) {
    INFO((mode == c30::sim::Mode::kCycle ? "cycle mode" : "functional mode"));
    c30::sim::MachineConfig cfg;
    cfg.mode = mode;
    c30::sim::Machine m(cfg);
    std::string error;
    REQUIRE(m.load(build(R"(
        .sect ".vectors"
        .word start
        .word isr                ; INT0, at address 1 = SP + 1
        .text
start:  ldi   1, ie
        or    2000h, st
loop:   br    loop
isr:    ldi   7, r0
        andn  2000h, st
        br    $
)"), error));
    m.run_until(100);
    const uint32_t loop = m.cpu().state().pc;  // waiting at `loop`
    m.cpu().set_interrupt_pin(0, true);
    CHECK(m.run_until(1000) == c30::sim::RunEnd::kHalted);
    CHECK(m.cpu().state().r[0].mantissa == 7u);
    CHECK(m.cpu().state().sp == 1u);
    CHECK(m.bus().peek(1) == loop);
  }
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(build(R"(
        .sect ".vectors"
        .word start
        .space 31
        .word handler            ; TRAP 0 at 0x20
        .text
start:  ldi   1Fh, sp            ; the push goes to 0x20, TRAP 0's vector
        trapu 0
        br    $
handler: ldi  9, r1
        br    $
)"), error));
  CHECK(m.run_until(1000) == c30::sim::RunEnd::kHalted);
  CHECK(m.cpu().state().r[1].mantissa == 9u);
  CHECK(m.cpu().state().sp == 0x20u);
}
