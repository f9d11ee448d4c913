/* tests/bench: code and data in the zero-wait internal RAM, so that cycle counts
 * measure the instructions and pipeline only (no external-bus wait states or cache misses). */
MEMORY
{
  VECS:  origin = 0x000000, length = 0x000040
  RAM0:  origin = 0x809800, length = 0x000400
  RAM1:  origin = 0x809C00, length = 0x000400
}
SECTIONS
{
  .vectors: > VECS
  .text:    > RAM0
  .cinit:   > RAM0
  .const:   > RAM0
  .data:    > RAM1
  .bss:     > RAM1
  .stack:   > RAM1
}
