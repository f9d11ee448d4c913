// Instruction execution on the CPU: loads, ALU, stores, flags, parallel pairs.
// Each expected value is worked out by hand from TI's definitions.
#include "run_program.hpp"

using c30::test::run_source;
namespace st = c30::st;

namespace {
c30::Extended ext(uint8_t e, uint32_t m) { return c30::Extended{static_cast<int8_t>(e), m}; }
}  // namespace

TEST_CASE("integer ALU and stores", "[core]") {
  const auto r = run_source(R"(
        .text
start:  ldi   100, r0
        addi  23, r0          ; 123
        ldi   -5, r1
        mpyi  r0, r1          ; -615
        ldp   buf
        sti   r1, @buf
        ldi   @buf, r2
        subri 15, r2          ; 15 - (-615) = 630
        and   0ff0h, r2       ; 630 = 0x276 -> 0x270
        br    $
        .bss  buf, 1
)");
  CHECK(r.end == c30::sim::RunEnd::kHalted);
  CHECK(r.state.r[0].mantissa == 123u);
  CHECK(r.state.r[1].mantissa == static_cast<uint32_t>(-615));
  CHECK(r.state.r[2].mantissa == 0x270u);
}

TEST_CASE("ASH and ASH3 set V and LV when a left shift overflows (TI-UG 13-72, 13-74)", "[core]") {
  // TI's ASH example 1: 000AE000h << 16 = E0000000h, the bits 000Ah are lost:
  // N = 1, V = LV = 1, C = 0 (bit 16, the last shifted out). ASH3's example 1:
  // 2B0h << 16 = 02B00000h fits: no flag. 40000000h << 1 changes the sign
  // (V and LV) and OVM does not saturate it; a right shift never overflows.
  const auto r = run_source(R"(
        .text
start:  ldi   0Ah, r3
        lsh   16, r3
        or    0E000h, r3        ; r3 = 000AE000h
        ldi   16, r1
        ash   r1, r3            ; E0000000h, N V LV
        ldi   st, r4            ; the flags after ASH
        andn  0FFFFh, st        ; clear them (LV too)
        ldi   2B0h, r5
        ash3  r1, r5, r0        ; 02B00000h, no flag
        ldi   st, r6
        or    80h, st           ; OVM
        ldi   1, r2
        lsh   30, r2            ; r2 = 40000000h
        ash   1, r2             ; 80000000h, not saturated; N V LV
        ldi   st, r7
        andn  0FFFFh, st
        ldi   -64, r1
        ash   -31, r1           ; right: -1, C = 1, never V
        br    $
)");
  const uint32_t kFlags = st::kN | st::kZ | st::kV | st::kUF | st::kC | st::kLV | st::kLUF;
  CHECK(r.state.r[3].mantissa == 0xE0000000u);
  CHECK((r.state.r[4].mantissa & kFlags) == (st::kN | st::kV | st::kLV));
  CHECK(r.state.r[0].mantissa == 0x02B00000u);
  CHECK((r.state.r[6].mantissa & kFlags) == 0u);
  CHECK(r.state.r[2].mantissa == 0x80000000u);
  CHECK((r.state.r[7].mantissa & kFlags) == (st::kN | st::kV | st::kLV));
  CHECK(r.state.r[1].mantissa == 0xFFFFFFFFu);
  CHECK((r.state.st & kFlags) == (st::kN | st::kC));
}

TEST_CASE("integer writes keep the exponent byte; float writes all 40 bits", "[core]") {
  const auto r = run_source(R"(
        .text
        ldf   2.5, r0        ; 01:20000000
        ldi   7, r0          ; mantissa word only
        ldf   -1.0, r1
        float r0, r2         ; 7 = 1.75 * 4 -> 02:60000000
        br    $
)");
  CHECK(r.state.r[0] == ext(0x01, 7));
  CHECK(r.state.r[1] == ext(0xFF, 0x80000000));
  CHECK(r.state.r[2] == ext(0x02, 0x60000000));
}

TEST_CASE("flags change only for R0-R7 destinations and compares", "[core]") {
  const auto r = run_source(R"(
        .text
        ldi   0, r0          ; Z = 1
        ldi   5, ar0         ; AR destination: flags unchanged (Z stays 1)
        ldiu  0, ir0
        br    $
)");
  CHECK((r.state.st & st::kZ) != 0);
  const auto r2 = run_source(R"(
        .text
        ldi   5, r0          ; Z = 0
        cmpi  5, ar1         ; compare: flags always (AR1 = 0: 0 - 5 < 0)
        br    $
)");
  CHECK((r2.state.st & st::kN) != 0);
}

