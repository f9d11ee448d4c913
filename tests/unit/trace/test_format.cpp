// The frame mapping (docs/traces.md): ID layout, frame split and padding, the
// exact timestamp rounding, the candump text, SHA-256, and the sidecar.
#include <nlohmann/json.hpp>

#include "host/trace/sha256.hpp"
#include "trace_test_util.hpp"

using namespace c30::trace;
using c30::test::msg;

TEST_CASE("the 29-bit ID packs direction, rejected, type, word count, frame and sequence", "[trace][id]") {
  const FrameId f{Direction::kDspToHost, false, 0x20, 6, 0, 1023};
  const uint32_t id = encode_id(f);
  CHECK(id == (1u << 28 | 0x20u << 19 | 6u << 12 | 1023u));
  CHECK(id <= 0x1FFFFFFFu);
  const FrameId g = decode_id(id);
  CHECK(g.direction == Direction::kDspToHost);
  CHECK_FALSE(g.rejected);
  CHECK(g.type == 0x20u);
  CHECK(g.words == 6u);
  CHECK(g.frame == 0u);
  CHECK(g.sequence_low == 1023u);
  const FrameId h = decode_id(encode_id({Direction::kHostToDsp, true, 0xFF, 64, 3, 5}));
  CHECK(h.rejected);
  CHECK(h.type == 0xFFu);
  CHECK(h.words == 64u);
  CHECK(h.frame == 3u);
  CHECK(h.sequence_low == 5u);
}

TEST_CASE("messages split into frames of 16 words, padded to CAN FD lengths", "[trace][id]") {
  CHECK(frame_count(0) == 1u);
  CHECK(frame_count(16) == 1u);
  CHECK(frame_count(17) == 2u);
  CHECK(frame_count(64) == 4u);
  CHECK(words_in_frame(21, 0) == 16u);
  CHECK(words_in_frame(21, 1) == 5u);
  CHECK(fd_length(0) == 0u);
  CHECK(fd_length(8) == 8u);
  CHECK(fd_length(20) == 20u);
  CHECK(fd_length(28) == 32u);
  CHECK(fd_length(36) == 48u);
  CHECK(fd_length(52) == 64u);
}

