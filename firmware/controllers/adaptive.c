/* adaptive.c: the Han/Seraji adaptive law, decentralized and centralized.
 * Operation counts and the loop structure follow controls.md §1.3.6:
 *   E = q_r - q, E' = q_r' - q', r_x = w1_x E + w2_x E', u_x = r_x s_x,
 *   S_x += u_x, P_x = P0_x + k1_x u_x + k2T_x S_x,
 *   tau = P_a q_r'' + P_b q_r' + P_c q_r + P_p E + P_v E' + P_f. */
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

float adaptive_step(const AdaptiveParams *p, AdaptiveState *z, const float *in) {
  float qr = in[2];
  float qrd = in[3];
  float qrdd = in[4];
  float E = qr - in[0];
  float Ed = qrd - in[1];
  float s[ADAPTIVE_LAWS];
  float P[ADAPTIVE_LAWS];
  float r = p->w1[0] * E + p->w2[0] * Ed;
  int x;
  s[0] = E;
  s[1] = Ed;
  s[2] = qr;
  s[3] = qrd;
  s[4] = qrdd;
  s[5] = 1.0f;
  for (x = 0; x < ADAPTIVE_LAWS; ++x) {
    float u;
    if (!p->shared) r = p->w1[x] * E + p->w2[x] * Ed;
    u = r * s[x];
    z->S[x] = z->S[x] + u;
    P[x] = p->P0[x] + p->k1[x] * u + p->k2T[x] * z->S[x];
  }
  return P[4] * qrdd + P[3] * qrd + P[2] * qr + P[0] * E + P[1] * Ed + P[5];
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
    const float *j = in + 5 * k;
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
