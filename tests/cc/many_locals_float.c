/* more float values live at once than there are registers: spills keep 40 bits */
float k(int i) { return (float)i * 0.3333333f; }
int main(void) {
  float a = k(1), b = k(2), c = k(3), d = k(4), e = k(5), f = k(6), g = k(7), h = k(8), i = k(9);
  float s1 = a + b + c + d + e + f + g + h + i;
  float s2 = i + h + g + f + e + d + c + b + a;
  float r = (a * b + c * d) - (e * f + g * h) + i;
  volatile float keep = r;
  (void)keep;
  if (s1 - s2 > 1e-5f || s2 - s1 > 1e-5f) return 1;
  if (s1 < 14.99f || s1 > 15.01f) return 2;
  return 0;
}
