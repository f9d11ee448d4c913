/* adaptive.c: the Han/Seraji adaptive law, decentralized and centralized.
 * Operation counts and the loop structure follow controls.md §1.3.6:
 *   E = q_r - q, E' = q_r' - q', r_x = w1_x E + w2_x E', u_x = r_x s_x,
 *   S_x += u_x, P_x = P0_x + k1_x u_x + k2T_x S_x,
 *   tau = P_f + P_p E + P_v E' + P_c q_r + P_b q_r' + P_a q_r''
 * (summed in this order; the host-native build sums the same way). */
#include "adaptive.h"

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
}

void adaptive_reset(AdaptiveState *z) {
  int x;
  for (x = 0; x < ADAPTIVE_LAWS; ++x) z->S[x] = 0.0f;
}

/* One law x with signal s: u = r s, S += u, and its term P_x s of tau.
 * Written out per law (no arrays, no loop) so that every parameter is a
 * constant offset from p; u and S are block-local so that their short lives
 * let the register allocator keep everything in registers. */
#define ADAPTIVE_LAW(x, r, s)                                     \
  {                                                               \
    float u = (r) * (s);                                          \
    float S = z->S[x] + u;                                        \
    z->S[x] = S;                                                  \
    tau = tau + (p->P0[x] + p->k1[x] * u + p->k2T[x] * S) * (s);  \
  }

void adaptive_step(const AdaptiveParams *p, AdaptiveState *z, const float *in, float *out, int joints) {
  /* One call for a run of joints: the registers are saved and restored once
   * per sample, not once per joint (docs/performance.md, "Eleventh round"). */
  for (; joints > 0; --joints) {
    /* q_r, q_r', q_r'' are read from `in` where they are used: fewer values
     * live at once, so they all stay in the eight extended registers. */
    float E = in[2] - in[0];
    float Ed = in[3] - in[1];
    float r;
    float tau;
    /* law f (s = 1) first: its P_f is the constant term of tau */
    if (p->shared) {
      r = p->w1[0] * E + p->w2[0] * Ed;
      z->S[5] = z->S[5] + r;
      tau = p->P0[5] + p->k1[5] * r + p->k2T[5] * z->S[5];
      ADAPTIVE_LAW(0, r, E)
      ADAPTIVE_LAW(1, r, Ed)
      ADAPTIVE_LAW(2, r, in[2])
      ADAPTIVE_LAW(3, r, in[3])
      ADAPTIVE_LAW(4, r, in[4])
    } else {
      /* Han's literal form: every law has its own weighting r_x */
      r = p->w1[5] * E + p->w2[5] * Ed;
      z->S[5] = z->S[5] + r;
      tau = p->P0[5] + p->k1[5] * r + p->k2T[5] * z->S[5];
      ADAPTIVE_LAW(0, p->w1[0] * E + p->w2[0] * Ed, E)
      ADAPTIVE_LAW(1, p->w1[1] * E + p->w2[1] * Ed, Ed)
      ADAPTIVE_LAW(2, p->w1[2] * E + p->w2[2] * Ed, in[2])
      ADAPTIVE_LAW(3, p->w1[3] * E + p->w2[3] * Ed, in[3])
      ADAPTIVE_LAW(4, p->w1[4] * E + p->w2[4] * Ed, in[4])
    }
    *out = tau;
    out = out + 1;
    p = p + 1;
    z = z + 1;
    in = in + ADAPTIVE_IN_WORDS;
  }
}

void central_reset(CentralState *z) {
  int x, i, k;
  for (x = 0; x < ADAPTIVE_LAWS - 1; ++x)
    for (i = 0; i < CENTRAL_JOINTS; ++i)
      for (k = 0; k < CENTRAL_JOINTS; ++k) z->S[x][i][k] = 0.0f;
  for (i = 0; i < CENTRAL_JOINTS; ++i) z->Sf[i] = 0.0f;
}

void central_step(const AdaptiveParams *p, CentralState *z, const float *in, float *tau) {
  float s[ADAPTIVE_LAWS - 1][CENTRAL_JOINTS]; /* s_x,k: E, E', q_r, q_r', q_r'' of joint k */
  float E[CENTRAL_JOINTS];
  float Ed[CENTRAL_JOINTS];
  int i, k, x;
  for (k = 0; k < CENTRAL_JOINTS; ++k) {
    const float *j = in + ADAPTIVE_IN_WORDS * k;
    E[k] = j[2] - j[0];
    Ed[k] = j[3] - j[1];
    s[0][k] = E[k];
    s[1][k] = Ed[k];
    s[2][k] = j[2];
    s[3][k] = j[3];
    s[4][k] = j[4];
  }
  for (i = 0; i < CENTRAL_JOINTS; ++i) {
    const AdaptiveParams *c = p + i;
    float r = c->w1[5] * E[i] + c->w2[5] * Ed[i];
    float acc;
    z->Sf[i] = z->Sf[i] + r;
    acc = c->P0[5] + c->k1[5] * r + c->k2T[5] * z->Sf[i];
    for (x = 0; x < ADAPTIVE_LAWS - 1; ++x) {
      r = c->w1[x] * E[i] + c->w2[x] * Ed[i];
      for (k = 0; k < CENTRAL_JOINTS; ++k) {
        float u = r * s[x][k];
        float P;
        z->S[x][i][k] = z->S[x][i][k] + u;
        P = c->k1[x] * u + c->k2T[x] * z->S[x][i][k];
        if (k == i) P = P + c->P0[x];
        acc = acc + P * s[x][k];
      }
    }
    tau[i] = acc;
  }
}
