// The instruction handlers that are not one of the generic ALU shapes
// (alu_forms.hpp), grouped by the file that holds them.
#pragma once

#include "core/handlers/exec_context.hpp"

namespace c30::core::handlers {

// data_moves.cpp: loads, stores, stack, exponent/mantissa loads, conditional
// loads, NOP, IACK, compares and tests, power control, interlocked operations.
void ldi(ExecContext&);
void ldf(ExecContext&);
void lde(ExecContext&);
void ldm(ExecContext&);
void fix(ExecContext&);
void float_op(ExecContext&);
void sti(ExecContext&);
void stf(ExecContext&);
void push(ExecContext&);
void pushf(ExecContext&);
void pop(ExecContext&);
void popf(ExecContext&);
void ldi_cond(ExecContext&);
void ldf_cond(ExecContext&);
void cmpi(ExecContext&);
void cmpf(ExecContext&);
void tstb(ExecContext&);
void subc(ExecContext&);
void rotate_rol(ExecContext&);
void rotate_rolc(ExecContext&);
void rotate_ror(ExecContext&);
void rotate_rorc(ExecContext&);
void nop(ExecContext&);
void iack(ExecContext&);
void idle(ExecContext&);
void lopower(ExecContext&);
void maxspeed(ExecContext&);
void ldfi(ExecContext&);
void ldii(ExecContext&);
void stfi(ExecContext&);
void stii(ExecContext&);
void sigi(ExecContext&);

// control.cpp: branches, calls, returns, traps, repeats, SWI.
void br(ExecContext&);
void brd(ExecContext&);
void call(ExecContext&);
void rptb(ExecContext&);
void rpts(ExecContext&);
void swi(ExecContext&);
void bcond(ExecContext&);
void bcond_delayed(ExecContext&);
void dbcond(ExecContext&);
void dbcond_delayed(ExecContext&);
void callcond(ExecContext&);
void trapcond(ExecContext&);
void reticond(ExecContext&);
void retscond(ExecContext&);

// parallel.cpp: the two parallel groups.
void mpyf_addf(ExecContext&);
void mpyf_subf(ExecContext&);
void mpyi_addi(ExecContext&);
void mpyi_subi(ExecContext&);
void stf_stf(ExecContext&);
void sti_sti(ExecContext&);
void ldf_ldf(ExecContext&);
void ldi_ldi(ExecContext&);
void op_store(ExecContext&);  // every op || STF/STI form, by semantics key

}  // namespace c30::core::handlers
