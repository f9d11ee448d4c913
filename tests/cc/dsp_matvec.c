/* a 4x4 matrix times a vector, rows through pointers */
float m[4][4] = {{1, 2, 3, 4}, {0.5f, 0, -1, 2}, {0, 0, 1, 0}, {-2, 0.25f, 0, 8}};
float v[4] = {1, -2, 0.5f, 4};
float out[4];
void matvec(float a[4][4], const float *x, float *y) {
  int i, j;
  for (i = 0; i < 4; i++) { float s = 0; for (j = 0; j < 4; j++) s += a[i][j] * x[j]; y[i] = s; }
}
int main(void) {
  matvec(m, v, out);
  if (out[0] != 14.5f) return 1;
  if (out[1] != 8.0f) return 2;
  if (out[2] != 0.5f) return 3;
  if (out[3] != 29.5f) return 4;
  return 0;
}
