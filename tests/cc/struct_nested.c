/* nested structs, arrays of structs, struct assignment */
typedef struct { float x, y; } Vec;
typedef struct { Vec p[3]; int n; } Poly;
Poly tri = {{{0, 0}, {4, 0}, {0, 3}}, 3};
float area2(const Poly *g) { int i; float s = 0; for (i = 0; i < g->n; i++) { const Vec *a = &g->p[i], *b = &g->p[(i + 1) % g->n]; s += a->x * b->y - b->x * a->y; } return s; }
int main(void) {
  Poly c;
  c = tri;
  if (area2(&c) != 12.0f) return 1;
  c.p[1].x = 8;
  if (area2(&c) != 24.0f || area2(&tri) != 12.0f) return 2;
  return 0;
}
