/* Brace elision (C11 6.7.9p20): the braces around a sub-aggregate's
   initialisers may be left out; the values then fill it in order. Expected
   values follow from the standard's rule (checked against gcc). */
int a[2][2] = {1, 2, 3, 4};
struct P { int x, y; } ps[2] = {1, 2, 3, 4};
struct P pu[] = {5, 6, 7};                  /* two elements, the last y 0 */
float m[2][3] = {{1.0f}, 4.0f, 5.0f, 6.0f}; /* a braced row, then one elided */
struct S { int v[3]; int w; } s = {1, 2, 3, 4};
char names[2][3] = {"ab", "cd"};            /* strings initialise char rows whole */
struct Q { struct P p; int k; } q[2] = {{7, 8, 9}, 10, 11, 12};
int main(void) {
  struct P loc[2] = {ps[1], ps[0]};          /* struct values initialise a struct whole */
  int b[2][2] = {a[1][1], 9, 8};             /* any scalar fills an elided array row */
  if (a[1][0] != 3 || a[0][1] != 2) return 1;
  if (ps[1].x != 3 || ps[1].y != 4) return 2;
  if (sizeof pu / sizeof pu[0] != 2 || pu[1].x != 7 || pu[1].y != 0) return 3;
  if (m[0][0] != 1.0f || m[0][1] != 0.0f || m[1][0] != 4.0f || m[1][2] != 6.0f) return 4;
  if (s.v[2] != 3 || s.w != 4) return 5;
  if (names[1][1] != 'd' || names[0][2] != 0) return 6;
  if (q[0].p.y != 8 || q[0].k != 9 || q[1].p.x != 10 || q[1].p.y != 11 || q[1].k != 12) return 7;
  if (loc[0].x != 3 || loc[1].y != 2) return 8;
  if (b[0][0] != 4 || b[0][1] != 9 || b[1][0] != 8 || b[1][1] != 0) return 9;
  return 0;
}
