/* more live values than registers: spills */
int g(int x) { return x + 1; }
int main(void) {
  int a = 1, b = 2, c = 3, d = 4, e = 5, f = 6, h = 7, i = 8, j = 9, k = 10, l = 11, m = 12, n = 13, o = 14;
  int s = g(a) + g(b);
  s += a + b + c + d + e + f + h + i + j + k + l + m + n + o;
  s += a * b + c * d + e * f + h * i + j * k + l * m + n * o;
  return s - (5 + 105 + 2 + 12 + 30 + 56 + 90 + 132 + 182);
}
