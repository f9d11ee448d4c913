// Capture from a running Machine and replay against the same and a changed
// firmware (tests/unit/trace/scale_echo.asm: tau_j = gain * q_j).
#include <cmath>
#include <cstdio>

#include "../core/run_program.hpp"
#include "arith/formats.hpp"
#include "firmware/include/scara_protocol.h"
#include "host/trace/capture.hpp"
#include "host/trace/replay.hpp"
#include "trace_test_util.hpp"

using namespace c30::trace;

namespace {

std::string firmware_source(const std::string& gain = "2.0") {
  std::string src = c30::test::slurp(std::string(C30_TRACE_TEST_DIR) + "/scale_echo.asm");
  const size_t at = src.rfind(".float 2.0");
  REQUIRE(at != std::string::npos);
  return src.replace(at, 10, ".float " + gain);
}

// A short experiment: a CONFIG, then 8 samples every 2000 cycles; joint 0's q
// is 0 for samples 0-2 and 0.5 * k from sample 3 on.
void run_experiment(c30::sim::Machine& m, MachineCapture& cap, std::vector<std::vector<uint32_t>>* torques = nullptr) {
  m.run_until(1000);
  const uint32_t config[] = {0, SCARA_CTRL_PID, c30::encode_single(1.0).word, 0, 0, 0};
  REQUIRE(cap.post(SCARA_MSG_CONFIG, config) == c30::sim::Mailbox::PostResult::kAccepted);
  for (uint32_t k = 0; k < 8; ++k) {
    m.run_until(3000 + 2000 * uint64_t{k});
    for (auto& r : cap.take_replies()) {
      if (torques && r.type == SCARA_MSG_TORQUE) torques->push_back(r.words);
    }
    std::vector<uint32_t> sample(SCARA_SAMPLE_WORDS, 0);
    sample[0] = k;
    for (uint32_t j = 0; j < 4; ++j) {
      const double q = j == 0 ? (k >= 3 ? 0.5 * k : 0.0) : 0.25 * j;
      sample[SCARA_SAMPLE_JOINT0 + SCARA_SAMPLE_STRIDE * j] = c30::encode_single(q).word;
    }
    REQUIRE(cap.post(SCARA_MSG_SAMPLE, sample) == c30::sim::Mailbox::PostResult::kAccepted);
  }
  m.run_until(m.cycle() + 2000);
  for (auto& r : cap.take_replies()) {
    if (torques && r.type == SCARA_MSG_TORQUE) torques->push_back(r.words);
  }
}

Trace capture_trace(const c30::test::TempDir& dir, const c30::coff::File& fw, const c30::sim::MachineConfig& cfg = {}) {
  c30::sim::Machine m(cfg);
  std::string error;
  REQUIRE(m.load(fw, error));
  {
    TraceWriter w(dir / "run.log", info_for(m.config(), "", "[experiment]\n"));
    MachineCapture cap(m, &w);
    std::vector<std::vector<uint32_t>> torques;
    run_experiment(m, cap, &torques);
    REQUIRE(torques.size() == 8u);
    CHECK(c30::single_to_double(torques[4][1]) == 4.0);  // 2.0 * 0.5 * 4
    w.close();
  }
  return read_trace(dir / "run.log", {.require_sidecar = true});
}

// The trace with message `i` taken out (the log lines of the others kept).
Trace without(const Trace& t, size_t i) {
  Trace r = t;
  r.messages.erase(r.messages.begin() + static_cast<std::ptrdiff_t>(i));
  r.first_line.erase(r.first_line.begin() + static_cast<std::ptrdiff_t>(i));
  return r;
}

}  // namespace

