// Program control: branches, delayed branches, repeats, calls, traps
// (c30-facts.md §4.7, §4.8; TI-UG 7-2, 7-8, 7-9).
#include <cstdio>

#include "run_program.hpp"

using c30::test::run_source;
namespace st = c30::st;

TEST_CASE("delayed branch runs its three slots, not the word after them", "[core][control]") {
  // TI Example 8-2 (UG 8-6).
  const auto r = run_source(R"(
        .text
        ldi   0, r0
        brd   three
        addi  1, r0              ; slot 1
        addi  2, r0              ; slot 2
        addi  4, r0              ; slot 3
        addi  100, r0            ; never executed
three:  br    $
)");
  CHECK(r.state.r[0].mantissa == 7u);
}

TEST_CASE("conditional delayed branch decides on the flags before the slots", "[core][control]") {
  const auto r = run_source(R"(
        .text
        ldi   1, r1              ; Z = 0
        bzd   skip               ; not taken: decided now
        ldi   0, r2              ; slot: sets Z, but too late
        nop
        nop
        ldi   55, r3             ; runs
skip:   br    $
)");
  CHECK(r.state.r[3].mantissa == 55u);
}

TEST_CASE("RPTS repeats the next instruction RC + 1 times", "[core][control]") {
  const auto r = run_source(R"(
        .text
        ldi   0, r0
        rpts  9
        addi  3, r0              ; 10 times
        ldi   rc, r1
        br    $
)");
  CHECK(r.state.r[0].mantissa == 30u);
  CHECK(r.state.r[1].mantissa == 0xFFFFFFFFu);  // RC ends at -1
  CHECK((r.state.st & st::kRM) == 0);
}

TEST_CASE("RPTS repeats the word it fetched, even after the loop overwrote it", "[core][control]") {
  // UG 7-2: the instruction is fetched once. The body stores `addi 100, r2`
  // over itself on its first pass; the chip keeps running the held word, so
  // R2 = 10 x 7 (a re-fetch would give 7 + 9 x 100 = 907).
  const char* src = R"(
        .text
start:  ldp   pbody
        ldi   @pbody, ar0
        ldi   @pseven, ar1
        ldi   @newop, r4
        ldi   0, r2
        rpts  9
body:   addi3 *ar1, r2, r2
||      sti   r4, *ar0
        ldi   *ar0, r5           ; memory does hold the new word
        br    $
newop:  addi  100, r2
pbody:  .word body
pseven: .word seven
        .data
seven:  .word 7
)";
  for (auto mode : {c30::sim::Mode::kCycle, c30::sim::Mode::kFunctional}) {
    const auto r = run_source(src, mode);
    CHECK(r.state.r[2].mantissa == 70u);
    CHECK(r.state.r[5].mantissa == r.state.r[4].mantissa);
    // The same with a batch boundary after every cycle: a batch that starts
    // inside the loop, after the overwrite, still runs the held word.
    c30::sim::MachineConfig cfg;
    cfg.mode = mode;
    c30::sim::Machine m(cfg);
    std::string error;
    REQUIRE(m.load(c30::test::build(src), error));
    for (uint64_t c = 1; c < 200 && m.run_until(c) == c30::sim::RunEnd::kCycleLimit; ++c) {
    }
    CHECK(m.cpu().state().r[2].mantissa == 70u);
    CHECK(m.cpu().state().r[5].mantissa == m.cpu().state().r[4].mantissa);
  }
}

TEST_CASE("RPTB repeats a block RC + 1 times with zero overhead", "[core][control]") {
  const auto r = run_source(R"(
        .text
        ldi   0, r0
        ldi   0, r1
        ldi   4, rc              ; 5 passes
        rptb  last
        addi  1, r0
last:   addi  2, r1
        br    $
)");
  CHECK(r.state.r[0].mantissa == 5u);
  CHECK(r.state.r[1].mantissa == 10u);
}

TEST_CASE("DBcond decrements ARn and loops while it stays >= 0", "[core][control]") {
  const auto r = run_source(R"(
        .text
        ldi   3, ar0
        ldi   0, r0
loop:   addi  1, r0
        db    ar0, loop          ; body runs ar0 + 1 = 4 times
        br    $
)");
  CHECK(r.state.r[0].mantissa == 4u);
  CHECK(r.state.ar[0] == 0x00FFFFFFu);  // -1 in 24 bits; bits 31-24 kept (0)
}

