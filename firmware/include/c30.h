/* c30.h: C30 intrinsics for c30cc programs (docs/c-subset.md, "Intrinsics"). */
#ifndef C30_H
#define C30_H

/* Global interrupt enable: ST bit 13 (GIE). */
#define c30_enable_interrupts()  __asm("\tOR\t0x2000,ST")
#define c30_disable_interrupts() __asm("\tANDN\t0x2000,ST")
/* IDLE: sets GIE and waits for an interrupt. */
#define c30_idle()               __asm("\tIDLE")

/* IE bits (TI-UG 3-9): EINT0..EINT3 = bits 0..3. */
#define C30_IE_INT0 0x1u
#define C30_IE_INT1 0x2u
#define C30_IE_INT2 0x4u
#define C30_IE_INT3 0x8u
void c30_set_ie(unsigned mask);
unsigned c30_get_ie(void);
unsigned c30_get_if(void);
void c30_clear_if(unsigned mask);

/* The external flags XF0/XF1 (IOF, TI-UG 3-11): c30_xf_out makes pin n (0 or 1)
   an output driving level (0 or 1); c30_xf_in makes it an input and returns
   its level (0 or 1). */
void c30_xf_out(unsigned n, unsigned level);
unsigned c30_xf_in(unsigned n);

/* Interrupt vector numbers for __interrupt(N) (TI-UG 6-22, microprocessor mode). */
#define C30_VECTOR_INT0 1
#define C30_VECTOR_INT1 2
#define C30_VECTOR_INT2 3
#define C30_VECTOR_INT3 4
#define C30_VECTOR_TINT0 9
#define C30_VECTOR_TINT1 10

/* A cycle counter on timer 1 (docs/c-subset.md, "Intrinsics"): with the
   internal clock the timer ticks once every 2 CPU cycles (H1/2;
   docs/peripherals.md T1). c30_cycles_start() starts it from 0 with the
   longest period (GO | HLD | CLKSRC, pulse mode); c30_cycles() is the CPU
   cycles since then, to 2 cycles (it wraps after 2^33). The timer is the
   program's: do not also use timer 1 for interrupts. */
#define C30_TIMER1_CONTROL (*(volatile unsigned *)0x808030)
#define C30_TIMER1_COUNTER (*(volatile unsigned *)0x808034)
#define C30_TIMER1_PERIOD  (*(volatile unsigned *)0x808038)
#define c30_cycles_start() (C30_TIMER1_PERIOD = 0xFFFFFFFFu, C30_TIMER1_CONTROL = 0x2C0u)
#define c30_cycles()       (C30_TIMER1_COUNTER * 2u)

#endif
