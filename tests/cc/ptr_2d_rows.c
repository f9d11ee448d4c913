/* rows of a 2-D array as pointers; a transpose in place */
float m[4][4];
void transpose(float a[4][4]) { int i, j; for (i = 0; i < 4; i++) for (j = i + 1; j < 4; j++) { float t = a[i][j]; a[i][j] = a[j][i]; a[j][i] = t; } }
int main(void) {
  int i, j;
  for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) m[i][j] = (float)(4 * i + j);
  transpose(m);
  for (i = 0; i < 4; i++) { float *row = m[i]; for (j = 0; j < 4; j++) if (row[j] != (float)(4 * j + i)) return 1 + 4 * i + j; }
  return 0;
}
