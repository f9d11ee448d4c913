// The link to the controller: configuration, the firmware's arithmetic against
// a float64 reference (T1.3), the host-native cross-check (§5 of the issue),
// deadline misses and overruns, determinism, bad firmware images.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <vector>

#include "../core/run_program.hpp"
#include "coff/coff.hpp"
#include "host/lab/experiment.hpp"
#include "host/lab/gains.hpp"
#include "host/link/dsp_link.hpp"
#include "host/link/native_link.hpp"
#include "lab_test_util.hpp"

using namespace c30;
using namespace c30::lab;
using c30::lab::test::base_config;
using c30::lab::test::run_case;

namespace {

coff::File firmware() {
  coff::ReadResult r = coff::read_file(default_firmware_path());
  REQUIRE(r.file);
  return std::move(*r.file);
}

// Passes every exchange through and keeps the inputs (a recorder between loop and link).
class RecordingLink : public link::ControllerLink {
 public:
  explicit RecordingLink(link::ControllerLink& inner) : inner_(inner) {}
  void configure(const link::ControllerParameters& p) override { inner_.configure(p); }
  link::SampleReply exchange(const link::SampleInput& in) override {
    inputs.push_back(in);
    return inner_.exchange(in);
  }
  std::string name() const override { return inner_.name(); }
  std::vector<link::SampleInput> inputs;

 private:
  link::ControllerLink& inner_;
};

// controls.md §1.3.6 in float64, written from the formulas (not from the firmware's C).
struct ReferenceLaw {
  std::array<std::array<double, 6>, 4> S{};
  std::array<double, 4> step(const link::ControllerParameters& p, const link::SampleInput& in) {
    std::array<double, 4> tau{};
    for (int j = 0; j < 4; ++j) {
      const double* x = &in.joints[static_cast<size_t>(5 * j)];
      const double q = x[0], qd = x[1], qr = x[2], qrd = x[3], qrdd = x[4];
      const double E = qr - q, Ed = qrd - qd;
      const double s[6] = {E, Ed, qr, qrd, qrdd, 1.0};
      const std::vector<double>& v = p[j].values;
      double t = 0;
      for (int law = 0; law < 6; ++law) {
        const double r = v[SCARA_ADAPTIVE_W1 + law] * E + v[SCARA_ADAPTIVE_W2 + law] * Ed;
        const double u = r * s[law];
        S[j][law] += u;
        const double P = v[SCARA_ADAPTIVE_P0 + law] + v[SCARA_ADAPTIVE_K1 + law] * u + v[SCARA_ADAPTIVE_K2T + law] * S[j][law];
        t += P * s[law];
      }
      tau[j] = t;
    }
    return tau;
  }
};

}  // namespace

TEST_CASE("the firmware boots to IDLE, accepts parameters and refuses bad ones", "[lab][link]") {
  const coff::File fw = firmware();
  link::DspLink dsp(fw, {});
  CHECK(dsp.machine().cpu().idle());
  CHECK(dsp.cycles_per_sample() == 20000);  // 1 ms at CLKIN 40 MHz
  link::ControllerParameters p = controller_parameters(ExperimentConfig{}, "adaptive");
  dsp.configure(p);
  CHECK(dsp.start_cycle() % 20000 == 0);
  p[2].kind = 9;
  CHECK_THROWS_WITH(dsp.configure(p), "the firmware refused joint 3's parameters (code 2)");
  p[2].kind = SCARA_CTRL_PID;  // a PID block has 4 words, not 30
  CHECK_THROWS_WITH(dsp.configure(p), "the firmware refused joint 3's parameters (code 3)");
  link::NativeLink native;
  CHECK_THROWS_WITH(native.configure(p), Catch::Contains("refused joint 3's parameters (code 3)"));
}

