#include "arith/int_ops.hpp"

#include "arith/status.hpp"

namespace c30 {

namespace {

constexpr uint32_t kArithFlags = st::kN | st::kZ | st::kV | st::kUF | st::kC;
constexpr uint32_t kNoCarryFlags = st::kN | st::kZ | st::kV | st::kUF;

constexpr int64_t s32(uint32_t v) { return static_cast<int32_t>(v); }
constexpr int64_t sext24(uint32_t v) { return static_cast<int32_t>(v << 8) >> 8; }
constexpr uint32_t carry_in(uint32_t st) { return st & st::kC; }

constexpr bool fits32(int64_t v) { return v >= INT32_MIN && v <= INT32_MAX; }

// Flags and result of an integer operation from its exact value (TI-UG 13-28):
// N and Z from the exact value, V when it does not fit, OVM saturation.
uint32_t finish(int64_t exact, bool carry, uint32_t mask, uint32_t& st) {
  const bool overflow = !fits32(exact);
  uint32_t flags = (exact < 0 ? st::kN : 0u) | (exact == 0 ? st::kZ : 0u) |
                   (overflow ? st::kV : 0u) | (carry ? st::kC : 0u);
  uint32_t result = static_cast<uint32_t>(exact);
  if (overflow && (st & st::kOVM)) result = exact < 0 ? 0x80000000u : 0x7FFFFFFFu;
  st = st::update(st, mask, flags);
  return result;
}

// a + b + c_in with C = unsigned carry out of bit 31.
uint32_t add(uint32_t a, uint32_t b, uint32_t c_in, uint32_t& st) {
  const uint64_t unsigned_sum = uint64_t{a} + b + c_in;
  return finish(s32(a) + s32(b) + c_in, unsigned_sum > 0xFFFFFFFFu, kArithFlags, st);
}

// a - b - c_in with C = borrow (the unsigned subtrahend exceeds the minuend).
uint32_t sub(uint32_t a, uint32_t b, uint32_t c_in, uint32_t& st) {
  const bool borrow = uint64_t{b} + c_in > a;
  return finish(s32(a) - s32(b) - c_in, borrow, kArithFlags, st);
}

// Logical results: N = bit 31, Z, V = 0 (fidelity I3), UF = 0; C unchanged.
uint32_t logical(uint32_t r, uint32_t& st) {
  const uint32_t flags = ((r & 0x80000000u) ? st::kN : 0u) | (r == 0 ? st::kZ : 0u);
  st = st::update(st, kNoCarryFlags, flags);
  return r;
}

// Shift and rotate results: N, Z, C; V = UF = 0.
uint32_t shifted(uint32_t r, bool carry, uint32_t& st) {
  const uint32_t flags =
      ((r & 0x80000000u) ? st::kN : 0u) | (r == 0 ? st::kZ : 0u) | (carry ? st::kC : 0u);
  st = st::update(st, kArithFlags, flags);
  return r;
}

// The shift count: bits 6-0 of the operand, sign-extended (TI-UG ASH/LSH pages).
constexpr int shift_count(uint32_t count) { return static_cast<int8_t>(count << 1) >> 1; }

constexpr bool bit(uint32_t v, int n) { return ((v >> n) & 1u) != 0; }

// Left shifts are the same for ASH and LSH: C = the last bit shifted out;
// by 32 the result is 0 with C = bit 0; beyond, 0 with C = 0 (fidelity I5).
uint32_t shift_left(uint32_t dst, int n, uint32_t& st) {
  if (n > 32) return shifted(0, false, st);
  const uint32_t r = n == 32 ? 0u : dst << n;
  return shifted(r, bit(dst, 32 - n), st);
}

}  // namespace

uint32_t addi(uint32_t dst, uint32_t src, uint32_t& st) { return add(dst, src, 0, st); }
uint32_t addc(uint32_t dst, uint32_t src, uint32_t& st) { return add(dst, src, carry_in(st), st); }
uint32_t subi(uint32_t dst, uint32_t src, uint32_t& st) { return sub(dst, src, 0, st); }
uint32_t subb(uint32_t dst, uint32_t src, uint32_t& st) { return sub(dst, src, carry_in(st), st); }
uint32_t subri(uint32_t dst, uint32_t src, uint32_t& st) { return sub(src, dst, 0, st); }
uint32_t subrb(uint32_t dst, uint32_t src, uint32_t& st) { return sub(src, dst, carry_in(st), st); }
uint32_t negi(uint32_t src, uint32_t& st) { return sub(0, src, 0, st); }
uint32_t negb(uint32_t src, uint32_t& st) { return sub(0, src, carry_in(st), st); }

void cmpi(uint32_t dst, uint32_t src, uint32_t& st) { sub(dst, src, 0, st); }

// SUBC (TI-UG 13-226): one step of unsigned division; no flags.
uint32_t subc(uint32_t dst, uint32_t src) {
  if (dst >= src) return ((dst - src) << 1) | 1u;
  return dst << 1;
}

// ABSI: |src|; 0x80000000 overflows (fidelity I7); C unchanged.
uint32_t absi(uint32_t src, uint32_t& st) {
  const int64_t v = s32(src);
  return finish(v < 0 ? -v : v, false, kNoCarryFlags, st);
}

// MPYI: the low 24 bits of each operand, signed; 48-bit product (fidelity I4).
uint32_t mpyi(uint32_t dst, uint32_t src, uint32_t& st) {
  return finish(sext24(dst) * sext24(src), false, kNoCarryFlags, st);
}

uint32_t and_(uint32_t dst, uint32_t src, uint32_t& st) { return logical(dst & src, st); }
uint32_t andn(uint32_t dst, uint32_t src, uint32_t& st) { return logical(dst & ~src, st); }
uint32_t or_(uint32_t dst, uint32_t src, uint32_t& st) { return logical(dst | src, st); }
uint32_t xor_(uint32_t dst, uint32_t src, uint32_t& st) { return logical(dst ^ src, st); }
uint32_t not_(uint32_t src, uint32_t& st) { return logical(~src, st); }
void tstb(uint32_t dst, uint32_t src, uint32_t& st) { logical(dst & src, st); }

// ASH: C = the last bit shifted out, 0 for a count of 0 (fidelity I5); V
// and LV on a left shift's overflow.
uint32_t ash(uint32_t dst, uint32_t count, uint32_t& st) {
  const int n = shift_count(count);
  if (n == 0) return shifted(dst, false, st);
  if (n > 0) {
    // An integer overflow (dst x 2^n outside the 32-bit range: the bits
    // shifted out and the new sign bit are not all equal) sets V and LV;
    // OVM does not saturate (TI-UG 13-72, 13-74; fidelity I5).
    const uint32_t r = shift_left(dst, n, st);
    const bool overflow = n >= 32 ? dst != 0 : (static_cast<int32_t>(r) >> n) != static_cast<int32_t>(dst);
    if (overflow) st |= st::kV | st::kLV;
    return r;
  }
  const int m = -n;
  const auto v = static_cast<int32_t>(dst);
  if (m >= 32) return shifted(static_cast<uint32_t>(v >> 31), bit(dst, 31), st);
  return shifted(static_cast<uint32_t>(v >> m), bit(dst, m - 1), st);
}

// LSH: as ASH, but right shifts bring in zeros.
uint32_t lsh(uint32_t dst, uint32_t count, uint32_t& st) {
  const int n = shift_count(count);
  if (n == 0) return shifted(dst, false, st);
  if (n > 0) return shift_left(dst, n, st);
  const int m = -n;
  if (m > 32) return shifted(0, false, st);
  const uint32_t r = m == 32 ? 0u : dst >> m;
  return shifted(r, bit(dst, m - 1), st);
}

uint32_t rol(uint32_t dst, uint32_t& st) { return shifted((dst << 1) | (dst >> 31), bit(dst, 31), st); }
uint32_t ror(uint32_t dst, uint32_t& st) { return shifted((dst >> 1) | (dst << 31), bit(dst, 0), st); }

uint32_t rolc(uint32_t dst, uint32_t& st) {
  return shifted((dst << 1) | carry_in(st), bit(dst, 31), st);
}

uint32_t rorc(uint32_t dst, uint32_t& st) {
  return shifted((dst >> 1) | (carry_in(st) << 31), bit(dst, 0), st);
}

}  // namespace c30
