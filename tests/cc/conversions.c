/* volatile: converted at run time, not folded on the host */
volatile float edge[6] = {-2147483648.0f, -1.0f, -1.5f, -8388607.5f, 8388607.5f, -0.25f};
volatile int int_min = -2147483647 - 1;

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
  /* -2^31 is an int: FIX(2^31) saturated and its negation gave INT_MIN + 1 */
  if ((int)edge[0] != -2147483647 - 1) return 9;
  if ((int)(float)int_min != -2147483647 - 1) return 10;
  if ((int)edge[1] != -1) return 11;
  if ((int)edge[2] != -1) return 12;
  if ((int)edge[3] != -8388607) return 13;
  if ((int)edge[4] != 8388607) return 14;
  if ((int)edge[5] != 0) return 15;
  return 0;
}
