/* pid.h: the independent-joint PID baseline (controls.md §1.5.1). */
#ifndef SCARA_PID_H
#define SCARA_PID_H

typedef struct {
  float kp;    /* N*m/rad */
  float kiT;   /* Ki times the sample period */
  float kd;    /* N*m*s/rad */
  float clamp; /* |integral sum| limit in rad*samples; 0 = none */
} PidParams;

typedef struct {
  float sum; /* sum of E over the samples */
} PidState;

void pid_load(PidParams *p, const float *block);
void pid_reset(PidState *z);
/* One joint's inputs: q, q', q_r, q_r', q_r'' (scara_protocol.h's sample stride). */
#define PID_IN_WORDS 5
/* One sample of `joints` consecutive joints: tau = Kp E + Ki T sum(E) + Kd E'
 * (derivative on the error); joint j uses p[j], z[j], in[PID_IN_WORDS * j ...], out[j]. */
void pid_step(const PidParams *p, PidState *z, const float *in, float *out, int joints);

#endif
