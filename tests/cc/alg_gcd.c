/* Euclid's gcd, iterative and recursive */
int gcd(int a, int b) { while (b) { int t = a % b; a = b; b = t; } return a; }
int rgcd(int a, int b) { return b == 0 ? a : rgcd(b, a % b); }
int main(void) {
  if (gcd(48, 18) != 6) return 1;
  if (rgcd(1071, 462) != 21) return 2;
  if (gcd(17, 5) != 1) return 3;
  if (rgcd(1 << 20, 3 << 12) != 1 << 12) return 4;
  return 0;
}
