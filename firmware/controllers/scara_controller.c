/* scara_controller.c: per-joint dispatch to the adaptive law or the PID. */
#include "scara_controller.h"

#include "adaptive.h"
#include "pid.h"

static unsigned kind[SCARA_JOINTS]; /* 0 = not configured */
static AdaptiveParams adaptive[SCARA_JOINTS];
static AdaptiveState adaptive_state[SCARA_JOINTS];
static CentralState central_state;
static PidParams pid[SCARA_JOINTS];
static PidState pid_state[SCARA_JOINTS];

unsigned scara_configure(unsigned joint, unsigned k, const float *params, unsigned count) {
  if (joint >= SCARA_JOINTS) return SCARA_ACK_BAD_JOINT;
  if (k == SCARA_CTRL_ADAPTIVE || k == SCARA_CTRL_ADAPTIVE_CENTRAL) {
    if (count != SCARA_ADAPTIVE_PARAMS) return SCARA_ACK_BAD_LENGTH;
    adaptive_load(adaptive + joint, params);
    adaptive_reset(adaptive_state + joint);
  } else if (k == SCARA_CTRL_PID) {
    if (count != SCARA_PID_PARAMS) return SCARA_ACK_BAD_LENGTH;
    pid_load(pid + joint, params);
    pid_reset(pid_state + joint);
  } else {
    return SCARA_ACK_BAD_KIND;
  }
  kind[joint] = k;
  central_reset(&central_state);
  return SCARA_ACK_OK;
}

void scara_reset(void) {
  int j;
  for (j = 0; j < SCARA_JOINTS; ++j) {
    adaptive_reset(adaptive_state + j);
    pid_reset(pid_state + j);
  }
  central_reset(&central_state);
}

unsigned scara_compute(const float *joints, float *tau) {
  unsigned status = 0;
  int j;
  int central = 1;
  for (j = 0; j < SCARA_JOINTS; ++j)
    if (kind[j] != SCARA_CTRL_ADAPTIVE_CENTRAL) central = 0;
  if (central) {
    central_step(adaptive, &central_state, joints, tau);
    return 0;
  }
  for (j = 0; j < SCARA_JOINTS; ++j) {
    const float *in = joints;
    joints = joints + SCARA_SAMPLE_STRIDE;
    if (kind[j] == SCARA_CTRL_ADAPTIVE) {
      tau[j] = adaptive_step(adaptive + j, adaptive_state + j, in);
    } else if (kind[j] == SCARA_CTRL_PID) {
      tau[j] = pid_step(pid + j, pid_state + j, in);
    } else {
      tau[j] = 0.0f; /* not configured, or central on only some joints */
      status = status | SCARA_STATUS_NOT_CONFIGURED;
    }
  }
  return status;
}