TEST_CASE("CALL, CALLcond and RETS use the stack", "[core][control]") {
  const auto r = run_source(R"(
        .text
        ldp   stk
        ldi   @stk, sp
        ldi   0, r0
        call  sub
        ldi   1, r1
        callz sub               ; Z = 0 after ldi 1: not called
        callnz sub
        br    $
sub:    addi  10, r0
        rets
stk:    .word 0809f00h
)");
  CHECK(r.state.r[0].mantissa == 20u);
  CHECK(r.state.sp == 0x809F00u);
}

TEST_CASE("TRAP vectors through 0x20 + N and RETI returns with GIE set", "[core][control]") {
  const auto r = run_source(R"(
        .sect ".vectors"
        .space 0x25
        .word handler            ; TRAP 5 at 0x25
        .text
start:  ldp   stk
        ldi   @stk, sp
        or    2000h, st          ; GIE = 1
        trap  5
        ldi   st, r2
        andn  2000h, st          ; GIE = 0 so that br $ halts
        br    $
handler:
        ldi   st, r1             ; GIE cleared on entry
        ldi   77, r0
        reti
stk:    .word 0809f00h
)");
  CHECK(r.state.r[0].mantissa == 77u);
  CHECK((r.state.r[1].mantissa & st::kGIE) == 0u);
  CHECK((r.state.r[2].mantissa & st::kGIE) != 0u);  // RETI sets GIE
}

TEST_CASE("a branch in a delay slot is reported, not guessed", "[core][control]") {
  const auto r = run_source(R"(
        .text
        brd   done
        nop
        br    done               ; TI-UG 7-9 forbids this
        nop
done:   br    $
)");
  CHECK(r.end == c30::sim::RunEnd::kIllegal);
}

TEST_CASE("a call in a delay slot is named by its disassembly", "[core][control]") {
  for (auto mode : {c30::sim::Mode::kCycle, c30::sim::Mode::kFunctional}) {
    c30::sim::MachineConfig cfg;
    cfg.mode = mode;
    c30::sim::Machine m(cfg);
    const auto exe = c30::test::build(R"(
        .text
        ldi   1, r0
        bned  done
        nop
        callz done               ; TI-UG 7-9 forbids this
        nop
done:   br    $
)");
    const auto r = c30::test::run(m, exe);
    CHECK(r.end == c30::sim::RunEnd::kIllegal);
    const uint32_t done = exe.find_symbol("done")->value;
    char want[40];
    std::snprintf(want, sizeof want, "CALLEQ 0x%06X at PC 0x%06X, cycle ", done, done - 2);
    CHECK(m.cpu().fault().message.rfind(want, 0) == 0);  // not "CALL<c> at PC"
    CHECK(m.cpu().fault().message.find("in the delay slots of a delayed branch (TI-UG 7-9)") != std::string::npos);
  }
}

TEST_CASE("illegal opcode stops with the PC", "[core][control]") {
  c30::sim::Machine m;
  auto exe = c30::test::build(R"(
        .text
        nop
        .word 03FFFFFFFh         ; a C4x-only encoding
)");
  const auto r = c30::test::run(m, exe);
  CHECK(r.end == c30::sim::RunEnd::kIllegal);
  CHECK(m.cpu().fault().pc == 0x809801u);
  CHECK(m.cpu().fault().message.find("0x3FFFFFFF") != std::string::npos);
}

TEST_CASE("unmapped accesses warn once, or stop", "[core][control]") {
  const char* src = R"(
        .text
        ldp   p
        ldi   @p, ar0
        ldi   *ar0, r0           ; 0x802000: reserved
        ldi   *ar0, r1
        br    $
p:      .word 0802000h
)";
  {
    c30::sim::Machine m;
    const auto r = c30::test::run(m, c30::test::build(src));
    CHECK(r.end == c30::sim::RunEnd::kHalted);
    const auto w = m.cpu().take_warnings();
    REQUIRE(w.size() == 1);
    CHECK(w[0].find("0x802000") != std::string::npos);
  }
  {
    c30::sim::MachineConfig cfg;
    cfg.on_unmapped = c30::core::UnmappedPolicy::kStop;
    c30::sim::Machine m(cfg);
    const auto r = c30::test::run(m, c30::test::build(src));
    CHECK(r.end == c30::sim::RunEnd::kBusFault);
    CHECK(m.cpu().fault().message.find("reserved address 0x802000 read") != std::string::npos);
  }
}
