int g[5] = {1, 2, 3, 4, 5};
int m[3][4];
int main(void) {
  int a[10];
  int i, j, s = 0;
  for (i = 0; i < 10; i++) a[i] = i * i;
  for (i = 0; i < 10; i++) s += a[i];
  if (s != 285) return 1;
  for (i = 0; i < 5; i++) s -= g[i];
  if (s != 270) return 2;
  for (i = 0; i < 3; i++) for (j = 0; j < 4; j++) m[i][j] = i * 10 + j;
  if (m[2][3] != 23 || m[1][0] != 10) return 3;
  if (sizeof(m) != 12 || sizeof(m[0]) != 4) return 4;
  return 0;
}