TEST_CASE("a sample period that is not a whole number of DSP cycles is refused", "[lab][link]") {
  link::DspLinkConfig c;
  c.sample_period = 1.00001e-3;
  CHECK_THROWS_WITH(link::DspLink(firmware(), c), Catch::Contains("not a whole number of DSP cycles"));
  // Half a thousandth of a cycle off is off too (a 1e-6 tolerance had let 15000.0005 through).
  c.sample_period = 1e-3;
  c.machine.clkin_hz = 30000001;
  CHECK_THROWS_WITH(link::DspLink(firmware(), c), Catch::Contains("(15000.0005 cycles at CLKIN 30.000001 MHz)"));
  c.machine.clkin_hz = 33e6;  // 16500 cycles exactly
  CHECK_NOTHROW(link::DspLink(firmware(), c));
}

TEST_CASE("T1.3: the DSP's torques match a float64 reference of §1.3.6 on 3 s of trajectory B", "[lab][link][T1.3]") {
  ExperimentConfig config = base_config("B", 5.0);
  // Record the inputs of a closed-loop run ...
  link::NativeLink native;
  RecordingLink recorder(native);
  run_experiment(config, "adaptive", recorder);
  REQUIRE(recorder.inputs.size() == 3000);
  // ... and replay them open loop into the emulated DSP, the host IEEE build
  // and the reference.
  const link::ControllerParameters p = controller_parameters(config, "adaptive");
  link::DspLink dsp(firmware(), {});
  dsp.configure(p);
  native.configure(p);
  ReferenceLaw ref;
  double worst_ieee = 0, excess_ieee = -1, worst_dsp = 0, excess_dsp = -1;
  size_t worst_k = 0;
  for (const link::SampleInput& in : recorder.inputs) {
    const link::SampleReply r = dsp.exchange(in);
    const link::SampleReply ieee = native.exchange(in);
    REQUIRE(r.replied);
    const auto expect = ref.step(p, in);
    for (int j = 0; j < 4; ++j) {
      const double tol = 1e-3 + 1e-4 * std::fabs(expect[j]);
      worst_ieee = std::max(worst_ieee, std::fabs(ieee.tau[j] - expect[j]));
      excess_ieee = std::max(excess_ieee, std::fabs(ieee.tau[j] - expect[j]) - tol);
      const double d = std::fabs(r.tau[j] - expect[j]);
      if (d > worst_dsp) worst_k = in.index;
      worst_dsp = std::max(worst_dsp, d);
      // The C30 stores floats by truncating (STF drops the low 8 mantissa bits,
      // a bias toward -inf): the running sums S_x drift by up to ~1/2 ulp per
      // sample, which k2T_x turns into a torque drift (docs/experiments.md §T1.3).
      excess_dsp = std::max(excess_dsp, d - (tol + 4e-6 * in.index));
    }
  }
  INFO("largest |tau - tau_ref|: IEEE float32 " << worst_ieee << " N·m, C30 " << worst_dsp << " N·m at sample "
                                               << worst_k);
  CHECK(excess_ieee <= 0.0);  // controls.md's T1.3 bound, for round-to-nearest single precision
  CHECK(excess_dsp <= 0.0);
  // A reset gives the same first torque again (identical reset behaviour).
  dsp.configure(p);
  ReferenceLaw fresh;
  link::SampleInput first = recorder.inputs[500];
  first.index = 0;
  const auto again = dsp.exchange(first);
  const auto expect = fresh.step(p, first);
  for (int j = 0; j < 4; ++j) CHECK(std::fabs(again.tau[j] - expect[j]) <= 1e-3 + 1e-4 * std::fabs(expect[j]));
}