TEST_CASE("capture records every message with its cycle and sequence", "[trace][capture]") {
  c30::test::TempDir dir;
  const auto fw = c30::test::build(firmware_source());
  const Trace t = capture_trace(dir, fw);
  REQUIRE(t.messages.size() == 18u);  // CONFIG + ACK, 8 x (SAMPLE + TORQUE)
  CHECK(t.messages[0].type == SCARA_MSG_CONFIG);
  CHECK(t.messages[0].cycle == 1000u);
  CHECK(t.messages[1].type == SCARA_MSG_ACK);
  CHECK(t.messages[1].direction == Direction::kDspToHost);
  CHECK(t.messages[1].cycle > 1000u);
  CHECK(t.messages[1].words == std::vector<uint32_t>{SCARA_MSG_CONFIG, 0, 0});
  CHECK(t.messages[17].sequence == 8u);
  CHECK(t.messages[2].words.size() == 21u);
  // Capture off: the same run, nothing written, the same replies.
  c30::sim::Machine m;
  std::string error;
  REQUIRE(m.load(fw, error));
  MachineCapture off(m, nullptr);
  std::vector<std::vector<uint32_t>> torques;
  run_experiment(m, off, &torques);
  CHECK(torques.size() == 8u);
  CHECK_FALSE(off.capturing());
}

TEST_CASE("replay against the recorded firmware is identical, cycles included", "[trace][replay]") {
  c30::test::TempDir dir;
  const auto fw = c30::test::build(firmware_source());
  const Trace t = capture_trace(dir, fw);
  const ReplayResult r = replay(t, fw, {.strict_timing = true});
  INFO(r.first_divergence);
  CHECK_FALSE(r.diverged);
  CHECK(r.posts == 9u);
  CHECK(r.posts_off_cycle == 0u);
  CHECK(r.replies_expected == 9u);
  CHECK(r.replies_identical == 9u);
  CHECK(r.reply_cycles_differing == 0u);
  // Re-recording the replay gives the same log, byte for byte.
  {
    TraceWriter w(dir / "again.log", t.info);
    ReplayOptions o;
    o.record = &w;
    CHECK_FALSE(replay(t, fw, o).diverged);
  }
  CHECK(c30::test::slurp(dir / "again.log") == c30::test::slurp(dir / "run.log"));
}

TEST_CASE("the sidecar keeps the machine's bus settings, and replay builds that machine", "[trace][replay][sidecar]") {
  // The firmware runs from external memory, so the memory's own wait states
  // (RDY) move every reply; a replay on the default machine would not match.
  const char* map = R"(
MEMORY {
  VECS: origin = 0x000000, length = 0x40
  EXT:  origin = 0x001000, length = 0x1000
  RAM1: origin = 0x809C00, length = 0x400
}
SECTIONS {
  .vectors: > VECS
  .text: > EXT
  .data: > RAM1
  .bss:  > RAM1
}
)";
  c30::test::TempDir dir;
  const auto fw = c30::test::build(firmware_source(), map);
  c30::sim::MachineConfig cfg;
  cfg.bus.primary_memory = {{0x000000, 0x003FFF}};
  cfg.bus.primary_ready_wait_states = 9;
  cfg.on_unmapped = c30::core::UnmappedPolicy::kStop;
  const Trace t = capture_trace(dir, fw, cfg);
  REQUIRE(t.info.setup);
  CHECK(t.info.setup->primary_memory == std::vector<AddressSpan>{{0x000000, 0x003FFF}});
  CHECK(t.info.setup->expansion_memory == std::vector<AddressSpan>{{0x800000, 0x801FFF}});
  CHECK(t.info.setup->primary_ready_wait_states == 9u);
  CHECK(t.info.setup->on_unmapped == "stop");
  CHECK(t.info.setup->timer_match == "next_increment");
  const ReplayResult same = replay(t, fw, {.strict_timing = true});
  INFO(same.first_divergence);
  CHECK_FALSE(same.diverged);
  CHECK(same.reply_cycles_differing == 0u);
  Trace older = t;  // a sidecar without the settings: the default machine
  older.info.setup.reset();
  const ReplayResult other = replay(older, fw, {.strict_timing = true});
  CHECK(other.diverged);
  CHECK(other.reply_cycles_differing > 0u);
}

