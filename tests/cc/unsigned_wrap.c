/* unsigned wrap-around and large constants */
int main(void) {
  unsigned a = 0xFFFFFFF0u, b = 0x20u;
  if (a + b != 0x10u) return 1;
  if (b - a != 0x30u) return 2;
  if (a * 2u != 0xFFFFFFE0u) return 3;
  if (a / b != 0x7FFFFFFu) return 4;
  if ((a >> 28) != 15u || (a << 4) != 0xFFFFFF00u) return 5;
  if (!(a > b) || (a < b)) return 6;
  return 0;
}
