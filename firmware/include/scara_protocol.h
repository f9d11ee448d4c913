/* scara_protocol.h: the messages the SCARA lab exchanges through the mailbox
 * (docs/mailbox.md, "SCARA messages"). Shared by the firmware (c30cc) and the
 * host (C++), so both sides read one definition.
 *
 * Every float word is a C30 single-precision float (c30-facts.md §2), never
 * IEEE; every integer word is a 32-bit two's-complement or unsigned word.
 * Joint j (0-3) of a per-joint block starts at word base + j * stride.
 */
#ifndef C30_SCARA_PROTOCOL_H
#define C30_SCARA_PROTOCOL_H

#define SCARA_JOINTS 4

/* ---- host -> DSP ---- */

/* One control sample. word 0: sample index (unsigned); then per joint j:
 * 1 + 5j: q, q', q_r, q_r', q_r'' (rad, rad/s, rad/s^2; m, m/s, m/s^2 for joint 3). */
#define SCARA_MSG_SAMPLE        0x10u
#define SCARA_SAMPLE_INDEX      0
#define SCARA_SAMPLE_JOINT0     1
#define SCARA_SAMPLE_STRIDE     5
#define SCARA_SAMPLE_Q          0
#define SCARA_SAMPLE_QD         1
#define SCARA_SAMPLE_QR         2
#define SCARA_SAMPLE_QRD        3
#define SCARA_SAMPLE_QRDD       4
#define SCARA_SAMPLE_WORDS      (1 + SCARA_JOINTS * SCARA_SAMPLE_STRIDE) /* 21 */

/* Controller parameters for one joint, sent before the first sample.
 * word 0: joint index; word 1: controller kind (SCARA_CTRL_*); word 2 on:
 * the kind's parameter block (float words, layout below). */
#define SCARA_MSG_CONFIG        0x11u
#define SCARA_CONFIG_JOINT      0
#define SCARA_CONFIG_KIND       1
#define SCARA_CONFIG_PARAMS     2

/* Zeroes the controller state (running sums, integrators); no words. */
#define SCARA_MSG_RESET         0x12u

/* ---- DSP -> host ---- */

/* Torques for a sample. word 0: the sample index it answers; words 1-4:
 * tau_j (N*m; N for joint 3); word 5: status bits (SCARA_STATUS_*). */
#define SCARA_MSG_TORQUE        0x20u
#define SCARA_TORQUE_INDEX      0
#define SCARA_TORQUE_TAU0       1
#define SCARA_TORQUE_STATUS     (1 + SCARA_JOINTS)
#define SCARA_TORQUE_WORDS      (2 + SCARA_JOINTS) /* 6 */

/* Acknowledges a CONFIG or RESET. word 0: the message type it answers;
 * word 1: the joint (CONFIG) or 0; word 2: 0 = accepted, else an error code. */
#define SCARA_MSG_ACK           0x21u
#define SCARA_ACK_WORDS         3
#define SCARA_ACK_OK            0u
#define SCARA_ACK_BAD_JOINT     1u
#define SCARA_ACK_BAD_KIND      2u
#define SCARA_ACK_BAD_LENGTH    3u
#define SCARA_ACK_BAD_TYPE      4u

/* Status bits of a TORQUE reply. */
#define SCARA_STATUS_NOT_CONFIGURED 0x1u /* some joint has no parameters: tau = 0 */
#define SCARA_STATUS_MISSED_SAMPLE  0x2u /* the index skipped (the host missed a reply) */

/* ---- controller kinds and their parameter blocks ---- */

/* Han/Seraji adaptive law (controls.md §1.3.2, §1.3.6), 30 floats:
 * w1[6], w2[6] (per-law error weights: r_x = w1[x] E + w2[x] E'), k1[6]
 * (proportional gains), k2T[6] (integral gains times T), P0[6] (initial
 * gains); laws 0 = p, 1 = v, 2 = c, 3 = b, 4 = a, 5 = f. When all six
 * weights agree (Seraji's shared r, REC2) the firmware computes r once.
 * DECENTRAL: one scalar law per joint (the default). CENTRAL: Eqs. 16-21 as
 * outer products; joint i's block gives row i's weights and gains and the
 * diagonal P0 (off-diagonal initial gains are 0). */
#define SCARA_CTRL_ADAPTIVE     1u
#define SCARA_CTRL_ADAPTIVE_CENTRAL 3u
#define SCARA_ADAPTIVE_LAWS     6
#define SCARA_ADAPTIVE_W1       0
#define SCARA_ADAPTIVE_W2       6
#define SCARA_ADAPTIVE_K1       12
#define SCARA_ADAPTIVE_K2T      18
#define SCARA_ADAPTIVE_P0       24
#define SCARA_ADAPTIVE_PARAMS   30

/* Independent-joint PID (controls.md §1.5.1), 4 floats: Kp, Ki*T, Kd, integrator clamp (0 = none). */
#define SCARA_CTRL_PID          2u
#define SCARA_PID_PARAMS        4

#endif
