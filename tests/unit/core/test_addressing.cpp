// Address generation: the 26 indirect modes, circular and bit-reversed
// updates, direct addressing through DP (c30-facts.md §4.2). The table holds
// 10 * index, so each loaded value names the address that was used.
#include "run_program.hpp"

#include "core/addressing.hpp"

using c30::test::run_source;

namespace {

const char* kTable = R"(
        .data
        .align 32
tab:    .word 0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150
        .word 160, 170, 180, 190, 200, 210, 220, 230, 240, 250, 260, 270, 280, 290, 300, 310
ptab:   .word tab
)";

}  // namespace

TEST_CASE("displacement and index modes", "[core][addressing]") {
  const auto r = run_source(std::string(R"(
        .text
        ldp   ptab
        ldi   @ptab, ar0
        addi  8, ar0             ; ar0 = tab + 8
        ldi   3, ir0
        ldi   2, ir1
        ldi   *+ar0(5), r0       ; tab[13] = 130, ar0 unchanged
        ldi   *-ar0(2), r1       ; tab[6]  = 60
        ldi   *++ar0(1), r2      ; tab[9]  = 90, ar0 -> 9
        ldi   *ar0--(4), r3      ; tab[9]  = 90, ar0 -> 5
        ldi   *--ar0(1), r4      ; tab[4]  = 40, ar0 -> 4
        ldi   *+ar0(ir0), r5     ; tab[7]  = 70
        ldi   *ar0++(ir1), r6    ; tab[4]  = 40, ar0 -> 6
        ldi   *-ar0(ir1), r7     ; tab[4]  = 40
        ldi   ar0, ar5
        br    $
)") + kTable);
  CHECK(r.state.r[0].mantissa == 130u);
  CHECK(r.state.r[1].mantissa == 60u);
  CHECK(r.state.r[2].mantissa == 90u);
  CHECK(r.state.r[3].mantissa == 90u);
  CHECK(r.state.r[4].mantissa == 40u);
  CHECK(r.state.r[5].mantissa == 70u);
  CHECK(r.state.r[6].mantissa == 40u);
  CHECK(r.state.r[7].mantissa == 40u);
  CHECK((r.state.ar[5] & 0x1F) == 6u);  // tab is 32-aligned
}

TEST_CASE("circular addressing wraps in a BK-long buffer", "[core][addressing]") {
  // BK = 5: the buffer starts at a multiple of 8 (smallest power of two > 5).
  // From index 3, steps of +1: 3, 4, 0, 1 ... (c30-facts.md §4.2.1)
  const auto r = run_source(std::string(R"(
        .text
        ldp   ptab
        ldi   @ptab, ar1
        addi  3, ar1
        ldi   5, bk
        ldi   *ar1++%, r0        ; tab[3] = 30
        ldi   *ar1++%, r1        ; tab[4] = 40, then wraps to 0
        ldi   *ar1++%, r2        ; tab[0]
        ldi   *ar1--(2)%, r3     ; tab[1] = 10, then 1 - 2 + 5 = 4
        ldi   *ar1, r4           ; tab[4] = 40
        br    $
)") + kTable);
  CHECK(r.state.r[0].mantissa == 30u);
  CHECK(r.state.r[1].mantissa == 40u);
  CHECK(r.state.r[2].mantissa == 0u);
  CHECK(r.state.r[3].mantissa == 10u);
  CHECK(r.state.r[4].mantissa == 40u);
}

TEST_CASE("bit-reversed addressing for an 8-point FFT", "[core][addressing]") {
  // IR0 = N/2 = 4: the order 0, 4, 2, 6, 1, 5, 3, 7 (TI-UG ch. 6 example pattern).
  const auto r = run_source(std::string(R"(
        .text
        ldp   ptab
        ldi   @ptab, ar2
        ldi   4, ir0
        ldi   *ar2++(ir0)b, r0   ; 0
        ldi   *ar2++(ir0)b, r1   ; 4
        ldi   *ar2++(ir0)b, r2   ; 2
        ldi   *ar2++(ir0)b, r3   ; 6
        ldi   *ar2++(ir0)b, r4   ; 1
        ldi   *ar2++(ir0)b, r5   ; 5
        ldi   *ar2++(ir0)b, r6   ; 3
        ldi   *ar2++(ir0)b, r7   ; 7
        br    $
)") + kTable);
  const uint32_t want[8] = {0, 40, 20, 60, 10, 50, 30, 70};
  for (int i = 0; i < 8; ++i) CHECK(r.state.r[i].mantissa == want[i]);
}

TEST_CASE("circular_update and bit_reversed_add by formula", "[core][addressing]") {
  // BK = 10 -> mask 15; index 9 + 3 = 12 >= 10 -> 2.
  CHECK(c30::core::circular_update(0x809809, 3, 10) == 0x809802u);
  CHECK(c30::core::circular_update(0x809800, -1, 10) == 0x809809u);
  CHECK(c30::core::circular_update(0x809807, 1, 8) == 0x809800u);  // BK = 8: mask 15, wraps at 8
  CHECK(c30::core::circular_update(0x12345678, 1, 0) == 0x12345678u);  // BK = 0: no buffer
  // 0b110 + 0b100 with reverse carry: 110 -> 001 (carry moves right): 6 + 4 = 1.
  CHECK(c30::core::bit_reversed_add(6, 4) == 1u);
  CHECK(c30::core::bit_reversed_add(0xAB000000, 0x800000) == 0xAB800000u);  // bits 31-24 kept
}

TEST_CASE("AR arithmetic is 24-bit; bits 31-24 are kept", "[core][addressing]") {
  const auto r = run_source(std::string(R"(
        .text
        ldp   ptab
        ldi   @big, ar3
        ldi   *ar3++, r0         ; address 0xFFFFFF -> wraps to 0x000000 in 24 bits
        ldi   ar3, r1
        br    $
big:    .word 0AAFFFFFFh
)") + kTable);
  CHECK(r.state.r[1].mantissa == 0xAA000000u);
}
