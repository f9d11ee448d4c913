/* mailbox.h: the host mailbox at 0x804000 (docs/mailbox.md). */
#ifndef C30_MAILBOX_H
#define C30_MAILBOX_H

#define MBOX_BASE        0x804000
#define MBOX_STATUS      (*(volatile unsigned *)0x804000)
#define MBOX_IN_LENGTH   (*(volatile unsigned *)0x804001)
#define MBOX_IN_TYPE     (*(volatile unsigned *)0x804002)
#define MBOX_IN_SEQUENCE (*(volatile unsigned *)0x804003)
#define MBOX_IN_ACK      (*(volatile unsigned *)0x804004)
#define MBOX_OUT_TYPE    (*(volatile unsigned *)0x804005)
#define MBOX_DOORBELL    (*(volatile unsigned *)0x804006)
#define MBOX_CONTROL     (*(volatile unsigned *)0x804007)
#define MBOX_CLEAR_FLAGS (*(volatile unsigned *)0x804008)
#define MBOX_IN          ((volatile unsigned *)0x804100)
#define MBOX_OUT         ((volatile unsigned *)0x804200)

#define MBOX_IN_READY    0x1u
#define MBOX_OUT_FULL    0x2u

/* 1 when an inbound message is waiting. */
#define mbox_in_ready()        ((MBOX_STATUS & MBOX_IN_READY) != 0)
/* Done with the head message. */
#define mbox_ack()             (MBOX_IN_ACK = 1)
/* Sends the first n words of the OUT window as a reply of type t. */
#define mbox_send(t, n)        (MBOX_OUT_TYPE = (t), MBOX_DOORBELL = (n))

#endif
