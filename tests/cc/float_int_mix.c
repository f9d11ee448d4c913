/* int and float in one expression: the usual arithmetic conversions */
int main(void) {
  int i = 7;
  float f = 0.5f;
  unsigned u = 3u;
  if (i * f != 3.5f) return 1;
  if (i / 2 * f != 1.5f) return 2;      /* the int division first */
  if ((float)i / 2 != 3.5f) return 3;
  i += f * 4;                           /* 7 + 2.0 */
  if (i != 9) return 4;
  if (u + f != 3.5f) return 5;
  return 0;
}
