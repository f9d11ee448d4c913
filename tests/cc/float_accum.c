/* accumulation in a register keeps 40 bits; a store keeps 32 */
float g;
int main(void) {
  float s = 0.0f;
  int i;
  for (i = 0; i < 100; i++) s += 0.25f;
  if (s != 25.0f) return 1;
  g = 16777216.0f;
  g = g + 1.0f;          /* 2^24 + 1 does not fit in a single */
  if (g != 16777216.0f) return 2;
  return 0;
}
