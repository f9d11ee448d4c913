/* scara_controller.h: the four joints' controllers behind one interface,
 * independent of the mailbox (so the host can compile it natively). */
#ifndef SCARA_CONTROLLER_H
#define SCARA_CONTROLLER_H

#include <scara_protocol.h>

/* Loads joint `joint`'s parameters; returns a SCARA_ACK_* code. */
unsigned scara_configure(unsigned joint, unsigned kind, const float *params, unsigned count);
/* Zeroes every running sum and integrator. */
void scara_reset(void);
/* One sample: `joints` = 4 blocks of q, q', q_r, q_r', q_r''; writes tau[0..3].
 * Returns SCARA_STATUS_* bits. */
unsigned scara_compute(const float *joints, float *tau);

#endif
