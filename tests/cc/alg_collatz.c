/* Collatz trajectory lengths */
int steps(unsigned n) { int k = 0; while (n != 1u) { n = (n & 1u) ? 3u * n + 1u : n / 2u; k++; } return k; }
int main(void) {
  if (steps(27u) != 111) return 1;
  if (steps(97u) != 118) return 2;
  if (steps(1u) != 0) return 3;
  return 0;
}
