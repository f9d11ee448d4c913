// Handler shapes shared by the ALU instructions. The instruction table lists
// operands in TI's written order, so for every form the computation is
//   binary:  dst = op(operand 1, operand 0)   (2-op: `OP src, dst`; 3-op: `OP3 src2, src1, dst`)
//   unary:   dst = op(operand 0)
// with the arithmetic library's (dst, src) argument order (SUBI3 src2, src1 =
// src1 - src2; ASH3 count, src = src shifted by count), and dst the last operand.
#pragma once

#include "arith/float_ops.hpp"
#include "arith/int_ops.hpp"
#include "arith/status.hpp"
#include "core/handlers/exec_context.hpp"

namespace c30::core::alu {

using IntBinaryOp = uint32_t (*)(uint32_t, uint32_t, uint32_t&);
using IntUnaryOp = uint32_t (*)(uint32_t, uint32_t&);
using FloatBinaryOp = Extended (*)(Extended, Extended, uint32_t&);
using FloatUnaryOp = Extended (*)(Extended, uint32_t&);

template <IntBinaryOp Op>
void int_binary(ExecContext& x) {
  const uint32_t a = x.read_int(1), b = x.read_int(0);
  uint32_t st = x.s().st;
  const uint32_t r = Op(a, b, st);
  x.write_int(x.count() - 1, r, st);
}

template <IntUnaryOp Op>
void int_unary(ExecContext& x) {
  uint32_t st = x.s().st;
  const uint32_t r = Op(x.read_int(0), st);
  x.write_int(x.count() - 1, r, st);
}

template <FloatBinaryOp Op>
void float_binary(ExecContext& x) {
  const Extended a = x.read_float(1), b = x.read_float(0);
  uint32_t st = x.s().st;
  const Extended r = Op(a, b, st);
  x.write_float(x.count() - 1, r, st);
}

template <FloatUnaryOp Op>
void float_unary(ExecContext& x) {
  uint32_t st = x.s().st;
  const Extended r = Op(x.read_float(0), st);
  x.write_float(x.count() - 1, r, st);
}

// Flags of N, Z from a loaded integer; V = UF = 0 (LDI, LDII, POP).
inline uint32_t load_flags(uint32_t st, uint32_t v) {
  return st::update(st, st::kNZVUF, ((v & 0x80000000u) ? st::kN : 0u) | (v == 0 ? st::kZ : 0u));
}

}  // namespace c30::core::alu
