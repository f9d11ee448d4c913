// Machine::run_until runs unobserved steps in batches; a host that answers a
// reply from the mailbox's on_reply callback (posting while the DSP runs) must
// see its interrupt at the same cycle as when the machine runs step by step.
#include "../core/run_program.hpp"

namespace {

// A busy main loop (no IDLE: the interrupt lands between arithmetic) and an
// ISR that replies with the inbound word plus the loop counter.
const char* kBusyEcho = R"(
        .sect ".vectors"
        .word start
        .word host_isr            ; INT0
        .text
start:  ldp   stk
        ldi   @stk, sp
        ldi   @mbox, ar7
        ldi   1, ie               ; EINT0
        or    2000h, st
loop:   addi  1, r3
        mpyi  3, r4
        xor   r3, r4
        br    loop
host_isr:
        push  st
        ldi   @inw, ar0
        ldi   *ar0, r0
        addi  r3, r0
        ldi   @outw, ar1
        sti   r0, *ar1
        sti   r0, *+ar7(4)        ; IN_ACK
        ldi   1, r2
        sti   r2, *+ar7(6)        ; DOORBELL: on_reply posts the next message
        pop   st
        reti
stk:    .word 0809f00h
mbox:   .word 0804000h
inw:    .word 0804100h
outw:   .word 0804200h
)";

struct Result {
  c30::core::CpuState state;
  uint64_t cycle = 0, instructions = 0;
  std::vector<c30::sim::MailboxMessage> replies;
};

Result run(c30::sim::Mode mode, bool observed) {
  c30::sim::MachineConfig cfg;
  cfg.mode = mode;
  c30::sim::Machine m(cfg);
  std::string error;
  REQUIRE(m.load(c30::test::build(kBusyEcho), error));
  uint64_t steps = 0;
  if (observed) m.set_observer([](void* n, const c30::core::Cpu&) { ++*static_cast<uint64_t*>(n); }, &steps);
  uint32_t next = 1;
  Result r;
  m.mailbox().on_reply = [&](uint64_t) {
    for (auto& msg : m.take_replies()) r.replies.push_back(std::move(msg));  // the host takes it at once
    if (next < 40) {
      const uint32_t w[] = {next++ * 1000};
      m.post(1, w);
    }
  };
  m.run_until(500);
  const uint32_t w[] = {0};
  m.post(1, w);
  for (uint64_t stop : {777u, 5000u, 60'000u}) {
    m.run_until(stop);
    for (auto& msg : m.take_replies()) r.replies.push_back(std::move(msg));
  }
  r.state = m.cpu().state();
  r.cycle = m.cycle();
  r.instructions = m.cpu().instructions();
  CHECK((steps > 0) == observed);
  return r;
}

}  // namespace

TEST_CASE("posts from on_reply interrupt at the same cycle in batches and step by step", "[sim][batches]") {
  for (auto mode : {c30::sim::Mode::kFunctional, c30::sim::Mode::kCycle}) {
    INFO((mode == c30::sim::Mode::kCycle ? "cycle mode" : "functional mode"));
    const Result fast = run(mode, false), slow = run(mode, true);
    CHECK(fast.replies.size() > 30u);
    REQUIRE(fast.replies.size() == slow.replies.size());
    for (size_t i = 0; i < fast.replies.size(); ++i) {
      INFO("reply " << i);
      CHECK(fast.replies[i].cycle == slow.replies[i].cycle);
      CHECK(fast.replies[i].words == slow.replies[i].words);
    }
    CHECK(fast.state == slow.state);
    CHECK(fast.cycle == slow.cycle);
    CHECK(fast.instructions == slow.instructions);
  }
}

// Only the doorbell reaches the host mid-run, so only it ends a batch; reading
// the IN window, STATUS and writing the OUT window do not (they cost a batch
// end per access before: most of a DSP-in-the-loop sample's overhead).
TEST_CASE("only the mailbox doorbell ends a batch", "[sim][batches]") {
  const char* kReads = R"(
        .text
start:  ldp   mbox
        ldi   @mbox, ar7
        ldi   @inw, ar0
        ldi   @outw, ar1
        ldi   *ar7, r0            ; STATUS
        ldi   *ar0, r1            ; IN window
        sti   r1, *ar1            ; OUT window
        sti   r1, *+ar7(5)        ; OUT_TYPE
        ldi   1, r2
        sti   r2, *+ar7(6)        ; DOORBELL
        addi  1, r3
        addi  1, r3
self:   br    self
mbox:   .word 0804000h
inw:    .word 0804100h
outw:   .word 0804200h
)";
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(c30::test::build(kReads), error));
  const uint32_t w[] = {42};
  m.post(7, w);
  unsigned replies_seen = 0;
  m.mailbox().on_reply = [&](uint64_t) { ++replies_seen; };
  SECTION("an unrecorded run (functional batches) stops right after the doorbell") {
    CHECK(m.cpu().run_fast(1000) == c30::core::StopReason::kNone);
    CHECK(m.cpu().instructions() == 10);
    CHECK(m.cpu().take_peripheral_touched());
    CHECK(m.cpu().state().r[3].mantissa == 0);
  }
  SECTION("a recorded step (cycle-mode batches) flags only the doorbell") {
    for (int i = 1; i <= 12; ++i) {
      INFO("instruction " << i);
      REQUIRE(m.cpu().step() == c30::core::StopReason::kNone);
      CHECK(m.cpu().take_peripheral_touched() == (i == 10));
    }
  }
  CHECK(replies_seen == 1);
  const auto replies = m.take_replies();
  REQUIRE(replies.size() == 1);
  CHECK(replies[0].type == 42u);
  CHECK(replies[0].words == std::vector<uint32_t>{42});
}

TEST_CASE("run_until the end of time stops at the last cycle, idle or running", "[sim][batches]") {
  // UINT64_MAX is the peripherals' "no event": a run to it once spun for ever
  // in the serial ports' schedule. Both modes.
  const char* kSleeper = R"(
        .sect ".vectors"
        .word start
        .word isr
        .text
start:  ldi   1, ie
        or    2000h, st
wait:   idle
        br    wait
isr:    reti
)";
  for (const auto mode : {c30::sim::Mode::kCycle, c30::sim::Mode::kFunctional}) {
    c30::sim::MachineConfig cfg;
    cfg.mode = mode;
    c30::sim::Machine m(cfg);
    std::string error;
    REQUIRE(m.load(c30::test::build(kSleeper), error));
    CHECK(m.run_until(UINT64_MAX) == c30::sim::RunEnd::kCycleLimit);
    CHECK(m.cycle() == c30::sim::Machine::kLastCycle);
    CHECK(m.run_until_idle(UINT64_MAX) == c30::sim::RunEnd::kCycleLimit);
  }
}
