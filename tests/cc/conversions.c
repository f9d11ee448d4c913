int main(void) {
  float f = -2.75f, g = 2.75f;
  int i = (int)f, j = (int)g;
  unsigned u = 3000000000u;
  if (i != -2) return 1;        /* C truncation, not FIX's floor (-3) */
  if (j != 2) return 2;
  if ((int)-0.5f != 0) return 3;
  if ((float)7 != 7.0f) return 4;
  if ((float)-7 != -7.0f) return 5;
  if ((float)u < 2.9e9f || (float)u > 3.1e9f) return 6;
  int k = 5;
  float h = k / 2;              /* integer division first */
  if (h != 2.0f) return 7;
  h = k / 2.0f;
  if (h != 2.5f) return 8;
  return 0;
}