TEST_CASE("host-native cross-check: DSP-in-the-loop and host IEEE runs agree within single precision",
          "[lab][link][native]") {
  for (const char* controller : {"adaptive", "pid"}) {
    for (const char* trajectory : {"A", "C"}) {
      ExperimentConfig config = base_config(trajectory, 5.0);
      const auto dsp = run_case(config, controller);
      config.link = "native";
      const auto host = run_case(config, controller);
      REQUIRE(dsp.run.rows.size() == host.run.rows.size());
      double dtau = 0, dq = 0;
      for (size_t k = 0; k < dsp.run.rows.size(); ++k) {
        for (int j = 0; j < 4; ++j) {
          const double tol = 2e-3 + 2e-4 * std::fabs(host.run.rows[k].tau[j]);
          dtau = std::max(dtau, std::fabs(dsp.run.rows[k].tau[j] - host.run.rows[k].tau[j]) / tol);
          dq = std::max(dq, std::fabs(dsp.run.rows[k].q[j] - host.run.rows[k].q[j]));
        }
      }
      INFO(controller << " on " << trajectory << ": max |dtau|/tol = " << dtau << ", max |dq| = " << dq);
      CHECK(dtau <= 1.0);
      CHECK(dq <= 1e-5);
    }
  }
}

TEST_CASE("a native run's summary has no DSP cycles: null in JSON, n/a in the table", "[lab][link][native]") {
  ExperimentConfig config = base_config("A", 5.0);
  config.duration = 0.01;
  config.link = "native";
  const auto host = run_case(config);
  const nlohmann::json dsp = to_json(host.summary)["dsp"];
  for (const char* key : {"cycles_per_sample_budget", "busy_cycles_min", "busy_cycles_mean", "busy_cycles_max",
                          "reply_cycles_max", "budget_used_max", "instruction_clock_mhz"}) {
    INFO(key);
    CHECK(dsp.at(key).is_null());  // a 0 would read as an idle DSP, and 20 MHz as a clock something ran at
  }
  std::ostringstream table;
  write_table(table, host.summary, config);
  CHECK(table.str().find("  DSP: n/a (native link: no DSP, no cycles)\n") != std::string::npos);
  config.link = "emulator";
  const auto emulated = run_case(config);
  const nlohmann::json timed = to_json(emulated.summary)["dsp"];
  CHECK(timed.at("cycles_per_sample_budget") == 20000);
  CHECK(timed.at("instruction_clock_mhz") == 20.0);
  CHECK(timed.at("budget_used_max").get<double>() > 0);
}

TEST_CASE("a controller slower than the sample period: deadline misses and overruns are counted with their times",
          "[lab][link][deadline]") {
  ExperimentConfig config = base_config("A", 5.0);
  config.sample_period = 25e-6;  // 500 DSP cycles: less than the adaptive law needs (~1000)
  config.substep = 25e-6;
  config.duration = 0.01;
  const auto r = run_case(config);
  CHECK(r.summary.deadline_misses > 0);
  CHECK(r.summary.overruns > 0);
  CHECK(r.summary.first_miss_t >= 0.0);
  REQUIRE(!r.run.incidents.empty());
  bool saw_miss = false;
  for (const Incident& i : r.run.incidents) saw_miss |= i.what.rfind("deadline miss", 0) == 0 && i.cycle > 0;
  CHECK(saw_miss);
  // The replies the DSP sends after their deadlines are counted as late, one incident each at
  // its doorbell's cycle, and never applied (they had been dropped uncounted).
  CHECK(r.summary.late_replies > 0);
  size_t late = 0;
  for (const Incident& i : r.run.incidents) {
    if (i.what.rfind("late reply: the torque for sample ", 0) != 0) continue;
    ++late;
    CHECK(i.what.find("cycles after its deadline") != std::string::npos);
    CHECK(i.cycle > 0);
  }
  CHECK(late == r.summary.late_replies);
  // The missed sample a late reply answers records when its doorbell came: later than a period.
  size_t late_rows = 0;
  for (const auto& row : r.run.rows) {
    if (row.missed && row.reply_cycles > 0) {
      ++late_rows;
      CHECK(row.reply_cycles > r.run.cycles_per_sample);
    }
  }
  CHECK(late_rows == late);
  CHECK(r.summary.reply_cycles_max > r.run.cycles_per_sample);
  // a missed sample is busy the whole period, not the period plus the last instruction's overshoot
  for (const auto& row : r.run.rows) CHECK(row.busy_cycles <= r.run.cycles_per_sample);
  CHECK(r.summary.cycles_max == r.run.cycles_per_sample);
  size_t replied = 0;
  for (const auto& row : r.run.rows) replied += !row.missed;
  CHECK(replied + late + r.summary.overruns <= r.run.rows.size() + 1);  // each accepted sample answered once at most
  // A missed sample holds the torque applied before it.
  for (size_t k = 1; k + 1 < r.run.rows.size(); ++k) {
    if (r.run.rows[k].missed && r.run.rows[k - 1].missed) CHECK(r.run.rows[k + 1].tau == r.run.rows[k].tau);
  }
}

