// Parallel instructions (c30-facts.md §4.6): every source, including the
// register a parallel store writes out, is read before any result is written.
#include "arith/float_ops.hpp"
#include "arith/int_ops.hpp"
#include "core/handlers/alu_forms.hpp"
#include "core/handlers/handlers.hpp"

namespace c30::core::handlers {

namespace {

using S = isa::Semantics;

// MPY || ADD/SUB flags (docs/fidelity.md P1, TI leaves them open): N, Z (and
// C for integers) from the add/subtract; V and UF set if either half
// overflowed/underflowed; LV/LUF latch both.
uint32_t combine_flags(uint32_t st_before, uint32_t st_mpy, uint32_t st_add) {
  constexpr uint32_t kEither = st::kV | st::kUF | st::kLV | st::kLUF;
  return (st_add & ~kEither) | ((st_mpy | st_add) & kEither) | (st_before & (st::kLV | st::kLUF));
}

template <alu::FloatBinaryOp Second>
void mpyf_pair(ExecContext& x) {
  const Extended a = x.read_float(1), b = x.read_float(0);
  const Extended c = x.read_float(4), d = x.read_float(3);
  uint32_t st_m = x.s().st, st_a = x.s().st;
  const Extended product = c30::mpyf(a, b, st_m);
  const Extended sum = Second(c, d, st_a);
  x.commit_flags(0, combine_flags(x.s().st, st_m, st_a));
  x.cpu.write_float_register(x.reg(2) & 7u, product);
  x.cpu.write_float_register(x.reg(5) & 7u, sum);
}

template <alu::IntBinaryOp Second>
void mpyi_pair(ExecContext& x) {
  const uint32_t a = x.read_int(1), b = x.read_int(0);
  const uint32_t c = x.read_int(4), d = x.read_int(3);
  uint32_t st_m = x.s().st, st_a = x.s().st;
  const uint32_t product = c30::mpyi(a, b, st_m);
  const uint32_t sum = Second(c, d, st_a);
  x.commit_flags(0, combine_flags(x.s().st, st_m, st_a));
  x.cpu.write_register(x.reg(2), product);
  x.cpu.write_register(x.reg(5), sum);
}

// The first half of an op || store form, by its semantics key.
enum class Shape { kIntBinary, kIntUnary, kFloatBinary, kFloatUnary, kFix, kFloat, kLoadInt, kLoadFloat };

struct OpStore {
  Shape shape;
  alu::IntBinaryOp ib = nullptr;
  alu::IntUnaryOp iu = nullptr;
  alu::FloatBinaryOp fb = nullptr;
  alu::FloatUnaryOp fu = nullptr;
  bool stores_float = false;  // the second half is STF (else STI)
};

OpStore describe(S key) {
  switch (key) {
    case S::kAbsFStF: return {Shape::kFloatUnary, nullptr, nullptr, nullptr, c30::absf, true};
    case S::kAbsIStI: return {Shape::kIntUnary, nullptr, c30::absi};
    case S::kAddF3StF: return {Shape::kFloatBinary, nullptr, nullptr, c30::addf, nullptr, true};
    case S::kAddI3StI: return {Shape::kIntBinary, c30::addi};
    case S::kAnd3StI: return {Shape::kIntBinary, c30::and_};
    case S::kAsh3StI: return {Shape::kIntBinary, c30::ash};
    case S::kFixStI: return {Shape::kFix};
    case S::kFloatStF: return {Shape::kFloat, nullptr, nullptr, nullptr, nullptr, true};
    case S::kLdFStF: return {Shape::kLoadFloat, nullptr, nullptr, nullptr, nullptr, true};
    case S::kLdIStI: return {Shape::kLoadInt};
    case S::kLsh3StI: return {Shape::kIntBinary, c30::lsh};
    case S::kMpyF3StF: return {Shape::kFloatBinary, nullptr, nullptr, c30::mpyf, nullptr, true};
    case S::kMpyI3StI: return {Shape::kIntBinary, c30::mpyi};
    case S::kNegFStF: return {Shape::kFloatUnary, nullptr, nullptr, nullptr, c30::negf, true};
    case S::kNegIStI: return {Shape::kIntUnary, nullptr, c30::negi};
    case S::kNotStI: return {Shape::kIntUnary, nullptr, c30::not_};
    case S::kOr3StI: return {Shape::kIntBinary, c30::or_};
    case S::kSubF3StF: return {Shape::kFloatBinary, nullptr, nullptr, c30::subf, nullptr, true};
    case S::kSubI3StI: return {Shape::kIntBinary, c30::subi};
    case S::kXor3StI: return {Shape::kIntBinary, c30::xor_};
    default: return {Shape::kLoadInt};
  }
}

}  // namespace

void mpyf_addf(ExecContext& x) { mpyf_pair<c30::addf>(x); }
void mpyf_subf(ExecContext& x) { mpyf_pair<c30::subf>(x); }
void mpyi_addi(ExecContext& x) { mpyi_pair<c30::addi>(x); }
void mpyi_subi(ExecContext& x) { mpyi_pair<c30::subi>(x); }

// Two stores: same address -> the second (in written order) is the one kept
// (TI calls it undefined; docs/fidelity.md P2).
void stf_stf(ExecContext& x) {
  const uint32_t a = c30::stf(x.s().r[x.reg(0) & 7u]), b = c30::stf(x.s().r[x.reg(2) & 7u]);
  x.cpu.write_data(x.address(1), a);
  x.cpu.write_data(x.address(3), b);
}

void sti_sti(ExecContext& x) {
  const uint32_t a = x.s().get(x.reg(0)), b = x.s().get(x.reg(2));
  x.cpu.write_data(x.address(1), a);
  x.cpu.write_data(x.address(3), b);
}

// Two loads: into one register -> the second is kept (P2). No flags change.
void ldf_ldf(ExecContext& x) {
  const Extended a = x.read_float(0), b = x.read_float(2);
  x.cpu.write_float_register(x.reg(1) & 7u, a);
  x.cpu.write_float_register(x.reg(3) & 7u, b);
}

void ldi_ldi(ExecContext& x) {
  const uint32_t a = x.read_int(0), b = x.read_int(2);
  x.cpu.write_register(x.reg(1), a);
  x.cpu.write_register(x.reg(3), b);
}

void op_store(ExecContext& x) {
  const OpStore f = describe(x.d().row->semantics);
  const size_t first = x.first_half();  // slots [0, first) = the operation, then (register, memory)
  const size_t dst = first - 1;
  // The stored register is read before the operation writes its destination.
  const unsigned store_reg = x.reg(first) & 7u;
  const uint32_t stored = f.stores_float ? c30::stf(x.s().r[store_reg]) : x.s().get(store_reg);
  uint32_t st = x.s().st;
  switch (f.shape) {
    case Shape::kIntBinary: {
      const uint32_t a = x.read_int(1), b = x.read_int(0);
      const uint32_t v = f.ib(a, b, st);  // before write_int copies st (argument order is unspecified)
      x.write_int(dst, v, st);
      break;
    }
    case Shape::kIntUnary: {
      const uint32_t v = f.iu(x.read_int(0), st);
      x.write_int(dst, v, st);
      break;
    }
    case Shape::kFloatBinary: {
      const Extended a = x.read_float(1), b = x.read_float(0);
      const Extended v = f.fb(a, b, st);
      x.write_float(dst, v, st);
      break;
    }
    case Shape::kFloatUnary: {
      const Extended v = f.fu(x.read_float(0), st);
      x.write_float(dst, v, st);
      break;
    }
    case Shape::kFix: {
      const uint32_t v = c30::fix(x.read_float(0), st);
      x.write_int(dst, v, st);
      break;
    }
    case Shape::kFloat: {
      const Extended v = c30::float_(x.read_int(0), st);
      x.write_float(dst, v, st);
      break;
    }
    case Shape::kLoadInt: {
      const uint32_t v = x.read_int(0);
      x.write_int(dst, v, alu::load_flags(st, v));
      break;
    }
    case Shape::kLoadFloat: {
      const Extended v = c30::ldf(x.read_float(0), st);
      x.write_float(dst, v, st);
      break;
    }
  }
  x.cpu.write_data(x.address(first + 1), stored);
}

}  // namespace c30::core::handlers
