/* scara_main.c: the SCARA lab's DSP program. Boots, configures the buses,
 * enables the cache and the host interrupt, then sleeps in IDLE; every
 * mailbox message wakes the host ISR, which answers it (docs/mailbox.md,
 * "SCARA messages"). */
#include <c30.h>
#include <mailbox.h>
#include <scara_protocol.h>

#include "scara_controller.h"

/* Bus control registers (c30-facts.md §3.3). */
#define PRIMARY_BUS_CONTROL   (*(volatile unsigned *)0x808064)
#define EXPANSION_BUS_CONTROL (*(volatile unsigned *)0x808060)
/* Primary bus: SWW = 01 (software wait states), WTCNT = 0, BNKCMP = 16:
 * the evaluation board's zero-wait-state SRAM holds the program. */
#define PRIMARY_BUS_SETTING   0x1008u
/* Expansion bus: SWW = 01, WTCNT = 1: one wait state on the host port. */
#define EXPANSION_BUS_SETTING 0x0028u

static unsigned next_index; /* the sample index expected next */
static int started;

static void reply_ack(unsigned type, unsigned joint, unsigned code) {
  MBOX_OUT[0] = type;
  MBOX_OUT[1] = joint;
  MBOX_OUT[2] = code;
  mbox_send(SCARA_MSG_ACK, SCARA_ACK_WORDS);
}

static void handle_sample(unsigned length) {
  /* The IN window is read through a plain pointer: its words do not change
   * until IN_ACK, so the controller may read each one once, in any order. */
  const float *in = (const float *)MBOX_IN;
  float *tau = (float *)(MBOX_OUT + SCARA_TORQUE_TAU0);
  unsigned index;
  unsigned status;
  if (length != SCARA_SAMPLE_WORDS) {
    reply_ack(SCARA_MSG_SAMPLE, 0, SCARA_ACK_BAD_LENGTH);
    return;
  }
  index = MBOX_IN[SCARA_SAMPLE_INDEX];
  status = scara_compute(in + SCARA_SAMPLE_JOINT0, tau);
  if (started && index != next_index) status = status | SCARA_STATUS_MISSED_SAMPLE;
  started = 1;
  next_index = index + 1;
  MBOX_OUT[SCARA_TORQUE_INDEX] = index;
  MBOX_OUT[SCARA_TORQUE_STATUS] = status;
  mbox_send(SCARA_MSG_TORQUE, SCARA_TORQUE_WORDS);
}

/* Every message but SAMPLE (host_isr hands that one to handle_sample itself). */
static void handle_message(unsigned type, unsigned length) {
  if (type == SCARA_MSG_CONFIG) {
    unsigned joint = MBOX_IN[SCARA_CONFIG_JOINT];
    unsigned code = SCARA_ACK_BAD_LENGTH;
    if (length >= SCARA_CONFIG_PARAMS)
      code = scara_configure(joint, MBOX_IN[SCARA_CONFIG_KIND],
                             (const float *)(MBOX_IN + SCARA_CONFIG_PARAMS),
                             length - SCARA_CONFIG_PARAMS);
    reply_ack(SCARA_MSG_CONFIG, joint, code);
  } else if (type == SCARA_MSG_RESET) {
    scara_reset();
    started = 0;
    reply_ack(SCARA_MSG_RESET, 0, SCARA_ACK_OK);
  } else {
    reply_ack(type, 0, SCARA_ACK_BAD_TYPE);
  }
}

/* The sample that comes every millisecond takes the shortest way: one call
 * from the interrupt to its handler. */
__interrupt(C30_VECTOR_INT0) void host_isr(void) {
  while (mbox_in_ready()) {
    if (MBOX_IN_TYPE == SCARA_MSG_SAMPLE) handle_sample(MBOX_IN_LENGTH);
    else handle_message(MBOX_IN_TYPE, MBOX_IN_LENGTH);
    mbox_ack();
  }
}

int main(void) {
  PRIMARY_BUS_CONTROL = PRIMARY_BUS_SETTING;
  EXPANSION_BUS_CONTROL = EXPANSION_BUS_SETTING;
  __asm("\tOR\t0800h,ST"); /* CE: enable the instruction cache */
  MBOX_CONTROL = 0;        /* posts pulse INT0 */
  c30_set_ie(C30_IE_INT0);
  for (;;) c30_idle();
  return 0;
}
