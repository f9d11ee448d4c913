/* A written (float) of an int or unsigned narrows to single precision too: FLOAT
 * leaves all 32 bits in the register, and the cast keeps the 24 a store keeps
 * (truncated, as STF does). Found by review: (float)u held 4294967295. */
unsigned uid(unsigned x) { return x; }
int iid(int x) { return x; }
float g;

int main(void) {
  unsigned u = uid(0xFFFFFFFFu);
  int i = iid(16777217), j = iid(16777216), n = iid(-16777217);
  float t;
  if ((float)u != 4294967040.0f) return 1;       /* 0xFFFFFF00: the 24 top bits */
  if ((float)i != (float)j) return 2;            /* 2^24 + 1 is no single: 2^24 */
  if ((int)(float)i != 16777216) return 3;
  t = (float)iid(16777217);
  if (t != 16777216.0f) return 4;
  g = (float)i;                                  /* the store keeps what the cast kept */
  if (g != (float)i) return 5;
  if ((float)n != -16777218.0f) return 6;        /* two's complement truncation: toward -inf */
  if ((float)iid(100) != 100.0f) return 7;       /* exact values stay exact */
  return 0;
}
