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
/* tau = Kp E + Ki T sum(E) + Kd E' (derivative on the error); `in` as adaptive_step. */
float pid_step(const PidParams *p, PidState *z, const float *in);

#endif
