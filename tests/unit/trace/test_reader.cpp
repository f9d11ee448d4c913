// The reader is strict: every bad line is an error with its line number, and
// a sidecar that does not match its log is an error too. Nothing is skipped.
#include <zlib.h>

#include <nlohmann/json.hpp>

#include "host/trace/sha256.hpp"
#include "trace_test_util.hpp"

using namespace c30::trace;
using c30::test::parse_error;

namespace {

// TORQUE seq 0 at 1 us and seq 1 at 2 us (6 words each).
const std::string kGood =
    "(0000000000.000001) c30mbx 11006000##0000000000100000001000000010000000100000000000000\n"
    "(0000000000.000002) c30mbx 11006001##0010000000100000001000000010000000100000000000000\n";

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a well-formed log parses", "[trace][reader]") {
  CHECK(parse_error(kGood).empty());
  const Trace t = parse_trace(kGood, nullptr, "t.log", "t.json");
  REQUIRE(t.messages.size() == 2u);
  CHECK(t.messages[1].sequence == 1u);
  CHECK(t.messages[1].cycle == 40u);  // 2 us at 40 MHz
  CHECK(t.messages[1].words[0] == 1u);
  CHECK(parse_error("").empty());  // an empty trace is a trace
}

TEST_CASE("bad lines are errors naming their line", "[trace][reader]") {
  const std::string line2 = kGood.substr(kGood.find('\n') + 1);
  const std::string line1 = kGood.substr(0, kGood.find('\n') + 1);
  CHECK(parse_error(kGood.substr(0, kGood.size() - 1)) == "t.log:2: truncated line (the file ends without an end of line)");
  CHECK(parse_error(kGood.substr(0, kGood.size() - 4) + "\n") ==
        "t.log:2: odd number of data hex digits (truncated or corrupt frame)");
  CHECK(parse_error(kGood.substr(0, kGood.size() - 9) + "\n").find("t.log:2: frame 0 of a 6-word message needs 24 data bytes") == 0);
  CHECK(parse_error(line1 + "\n" + line2) == "t.log:2: empty line");
  CHECK(parse_error(replace(kGood, "(0000000000.000002)", "(0000000000.00002)")).find("t.log:2: the timestamp needs exactly 6") == 0);
  CHECK(parse_error(replace(kGood, "(0000000000.000002)", "0000000000.000002")).find("t.log:2: expected '('") == 0);
  CHECK(parse_error(replace(kGood, "11006001##0", "123##0")).find("t.log:2: unknown ID 123") == 0);
  CHECK(parse_error(replace(kGood, "11006001##0", "11006001#")).find("t.log:2: classic CAN frame") == 0);
  CHECK(parse_error(replace(kGood, "11006001##0", "21006001##0")).find("t.log:2: unknown ID 21006001: more than 29 bits") == 0);
  CHECK(parse_error(replace(kGood, "11006001##0", "11046001##0")).find("t.log:2: unknown ID 11046001: word count 70 over 64") == 0);
  CHECK(parse_error(replace(kGood, "11006001##0", "11006401##0")).find("t.log:2: unknown ID 11006401: frame 1 of a 6-word message") == 0);
  CHECK(parse_error(replace(kGood, "11006001##0", "1100600G##0")).find("t.log:2: expected a hexadecimal CAN ID") == 0);
  CHECK(parse_error(replace(kGood, "0000000000000\n(", "00000000000Z0\n(")).find("t.log:1: bad hex digit") == 0);
  // A space inside the data or after it is named (it was "odd number of data hex digits", or
  // accepted by the Python reader, whose bytes.fromhex skips spaces).
  const std::string space = "a space in the data (candump writes the data bytes as one run of hex digits)";
  CHECK(parse_error(replace(kGood, "0000000000000\n(", "0000000000000 \n(")) == "t.log:1: " + space);
  CHECK(parse_error(replace(kGood, "0000000000000\n(", "000000 0000000\n(")) == "t.log:1: " + space);
  CHECK(parse_error(replace(kGood, "##00000000001", "##0 0000000001")) == "t.log:1: " + space);
  CHECK(parse_error(replace(kGood, "c30mbx 11006001", "can0 11006001")).find("t.log:2: interface 'can0' differs") == 0);
  CHECK(parse_error(line2 + line1).find("t.log:2: out-of-order timestamp 0.000001 (the line before has 0.000002)") == 0);
  CHECK(parse_error(replace(kGood, "\n", "\r\n")).find("t.log:1: carriage return") == 0);
  // Both with sequence 0, as a --bus-view export writes them: 1023 messages between, never a capture.
  CHECK(parse_error(replace(kGood, "11006001##0", "11006000##0")) ==
        "t.log:2: sequence number 0 again right after the previous DSP->host message (1023 messages missing?); "
        "a c30trace --bus-view export is for CAN tools, not a trace c30lab reads");
  CHECK(parse_error(replace(kGood, "11006001##0", "11006002##0")).empty());  // one message missing: a gap, read
}

