// The paper's experiments as pass/fail cases (controls.md §1.4, T1.4-T1.11),
// every one DSP-in-the-loop on the emulated C30 in cycle mode at CLKIN 40 MHz,
// with the default one-sample computational delay. Tolerances are controls.md's
// (about twice its reference results). Every case also requires 0 deadline
// misses, 0 mailbox overruns and a controller under 10 % of the 1 ms budget.
#include <catch2/catch.hpp>

#include <string>

#include "lab_test_util.hpp"

using namespace c30::lab;
using c30::lab::test::base_config;
using c30::lab::test::CaseResult;
using c30::lab::test::run_case;

namespace {

void require_clean(const CaseResult& r) {
  INFO(r.summary.controller << ": busy max " << r.summary.cycles_max << " of " << r.summary.cycles_per_sample);
  CHECK_FALSE(r.summary.diverged);
  CHECK(r.summary.deadline_misses == 0);
  CHECK(r.summary.overruns == 0);
  CHECK(r.summary.late_replies == 0);
  CHECK(r.summary.status_reports == 0);
  CHECK(r.summary.samples == 3000);
  CHECK(r.summary.cycles_per_sample == 20000);
  CHECK(r.summary.budget_used_max < 0.10);
}

// max |E| bounds [rad, rad, m, rad].
void check_max_error(const CaseResult& r, double j1, double j2, double j3, double j4) {
  const double bound[4] = {j1, j2, j3, j4};
  for (int j = 0; j < 4; ++j) {
    INFO("joint " << j + 1 << " max |E| = " << r.summary.joints[j].max_e);
    CHECK(r.summary.joints[j].max_e <= bound[j]);
  }
}

}  // namespace

TEST_CASE("T1.4: trajectory A, 5 kg unknown payload, REC2", "[lab][paper][T1.4]") {
  const auto r = run_case(base_config("A", 5.0));
  require_clean(r);
  check_max_error(r, 10e-3, 10e-3, 5e-3, 10e-3);
  for (int j = 0; j < 4; ++j) {
    INFO("joint " << j + 1 << " rms |E| = " << r.summary.joints[j].rms_e);
    CHECK(r.summary.joints[j].rms_e <= (j == 2 ? 1e-3 : 4e-3));
  }
}

TEST_CASE("T1.5, T1.5b: trajectories B, C, D with 5 kg; velocity tracking on A-D", "[lab][paper][T1.5]") {
  for (const char* t : {"A", "B", "C", "D"}) {
    INFO("trajectory " << t);
    const auto r = run_case(base_config(t, 5.0));
    require_clean(r);
    if (std::string(t) != "A") check_max_error(r, 12e-3, 12e-3, 5e-3, 15e-3);
    const double vbound[4] = {0.1, 0.25, 0.1, 0.03};
    for (int j = 0; j < 4; ++j) {
      INFO("joint " << j + 1 << " max |E'| = " << r.summary.joints[j].max_ed);
      CHECK(r.summary.joints[j].max_ed <= vbound[j]);
    }
  }
}

TEST_CASE("T1.6: true link inertias +5 % and +10 %, controller unchanged", "[lab][paper][T1.6]") {
  for (const char* t : {"A", "C"}) {
    const auto nominal = run_case(base_config(t, 5.0));
    for (double scale : {1.05, 1.10}) {
      INFO("trajectory " << t << ", link scale " << scale);
      ExperimentConfig c = base_config(t, 5.0);
      c.link_scale = scale;
      const auto r = run_case(c);
      require_clean(r);
      check_max_error(r, 12e-3, 12e-3, 5e-3, 15e-3);
      for (int j = 0; j < 4; ++j) {
        INFO("joint " << j + 1);
        CHECK(r.summary.joints[j].max_e < 1.3 * nominal.summary.joints[j].max_e);
      }
    }
  }
}

TEST_CASE("T1.7: 10 kg payload on A, B, D", "[lab][paper][T1.7]") {
  for (const char* t : {"A", "B", "D"}) {
    INFO("trajectory " << t);
    const auto r = run_case(base_config(t, 10.0));
    require_clean(r);
    check_max_error(r, 15e-3, 15e-3, 10e-3, 15e-3);
  }
}

