/* bitwise CRC-32 (reflected, polynomial 0xEDB88320) of "123456789" */
unsigned crc32(const char *s) {
  unsigned c = 0xFFFFFFFFu;
  int k;
  while (*s) {
    c ^= (unsigned)*s++;
    for (k = 0; k < 8; k++) c = (c & 1u) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}
int main(void) {
  if (crc32("123456789") != 0xCBF43926u) return 1;
  if (crc32("") != 0u) return 2;
  return 0;
}
