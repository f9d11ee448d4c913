/* saturation and dead-band helpers with ternaries */
float sat(float x, float lim) { return x > lim ? lim : x < -lim ? -lim : x; }
float deadband(float x, float w) { return x > w ? x - w : x < -w ? x + w : 0.0f; }
int main(void) {
  if (sat(5.0f, 2.0f) != 2.0f || sat(-5.0f, 2.0f) != -2.0f || sat(1.5f, 2.0f) != 1.5f) return 1;
  if (deadband(0.25f, 0.5f) != 0.0f || deadband(1.0f, 0.5f) != 0.5f || deadband(-3.0f, 0.5f) != -2.5f) return 2;
  return 0;
}
