// Loads, stores, stack operations, compares and the small instructions
// (c30-facts.md §4.4, §4.9; TI-UG chapter 13 instruction pages).
#include "arith/float_ops.hpp"
#include "arith/int_ops.hpp"
#include "core/handlers/alu_forms.hpp"
#include "core/handlers/handlers.hpp"
#include "isa/conditions.hpp"

namespace c30::core::handlers {

namespace {

bool condition_true(const ExecContext& x) { return x.condition_true(); }

}  // namespace

// LDI src, dst: N, Z from the value; V = UF = 0.
void ldi(ExecContext& x) {
  const uint32_t v = x.read_int(0);
  x.write_int(1, v, alu::load_flags(x.s().st, v));
}

void ldf(ExecContext& x) {
  uint32_t st = x.s().st;
  const Extended v = c30::ldf(x.read_float(0), st);
  x.write_float(1, v, st);
}

void lde(ExecContext& x) {
  const Extended v = c30::lde(x.s().r[x.reg(1) & 7u], x.read_float(0));
  x.write_float(1, v, x.s().st);
}

void ldm(ExecContext& x) {
  const Extended v = c30::ldm(x.s().r[x.reg(1) & 7u], x.read_float(0));
  x.write_float(1, v, x.s().st);
}

// FIX: float source, integer destination (bits 31-0; the exponent byte stays).
void fix(ExecContext& x) {
  uint32_t st = x.s().st;
  const uint32_t v = c30::fix(x.read_float(0), st);
  x.write_int(x.count() - 1, v, st);
}

// FLOAT: integer source, float destination.
void float_op(ExecContext& x) {
  uint32_t st = x.s().st;
  const Extended v = c30::float_(x.read_int(0), st);
  x.write_float(x.count() - 1, v, st);
}

// STI src, dst: the register's bits 31-0 to memory; no flags.
void sti(ExecContext& x) { x.cpu.write_data(x.address(1), x.s().get(x.reg(0))); }

// STF src, dst: truncated to single precision (UG 5-13).
void stf(ExecContext& x) { x.cpu.write_data(x.address(1), c30::stf(x.s().r[x.reg(0) & 7u])); }

// PUSH SP pushes the incremented SP: the decode stage increments SP before the
// execute stage reads the source (c30-facts.md §5.2: *++SP = src).
void push(ExecContext& x) {
  const unsigned r = x.reg(0);
  x.cpu.push_named_sp(r == isa::reg::kSP ? x.s().sp + 1 : x.s().get(r));
}
void pushf(ExecContext& x) { x.cpu.push_named_sp(c30::stf(x.s().r[x.reg(0) & 7u])); }

void pop(ExecContext& x) {
  const uint32_t v = x.cpu.pop_named_sp();
  x.write_int(0, v, alu::load_flags(x.s().st, v));
}

void popf(ExecContext& x) {
  uint32_t st = x.s().st;
  const Extended v = c30::ldf(from_single(x.cpu.pop_named_sp()), st);
  x.write_float(0, v, st);
}

// LDIcond / LDFcond: the load happens only if the condition holds, and never
// changes flags (so tests can be chained; c30-facts.md §2.4).
void ldi_cond(ExecContext& x) {
  const uint32_t v = x.read_int(0);  // the operand is read (and ARs updated) either way
  if (condition_true(x)) x.cpu.write_register(x.reg(1), v);
}

void ldf_cond(ExecContext& x) {
  const Extended v = x.read_float(0);
  if (condition_true(x)) x.cpu.write_float_register(x.reg(1) & 7u, v);
}

// Compares and tests write flags whatever the register (UG 13-28).
void cmpi(ExecContext& x) {
  const uint32_t a = x.read_int(1), b = x.read_int(0);
  uint32_t st = x.s().st;
  c30::cmpi(a, b, st);
  x.commit_flags(0, st);
}

void cmpf(ExecContext& x) {
  const Extended a = x.read_float(1), b = x.read_float(0);
  uint32_t st = x.s().st;
  c30::cmpf(a, b, st);
  x.commit_flags(0, st);
}

void tstb(ExecContext& x) {
  const uint32_t a = x.read_int(1), b = x.read_int(0);
  uint32_t st = x.s().st;
  c30::tstb(a, b, st);
  x.commit_flags(0, st);
}

void subc(ExecContext& x) {
  const uint32_t v = c30::subc(x.read_int(1), x.read_int(0));
  x.cpu.write_register(x.reg(1), v);  // no flags
}

namespace {
template <uint32_t (*Op)(uint32_t, uint32_t&)>
void rotate(ExecContext& x) {
  uint32_t st = x.s().st;
  const uint32_t v = Op(x.s().get(x.reg(0)), st);
  x.write_int(0, v, st);
}
}  // namespace

void rotate_rol(ExecContext& x) { rotate<c30::rol>(x); }
void rotate_rolc(ExecContext& x) { rotate<c30::rolc>(x); }
void rotate_ror(ExecContext& x) { rotate<c30::ror>(x); }
void rotate_rorc(ExecContext& x) { rotate<c30::rorc>(x); }

// NOP: nothing, but an indirect operand's AR update (done by the decode stage).
void nop(ExecContext&) {}

// IACK: a dummy read of its operand with the IACK pin active (UG 13-1xx).
void iack(ExecContext& x) { (void)x.cpu.read_data(x.address(0)); }

void idle(ExecContext& x) { x.cpu.enter_idle(); }

// LOPOWER / MAXSPEED (C30 silicon >= 7) change the clock, which c30lab does not
// slow down: they retire as single-cycle instructions (docs/fidelity.md C2).
void lopower(ExecContext&) {}
void maxspeed(ExecContext&) {}

// Interlocked operations (UG 7-13..7-16): XF0 is the request output, XF1 the
// acknowledge input. The CPU holds LDFI/LDII/SIGI (XF0 low) while XF1 is high
// before they reach here (Cpu::step), so these run once the handshake allows.
void ldfi(ExecContext& x) {
  uint32_t st = x.s().st;
  const Extended v = c30::ldf(x.read_float(0), st);
  x.write_float(1, v, st);
}

void ldii(ExecContext& x) {
  const uint32_t v = x.read_int(0);
  x.write_int(1, v, alu::load_flags(x.s().st, v));
}

void stfi(ExecContext& x) {
  stf(x);
  x.cpu.set_xf0(true);
}

void stii(ExecContext& x) {
  sti(x);
  x.cpu.set_xf0(true);
}

void sigi(ExecContext& x) { x.cpu.set_xf0(true); }

}  // namespace c30::core::handlers
