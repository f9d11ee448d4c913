/* 3x3 integer matrix product and its determinant */
int a[3][3] = {{1, 2, 3}, {0, 1, 4}, {5, 6, 0}};
int inv[3][3] = {{-24, 18, 5}, {20, -15, -4}, {-5, 4, 1}};
int c[3][3];
int det(int m[3][3]) { return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]); }
int main(void) {
  int i, j, k;
  for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) { int s = 0; for (k = 0; k < 3; k++) s += a[i][k] * inv[k][j]; c[i][j] = s; }
  for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) if (c[i][j] != (i == j)) return 1 + 3 * i + j;
  if (det(a) != 1) return 20;
  return 0;
}
