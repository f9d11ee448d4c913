/* negation, absolute value and sign tests */
float fabs_(float x) { return x < 0 ? -x : x; }
int sign(float x) { return (x > 0) - (x < 0); }
int main(void) {
  if (fabs_(-2.5f) != 2.5f || fabs_(2.5f) != 2.5f || fabs_(0.0f) != 0.0f) return 1;
  if (sign(-1e-20f) != -1 || sign(3.0f) != 1 || sign(0.0f) != 0) return 2;
  if (-(-1.5f) != 1.5f) return 3;
  return 0;
}
