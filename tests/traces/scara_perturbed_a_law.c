/* A deliberately changed SCARA firmware for the golden-trace tests
 * (tests/py/test_golden_traces.py): the a-law's initial gain P_a(0) is 1 %
 * larger than the host sent. Replaying a golden trace must catch it at the
 * first sample whose q_r'' is not zero (sample 1 of trajectory A).
 * The wrapper's call makes each CONFIG answer a few cycles later than
 * recorded; the replay holds the next CONFIG until the mailbox has room
 * (docs/traces.md), so the first divergence is still the changed torque. */
#define adaptive_load adaptive_load_unchanged
#include "adaptive.c"
#undef adaptive_load

void adaptive_load(AdaptiveParams *p, const float *block) {
  adaptive_load_unchanged(p, block);
  p->P0[4] = p->P0[4] * 1.01f; /* the change */
}