TEST_CASE("the cycle model's timing memo changes no reply, stamp or stall of the SCARA firmware", "[lab][link][memo]") {
  ExperimentConfig config = base_config("C", 5.0);
  config.duration = 1.0;
  link::NativeLink native;
  RecordingLink recorder(native);
  run_experiment(config, "adaptive", recorder);
  const link::ControllerParameters p = controller_parameters(config, "adaptive");
  link::DspLinkConfig without;
  without.machine.timing_memo = false;
  link::DspLink a(firmware(), {}), b(firmware(), without);
  a.configure(p);
  b.configure(p);
  for (const link::SampleInput& in : recorder.inputs) {
    const link::SampleReply x = a.exchange(in), y = b.exchange(in);
    INFO("sample " << in.index);
    REQUIRE(x.replied == y.replied);
    REQUIRE(x.tau == y.tau);
    REQUIRE(x.post_cycle == y.post_cycle);
    REQUIRE(x.reply_cycle == y.reply_cycle);
    REQUIRE(x.busy_cycles == y.busy_cycles);
  }
  const auto& sa = a.machine().pipeline().stats();
  const auto& sb = b.machine().pipeline().stats();
  CHECK(sa.stalls == sb.stalls);
  CHECK(sa.cache_hits == sb.cache_hits);
  CHECK(sa.cache_misses == sb.cache_misses);
  // Nearly every instruction after the first samples is answered from the memo.
  const auto& counts = a.machine().pipeline().memo_counts();
  CHECK(counts.replayed > a.machine().cpu().instructions() / 100 * 98);
  CHECK(b.machine().pipeline().memo_counts().replayed == 0);
}

TEST_CASE("the firmware's dispatch plan: each joint gets its own law whatever its neighbours run",
          "[lab][link][plan]") {
  // scara_compute calls each law once per run of neighbouring joints that use
  // it; a joint's torque must not depend on how the joints are grouped.
  ExperimentConfig config = base_config("B", 5.0);
  const link::ControllerParameters adaptive = controller_parameters(config, "adaptive");
  const link::ControllerParameters pid = controller_parameters(config, "pid");
  link::ControllerParameters mixed = adaptive;  // PID, adaptive, adaptive, centralized
  mixed[0] = pid[0];
  mixed[3].kind = SCARA_CTRL_ADAPTIVE_CENTRAL;  // the centralized law on one joint only: no torque
  link::ControllerParameters alternating = adaptive;  // PID, adaptive, PID, adaptive
  alternating[0] = pid[0];
  alternating[2] = pid[2];
  link::DspLink all_adaptive(firmware(), {}), all_pid(firmware(), {}), dsp_mixed(firmware(), {}),
      dsp_alternating(firmware(), {});
  all_adaptive.configure(adaptive);
  all_pid.configure(pid);
  dsp_mixed.configure(mixed);
  dsp_alternating.configure(alternating);
  link::SampleInput in;
  for (uint32_t k = 0; k < 50; ++k) {
    in.index = k;
    for (size_t i = 0; i < in.joints.size(); ++i) in.joints[i] = 0.01 * static_cast<double>((i * 7 + k * 3) % 23) - 0.1;
    const link::SampleReply a = all_adaptive.exchange(in), p = all_pid.exchange(in), m = dsp_mixed.exchange(in),
                            alt = dsp_alternating.exchange(in);
    REQUIRE((a.replied && p.replied && m.replied && alt.replied));
    CHECK(a.status == 0);
    CHECK(p.status == 0);
    CHECK(alt.status == 0);
    CHECK(m.status == SCARA_STATUS_NOT_CONFIGURED);
    CHECK(m.tau[0] == p.tau[0]);
    CHECK(m.tau[1] == a.tau[1]);
    CHECK(m.tau[2] == a.tau[2]);
    CHECK(m.tau[3] == 0.0);
    CHECK(alt.tau[0] == p.tau[0]);
    CHECK(alt.tau[1] == a.tau[1]);
    CHECK(alt.tau[2] == p.tau[2]);
    CHECK(alt.tau[3] == a.tau[3]);
  }
  // Reconfiguring a joint rebuilds the plan: all four centralized is one coupled law.
  link::ControllerParameters central = adaptive;
  for (auto& j : central) j.kind = SCARA_CTRL_ADAPTIVE_CENTRAL;
  dsp_mixed.configure(central);
  in.index = 50;
  const link::SampleReply c = dsp_mixed.exchange(in);
  CHECK(c.status == 0);
  for (int j = 0; j < 4; ++j) CHECK(c.tau[j] != 0.0);
}

