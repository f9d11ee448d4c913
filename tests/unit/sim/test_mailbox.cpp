// The host mailbox and the host API (docs/mailbox.md): posts raise the host
// interrupt, replies come back stamped with their cycle, overruns are flagged
// and counted, an idle DSP fast-forwards.
#include <span>
#include <tuple>

#include "../core/run_program.hpp"

namespace {

// An ISR that doubles every inbound word and replies with type + 1.
const char* kEcho = R"(
        .sect ".vectors"
        .word start
        .word host_isr            ; INT0
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   @mbox, ar7
        ldi   1, ie               ; EINT0
        or    2000h, st
wait:   idle
        br    wait
host_isr:
        ldi   *+ar7(1), rc        ; IN_LENGTH
        ldi   *+ar7(2), r1        ; IN_TYPE
        addi  1, r1
        sti   r1, *+ar7(5)        ; OUT_TYPE
        ldi   @inw, ar0
        ldi   @outw, ar1
        ldi   *+ar7(1), r2        ; word count for the doorbell
        subi  1, rc
        rptb  copy
        ldi   *ar0++, r0
        addi  r0, r0
copy:   sti   r0, *ar1++
        sti   r0, *+ar7(4)        ; IN_ACK: releases the pin
        sti   r2, *+ar7(6)        ; DOORBELL
        reti
stk:    .word 0809f00h
mbox:   .word 0804000h
inw:    .word 0804100h
outw:   .word 0804200h
)";

}  // namespace

TEST_CASE("host posts, the DSP's ISR replies, stamped with its cycle", "[sim][mailbox]") {
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(c30::test::build(kEcho), error));
  m.run_until(1000);
  REQUIRE(m.cpu().idle());
  const uint32_t words[] = {1, 2, 3};
  const uint64_t posted_at = m.cycle();
  REQUIRE(m.post(7, words) == c30::sim::Mailbox::PostResult::kAccepted);
  m.run_until(posted_at + 5000);
  auto replies = m.take_replies();
  REQUIRE(replies.size() == 1);
  CHECK(replies[0].type == 8u);
  CHECK(replies[0].words == std::vector<uint32_t>{2, 4, 6});
  CHECK(replies[0].cycle > posted_at);
  CHECK(replies[0].cycle < posted_at + 5000);
  CHECK(m.mailbox().inbound_pending() == 0u);
  CHECK(m.mailbox().overruns().empty());
}

TEST_CASE("a post into a full inbound FIFO is rejected and recorded", "[sim][mailbox]") {
  c30::sim::Machine m;
  const uint32_t w[] = {1};
  CHECK(m.post(1, w) == c30::sim::Mailbox::PostResult::kAccepted);
  CHECK(m.post(2, w) == c30::sim::Mailbox::PostResult::kOverrun);  // nothing ran: still unread
  REQUIRE(m.mailbox().overruns().size() == 1);
  CHECK(m.mailbox().overruns()[0].inbound);
  CHECK(m.mailbox().overruns()[0].type == 2u);
  CHECK((m.mailbox().read(c30::sim::mailbox_reg::kStatus, 0) & 0x4u) != 0);
  std::vector<uint32_t> too_long(65, 0);
  CHECK(m.post(3, too_long) == c30::sim::Mailbox::PostResult::kTooLong);
}

TEST_CASE("replies the host does not take overrun the outbound FIFO", "[sim][mailbox]") {
  c30::sim::Mailbox box({0, 1, 2});
  for (uint32_t i = 0; i < 3; ++i) box.write(c30::sim::mailbox_reg::kDoorbell, 0, 100 + i);
  REQUIRE(box.overruns().size() == 1);
  CHECK_FALSE(box.overruns()[0].inbound);
  CHECK(box.overruns()[0].cycle == 102u);
  CHECK(box.take_replies().size() == 2u);
}

