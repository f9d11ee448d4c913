/* break and continue in nested loops */
int main(void) {
  int i, j, n = 0;
  for (i = 0; i < 10; i++) {
    if (i == 7) break;
    for (j = 0; j < 10; j++) { if (j == i) break; if (j & 1) continue; n++; }
  }
  if (n != 12) return 1;     /* sum over i<7 of ceil(i/2) */
  i = 0;
  do { i += 3; if (i > 10) break; } while (1);
  if (i != 12) return 2;
  return 0;
}
