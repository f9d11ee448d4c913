/* a ring buffer of messages (struct copies) */
typedef struct { int type; float value; } Msg;
Msg q[4];
int rd, wr, count;
int put(const Msg *m) { if (count == 4) return 0; q[wr] = *m; wr = (wr + 1) & 3; count++; return 1; }
int get(Msg *m) { if (count == 0) return 0; *m = q[rd]; rd = (rd + 1) & 3; count--; return 1; }
int main(void) {
  Msg m, o;
  int i;
  for (i = 0; i < 5; i++) { m.type = i; m.value = (float)i * 1.5f; if (put(&m) != (i < 4)) return 1 + i; }
  for (i = 0; i < 4; i++) { if (!get(&o)) return 10 + i; if (o.type != i || o.value != (float)i * 1.5f) return 20 + i; }
  if (get(&o)) return 30;
  return 0;
}
