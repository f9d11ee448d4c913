/* integer arithmetic, division and modulo (runtime helpers) */
int main(void) {
  int a = 1000, b = -7;
  unsigned u = 4000000000u;
  if (a + b != 993) return 1;
  if (a * b != -7000) return 2;
  if (a / b != -142) return 3;
  if (a % b != 6) return 4;
  if (-a / 7 != -142 || -a % 7 != -6) return 5;
  if (u / 3u != 1333333333u) return 6;
  if (u % 10u != 0u) return 7;
  if (123456789 * 10 != 1234567890) return 8;
  if (70000 * 70000 != 605032704) return 9;
  return 0;
}
