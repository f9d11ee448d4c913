/* initialised global arrays of structs and partial initialisers */
struct Entry { int id; float gain; int flags[2]; };
struct Entry tab[4] = {{1, 0.5f, {1, 2}}, {2, 1.5f}, {3}};
int main(void) {
  int i, s = 0;
  for (i = 0; i < 4; i++) s += tab[i].id + tab[i].flags[0] + tab[i].flags[1];
  if (s != 9) return 1;
  if (tab[1].gain != 1.5f || tab[2].gain != 0.0f || tab[3].id != 0) return 2;
  return 0;
}