TEST_CASE("a doorbell for more words than the OUT window holds sends nothing and is recorded", "[sim][mailbox]") {
  using namespace c30::sim::mailbox_reg;
  c30::sim::Mailbox box;
  box.write(kOutType, 0x22, 10);
  box.write(kDoorbell, 64, 11);  // the whole window: a reply
  box.write(kDoorbell, 65, 12);  // one word more: it was cut to 64 before, silently
  box.write(kDoorbell, 0xFFFFFFFFu, 13);
  const auto replies = box.take_replies();
  REQUIRE(replies.size() == 1u);
  CHECK(replies[0].words.size() == 64u);
  REQUIRE(box.bad_doorbells().size() == 2u);
  CHECK(box.bad_doorbells()[0].cycle == 12u);
  CHECK(box.bad_doorbells()[0].value == 65u);
  CHECK(box.bad_doorbells()[0].type == 0x22u);
  CHECK(box.bad_doorbells()[1].value == 0xFFFFFFFFu);
  CHECK(box.replied() == 1u);
  box.write(kOutType, 0x120, 14);  // a type over 255 (a trace's type field has 8 bits)
  box.write(kDoorbell, 6, 15);
  CHECK(box.take_replies().empty());
  REQUIRE(box.bad_doorbells().size() == 3u);
  CHECK(box.bad_doorbells()[2].type == 0x120u);
  CHECK(box.bad_doorbells()[2].value == 6u);
  box.reset();
  CHECK(box.bad_doorbells().empty());
}

TEST_CASE("the IN window reads the head message as plain words, kept current at post, IN_ACK and reset",
          "[sim][mailbox]") {
  c30::sim::Mailbox box({0, 2, 4});
  c30::core::AddressRange range;
  const uint32_t* window = box.plain_words(range);
  REQUIRE(window);
  CHECK(range.first == c30::sim::mailbox_reg::kInWindow);
  CHECK(range.last == c30::sim::mailbox_reg::kInWindow + 63);
  auto word = [&](uint32_t i) { return box.read(c30::sim::mailbox_reg::kInWindow + i, 0); };
  CHECK(window[0] == 0u);
  const uint32_t first[] = {5, 6, 7}, second[] = {9};
  REQUIRE(box.post(1, first, 10) == c30::sim::Mailbox::PostResult::kAccepted);
  REQUIRE(box.post(2, second, 11) == c30::sim::Mailbox::PostResult::kAccepted);
  for (uint32_t i = 0; i < 4; ++i) CHECK(window[i] == word(i));
  CHECK(window[2] == 7u);  // the head is still the first message
  box.write(c30::sim::mailbox_reg::kInAck, 1, 20);
  CHECK(window[0] == 9u);
  CHECK(window[1] == 0u);  // past the new head's length: 0, not the old message's word
  CHECK(window[2] == word(2));
  box.write(c30::sim::mailbox_reg::kInAck, 1, 21);
  CHECK(window[0] == 0u);
  REQUIRE(box.post(3, first, 30) == c30::sim::Mailbox::PostResult::kAccepted);
  CHECK(window[1] == 6u);
  box.reset();
  CHECK(window[1] == 0u);
}

TEST_CASE("each message reaches the ISR word for word through the CPU's reads of the IN window",
          "[sim][mailbox]") {
  // The echo ISR's first read of the window goes through the bus and its
  // device; the later ones, in this message and the next, take the plain-word
  // path (Bus::plain_device_word), which must see each new head.
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(c30::test::build(kEcho), error));
  m.run_until(1000);
  const uint32_t a[] = {1, 2, 3, 4}, b[] = {10, 20}, c[] = {7, 8, 9};
  for (const auto& [type, words, expect] :
       {std::tuple{7u, std::span<const uint32_t>(a), std::vector<uint32_t>{2, 4, 6, 8}},
        std::tuple{9u, std::span<const uint32_t>(b), std::vector<uint32_t>{20, 40}},
        std::tuple{3u, std::span<const uint32_t>(c), std::vector<uint32_t>{14, 16, 18}}}) {
    REQUIRE(m.post(type, words) == c30::sim::Mailbox::PostResult::kAccepted);
    m.run_until(m.cycle() + 5000);
    auto replies = m.take_replies();
    REQUIRE(replies.size() == 1);
    CHECK(replies[0].type == type + 1);
    CHECK(replies[0].words == expect);
  }
}

