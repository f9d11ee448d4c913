#include <c30.h>
int ticks;
__interrupt(C30_VECTOR_INT0) void on_int0(void) { ticks = ticks + 1; }
int main(void) {
  c30_disable_interrupts();
  return ticks;
}
