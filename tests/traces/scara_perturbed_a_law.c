/* A deliberately changed SCARA firmware for the golden-trace tests
 * (tests/py/test_golden_traces.py): the a-law's initial gain P_a(0) is 1 %
 * larger than the host sent. Replaying a golden trace must catch it at the
 * first sample whose q_r'' is not zero (sample 1 of trajectory A).
 * adaptive_load is written out here with its one extra line, so that the
 * firmware differs from the built one in that line alone. */
#define adaptive_load adaptive_load_unchanged
#include "adaptive.c"
#undef adaptive_load

void adaptive_load(AdaptiveParams *p, const float *block) {
  int x;
  p->shared = 1;
  for (x = 0; x < ADAPTIVE_LAWS; ++x) {
    p->w1[x] = block[x];
    p->w2[x] = block[ADAPTIVE_LAWS + x];
    p->k1[x] = block[2 * ADAPTIVE_LAWS + x];
    p->k2T[x] = block[3 * ADAPTIVE_LAWS + x];
    p->P0[x] = block[4 * ADAPTIVE_LAWS + x];
    if (p->w1[x] != p->w1[0] || p->w2[x] != p->w2[0]) p->shared = 0;
  }
  p->P0[4] = p->P0[4] * 1.01f; /* the change */
}
