int near(float x, float y) { float d = x - y; if (d < 0) d = -d; return d < 1e-5f * (y < 0 ? -y : y) + 1e-30f; }
int main(void) {
  float a = 10.0f, b = 4.0f, c = 3.0f;
  if (!near(a / b, 2.5f)) return 1;
  if (!near(1.0f / c, 0.3333333f)) return 2;
  if (!near(-7.0f / 2.0f, -3.5f)) return 3;
  if (!near(100.0f / -3.0f, -33.333333f)) return 4;
  if (!near(1e6f / 7.0f, 142857.14f)) return 5;
  return 0;
}