TEST_CASE("a changed gain is caught at the first reply it changes", "[trace][replay]") {
  c30::test::TempDir dir;
  const Trace t = capture_trace(dir, c30::test::build(firmware_source()));
  const auto changed = c30::test::build(firmware_source("2.5"));
  const ReplayResult r = replay(t, changed);
  REQUIRE(r.diverged);
  // Samples 0-2 have q_0 = 0, and q_1..3 give tau_1..3 that also change... so
  // the first TORQUE already differs in tau1: message 3 (CONFIG, ACK, SAMPLE 0, TORQUE 0).
  CHECK(r.first_message == 3u);
  CHECK_THAT(r.first_divergence, Catch::Contains("DSP->host TORQUE seq 1"));
  CHECK_THAT(r.first_divergence, Catch::Contains("word 2 (tau1): expected 0xFF000000 (0.5), actual 0xFF200000 (0.625)"));
  CHECK(r.replies_differing == 8u);
  CHECK(r.replies_identical == 1u);  // the ACK
  // Tolerance mode: per-signal RMS and max of the differences.
  const ReplayResult tol = replay(t, changed, {.tolerance_mode = true, .tolerance = 2.0});
  CHECK_FALSE(tol.diverged);
  // Replies that differ within the tolerance are counted apart from identical ones (all were "identical").
  CHECK(tol.replies_identical == 1u);
  CHECK(tol.replies_within_tolerance == 8u);
  CHECK_THAT(tol.totals(), Catch::Contains("1 identical, 8 within tolerance, 0 differing"));
  CHECK_THAT(r.totals(), !Catch::Contains("within tolerance"));
  bool seen = false;
  for (const auto& s : tol.signals) {
    if (s.name == "TORQUE.tau0") {
      seen = true;
      CHECK(s.count == 8u);
      CHECK(s.max_abs == Approx(0.5 * 0.5 * 7));  // q = 3.5 at sample 7
      CHECK(s.rms() > 0);
    }
  }
  CHECK(seen);
  CHECK(replay(t, changed, {.tolerance_mode = true, .tolerance = 0.1}).diverged);
}

TEST_CASE("a post that finds the FIFO full waits for room unless timing is strict", "[trace][replay]") {
  // The changed firmware answers the CONFIG (posted at cycle 1000) 3000 cycles
  // later: SAMPLE 0, recorded at 3000, finds it still unread. Its words are
  // the recorded ones, so only the timing differs.
  c30::test::TempDir dir;
  const Trace t = capture_trace(dir, c30::test::build(firmware_source()));
  std::string src = firmware_source();
  const size_t at = src.find("other:  sti   r1, *ar1");
  REQUIRE(at != std::string::npos);
  src.replace(at, 6, "other:  rpts  2999\n        nop\n       ");
  const auto slow = c30::test::build(src);
  const ReplayResult r = replay(t, slow);
  INFO(r.first_divergence);
  CHECK_FALSE(r.diverged);
  CHECK(r.replies_identical == 9u);
  CHECK(r.posts_waited == 1u);
  CHECK(r.posts_off_cycle == 1u);
  CHECK(r.max_wait >= 1000u);  // the NOPs alone end ~4000
  CHECK(r.max_wait < 1100u);
  CHECK(r.reply_cycles_differing >= 2u);  // the ACK, and TORQUE 0 after the late SAMPLE
  CHECK_THAT(r.totals(), Catch::Contains("1 after their recorded cycle (1 held until the inbound FIFO had room, up to "));
  // Strict timing: no waiting. The late ACK is the first divergence; the
  // SAMPLE posted into the full FIFO is rejected, so its TORQUE never comes.
  const ReplayResult strict = replay(t, slow, {.strict_timing = true});
  REQUIRE(strict.diverged);
  CHECK(strict.first_message == 1u);  // CONFIG, ACK
  CHECK_THAT(strict.first_divergence, Catch::Contains("DSP->host ACK seq 0"));
  CHECK(strict.posts_waited == 0u);
  CHECK(strict.replies_identical < 9u);
  // A wait too short to reach the ACK posts anyway: rejected, a divergence.
  const ReplayResult short_wait = replay(t, slow, {.wait_cycles = 100});
  REQUIRE(short_wait.diverged);
  CHECK_THAT(short_wait.first_divergence, Catch::Contains("rejected the post"));
}

