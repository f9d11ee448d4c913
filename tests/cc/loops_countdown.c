/* loops counting down, by steps, with an unsigned counter */
int main(void) {
  int s = 0, i;
  unsigned u;
  for (i = 10; i > 0; i -= 3) s += i;
  if (s != 22) return 1;
  s = 0;
  for (u = 5u; u != 0u; u--) s += (int)u;
  if (s != 15) return 2;
  s = 0;
  for (i = -5; i <= 5; i++) s += i * i;
  if (s != 110) return 3;
  return 0;
}