TEST_CASE("timestamps are cycles at the clock rounded to the nearest microsecond, ties up", "[trace][time]") {
  CHECK(cycle_to_microseconds(0, 40'000'000) == 0u);
  CHECK(cycle_to_microseconds(9, 40'000'000) == 0u);    // 0.45 us
  CHECK(cycle_to_microseconds(10, 40'000'000) == 1u);   // 0.5 us: tie goes up
  CHECK(cycle_to_microseconds(20, 40'000'000) == 1u);
  CHECK(cycle_to_microseconds(20'000'000, 40'000'000) == 1'000'000u);
  CHECK(cycle_to_microseconds(3, 33'300'000) == 0u);
  // No overflow for long runs: 10^13 cycles (~6 days at 20 MHz).
  CHECK(cycle_to_microseconds(10'000'000'000'000ull, 40'000'000) == 500'000'000'000ull);
}

TEST_CASE("SHA-256 of the FIPS 180-4 examples", "[trace][sha256]") {
  CHECK(sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  Sha256 h;  // the same in pieces across block boundaries
  const std::string a(1000, 'a');
  for (int i = 0; i < 1000; ++i) h.update(a);
  CHECK(h.hex() == "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("a message becomes one candump line per frame, words little-endian", "[trace][writer]") {
  std::string out;
  append_log_lines(out, msg(Direction::kDspToHost, 0x20, 1025, 20'000'010, {0x11223344, 2, 3, 4, 5, 6}), "c30mbx",
                   40'000'000);
  // ID: 1 << 28 | 0x20 << 19 | 6 << 12 | 1025 % 1024
  CHECK(out == "(0000000001.000001) c30mbx 11006001##0443322110200000003000000040000000500000006000000\n");
  out.clear();
  std::vector<uint32_t> w(21);
  for (uint32_t i = 0; i < 21; ++i) w[i] = i;
  append_log_lines(out, msg(Direction::kHostToDsp, 0x10, 0, 0, w), "c30mbx", 40'000'000);
  std::istringstream lines(out);
  std::string l0, l1, extra;
  REQUIRE(std::getline(lines, l0));
  REQUIRE(std::getline(lines, l1));
  CHECK_FALSE(std::getline(lines, extra));
  CHECK(l0.substr(0, 37) == "(0000000000.000000) c30mbx 00815000##");  // frame 0
  CHECK(l1.substr(0, 37) == "(0000000000.000000) c30mbx 00815400##");  // frame 1
  CHECK(l1.size() == 38 + 2 * 20);  // 5 words = 20 bytes, a valid FD length
  out.clear();
  append_log_lines(out, msg(Direction::kHostToDsp, 0x12, 3, 0, {}), "c30mbx", 40'000'000);
  CHECK(out == "(0000000000.000000) c30mbx 00900003##0\n");  // RESET: no words, one empty frame
}

TEST_CASE("the writer writes the log and a sidecar the reader accepts", "[trace][writer][reader]") {
  c30::test::TempDir dir;
  TraceInfo info;
  info.firmware_path = "fw.out";
  info.firmware_sha256 = sha256_hex("fw");
  info.experiment_config = "[experiment]\nname = \"t\"\n";
  std::vector<Message> sent;
  {
    TraceWriter w(dir / "run.log", info);
    for (uint64_t k = 0; k < 1500; ++k) {  // the sequence wraps the ID's 10 bits
      std::vector<uint32_t> words(21, static_cast<uint32_t>(k * 7));
      sent.push_back(msg(Direction::kHostToDsp, 0x10, k, 1000 * k + 3, words));
      w.add(sent.back());
      sent.push_back(msg(Direction::kDspToHost, 0x20, k, 1000 * k + 400, {static_cast<uint32_t>(k), 1, 2, 3, 4, 0}));
      w.add(sent.back());
    }
    sent.push_back(msg(Direction::kHostToDsp, 0x10, 1501, 2'000'000, std::vector<uint32_t>(21, 9), true));
    w.add(sent.back());
    sent.push_back(msg(Direction::kDspToHost, 0x20, 1502, 2'000'000, {}, true));
    w.add(sent.back());
    w.close();
    CHECK(w.messages() == sent.size());
  }
  REQUIRE(std::filesystem::exists(dir / "run.json"));
  const Trace t = read_trace(dir / "run.log", {.require_sidecar = true});
  CHECK(t.has_sidecar);
  CHECK(t.messages == sent);
  CHECK(t.info.firmware_sha256 == info.firmware_sha256);
  CHECK(t.info.experiment_config == info.experiment_config);
  CHECK(t.info.c30lab_version == c30lab_version());
  CHECK(t.first_line[0] == 1u);
  CHECK(t.first_line[1] == 3u);  // a SAMPLE takes two lines
  const auto j = nlohmann::json::parse(c30::test::slurp(dir / "run.json"));
  CHECK(j["format"] == "c30lab-trace");
  CHECK(j["clock"]["clkin_hz"] == 40'000'000);
  CHECK(j["messages"]["count"] == sent.size());
  CHECK(j["log_sha256"] == sha256_hex(c30::test::slurp(dir / "run.log")));
  // Without the sidecar, cycles come from the 1 us timestamps and the sequence is unwrapped.
  const Trace bare = read_trace(dir / "run.log", {.use_sidecar = false});
  CHECK_FALSE(bare.has_sidecar);
  REQUIRE(bare.messages.size() == sent.size());
  CHECK(bare.messages[2999].sequence == 1499u);
  CHECK(bare.messages[2].cycle == 1000u);  // 1003 cycles = 50.15 us -> 50 us -> 1000 cycles
}

TEST_CASE("the writer refuses what the format cannot hold", "[trace][writer]") {
  {
    c30::test::TempDir dir;
    CHECK_THROWS_WITH(TraceWriter(dir / "run.log.gz", TraceInfo{}), Catch::Contains("writes candump .log files"));
  }
  c30::test::TempDir dir;
  TraceWriter w(dir / "x.log", {});
  CHECK_THROWS_AS(w.add(msg(Direction::kHostToDsp, 0x100, 0, 0, {})), std::invalid_argument);
  CHECK_THROWS_AS(w.add(msg(Direction::kHostToDsp, 1, 0, 0, std::vector<uint32_t>(65))), std::invalid_argument);
  CHECK_THROWS_AS(w.add(msg(Direction::kDspToHost, 1, 0, 0, {1}, true)), std::invalid_argument);
  w.add(msg(Direction::kHostToDsp, 1, 0, 100, {}));
  CHECK_THROWS_AS(w.add(msg(Direction::kDspToHost, 1, 0, 99, {})), std::invalid_argument);  // back in time
  CHECK_THROWS_AS(w.add(msg(Direction::kHostToDsp, 1, 0, 100, {})), std::invalid_argument); // same sequence
  w.add(msg(Direction::kDspToHost, 1, 0, 100, {}));  // same cycle, other direction: fine
  w.close();
  CHECK_THROWS_AS(w.add(msg(Direction::kHostToDsp, 1, 1, 200, {})), std::logic_error);
  TraceInfo bad;
  bad.channel = "has space";
  CHECK_THROWS_AS(TraceWriter(dir / "y.log", bad), TraceError);
  CHECK_THROWS_AS(TraceWriter(dir / "nodir" / "z.log", {}), TraceError);
}

TEST_CASE("sidecar paths", "[trace]") {
  CHECK(sidecar_path("a/run.log") == std::filesystem::path("a/run.json"));
  CHECK(sidecar_path("run.log.gz") == std::filesystem::path("run.json"));
  CHECK(sidecar_path("run.asc") == std::filesystem::path("run.json"));
  CHECK(sidecar_path("run.blf") == std::filesystem::path("run.json"));
}