TEST_CASE("an idle DSP fast-forwards to the next event", "[sim][mailbox]") {
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(c30::test::build(kEcho), error));
  m.run_until(1000);
  const uint64_t before = m.cpu().instructions();
  m.run_until(10'000'000);  // 10 M cycles of idling
  CHECK(m.cycle() == 10'000'000u);
  CHECK(m.cpu().instructions() == before);
}

TEST_CASE("a timer interrupt wakes an idle DSP through the fast-forward", "[sim][periph]") {
  // Timer 0: period 99, internal clock, pulse mode -> TINT0 every 2 * (99 + 1)
  // cycles (docs/peripherals.md). The ISR counts; IDLE waits between ticks.
  const char* src = R"(
        .sect ".vectors"
        .word start
        .space 8
        .word tick               ; TINT0 at vector 9
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   @t0, ar0
        ldi   99, r0
        sti   r0, *+ar0(8)       ; period
        ldi   2C0h, r0           ; CLKSRC | HLD | GO
        sti   r0, *ar0
        ldi   100h, ie           ; ETINT0
        or    2000h, st
wait:   idle
        br    wait
tick:   addi  1, r5
        reti
stk:    .word 0809f00h
t0:     .word 0808020h
)";
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(c30::test::build(src), error));
  m.run_until(20'000);
  const auto ticks = m.cpu().state().r[5].mantissa;
  CHECK(ticks >= 98u);
  CHECK(ticks <= 100u);
  CHECK(m.cpu().instructions() < 20u + 4u * ticks);  // idle time cost no instructions
}

namespace {
void observe_nothing(void*, const c30::core::Cpu&) {}
}  // namespace

TEST_CASE("run_until_idle returns when the ISR is done, at the same cycle batched and observed", "[sim][mailbox]") {
  uint64_t done[2] = {0, 0};
  for (int observed = 0; observed < 2; ++observed) {
    for (auto mode : {c30::sim::Mode::kFunctional, c30::sim::Mode::kCycle}) {
      c30::sim::MachineConfig config;
      config.mode = mode;
      c30::sim::Machine m(config);
      std::string error;
      REQUIRE(m.load(c30::test::build(kEcho), error));
      if (observed) m.set_observer(&observe_nothing, nullptr);
      m.run_until_idle(100000);
      REQUIRE(m.sleeping());
      const uint64_t booted = m.cycle();
      CHECK(booted < 100);  // it sleeps as soon as it reaches IDLE, not at the limit
      const uint32_t words[] = {5, 6};
      REQUIRE(m.post(3, words) == c30::sim::Mailbox::PostResult::kAccepted);
      CHECK_FALSE(m.sleeping());  // the message waits: the DSP has work
      m.run_until_idle(booted + 100000);
      REQUIRE(m.sleeping());
      const auto replies = m.take_replies();
      REQUIRE(replies.size() == 1);
      CHECK(replies[0].words == std::vector<uint32_t>{10, 12});
      CHECK(m.cycle() > replies[0].cycle);   // RETI and the IDLE came after the doorbell
      CHECK(m.cycle() < booted + 200);
      if (mode == c30::sim::Mode::kCycle) done[observed] = m.cycle();
    }
  }
  CHECK(done[0] == done[1]);
  // With the interrupt masked nothing wakes it: run_until_idle stops at the limit.
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(c30::test::build(kEcho), error));
  m.run_until_idle(100000);
  m.cpu().state().ie = 0;
  const uint32_t w[] = {1};
  REQUIRE(m.post(3, w) == c30::sim::Mailbox::PostResult::kAccepted);
  m.run_until_idle(m.cycle() + 5000);
  CHECK_FALSE(m.sleeping());
  CHECK(m.take_replies().empty());
}