TEST_CASE("one reply missing or extra is counted as such; the others still compare with their own", "[trace][replay]") {
  c30::test::TempDir dir;
  const auto fw = c30::test::build(firmware_source());
  const Trace t = capture_trace(dir, fw);
  // Trace order: CONFIG, ACK, then SAMPLE k / TORQUE k pairs: TORQUE 4 is message 11.
  REQUIRE(t.messages[11].type == SCARA_MSG_TORQUE);
  REQUIRE(t.messages[11].words[0] == 4u);
  {  // The recording without TORQUE 4: the firmware's is one extra.
    const Trace fewer = without(t, 11);
    const ReplayResult r = replay(fewer, fw);
    REQUIRE(r.diverged);
    CHECK(r.replies_extra == 1u);
    CHECK(r.replies_identical == 8u);
    CHECK(r.replies_missing == 0u);
    CHECK(r.replies_differing == 0u);
    CHECK(r.reply_cycles_differing == 0u);  // each compared with its own recording
    CHECK_THAT(r.first_divergence, Catch::StartsWith("an extra DSP->host TORQUE (seq 5, cycle "));
    CHECK_THAT(r.first_divergence, Catch::Contains(") before message 12 "));
  }
  {  // The recording with TORQUE 4 twice: one is missing.
    Trace more = t;
    more.messages.insert(more.messages.begin() + 12, t.messages[11]);
    more.first_line.insert(more.first_line.begin() + 12, t.first_line[11]);
    const ReplayResult r = replay(more, fw);
    REQUIRE(r.diverged);
    CHECK(r.replies_missing == 1u);
    CHECK(r.replies_identical == 9u);
    CHECK(r.replies_extra == 0u);
    CHECK(r.reply_cycles_differing == 0u);
    CHECK_THAT(r.first_divergence, Catch::Contains("missing: the firmware sent no such reply"));
  }
  {  // With a changed gain no reply is alike: they pair in order, every TORQUE differing.
    const Trace fewer = without(t, 11);
    const ReplayResult r = replay(fewer, c30::test::build(firmware_source("2.5")));
    CHECK(r.replies_compared == 8u);
    CHECK(r.replies_extra == 1u);  // the last: nothing recorded is left for it
  }
}

TEST_CASE("the sidecar's end cycle says how long the capture watched: a reply before it was not sent", "[trace][replay]") {
  c30::test::TempDir dir;
  const auto fw = c30::test::build(firmware_source());
  Trace t = capture_trace(dir, fw);
  REQUIRE(t.messages.back().type == SCARA_MSG_TORQUE);
  const uint64_t last = t.messages.back().cycle;
  // The recording without its last TORQUE: the firmware's comes after the last
  // recorded message. Without an end cycle nothing says the capture saw it.
  t.messages.pop_back();
  t.first_line.pop_back();
  const ReplayResult open_end = replay(t, fw);
  CHECK_FALSE(open_end.diverged);
  CHECK(open_end.replies_after_end == 1u);
  // With one, the capture was still watching then: the reply is extra.
  t.info.end_cycle = last + 100;
  const ReplayResult closed = replay(t, fw);
  REQUIRE(closed.diverged);
  CHECK(closed.replies_extra == 1u);
  CHECK(closed.replies_after_end == 0u);
  CHECK_THAT(closed.first_divergence, Catch::Contains("after the last recorded reply"));
  // Writer and reader keep it; it may not come before the last message.
  {
    TraceWriter w(dir / "end.log", t.info);
    for (const Message& m : t.messages) w.add(m);
    CHECK_THROWS_AS(w.set_end_cycle(t.messages.back().cycle - 1), std::invalid_argument);
    w.set_end_cycle(last + 7);
    w.close();
  }
  const Trace back = read_trace(dir / "end.log", {.require_sidecar = true});
  CHECK(back.info.end_cycle == std::optional<uint64_t>(last + 7));
  // --record writes where the replay stopped.
  {
    TraceWriter w(dir / "again.log", t.info);
    ReplayOptions o;
    o.record = &w;
    o.tail_cycles = 500;
    replay(t, fw, o);
    w.close();
  }
  const Trace again = read_trace(dir / "again.log", {.require_sidecar = true});
  REQUIRE(again.info.end_cycle.has_value());
  CHECK(*again.info.end_cycle >= last + 100 + 500);
}

