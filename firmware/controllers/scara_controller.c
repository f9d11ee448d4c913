/* scara_controller.c: the dispatch to the adaptive law or the PID, one call per run of joints. */
#include "scara_controller.h"

#include "adaptive.h"
#include "pid.h"

/* The laws step through the sample's joints by their own stride: it must be the protocol's
 * (a negative array size stops the build otherwise, on the DSP and on the host). */
typedef char adaptive_stride_is_the_protocol_s[ADAPTIVE_IN_WORDS == SCARA_SAMPLE_STRIDE ? 1 : -1];
typedef char pid_stride_is_the_protocol_s[PID_IN_WORDS == SCARA_SAMPLE_STRIDE ? 1 : -1];

static unsigned kind[SCARA_JOINTS]; /* 0 = not configured */
static AdaptiveParams adaptive[SCARA_JOINTS];
static AdaptiveState adaptive_state[SCARA_JOINTS];
static CentralState central_state;
static PidParams pid[SCARA_JOINTS];
static PidState pid_state[SCARA_JOINTS];

/* The dispatch plan: the joints as runs of neighbours with the same law, so
 * that a sample makes one call per run (one for the usual four adaptive
 * joints) instead of one per joint. Rebuilt whenever a joint is configured. */
typedef struct {
  unsigned kind;  /* SCARA_CTRL_*, or 0: the joints get tau = 0 and NOT_CONFIGURED */
  int first;      /* first joint of the run */
  int count;      /* joints in the run */
  int offset;     /* first * SCARA_SAMPLE_STRIDE: where the run's inputs start */
} Run;
static Run plan[SCARA_JOINTS];
static int plan_runs;

static void build_plan(void) {
  int j;
  int central = 1;
  unsigned k;
  for (j = 0; j < SCARA_JOINTS; ++j)
    if (kind[j] != SCARA_CTRL_ADAPTIVE_CENTRAL) central = 0;
  plan_runs = 0;
  for (j = 0; j < SCARA_JOINTS; ++j) {
    k = kind[j];
    /* the centralized law couples all four joints: on only some, those get none */
    if (k == SCARA_CTRL_ADAPTIVE_CENTRAL && !central) k = 0;
    if (plan_runs > 0 && plan[plan_runs - 1].kind == k) {
      plan[plan_runs - 1].count = plan[plan_runs - 1].count + 1;
    } else {
      plan[plan_runs].kind = k;
      plan[plan_runs].first = j;
      plan[plan_runs].count = 1;
      plan[plan_runs].offset = j * SCARA_SAMPLE_STRIDE;
      plan_runs = plan_runs + 1;
    }
  }
}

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
  build_plan();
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
  int r;
  int j;
  if (plan_runs == 0) build_plan(); /* nothing configured yet: one run of kind 0 */
  for (r = 0; r < plan_runs; ++r) {
    const Run *run = plan + r;
    const int first = run->first;
    const float *in = joints + run->offset;
    if (run->kind == SCARA_CTRL_ADAPTIVE) {
      adaptive_step(adaptive + first, adaptive_state + first, in, tau + first, run->count);
    } else if (run->kind == SCARA_CTRL_PID) {
      pid_step(pid + first, pid_state + first, in, tau + first, run->count);
    } else if (run->kind == SCARA_CTRL_ADAPTIVE_CENTRAL) {
      central_step(adaptive, &central_state, joints, tau); /* the plan's only run */
    } else {
      for (j = first; j < first + run->count; ++j) tau[j] = 0.0f;
      status = status | SCARA_STATUS_NOT_CONFIGURED;
    }
  }
  return status;
}
