// Controller parameter blocks against the numbers of controls.md §1.3.5 and §1.5.1.
#include <catch2/catch.hpp>

#include "host/lab/gains.hpp"

using namespace c30::lab;
using Approx = Catch::Detail::Approx;

TEST_CASE("nominal inertia D̂ is controls.md's (3.3387, 0.7193, 4.3532, 0.0143)", "[lab][gains]") {
  const auto d = nominal_inertia();
  CHECK(d[0] == Approx(3.3387).margin(5e-5));
  CHECK(d[1] == Approx(0.7193).margin(5e-5));
  CHECK(d[2] == Approx(4.3532).margin(5e-5));
  CHECK(d[3] == Approx(0.0143).margin(5e-5));
}

TEST_CASE("REC2: k2_f = 5000 D̂ (16693.3 on joint 1, 71.45 on joint 4), times T in the block", "[lab][gains]") {
  const ExperimentConfig c;  // T = 1 ms
  const auto p = controller_parameters(c, "adaptive");
  for (const auto& j : p) {
    REQUIRE(j.kind == SCARA_CTRL_ADAPTIVE);
    REQUIRE(j.values.size() == SCARA_ADAPTIVE_PARAMS);
    for (int x = 0; x < 6; ++x) {
      CHECK(j.values[SCARA_ADAPTIVE_W1 + x] == 10.0);  // one shared r = 10 E + E'
      CHECK(j.values[SCARA_ADAPTIVE_W2 + x] == 1.0);
    }
  }
  CHECK(p[0].values[SCARA_ADAPTIVE_K2T + 5] == Approx(16693.3 * 1e-3).epsilon(1e-4));
  CHECK(p[3].values[SCARA_ADAPTIVE_K2T + 5] == Approx(71.45 * 1e-3).epsilon(2e-3));
  const auto d = nominal_inertia();
  // k1 = (0, 0, 1, 1, 0.5, 20) D̂, k2 = (2000, 200, 50, 200, 50, 5000) D̂, P0 = (100, 100, 0, 0, 1) D̂.
  CHECK(p[1].values[SCARA_ADAPTIVE_K1 + 0] == 0.0);
  CHECK(p[1].values[SCARA_ADAPTIVE_K1 + 4] == Approx(0.5 * d[1]));
  CHECK(p[1].values[SCARA_ADAPTIVE_K1 + 5] == Approx(20 * d[1]));
  CHECK(p[2].values[SCARA_ADAPTIVE_K2T + 0] == Approx(2000 * d[2] * 1e-3));
  CHECK(p[2].values[SCARA_ADAPTIVE_P0 + 0] == Approx(100 * d[2]));
  CHECK(p[2].values[SCARA_ADAPTIVE_P0 + 4] == Approx(d[2]));
  // P_f(0) = the nominal gravity of m3 + m4: −39.24 N on joint 3 only.
  CHECK(p[2].values[SCARA_ADAPTIVE_P0 + 5] == Approx(-39.24));
  CHECK(p[0].values[SCARA_ADAPTIVE_P0 + 5] == 0.0);
}

TEST_CASE("freezing laws zeroes their adaptation gains and keeps P(0)", "[lab][gains]") {
  ExperimentConfig c;
  c.adaptive.freeze = {"a", "b", "c"};
  const auto p = controller_parameters(c, "adaptive");
  for (int x : {2, 3, 4}) {
    CHECK(p[0].values[SCARA_ADAPTIVE_K1 + x] == 0.0);
    CHECK(p[0].values[SCARA_ADAPTIVE_K2T + x] == 0.0);
  }
  CHECK(p[0].values[SCARA_ADAPTIVE_P0 + 4] == Approx(nominal_inertia()[0]));
  CHECK(p[0].values[SCARA_ADAPTIVE_K2T + 0] > 0.0);
}

TEST_CASE("han1996_literal: the printed numbers (reading R12), unscaled", "[lab][gains]") {
  ExperimentConfig c;
  c.adaptive.preset = "han1996_literal";
  const auto p = controller_parameters(c, "adaptive");
  const auto& v = p[1].values;
  CHECK(v[SCARA_ADAPTIVE_K1 + 0] == 0.01);                       // p1
  CHECK(v[SCARA_ADAPTIVE_K2T + 0] == Approx(0.3e-3));            // p2 T
  CHECK(v[SCARA_ADAPTIVE_K1 + 3] == 10.0);                       // b1
  CHECK(v[SCARA_ADAPTIVE_K2T + 5] == Approx(0.02e-3));           // λ2 T
  CHECK(v[SCARA_ADAPTIVE_W1 + 4] == 1e-5);                       // P_a1
  CHECK(v[SCARA_ADAPTIVE_W2 + 1] == 15.0);                       // P_v2
  CHECK(v[SCARA_ADAPTIVE_W1 + 5] == 20.0);                       // P_f weights: the P_p ones
  CHECK_THROWS_AS(adaptive_preset("rec3"), std::invalid_argument);
}

TEST_CASE("PID: triple pole at −20 rad/s on D̂ (controls.md §1.5.1)", "[lab][gains]") {
  const ExperimentConfig c;
  const auto p = controller_parameters(c, "pid");
  const double kp[] = {4006.4, 863.1, 5223.8, 17.15}, kd[] = {200.3, 43.2, 261.2, 0.857},
               ki[] = {26709, 5754, 34825, 114.3};
  for (int j = 0; j < 4; ++j) {
    REQUIRE(p[j].kind == SCARA_CTRL_PID);
    CHECK(p[j].values[0] == Approx(kp[j]).epsilon(2e-3));
    CHECK(p[j].values[1] == Approx(ki[j] * 1e-3).epsilon(3e-3));
    CHECK(p[j].values[2] == Approx(kd[j]).epsilon(3e-3));
    CHECK(p[j].values[3] == 0.0);
  }
}