TEST_CASE("the replay runs through the last recorded cycle, with or without a tail", "[trace][replay]") {
  c30::test::TempDir dir;
  const auto fw = c30::test::build(firmware_source());
  const Trace t = capture_trace(dir, fw);
  // The last message is a reply: with no tail, the run must still reach its cycle.
  REQUIRE(t.messages.back().direction == Direction::kDspToHost);
  const ReplayResult r = replay(t, fw, {.tail_cycles = 0});
  INFO(r.first_divergence);
  CHECK_FALSE(r.diverged);
  CHECK(r.replies_identical == 9u);
  // A tail near the cycle counter's end saturates instead of wrapping.
  CHECK_FALSE(replay(t, fw, {.tail_cycles = UINT64_MAX}).diverged);
}

TEST_CASE("a trace of host messages alone is replayed, its replies counted but not compared", "[trace][replay]") {
  // As c30trace map makes from a foreign log: every reply was an "extra" divergence (exit 1).
  c30::test::TempDir dir;
  const auto firmware = c30::test::build(firmware_source());
  Trace t = capture_trace(dir, firmware);
  size_t replies = 0;
  std::erase_if(t.messages, [&](const Message& m) { return m.direction == Direction::kDspToHost && ++replies; });
  REQUIRE(replies > 0u);
  const ReplayResult r = replay(t, firmware);
  CHECK_FALSE(r.diverged);
  CHECK(r.replies_expected == 0u);
  CHECK(r.replies_unrecorded == replies);  // the last post's reply too (the tail runs as with --record)
  CHECK(r.replies_extra == 0u);
  CHECK_THAT(r.totals(), Catch::Contains("replies: none recorded (a trace of host messages alone), " +
                                         std::to_string(replies) + " from the firmware, not compared"));
}

TEST_CASE("a divergence only in joint 0 is caught at the sample where q_0 leaves 0", "[trace][replay]") {
  c30::test::TempDir dir;
  const Trace t = capture_trace(dir, c30::test::build(firmware_source()));
  // Joint 0 multiplied by 2.0 but the others too: make a firmware whose
  // difference shows only for q_0 != 0 by recording a trace where only joint 0 moves.
  Trace moving = t;
  for (auto& m : moving.messages) {
    if (m.direction == Direction::kHostToDsp && m.type == SCARA_MSG_SAMPLE) {
      for (uint32_t j = 1; j < 4; ++j) m.words[SCARA_SAMPLE_JOINT0 + SCARA_SAMPLE_STRIDE * j] = c30::encode_single(0.0).word;
    }
  }
  const auto fw = c30::test::build(firmware_source());
  TraceWriter w(dir / "moving.log", t.info);
  ReplayOptions o;
  o.record = &w;
  replay(moving, fw, o);  // diverges (the recorded replies are for the other q): re-record
  w.close();
  const Trace golden = read_trace(dir / "moving.log");
  CHECK_FALSE(replay(golden, fw).diverged);
  const ReplayResult r = replay(golden, c30::test::build(firmware_source("2.5")));
  REQUIRE(r.diverged);
  // Message 9 = the TORQUE answering sample 3 (CONFIG, ACK, then SAMPLE/TORQUE pairs).
  CHECK(r.first_message == 9u);
  CHECK_THAT(r.first_divergence, Catch::Contains("TORQUE seq 4"));
  CHECK_THAT(r.first_divergence, Catch::Contains("word 1 (tau0)"));
  CHECK(r.replies_differing == 5u);  // samples 3-7
}