TEST_CASE("multi-frame messages must be whole and in order", "[trace][reader]") {
  std::string sample;
  c30::trace::append_log_lines(sample, c30::test::msg(Direction::kHostToDsp, 0x10, 0, 0, std::vector<uint32_t>(21, 5)),
                               "c30mbx", 40'000'000);
  CHECK(parse_error(sample).empty());
  const std::string f0 = sample.substr(0, sample.find('\n') + 1), f1 = sample.substr(sample.find('\n') + 1);
  CHECK(parse_error(f0) == "t.log:1: truncated: the message lacks frame 1 of 2 at the end of the file");
  CHECK(parse_error(f1).find("t.log:1: frame 1 without the frames before it") == 0);
  CHECK(parse_error(f0 + f0).find("t.log:2: a new message starts, but the message at line 1 lacks frame 1 of 2") == 0);
  CHECK(parse_error(f0 + replace(f1, "(0000000000.000000)", "(0000000000.000001)")).find("t.log:2: frame 1 has another timestamp") == 0);
  CHECK(parse_error(replace(sample, "05000000\n", "05000001\n")).find("t.log:2: padding byte") == std::string::npos);  // word, not padding
  std::string padded;  // 7 words = 28 bytes, padded to 32
  c30::trace::append_log_lines(padded, c30::test::msg(Direction::kHostToDsp, 0x30, 0, 0, std::vector<uint32_t>(7, 1)), "c30mbx", 40'000'000);
  CHECK(parse_error(padded).empty());
  CHECK(parse_error(padded.substr(0, padded.size() - 3) + "01\n").find("t.log:1: padding byte 31 is not zero") == 0);
}

