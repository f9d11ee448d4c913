/* pid.c: the PID baseline; forward-Euler integral, derivative on the error. */
#include "pid.h"

void pid_load(PidParams *p, const float *block) {
  p->kp = block[0];
  p->kiT = block[1];
  p->kd = block[2];
  p->clamp = block[3];
}

void pid_reset(PidState *z) { z->sum = 0.0f; }

void pid_step(const PidParams *p, PidState *z, const float *in, float *out, int joints) {
  for (; joints > 0; --joints) {
    float E = in[2] - in[0];
    float Ed = in[3] - in[1];
    float sum = z->sum + E;
    if (p->clamp > 0.0f) {
      if (sum > p->clamp) sum = p->clamp;
      if (sum < -p->clamp) sum = -p->clamp;
    }
    z->sum = sum;
    *out = p->kp * E + p->kiT * sum + p->kd * Ed;
    out = out + 1;
    p = p + 1;
    z = z + 1;
    in = in + PID_IN_WORDS;
  }
}
