enum color { RED, GREEN = 5, BLUE };
int code(int c) {
  switch (c) {
    case RED: return 100;
    case GREEN: return 200;
    case BLUE:
    case 7: return 300;
    default: break;
  }
  return -1;
}
int main(void) {
  if (code(RED) != 100 || code(5) != 200 || code(6) != 300 || code(7) != 300 || code(9) != -1) return 1;
  return BLUE - 6;
}
