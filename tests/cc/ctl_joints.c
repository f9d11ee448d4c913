/* a struct of float arrays and loops over the joints (the controllers' shape) */
#define NJ 4
typedef struct { float q[NJ], dq[NJ], tau[NJ]; float kp[NJ], kd[NJ]; } Arm;
Arm arm;
void control(Arm *a, const float *qd) {
  int j;
  for (j = 0; j < NJ; j++) a->tau[j] = a->kp[j] * (qd[j] - a->q[j]) - a->kd[j] * a->dq[j];
}
int main(void) {
  float qd[NJ] = {1.0f, -1.0f, 0.5f, 0.0f};
  int j;
  for (j = 0; j < NJ; j++) { arm.kp[j] = (float)(j + 1); arm.kd[j] = 0.5f; arm.q[j] = 0.25f * (float)j; arm.dq[j] = 1.0f; }
  control(&arm, qd);
  if (arm.tau[0] != 0.5f) return 1;     /* 1*(1-0) - 0.5 */
  if (arm.tau[1] != -3.0f) return 2;    /* 2*(-1-0.25) - 0.5 */
  if (arm.tau[2] != -0.5f) return 3;    /* 3*(0.5-0.5) - 0.5 */
  if (arm.tau[3] != -3.5f) return 4;    /* 4*(0-0.75) - 0.5 */
  return 0;
}
