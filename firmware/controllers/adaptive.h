/* adaptive.h: the Han/Seraji adaptive law (controls.md §1.3.2, §1.3.6).
 * Pure C over float arrays: compiled by c30cc for the DSP and by the host
 * compiler for the host-native cross-check (docs/experiments.md §5). */
#ifndef SCARA_ADAPTIVE_H
#define SCARA_ADAPTIVE_H

#define ADAPTIVE_LAWS 6 /* 0 = p (E), 1 = v (E'), 2 = c (q_r), 3 = b (q_r'), 4 = a (q_r''), 5 = f (1) */

/* One joint's constants, loaded from a SCARA_MSG_CONFIG block. */
typedef struct {
  float w1[ADAPTIVE_LAWS];  /* weight of E in r_x */
  float w2[ADAPTIVE_LAWS];  /* weight of E' in r_x */
  float k1[ADAPTIVE_LAWS];  /* proportional ("instantaneous") gains */
  float k2T[ADAPTIVE_LAWS]; /* integral gains times the sample period */
  float P0[ADAPTIVE_LAWS];  /* initial gains P_x(0) */
  int shared;               /* 1: all laws share one r (Seraji form): computed once */
} AdaptiveParams;

/* One joint's running sums S_x = sum of r_x s_x (rectangular integration). */
typedef struct {
  float S[ADAPTIVE_LAWS];
} AdaptiveState;

/* Copies a SCARA_ADAPTIVE_PARAMS-float block (scara_protocol.h layout). */
void adaptive_load(AdaptiveParams *p, const float *block);
void adaptive_reset(AdaptiveState *z);
/* One joint's inputs: q, q', q_r, q_r', q_r'' (scara_protocol.h's sample stride). */
#define ADAPTIVE_IN_WORDS 5
/* One sample of `joints` consecutive joints, decentralized form: joint j uses
 * p[j] and z[j], reads in[ADAPTIVE_IN_WORDS * j ...] and writes out[j]. */
void adaptive_step(const AdaptiveParams *p, AdaptiveState *z, const float *in, float *out, int joints);

/* Centralized form (Eqs. 16-21 as outer products): the law of row i uses
 * row i's weights and gains over all four joints' signals. */
#define CENTRAL_JOINTS 4
typedef struct {
  float S[ADAPTIVE_LAWS - 1][CENTRAL_JOINTS][CENTRAL_JOINTS]; /* laws p..a: S_x[i][k] */
  float Sf[CENTRAL_JOINTS];                                   /* law f: a vector */
} CentralState;

void central_reset(CentralState *z);
/* `in` = the four joints' ADAPTIVE_IN_WORDS-word blocks back to back; writes tau[0..3]. */
void central_step(const AdaptiveParams *p, CentralState *z, const float *in, float *tau);

#endif