TEST_CASE("missing replies, a firmware that halts or faults", "[trace][replay]") {
  c30::test::TempDir dir;
  const Trace t = capture_trace(dir, c30::test::build(firmware_source()));
  // A firmware that never answers (GIE set and no interrupt enabled: it
  // loops, it does not halt).
  const auto silent = c30::test::build(R"(
        .sect ".vectors"
        .word start
        .text
start:  or    2000h, st
loop:   br    loop
)");
  const ReplayResult r = replay(t, silent, {.tail_cycles = 10'000});
  REQUIRE(r.diverged);
  CHECK(r.first_message == 1u);
  CHECK_THAT(r.first_divergence, Catch::Contains("missing: the firmware sent no such reply"));
  CHECK(r.replies_missing == 9u);
  CHECK_FALSE(r.fault);
  CHECK_FALSE(r.halted);
  // A firmware that halts (a branch to itself with GIE = 0) is reported as
  // halted, where and before which message, not only by its missing replies.
  const auto halts = c30::test::build(R"(
        .sect ".vectors"
        .word start
        .text
start:  br    start
)");
  uint32_t start = 0;
  for (const auto& sym : halts.symbols) {
    if (sym.name == "start") start = static_cast<uint32_t>(sym.value);
  }
  char pc[32];
  std::snprintf(pc, sizeof pc, "(PC 0x%06X)", start);
  const ReplayResult h = replay(t, halts);
  REQUIRE(h.diverged);
  CHECK(h.halted);
  CHECK_FALSE(h.fault);
  CHECK(h.first_message == 0u);
  CHECK_THAT(h.first_divergence, Catch::Contains("the firmware halted at cycle") && Catch::Contains(pc) &&
                                     Catch::Contains("before message 0"));
  CHECK(h.replies_missing == 9u);
  // One that halts later, after the first post: its missing reply is the first
  // divergence, and the halt is said after it (it was lost).
  size_t second_post = 0;
  for (size_t i = 1; i < t.messages.size() && second_post == 0; ++i) {
    if (t.messages[i].direction == Direction::kHostToDsp) second_post = i;
  }
  REQUIRE(second_post > 1);
  const uint64_t halt_after = (t.messages[0].cycle + t.messages[second_post].cycle) / 2;
  REQUIRE(halt_after > t.messages[0].cycle + 10);
  const auto halts_later = c30::test::build(R"(
        .sect ".vectors"
        .word start
        .text
start:  rpts  )" + std::to_string(halt_after) + R"(
        nop
stop:   br    stop
)");
  const ReplayResult later = replay(t, halts_later);
  REQUIRE(later.diverged);
  CHECK(later.halted);
  CHECK(later.first_message == 1u);
  CHECK_THAT(later.first_divergence, Catch::Contains("missing: the firmware sent no such reply") &&
                                         Catch::Contains("\nthen the firmware halted at cycle") &&
                                         Catch::Contains("before message " + std::to_string(second_post)));
  // One that takes the first post but never acknowledges it, and halts while the
  // second waits for room: that post was never made, and is not counted as fed.
  const auto halts_waiting = c30::test::build(R"(
        .sect ".vectors"
        .word start
        .word isr                ; INT0
        .text
start:  ldi   1, ie
        or    2000h, st
loop:   br    loop
isr:    rpts  )" + std::to_string(t.messages[second_post].cycle - t.messages[0].cycle + 500) + R"(
        nop
stop:   br    stop               ; GIE = 0 in the handler: a halt
)");
  const ReplayResult waiting = replay(t, halts_waiting);
  CHECK(waiting.halted);
  CHECK(waiting.posts == 1u);
  CHECK_THAT(waiting.totals(), Catch::Contains("posts: 1 fed"));
  CHECK_THAT(waiting.first_divergence, Catch::Contains("before message " + std::to_string(second_post)));
  // A firmware that runs into an illegal instruction.
  const auto bad = c30::test::build(R"(
        .sect ".vectors"
        .word start
        .text
start:  ldi   0, r0
        .word 0FFFFFFFFh
)");
  const ReplayResult f = replay(t, bad);
  CHECK(f.fault);
  CHECK(f.load_error.empty());
  REQUIRE(f.diverged);
  CHECK(f.first_message == 0u);
  CHECK_THAT(f.first_divergence, Catch::Contains("the firmware stopped at cycle"));
}

TEST_CASE("an object file is refused as firmware before anything runs", "[trace][replay]") {
  c30::test::TempDir dir;
  const Trace t = capture_trace(dir, c30::test::build(firmware_source()));
  c30::coff::File object = c30::test::build(firmware_source());
  object.flags = static_cast<uint16_t>(object.flags & ~c30::coff::kExecutable);  // what c30as -c writes
  const ReplayResult r = replay(t, object);
  CHECK_THAT(r.load_error, Catch::Contains("not an executable but an object file"));
  CHECK(r.posts == 0u);
  CHECK_FALSE(r.diverged);
}