TEST_CASE("the same configuration gives bit-identical samples", "[lab][link][determinism]") {
  ExperimentConfig config = base_config("B", 3.0);
  config.duration = 0.5;
  config.quantisation = "floor";
  config.position_noise = {1e-5, 1e-5, 1e-6, 1e-5};
  std::ostringstream a, b;
  write_samples_csv(a, run_case(config).run);
  write_samples_csv(b, run_case(config).run);
  CHECK(a.str() == b.str());
  config.seed = 2;
  std::ostringstream c;
  write_samples_csv(c, run_case(config).run);
  CHECK(c.str() != a.str());
}

TEST_CASE("a missing or corrupt firmware image is a clear error", "[lab][link]") {
  ExperimentConfig config = base_config("A", 5.0);
  CHECK_THROWS_WITH(run_controller(config, "adaptive", "/nonexistent/fw.out"),
                    Catch::Contains("no such firmware image"));
  const std::string junk = "lab_junk_firmware.out";
  std::ofstream(junk) << "this is not COFF";
  CHECK_THROWS_WITH(run_controller(config, "adaptive", junk), Catch::Contains("not a valid C30 COFF image"));
  std::remove(junk.c_str());
}

TEST_CASE("replies the protocol has no place for are incidents, never applied", "[lab][link]") {
  // tests/unit/lab/stray_replies.asm: sample 2 answered twice, sample 3 also
  // with an ACK, sample 4 with a TORQUE numbered 9.
  std::ifstream in(std::string(C30_LAB_TEST_DIR) + "/stray_replies.asm");
  std::stringstream src;
  src << in.rdbuf();
  link::DspLinkConfig cfg;
  link::DspLink dsp(c30::test::build(src.str()), cfg);
  ExperimentConfig config = base_config("A", 5.0);
  config.duration = 0.006;
  const RunResult r = run_experiment(config, "pid", dsp, nullptr);
  REQUIRE(r.rows.size() == 6u);
  CHECK(r.unexpected_replies == 3u);
  std::vector<std::string> what;
  for (const Incident& i : r.incidents) {
    if (i.what.rfind("unexpected reply: ", 0) == 0) {
      what.push_back(i.what);
      CHECK(i.cycle > 0);
    }
  }
  REQUIRE(what.size() == 3u);
  CHECK(what[0] == "unexpected reply: a second torque for sample 2; not applied");
  CHECK(what[1] == "unexpected reply: a message of type 0x21 with 3 words, where only torques (type 0x20, 6 words) "
                   "belong; not applied");
  CHECK(what[2] == "unexpected reply: a torque for sample 9, which was not posted yet; not applied");
  CHECK(r.rows[4].missed);  // its only torque was numbered 9
  CHECK_FALSE(r.rows[2].missed);
  CHECK(r.late_replies == 0u);
}