TEST_CASE("a sidecar that does not match its log is an error", "[trace][reader][sidecar]") {
  c30::test::TempDir dir;
  {
    TraceWriter w(dir / "run.log", {});
    w.add(c30::test::msg(Direction::kHostToDsp, 0x10, 0, 100, std::vector<uint32_t>(21, 1)));
    w.add(c30::test::msg(Direction::kDspToHost, 0x20, 0, 900, {0, 0, 0, 0, 0, 0}));
    w.add(c30::test::msg(Direction::kHostToDsp, 0x10, 1, 20'000, std::vector<uint32_t>(21, 2)));
  }
  const std::string log = c30::test::slurp(dir / "run.log");
  const std::string side = c30::test::slurp(dir / "run.json");
  auto error = [&](const std::string& l, const std::string& s) {
    try {
      parse_trace(l, &s, "run.log", "run.json");
    } catch (const TraceError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  using nlohmann::json;
  auto edit = [&](auto change) {
    json j = json::parse(side);
    change(j);
    return j.dump(1);
  };
  CHECK(error(log, side).empty());
  CHECK(error(log, edit([](json& j) { j["messages"]["cycle"][1] = 960; })) ==
        "run.log:3: timestamp 0.000045 does not match the sidecar's cycle 960 (= 0.000048 s at 40000000 Hz)");
  CHECK(error(log, edit([](json& j) { j["messages"]["count"] = 4; })) ==
        "run.json: sidecar messages.cycle and messages.sequence must be arrays of messages.count entries");
  CHECK(error(log, edit([](json& j) {
          j["messages"] = {{"count", 2}, {"cycle", {100, 900}}, {"sequence", {0, 0}}};
        })) == "run.json: sidecar has 2 messages, run.log has 3");
  CHECK(error(log, edit([](json& j) { j["messages"]["sequence"][2] = 2; })) ==
        "run.log:4: sequence bits 1 of the ID do not match the sidecar's sequence 2");
  // A gap the ID's 10 sequence bits cannot show: the sidecar has the full number.
  CHECK(error(log, edit([](json& j) { j["messages"]["sequence"][2] = 1025; })).empty());
  CHECK(parse_trace(log, nullptr, "run.log", "").messages[2].sequence == 1u);
  CHECK(error(log, edit([](json& j) {
          j["clock"]["clkin_hz"] = 30000000;
          j["clock"]["cycle_seconds"] = 2.0 / 30e6;
        })).find("run.log:1: timestamp 0.000005 does not match") == 0);
  // The clock: inside the tools' 1-100 MHz, and cycle_seconds agreeing with it.
  CHECK(error(log, edit([](json& j) { j["clock"]["clkin_hz"] = 30000000; })) ==
        "run.json: sidecar clock.cycle_seconds 4.9999999999999998e-08 is not 2 / clock.clkin_hz (6.6666666666666668e-08)");
  CHECK(error(log, edit([](json& j) { j["clock"]["clkin_hz"] = 0; })) ==
        "run.json: sidecar clock.clkin_hz 0 is outside 1 MHz to 100 MHz (the C30 tools' range)");
  CHECK(error(log, edit([](json& j) { j["clock"]["clkin_hz"] = uint64_t{1} << 63; })) ==
        "run.json: sidecar clock.clkin_hz 9223372036854775808 is outside 1 MHz to 100 MHz (the C30 tools' range)");
  CHECK(error(log, edit([](json& j) { j["clock"]["cycle_seconds"] = 1.0; })) ==
        "run.json: sidecar clock.cycle_seconds 1 is not 2 / clock.clkin_hz (4.9999999999999998e-08)");
  CHECK(error(log, edit([](json& j) { j["clock"].erase("cycle_seconds"); })) ==
        "run.json: sidecar lacks 'clock.cycle_seconds'");
  CHECK(error(log, edit([](json& j) { j["clock"]["cycle_seconds"] = "5e-8"; })) ==
        "run.json: sidecar 'clock.cycle_seconds' is not a number");
  CHECK(error(log, edit([](json& j) { j["format"] = "other"; })) == "run.json: sidecar 'format' is not \"c30lab-trace\"");
  CHECK(error(log, side.substr(0, side.size() / 2)).find("run.json: sidecar is not valid JSON") == 0);
  CHECK(error(log, edit([](json& j) { j["machine"]["mode"] = 3; })) == "run.json: sidecar 'machine.mode' is not a string");
  CHECK(error(log, edit([](json& j) { j.erase("machine"); })) == "run.json: sidecar lacks 'machine'");
  CHECK(error(log, edit([](json& j) { j["machine"]["mode"] = "turbo"; })) ==
        "run.json: sidecar machine.mode is neither cycle nor functional");
  CHECK(error(log, edit([](json& j) { j["machine"]["inbound_depth"] = 0; })) ==
        "run.json: sidecar machine.inbound_depth is 0 (at least 1)");
  CHECK(error(log, edit([](json& j) { j["machine"]["outbound_depth"] = 0; })) ==
        "run.json: sidecar machine.outbound_depth is 0 (at least 1)");
  CHECK(error(log, edit([](json& j) { j["messages"]["cycle"][2] = -5; })) ==
        "run.json: sidecar messages entry 2 is not an unsigned integer");
  // A word changed in the log (timestamps and IDs still agree): the log's hash catches it.
  CHECK(error(replace(log, "01000000", "01000001"), side) ==
        "run.json: sidecar log_sha256 does not match run.log (the log was changed after capture)");
  // read_trace: a missing sidecar is an error only when required.
  std::filesystem::remove(dir / "run.json");
  CHECK(read_trace(dir / "run.log").messages.size() == 3u);
  CHECK_THROWS_WITH(read_trace(dir / "run.log", {.require_sidecar = true}), Catch::Contains("the sidecar is missing"));
  CHECK_THROWS_WITH(read_trace(dir / "absent.log"), Catch::Contains("cannot read the file"));
}

TEST_CASE("a .log.gz reads like its .log, with the sidecar; a bad gzip is an error", "[trace][reader][gzip]") {
  c30::test::TempDir dir;
  TraceInfo info;
  info.firmware_path = "fw.out";
  info.firmware_sha256 = sha256_hex("fw");
  {
    TraceWriter w(dir / "run.log", info);
    for (uint64_t k = 0; k < 200; ++k) {
      w.add(c30::test::msg(Direction::kHostToDsp, 0x10, k, 1000 * k + 3, std::vector<uint32_t>(21, static_cast<uint32_t>(k))));
      w.add(c30::test::msg(Direction::kDspToHost, 0x20, k, 1000 * k + 400, {static_cast<uint32_t>(k), 1, 2, 3, 4, 0}));
    }
    w.close();
  }
  const std::string text = c30::test::slurp(dir / "run.log");
  gzFile gz = gzopen((dir / "run.log.gz").c_str(), "wb");
  REQUIRE(gz);
  REQUIRE(gzwrite(gz, text.data(), static_cast<unsigned>(text.size())) == static_cast<int>(text.size()));
  REQUIRE(gzclose(gz) == Z_OK);
  std::filesystem::remove(dir / "run.log");  // the sidecar run.json now belongs to run.log.gz

  const Trace t = read_trace(dir / "run.log.gz", {.require_sidecar = true});  // log_sha256 over the decompressed text
  CHECK(t.has_sidecar);
  REQUIRE(t.messages.size() == 400u);
  CHECK(t.messages[399].words[0] == 199u);

  const std::string packed = c30::test::slurp(dir / "run.log.gz");
  c30::test::spit(dir / "cut.log.gz", packed.substr(0, packed.size() / 2));
  c30::test::spit(dir / "plain.log.gz", text);
  c30::test::spit(dir / "trailing.log.gz", packed + "junk after the data\n");  // zlib's gzread ignored it
  c30::test::spit(dir / "empty.log.gz", "");
  // Two gzip members in a row (cat a.gz b.gz) are one text, as gunzip reads them.
  const size_t half = text.find('\n', text.size() / 2) + 1;
  std::string two;
  for (const std::string& part : {text.substr(0, half), text.substr(half)}) {
    c30::test::spit(dir / "part.gz", "");
    gzFile p = gzopen((dir / "part.gz").c_str(), "wb");
    REQUIRE(p);
    REQUIRE(gzwrite(p, part.data(), static_cast<unsigned>(part.size())) == static_cast<int>(part.size()));
    REQUIRE(gzclose(p) == Z_OK);
    two += c30::test::slurp(dir / "part.gz");
  }
  c30::test::spit(dir / "two.log.gz", two);
  CHECK(read_trace(dir / "two.log.gz", {.use_sidecar = false}).messages.size() == 400u);
  try {
    read_trace(dir / "trailing.log.gz", {.use_sidecar = false});
    FAIL("accepted");
  } catch (const TraceError& e) {
    CHECK_THAT(e.what(), Catch::Contains("not a valid gzip file: 20 bytes after the gzip data (from byte " +
                                         std::to_string(packed.size()) + ")"));
  }
  for (const char* bad : {"cut.log.gz", "plain.log.gz", "empty.log.gz"}) {
    INFO(bad);
    try {
      read_trace(dir / bad, {.use_sidecar = false});
      FAIL("accepted");
    } catch (const TraceError& e) {
      CHECK_THAT(e.what(), Catch::Contains("not a valid gzip file") && Catch::Contains(bad));
    }
  }
}

TEST_CASE("the machine's bus settings round-trip through the sidecar, and bad ones are errors", "[trace][reader][sidecar]") {
  c30::test::TempDir dir;
  TraceInfo info;
  MachineSetup m;
  m.microcomputer_mode = true;
  m.primary_memory = {{0, 0x3FFF}, {0x80A000, 0x80AFFF}};
  m.expansion_memory = {};
  m.primary_ready_wait_states = 2;
  m.expansion_ready_wait_states = 5;
  m.on_unmapped = "stop";
  m.timer_match = "match";
  info.setup = m;
  {
    TraceWriter w(dir / "run.log", info);
    w.add(c30::test::msg(Direction::kDspToHost, 0x20, 0, 40, {1, 2, 3, 4, 5, 0}));
    w.close();
  }
  const Trace t = read_trace(dir / "run.log", {.require_sidecar = true});
  REQUIRE(t.info.setup);
  CHECK(*t.info.setup == m);

  const std::string side = c30::test::slurp(dir / "run.json");
  const std::string log = c30::test::slurp(dir / "run.log");
  auto error_with = [&](const std::string& from, const std::string& to) {
    const std::string bad = replace(side, from, to);
    try {
      parse_trace(log, &bad, "run.log", "run.json");
    } catch (const TraceError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(error_with("\"on_unmapped\": \"stop\"", "\"on_unmapped\": \"halt\""), Catch::Contains("on_unmapped"));
  CHECK_THAT(error_with("\"timer_match\": \"match\"", "\"timer_match\": 1"), Catch::Contains("timer_match"));
  CHECK_THAT(error_with("\"primary_ready_wait_states\": 2", "\"primary_ready_wait_states\": 300"), Catch::Contains("over 255"));
  CHECK_THAT(error_with("\"microcomputer_mode\": true", "\"microcomputer_mode\": 1"), Catch::Contains("microcomputer_mode"));
}
