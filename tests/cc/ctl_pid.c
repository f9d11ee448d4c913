/* a PID controller step over a struct, as the SCARA firmware runs it per joint */
typedef struct { float kp, ki, kd, integ, prev; } Pid;
float pid_step(Pid *p, float err, float dt) {
  float d = (err - p->prev) / dt;
  p->integ += err * dt;
  p->prev = err;
  return p->kp * err + p->ki * p->integ + p->kd * d;
}
int main(void) {
  Pid p = {2.0f, 0.5f, 0.25f, 0.0f, 0.0f};
  if (pid_step(&p, 1.0f, 0.5f) != 2.75f) return 1;   /* 2 + 0.25 + 0.5 */
  if (pid_step(&p, 1.0f, 0.5f) != 2.5f) return 2;    /* 2 + 0.5 + 0 */
  if (pid_step(&p, 0.0f, 0.5f) != 0.0f) return 3;    /* 0 + 0.5 - 0.5 */
  return 0;
}