TEST_CASE("float ALU through memory, with STF truncation", "[core]") {
  const auto r = run_source(R"(
        .text
        ldp   vals
        ldf   @vals, r0          ; 0.1 single
        mpyf  @vals+1, r0        ; * 10.0 -> 00:00000020 (c30-facts 2.4.1)
        stf   r0, @out           ; truncated to 0x00000000 = 1.0
        ldf   @out, r1
        addf3 r1, r1, r2         ; 2.0
        br    $
        .data
vals:   .float 0.1, 10.0
out:    .word  0
)");
  CHECK(r.state.r[0] == ext(0x00, 0x00000020));
  CHECK(r.state.r[1] == ext(0x00, 0x00000000));
  CHECK(r.state.r[2] == ext(0x01, 0x00000000));
}

TEST_CASE("parallel MPYF3 || ADDF3 reads all sources before writing", "[core]") {
  // P = 11: r0 = *ar0 * r4 while r2 = r0 + *ar1 uses the OLD r0.
  const auto r = run_source(R"(
        .text
        ldp   pa
        ldi   @pa, ar0
        ldi   @pb, ar1
        ldf   3.0, r0
        ldf   4.0, r4
        mpyf3 *ar0, r4, r0
||      addf3 *ar1, r0, r2
        br    $
pa:     .word a
pb:     .word b
a:      .float 2.0
b:      .float 1.0
)");
  CHECK(r.state.r[0] == ext(0x03, 0x00000000));  // 8.0
  CHECK(r.state.r[2] == ext(0x02, 0x00000000));  // 1 + 3 = 4.0
}

TEST_CASE("op || STF stores the register before the operation writes it", "[core]") {
  const auto r = run_source(R"(
        .text
        ldp   p
        ldi   @p, ar0
        ldi   @q, ar1
        ldf   5.0, r2
        addf3 *ar0, r2, r2       ; r2 = 1.0 + 5.0
||      stf   r2, *ar1           ; stores the old 5.0
        ldf   *ar1, r3
        br    $
p:      .word vals
q:      .word outv
vals:   .float 1.0
outv:   .word 0
)");
  CHECK(r.state.r[2] == ext(0x02, 0x40000000));  // 6.0
  CHECK(r.state.r[3] == ext(0x02, 0x20000000));  // 5.0
}