TEST_CASE("T1.8: adaptive beats the PID baseline at 3 kg (RMS < 0.5 x PID on every joint)", "[lab][paper][T1.8]") {
  for (const char* t : {"A", "B"}) {
    const auto adaptive = run_case(base_config(t, 3.0), "adaptive");
    const auto pid = run_case(base_config(t, 3.0), "pid");
    require_clean(adaptive);
    require_clean(pid);
    for (int j = 0; j < 4; ++j) {
      INFO("trajectory " << t << ", joint " << j + 1 << ": adaptive " << adaptive.summary.joints[j].rms_e << ", PID "
                         << pid.summary.joints[j].rms_e);
      CHECK(adaptive.summary.joints[j].rms_e < 0.5 * pid.summary.joints[j].rms_e);
    }
  }
}

TEST_CASE("T1.9: freezing the feedforward laws (a, b, c) costs >= 1.3x on joints 1, 2 (trajectory C)",
          "[lab][paper][T1.9]") {
  const auto full = run_case(base_config("C", 5.0));
  ExperimentConfig c = base_config("C", 5.0);
  c.adaptive.freeze = {"a", "b", "c"};
  const auto frozen = run_case(c);
  require_clean(frozen);
  for (int j = 0; j < 2; ++j) {
    INFO("joint " << j + 1 << ": REC2 " << full.summary.joints[j].max_e << ", frozen " << frozen.summary.joints[j].max_e);
    CHECK(frozen.summary.joints[j].max_e >= 1.3 * full.summary.joints[j].max_e);
  }
}

TEST_CASE("T1.10: resolver quantisation (8096 pulses/rev) with backward-difference velocity", "[lab][paper][T1.10]") {
  for (const char* t : {"B", "C"}) {
    INFO("trajectory " << t);
    ExperimentConfig c = base_config(t, 5.0);
    c.quantisation = "floor";
    c.velocity = "backward_difference";
    const auto r = run_case(c);
    require_clean(r);
    check_max_error(r, 1.5 * 12e-3, 1.5 * 12e-3, 1.5 * 5e-3, 1.5 * 15e-3);
  }
  // ... and with no computational delay (the other choice of controls.md §1.3.7).
  ExperimentConfig c = base_config("B", 5.0);
  c.delay_samples = 0;
  const auto r = run_case(c);
  require_clean(r);
  check_max_error(r, 12e-3, 12e-3, 5e-3, 15e-3);
}

TEST_CASE("T1.11: the literal preset han1996_literal runs 3 s without diverging (no computational delay)",
          "[lab][paper][T1.11]") {
  ExperimentConfig c = base_config("A", 5.0);
  c.adaptive.preset = "han1996_literal";
  c.delay_samples = 0;  // as controls.md validated it
  const auto r = run_case(c);
  require_clean(r);
  for (const auto& row : r.run.rows)
    for (double v : row.tau) REQUIRE(std::isfinite(v));
}

TEST_CASE("the literal preset with the one-sample delay: joint 4 diverges, and the run says so", "[lab][paper][T1.11]") {
  // The f-law's instantaneous term λ1·P_λ2·E' = 0.5·30 = 15 N·m·s/rad on the
  // 0.0143 kg·m² wrist: K·T/J = 1.05 > 1, unstable behind one sample of delay
  // (docs/experiments.md). The loop must stop cleanly and report it.
  ExperimentConfig c = base_config("A", 5.0);
  c.adaptive.preset = "han1996_literal";
  const auto r = run_case(c);
  CHECK(r.summary.diverged);
  CHECK(r.summary.samples < 3000);
  REQUIRE_FALSE(r.run.incidents.empty());
  CHECK(r.run.incidents.back().what.find("diverged") != std::string::npos);
  CHECK(r.summary.joints[3].max_e > r.summary.joints[0].max_e);
}

TEST_CASE("the centralized form runs DSP-in-the-loop and tracks", "[lab][paper][central]") {
  ExperimentConfig c = base_config("A", 5.0);
  c.adaptive.form = "central";
  const auto r = run_case(c);
  CHECK_FALSE(r.summary.diverged);
  CHECK(r.summary.deadline_misses == 0);
  check_max_error(r, 20e-3, 20e-3, 10e-3, 20e-3);
}

TEST_CASE("voltage-driven drives (armature dynamics, ±150 V): the loop still tracks", "[lab][paper][drive]") {
  ExperimentConfig c = base_config("A", 5.0);
  c.drive = "voltage";
  const auto r = run_case(c);
  require_clean(r);
  check_max_error(r, 10e-3, 10e-3, 5e-3, 10e-3);
}
