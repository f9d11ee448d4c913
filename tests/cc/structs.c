struct pt { int x, y; };
struct box { struct pt lo, hi; float w; };
struct box gb = {{1, 2}, {3, 4}, 0.5f};
int area(const struct box *b) { return (b->hi.x - b->lo.x) * (b->hi.y - b->lo.y); }
int main(void) {
  struct box b;
  struct pt p = {7, 8};
  b.lo.x = 0; b.lo.y = 0; b.hi = p;
  b.w = 1.0f;
  if (area(&b) != 56) return 1;
  if (area(&gb) != 4) return 2;
  if (gb.w != 0.5f) return 3;
  b = gb;
  if (b.hi.y != 4) return 4;
  if (sizeof(struct box) != 5) return 5;
  return 0;
}