// c30-facts.md §4.6.2: the operation half sets the flags as the instruction
// alone would (§2.4, §2.5), the store half none. Before a fix the binary
// forms left ST as it was (the flags were computed, then dropped).
TEST_CASE("op3 || store sets the operation's flags", "[core][parallel]") {
  const uint32_t kFlags = st::kN | st::kZ | st::kV | st::kUF | st::kLV | st::kLUF;
  SECTION("ADDF3 || STF: 3.0 + 2.0 = 5.0 clears the Z and N left by the load before it") {
    for (const char* before : {"ldi 0, r7", "ldi -1, r7"}) {
      INFO(before);
      const auto r = run_source(std::string(R"(
        .text
        ldp   p
        ldi   @p, ar0
        ldi   @q, ar1
        ldf   2.0, r3
        )") + before + R"(
        addf3 *ar0, r3, r1
||      stf   r2, *ar1
        br    $
p:      .word vals
q:      .word outv
vals:   .float 3.0
outv:   .word 0
)");
      CHECK(r.state.r[1] == ext(0x02, 0x20000000));  // 5.0 = 1.25 * 2^2
      CHECK((r.state.st & kFlags) == 0u);
    }
  }
  SECTION("ADDI3 || STI: 0x7FFFFFFF + 1 overflows: V and the latched LV") {
    const auto r = run_source(R"(
        .text
        ldp   p
        ldi   @p, ar0
        ldi   @q, ar1
        ldi   1, r4
        addi3 *ar0, r4, r1
||      sti   r2, *ar1
        br    $
p:      .word vals
q:      .word outv
vals:   .word 7FFFFFFFh
outv:   .word 0
)");
    CHECK(r.state.r[1].mantissa == 0x80000000u);  // wraps without OVM
    CHECK((r.state.st & (st::kV | st::kLV)) == (st::kV | st::kLV));
    CHECK((r.state.st & st::kZ) == 0u);
  }
  SECTION("MPYF3 || STF: 2^127 * 2 overflows: saturated to the largest positive value, V and LV") {
    const auto r = run_source(R"(
        .text
        ldp   p
        ldi   @p, ar0
        ldi   @q, ar1
        ldf   2.0, r4
        mpyf3 *ar0, r4, r1
||      stf   r2, *ar1
        br    $
p:      .word vals
q:      .word outv
vals:   .word 7F000000h          ; 1.0 * 2^127
outv:   .word 0
)");
    CHECK(r.state.r[1] == ext(0x7F, 0x7FFFFFFF));
    CHECK((r.state.st & (st::kV | st::kLV | st::kN | st::kZ)) == (st::kV | st::kLV));
  }
  SECTION("AND3 || STI: a zero result sets Z") {
    const auto r = run_source(R"(
        .text
        ldp   p
        ldi   @p, ar0
        ldi   @q, ar1
        ldi   0F0h, r4
        ldi   1, r7              ; Z = 0 before
        and3  *ar0, r4, r1
||      sti   r2, *ar1
        br    $
p:      .word vals
q:      .word outv
vals:   .word 0Fh
outv:   .word 0
)");
    CHECK(r.state.r[1].mantissa == 0u);
    CHECK((r.state.st & (st::kZ | st::kN | st::kV)) == st::kZ);
  }
}

TEST_CASE("LDF || LDF and STI || STI", "[core]") {
  const auto r = run_source(R"(
        .text
        ldp   pa
        ldi   @pa, ar0
        ldi   @pb, ar1
        ldf   *ar0++, r1
||      ldf   *ar1++, r2
        ldi   7, r3
        ldi   9, r4
        sti   r3, *ar0
||      sti   r4, *ar1
        ldi   *ar0, r5
        ldi   *ar1, r6
        br    $
pa:     .word a
pb:     .word b
a:      .float 1.5
        .word 0
b:      .float -2.0
        .word 0
)");
  CHECK(r.state.r[1] == ext(0x00, 0x40000000));
  CHECK(r.state.r[2] == ext(0x00, 0x80000000));
  CHECK(r.state.r[5].mantissa == 7u);
  CHECK(r.state.r[6].mantissa == 9u);
}

TEST_CASE("MPYI3 || SUBI3 integer pair", "[core]") {
  const auto r = run_source(R"(
        .text
        ldp   pa
        ldi   @pa, ar0
        ldi   @pb, ar1
        ldi   7, r4
        ldi   10, r6
        mpyi3 *ar0, r4, r1       ; r1 = 6 * 7
||      subi3 *ar1, r6, r3       ; r3 = r6 - 3
        br    $
pa:     .word a
pb:     .word b
a:      .word 6
b:      .word 3
)");
  CHECK(r.state.r[1].mantissa == 42u);
  CHECK(r.state.r[3].mantissa == 7u);
}

TEST_CASE("conditional loads never change flags", "[core]") {
  const auto r = run_source(R"(
        .text
        ldi   -1, r0             ; N = 1
        ldige 5, r1              ; not taken (N set)
        ldilt 0, r2              ; taken; loads 0 but Z stays 0
        ldflt 2.0, r3
        br    $
)");
  CHECK(r.state.r[1].mantissa == 0u);
  CHECK(r.state.r[2].mantissa == 0u);
  CHECK((r.state.st & st::kN) != 0);
  CHECK((r.state.st & st::kZ) == 0);
  CHECK(r.state.r[3] == ext(0x01, 0x00000000));
}

TEST_CASE("PUSH SP pushes SP as the decode stage incremented it", "[core]") {
  // *++SP = SP: the decode stage's SP + 1 is what the execute stage reads (it
  // pushed the old SP).
  for (const auto mode : {c30::sim::Mode::kCycle, c30::sim::Mode::kFunctional}) {
    const auto r = run_source(R"(
        .text
        ldp   stk
        ldi   @stk, sp
        push  sp
        push  sp
        pop   r1
        pop   r0
        br    $
stk:    .word 0809f00h
)", mode);
    CHECK(r.state.r[0].mantissa == 0x809F01u);
    CHECK(r.state.r[1].mantissa == 0x809F02u);
    CHECK(r.state.sp == 0x809F00u);
  }
}

TEST_CASE("stack: PUSH, PUSHF, POP, POPF", "[core]") {
  const auto r = run_source(R"(
        .text
        ldp   stk
        ldi   @stk, sp
        ldi   42, r0
        ldf   -0.5, r1
        push  r0
        pushf r1
        pop   r2                 ; -0.5 as a single word: 0xFE800000
        popf  r3
        br    $
stk:    .word 0809f00h
)");
  CHECK(r.state.r[2].mantissa == 0xFE800000u);
  CHECK(r.state.r[3].mantissa == 42u << 8);  // 42 read as a single: exponent 0, mantissa 0x2A << 8
  CHECK(r.state.sp == 0x809F00u);
}
