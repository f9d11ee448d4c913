int main(void) {
  int x = -16;
  unsigned y = 0x80000000u;
  int n = 3;
  if ((x >> 2) != -4) return 1;
  if ((y >> 31) != 1u) return 2;
  if ((1 << n) != 8) return 3;
  if ((x >> n) != -2) return 4;
  if ((y >> n) != 0x10000000u) return 5;
  if ((0xF0F0 & 0xFF00) != 0xF000) return 6;
  if ((0xF0F0 | 0x0F0F) != 0xFFFF) return 7;
  if ((0xF0F0 ^ 0xFFFF) != 0x0F0F) return 8;
  if (~0 != -1) return 9;
  if ((x & 0x7FFFFFFF) != 0x7FFFFFF0) return 10;
  return 0;
}
