/* population count three ways */
int pc1(unsigned x) { int n = 0; while (x) { n += x & 1u; x >>= 1; } return n; }
int pc2(unsigned x) { int n = 0; while (x) { x &= x - 1u; n++; } return n; }
int pc3(unsigned x) {
  x = x - ((x >> 1) & 0x55555555u);
  x = (x & 0x33333333u) + ((x >> 2) & 0x33333333u);
  x = (x + (x >> 4)) & 0x0F0F0F0Fu;
  return (int)((x * 0x01010101u) >> 24);
}
unsigned vals[6] = {0u, 1u, 0xFFFFFFFFu, 0x80000000u, 0x12345678u, 0xF0F0F0F0u};
int want[6] = {0, 1, 32, 1, 13, 16};
int main(void) {
  int i;
  for (i = 0; i < 6; i++) {
    if (pc1(vals[i]) != want[i]) return 1 + i;
    if (pc2(vals[i]) != want[i]) return 10 + i;
    if (pc3(vals[i]) != want[i]) return 20 + i;
  }
  return 0;
}
