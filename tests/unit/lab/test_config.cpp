// Experiment files: parsing, errors with file:line:column, overrides, round trip.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include <unistd.h>

#include "host/lab/config.hpp"

using namespace c30::lab;

namespace {
std::string error_of(const std::string& text) {
  try {
    parse_config(text, "exp.toml");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("an empty file is the default experiment: adaptive, 5 kg, trajectory A, 3 s", "[lab][config]") {
  const ExperimentConfig c = parse_config("", "empty.toml");
  CHECK(c.controllers == std::vector<std::string>{"adaptive"});
  CHECK(c.payload == 5.0);
  CHECK(c.trajectory == "A");
  CHECK(c.duration == 3.0);
  CHECK(c.delay_samples == 1);
  CHECK(c.link == "emulator");
  CHECK(c.adaptive.preset == "rec2");
  CHECK(c.clkin_hz == 40e6);
}

TEST_CASE("every section and key is read", "[lab][config]") {
  const ExperimentConfig c = parse_config(R"(
[experiment]
name = "x"
trajectory = "C"
duration = 1.5
controllers = ["pid", "adaptive"]
[plant]
payload = 10
link_scale = 1.1
drive = "voltage"
[sensor]
quantisation = "floor"
pulses_per_rev = 8192
velocity = "backward_difference"
position_noise = [1e-6, 1e-6, 0, 0]
seed = 7
[loop]
delay_samples = 0
substep = 5e-5
[dsp]
mode = "functional"
budget_limit = 0.2
[report]
plots = false
chrome_trace_samples = 0
[adaptive]
preset = "han1996_literal"
form = "central"
freeze = ["a", "b", "c"]
[pid]
bandwidth = 10
)",
                                        "full.toml");
  CHECK(c.name == "x");
  CHECK(c.trajectory == "C");
  CHECK(c.duration == 1.5);
  CHECK(c.controllers == std::vector<std::string>{"pid", "adaptive"});
  CHECK(c.payload == 10.0);
  CHECK(c.link_scale == 1.1);
  CHECK(c.drive == "voltage");
  CHECK(c.quantisation == "floor");
  CHECK(c.pulses_per_rev == 8192.0);
  CHECK(c.velocity == "backward_difference");
  CHECK(c.position_noise[0] == 1e-6);
  CHECK(c.seed == 7);
  CHECK(c.delay_samples == 0);
  CHECK(c.substep == 5e-5);
  CHECK(c.mode == "functional");
  CHECK(c.budget_limit == 0.2);
  CHECK_FALSE(c.plots);
  CHECK(c.chrome_trace_samples == 0);
  CHECK(c.adaptive.preset == "han1996_literal");
  CHECK(c.adaptive.form == "central");
  CHECK(c.adaptive.freeze == std::vector<std::string>{"a", "b", "c"});
  CHECK(c.pid.bandwidth == 10.0);
}

TEST_CASE("errors name the file, line and column and what was expected", "[lab][config]") {
  CHECK(error_of("[plant]\npayload = \"heavy\"\n") == "exp.toml:2:11: plant.payload must be a number");
  CHECK(error_of("[plant]\npayloda = 5\n") == "exp.toml:2:1: unknown key 'payloda' in [plant]");
  CHECK(error_of("[experiment]\ntrajectory = \"E\"\n") ==
        "exp.toml:2:14: experiment.trajectory = \"E\": expected one of A, B, C, D");
  CHECK(error_of("[robot]\nx = 1\n").rfind("exp.toml:1:2: unknown section or key 'robot'", 0) == 0);
  CHECK(error_of("[plant\n").rfind("exp.toml:1:", 0) == 0);  // a TOML syntax error
  CHECK(error_of("[plant]\npayload = -1\n") == "exp.toml:2:11: plant.payload must be in [0, 50] kg");
  CHECK(error_of("[loop]\nsubstep = 3e-4\n") == "exp.toml:2:11: loop.substep must divide loop.sample_period (0.0003 s and 0.001 s)");
  // A period shorter than the default sub-step blames the key the file set, not the default.
  CHECK(error_of("[loop]\nsample_period = 1e-5\n") ==
        "exp.toml:2:17: loop.sample_period must be at least loop.substep (0.0001 s and 1e-05 s); set loop.substep too");
  CHECK(error_of("[loop]\nsubstep = 2e-3\n") ==
        "exp.toml:2:11: loop.substep must be in [1 us, loop.sample_period] (0.002 s and 0.001 s)");
  CHECK(error_of("[loop]\nsubstep = 0\n") == "exp.toml:2:11: loop.substep must be at least 1 us (0 s)");
  // A tiny sub-step once overflowed the count of sub-steps (a run that integrated nothing) or hung.
  CHECK(error_of("[loop]\nsubstep = 1e-300\n") == "exp.toml:2:11: loop.substep must be at least 1 us (1e-300 s)");
  CHECK(error_of("[loop]\nsubstep = 1e-7\n") == "exp.toml:2:11: loop.substep must be at least 1 us (1e-07 s)");
  CHECK(error_of("[loop]\nsubstep = 1e-6\n").empty());
  // Every sample stays in memory: an hour at 1 ms at most (10 us samples for an hour once ended in bad_alloc).
  CHECK(error_of("[experiment]\nduration = 3600\n[loop]\nsample_period = 1e-5\nsubstep = 1e-5\n") ==
        "exp.toml:4:17: loop.sample_period must give at most 3.6e+06 samples a run (experiment.duration / "
        "loop.sample_period = 3.6e+08)");
  CHECK(error_of("[experiment]\nduration = 3600\n").empty());
  CHECK(error_of("[sensor]\nposition_noise = [1, 2]\n") ==
        "exp.toml:2:18: sensor.position_noise must be an array of 4 numbers (joints 1-4)");
  CHECK(error_of("[loop]\ndelay_samples = 2\n") == "exp.toml:2:17: loop.delay_samples must be 0 or 1");
  CHECK(error_of("[adaptive]\nfreeze = [\"a\", \"v\", \"a\"]\n") == "exp.toml:2:10: adaptive.freeze names 'a' twice");
  // A clock that makes a sample a fraction of a cycle: said with its origin
  // (it surfaced only when the DSP started, without one).
  const std::string fraction = " must make loop.sample_period a whole number of instruction cycles (2 CLKIN periods each)";
  CHECK(error_of("[dsp]\nclkin_hz = 33.333e6\n") == "exp.toml:2:12: dsp.clkin_hz" + fraction + " (16666.5 cycles per 0.001 s sample)");
  CHECK(error_of("[loop]\nsample_period = 1.00003e-3\nsubstep = 1.00003e-3\n").find("loop.sample_period" + fraction) != std::string::npos);
  CHECK(error_of("[dsp]\nlink = \"native\"\nclkin_hz = 33.333e6\n").empty());  // no DSP cycles on the host
}

TEST_CASE("command-line overrides: bare words are strings, TOML values as written", "[lab][config]") {
  ExperimentConfig c;
  apply_override(c, "plant.payload=10");
  apply_override(c, "experiment.trajectory=B");
  apply_override(c, "experiment.controllers=[\"adaptive\",\"pid\"]");
  apply_override(c, "report.plots=false");
  CHECK(c.payload == 10.0);
  CHECK(c.trajectory == "B");
  CHECK(c.controllers.size() == 2);
  CHECK_FALSE(c.plots);
  CHECK_THROWS_WITH(apply_override(c, "payload=10"), Catch::Contains("expected section.key=value"));
  CHECK_THROWS_WITH(apply_override(c, "plant.mass=3"), "--set plant.mass=3: unknown key 'mass' in [plant]");
  const std::string forms = " (TOML: 10, -2.5, 1e-3, 1_000, 0x10, 0o17, 0b101)";
  CHECK_THROWS_WITH(apply_override(c, "plant.payload=abc"), "--set plant.payload=abc: plant.payload must be a number" + forms);
  // Words made of number characters that are no TOML number are words too: the key's check speaks.
  CHECK_THROWS_WITH(apply_override(c, "experiment.trajectory=E"),
                    "--set experiment.trajectory=E: experiment.trajectory = \"E\": expected one of A, B, C, D");
  CHECK_THROWS_WITH(apply_override(c, "plant.payload=1e"), "--set plant.payload=1e: plant.payload must be a number" + forms);
  apply_override(c, "experiment.controllers=[pid, adaptive]");  // bare words in an array are strings too
  CHECK(c.controllers == std::vector<std::string>{"pid", "adaptive"});
  apply_override(c, "plant.payload=-3");  // ranges are checked once every override is in
  CHECK_THROWS_WITH(validate(c), "--set plant.payload=-3: plant.payload must be in [0, 50] kg");
  apply_override(c, "plant.payload=3");
  apply_override(c, "experiment.controllers=[pid, adaptive, pid]");  // each would write pid/ over the other
  CHECK_THROWS_WITH(validate(c), "--set experiment.controllers=[pid, adaptive, pid]: experiment.controllers names 'pid' twice");
}

TEST_CASE("a --set number is any TOML number, finite; a string key says how to quote one", "[lab][config]") {
  ExperimentConfig c;
  for (const auto& [text, value] : std::vector<std::pair<std::string, double>>{
           {"0x10", 16}, {"0o17", 15}, {"0b101", 5}, {"1_0", 10}, {"+2.5", 2.5}, {"25e-1", 2.5}}) {
    apply_override(c, "plant.payload=" + text);
    CHECK(c.payload == value);
  }
  apply_override(c, "sensor.position_noise=[0x0, 1e-6, 0, 1_0]");
  CHECK(c.position_noise == std::array<double, 4>{0, 1e-6, 0, 10});
  CHECK_THROWS_WITH(apply_override(c, "plant.payload=inf"),
                    "--set plant.payload=inf: plant.payload must be a finite number, not inf or nan");
  CHECK_THROWS_WITH(apply_override(c, "sensor.velocity_noise=[0, nan, 0, 0]"),
                    "--set sensor.velocity_noise=[0, nan, 0, 0]: sensor.velocity_noise must hold finite numbers, not inf or nan");
  CHECK(error_of("[pid]\nbandwidth = inf\n") == "exp.toml:2:13: pid.bandwidth must be a finite number, not inf or nan");
  CHECK_THROWS_WITH(apply_override(c, "experiment.name=123"),
                    "--set experiment.name=123: experiment.name must be a string (a number or true/false after --set "
                    "is TOML; quote it for a string: --set 'experiment.name=\"...\"')");
  apply_override(c, "experiment.name=\"123\"");
  CHECK(c.name == "123");
  apply_override(c, "experiment.name=2024-05-01");  // a TOML date, but no key takes one: a bare word
  CHECK(c.name == "2024-05-01");
  // An integer beyond int was cast to 0 and passed "0 or 1".
  CHECK_THROWS_WITH(apply_override(c, "loop.delay_samples=4294967296"),
                    "--set loop.delay_samples=4294967296: loop.delay_samples is out of range (4294967296)");
}

TEST_CASE("sensor.pulses_per_rev is a whole count from 1 to 1e9", "[lab][config]") {
  const auto pulses_error = [](const std::string& value) {
    ExperimentConfig c;
    apply_override(c, "sensor.pulses_per_rev=" + value);
    try {
      validate(c);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK(pulses_error("1.5") == "--set sensor.pulses_per_rev=1.5: sensor.pulses_per_rev must be a whole number from 1 to 1e9 (1.5)");
  CHECK(pulses_error("1e20") ==
        "--set sensor.pulses_per_rev=1e20: sensor.pulses_per_rev must be a whole number from 1 to 1e9 (1e+20)");
  CHECK(pulses_error("8096.7").find("(8096.7)") != std::string::npos);  // the shortest text, not 8096.6999999999998
  CHECK(pulses_error("0").find("must be a whole number from 1 to 1e9") != std::string::npos);
  CHECK(pulses_error("8192") == "");
  CHECK(pulses_error("8192.0") == "");  // resolved files write it as a float
  CHECK(pulses_error("1e9") == "");
  CHECK(error_of("[sensor]\npulses_per_rev = 100.5\n") ==
        "exp.toml:2:18: sensor.pulses_per_rev must be a whole number from 1 to 1e9 (100.5)");
}

TEST_CASE("a range error names where the value came from: the file's line or the --set", "[lab][config]") {
  ExperimentConfig c = parse_config("[plant]\nlink_scale = 1.5\n", "exp.toml");
  apply_override(c, "plant.link_scale=0");  // the --set replaces the file's value, and its origin
  CHECK_THROWS_WITH(validate(c), "--set plant.link_scale=0: plant.link_scale must be in [0.5, 2]");
  c = parse_config("[loop]\nsubstep = 2e-4\n", "exp.toml");
  apply_override(c, "loop.substep=3e-4");  // a check across two keys names the --set too
  CHECK_THROWS_WITH(validate(c), "--set loop.substep=3e-4: loop.substep must divide loop.sample_period (0.0003 s and 0.001 s)");
  ExperimentConfig defaults;
  defaults.payload = 60;  // never read from anywhere: no place to name
  CHECK_THROWS_WITH(validate(defaults), "invalid experiment: plant.payload must be in [0, 50] kg");
}

TEST_CASE("a run has duration / sample_period samples, rounded, and at least one", "[lab][config]") {
  ExperimentConfig c;
  c.duration = 0.0025;  // 2.5 periods of 1 ms: rounded to 3 samples
  CHECK(sample_count(c) == 3);
  c.duration = 0.001;
  CHECK_NOTHROW(validate(c));
  CHECK(sample_count(c) == 1);
  c.duration = 0.0001;  // llround would give 0 samples and an empty, "clean" run
  CHECK_THROWS_WITH(validate(c), "invalid experiment: experiment.duration must be at least one loop.sample_period "
                                 "(0.0001 s < 0.001 s)");
  CHECK(error_of("[experiment]\nduration = 0.0005\n") ==
        "exp.toml:2:12: experiment.duration must be at least one loop.sample_period (0.0005 s < 0.001 s)");
}

TEST_CASE("experiment.name is one folder inside runs/", "[lab][config]") {
  CHECK(error_of("[experiment]\nname = \"\"\n") ==
        "exp.toml:2:8: experiment.name must not be empty (it names the run folder runs/<name>)");
  const std::string inside = ": must be one folder name inside runs/ (no '/' or '\\', not '.' or '..')";
  CHECK(error_of("[experiment]\nname = \"../escaped\"\n") == "exp.toml:2:8: experiment.name = \"../escaped\"" + inside);
  CHECK(error_of("[experiment]\nname = \"a/b\"\n") == "exp.toml:2:8: experiment.name = \"a/b\"" + inside);
  CHECK(error_of("[experiment]\nname = 'a\\b'\n") == "exp.toml:2:8: experiment.name = \"a\\b\"" + inside);
  CHECK(error_of("[experiment]\nname = \"..\"\n") == "exp.toml:2:8: experiment.name = \"..\"" + inside);
  CHECK(error_of("[experiment]\nname = \".\"\n") == "exp.toml:2:8: experiment.name = \".\"" + inside);
  CHECK(parse_config("[experiment]\nname = \"5 kg, v2..final\"\n", "exp.toml").name == "5 kg, v2..final");
}

TEST_CASE("the resolved config reads back to the same settings", "[lab][config]") {
  ExperimentConfig c;
  apply_override(c, "plant.payload=3");
  apply_override(c, "adaptive.freeze=[\"a\"]");
  apply_override(c, "sensor.velocity_noise=[0.1, 0.2, 0.3, 0.4]");
  const ExperimentConfig back = parse_config(to_toml(c), "resolved.toml");
  CHECK(to_toml(back) == to_toml(c));
  CHECK(back.payload == 3.0);
  CHECK(back.adaptive.freeze == std::vector<std::string>{"a"});
  CHECK(back.velocity_noise[3] == 0.4);
  // Shortest round-trip floats: what a person wrote, not 17 digits.
  CHECK(to_toml(c).find("budget_limit = 0.1\n") != std::string::npos);
  CHECK(to_toml(c).find("velocity_noise = [ 0.1, 0.2, 0.3, 0.4 ]") != std::string::npos);
  CHECK(to_toml(c).find("clkin_hz = 40000000.0\n") != std::string::npos);
  CHECK(to_toml(c).find("substep = 0.0001\n") != std::string::npos);
  apply_override(c, "sensor.position_noise=[1e-9, 0, 2.5e20, 3]");
  CHECK(to_toml(c).find("position_noise = [ 1e-09, 0.0, 2.5e+20, 3.0 ]") != std::string::npos);
  CHECK(parse_config(to_toml(c), "resolved.toml").position_noise[0] == 1e-9);
}

namespace {
std::string load_error_of(const std::string& path) {
  try {
    load_config(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("an experiment path that is no readable file is an error naming it, not the defaults", "[lab][config]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "c30lab_test_load_config";
  std::filesystem::create_directories(dir);
  // A directory opens as an empty stream: it must not pass for an empty experiment.
  CHECK(load_error_of(dir.string()) == dir.string() + ": is a directory, not an experiment file (TOML)");
  CHECK(load_error_of((dir / "missing.toml").string()) == (dir / "missing.toml").string() + ": no such experiment file");
  CHECK(load_error_of("") == "the experiment file name is empty (omit it for the defaults)");
  const std::filesystem::path locked = dir / "locked.toml";
  std::ofstream(locked) << "[plant]\npayload = 3\n";
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  if (::geteuid() != 0) {  // root reads it anyway
    CHECK(load_error_of(locked.string()) == locked.string() + ": cannot read the experiment file: Permission denied");
  }
  std::filesystem::permissions(locked, std::filesystem::perms::owner_read);
  CHECK(load_config(locked.string()).payload == 3.0);
  std::filesystem::remove_all(dir);
}
