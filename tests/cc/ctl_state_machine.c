/* an enum-driven state machine with switch */
enum State { IDLE, HOMING, RUN, FAULT };
enum State next(enum State s, int ev) {
  switch (s) {
    case IDLE: return ev == 1 ? HOMING : IDLE;
    case HOMING: if (ev == 2) return RUN; if (ev < 0) return FAULT; return HOMING;
    case RUN: return ev < 0 ? FAULT : ev == 3 ? IDLE : RUN;
    default: return FAULT;
  }
}
int main(void) {
  int evs[8] = {0, 1, 0, 2, 5, 3, 1, -1};
  enum State want[8] = {IDLE, HOMING, HOMING, RUN, RUN, IDLE, HOMING, FAULT};
  enum State s = IDLE;
  int i;
  for (i = 0; i < 8; i++) { s = next(s, evs[i]); if (s != want[i]) return 1 + i; }
  if (next(FAULT, 1) != FAULT) return 10;
  return 0;
}
