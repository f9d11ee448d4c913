/* (float) of a float removes the register's extra precision (C11 6.3.1.8p2): the value
 * then equals what a store keeps, as a PI controller's anti-windup test `us == u` needs. */
volatile float a = 1.0f, b = 0.1f;
float g;

float clampf(float x, float lo, float hi) { return x < lo ? lo : x > hi ? hi : x; }

int main(void) {
  float u = (float)(a + b); /* 1.1 with 32 mantissa bits in a register, cut to 24 */
  float us;
  g = u;
  if (g != u) return 1;          /* the store keeps what the cast kept */
  if (g != (float)u) return 2;
  if ((float)(a + b) != g) return 3;
  us = clampf(u, -2.0f, 2.0f);   /* inside the limits: unchanged */
  if (us != u) return 4;
  /* without the cast the register keeps 32 bits: a + b differs from its stored copy */
  g = a + b;
  if ((float)(a + b) != g) return 5;
  return 0;
}
