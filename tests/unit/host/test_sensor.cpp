// Resolver quantisation and seeded sensor noise.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "host/plant/sensor.hpp"
#include "host_test_util.hpp"

using namespace c30::plant;
using c30::plant::test::StateSampler;

TEST_CASE("joint-side resolution of 8096 pulses per motor revolution", "[host][sensor]") {
  const Vector4d step = joint_resolution(ScaraModel{}, SensorModel{});
  // controls.md §1.2.7: 7.76e-6, 9.70e-6, 3.9e-6 m (200 rad/m), 1.035e-5.
  CHECK(step[0] == Approx(7.76e-6).epsilon(1e-3));
  CHECK(step[1] == Approx(9.70e-6).epsilon(1e-3));
  CHECK(step[2] == Approx(3.88e-6).epsilon(1e-3));
  CHECK(step[3] == Approx(1.035e-5).epsilon(1e-3));
  CHECK(step[0] == Approx(2.0 * std::numbers::pi / (8096.0 * 100.0)).epsilon(1e-15));
  SensorModel s8192;
  s8192.pulses_per_rev = 8192;
  CHECK(joint_resolution(ScaraModel{}, s8192)[0] == Approx(step[0] * 8096.0 / 8192.0));
}

TEST_CASE("quantisation: floor counts, nearest and none", "[host][sensor]") {
  const ScaraModel m;
  SensorModel sensor;
  const Vector4d step = joint_resolution(m, sensor);
  StateSampler s(31);
  for (int k = 0; k < 1000; ++k) {
    const Vector4d q = s.q();
    sensor.quantisation = Quantisation::kFloor;
    const Vector4d qf = quantise(m, sensor, q);
    sensor.quantisation = Quantisation::kNearest;
    const Vector4d qn = quantise(m, sensor, q);
    for (int j = 0; j < 4; ++j) {
      const double counts = qf[j] / step[j];
      REQUIRE(std::abs(counts - std::round(counts)) < 1e-6);  // a whole number of steps
      REQUIRE(q[j] - qf[j] >= -1e-12 * step[j]);
      REQUIRE(q[j] - qf[j] < step[j] * (1 + 1e-9));
      REQUIRE(std::abs(q[j] - qn[j]) <= 0.5 * step[j] * (1 + 1e-9));
    }
  }
  // Exactly one step up reads one count; just below it reads zero (floor).
  sensor.quantisation = Quantisation::kFloor;
  CHECK(quantise(m, sensor, step)[0] == Approx(step[0]));
  CHECK(quantise(m, sensor, 0.999 * step)[0] == 0.0);
  CHECK(quantise(m, sensor, -0.001 * step)[0] == Approx(-step[0]));
  sensor.quantisation = Quantisation::kNone;
  const Vector4d q(0.123456789, -1.0, 0.01, 2.0);
  CHECK(quantise(m, sensor, q) == q);
}

TEST_CASE("noise: same seed, same sequence; different seed, different", "[host][sensor]") {
  const ScaraModel m;
  SensorModel sensor;
  sensor.position_noise = Vector4d::Constant(1e-4);
  sensor.velocity_noise = Vector4d::Constant(1e-2);
  sensor.seed = 42;
  SensorData a(sensor), b(sensor);
  SensorModel other = sensor;
  other.seed = 43;
  SensorData c(other);
  const Vector4d q(0.1, 0.2, 0.03, 0.4), qd(1, 2, 0.1, 3);
  bool any_diff = false;
  for (int k = 0; k < 100; ++k) {
    const Measurement ma = measure(m, sensor, a, q, qd);
    const Measurement mb = measure(m, sensor, b, q, qd);
    const Measurement mc = measure(m, other, c, q, qd);
    REQUIRE(ma.q == mb.q);
    REQUIRE(ma.qd == mb.qd);
    any_diff = any_diff || ma.qd != mc.qd;
  }
  CHECK(any_diff);
  // Reseeding restarts the sequence.
  a.noise.reseed(42);
  b.noise.reseed(42);
  CHECK(a.noise.normal() == b.noise.normal());
  // Pinned first values: mt19937_64 is fully specified and the uniform and
  // Box–Muller steps are ours, so only libm's log/sin/cos (last-bit accuracy)
  // could move these; hence 1e-14 and not bit equality.
  GaussianSource g(42);
  CHECK(g.normal() == Approx(-0x1.ecc4552b9eff1p-2).epsilon(1e-14));
  CHECK(g.normal() == Approx(-0x1.2629b2777a857p-1).epsilon(1e-14));
  CHECK(g.normal() == Approx(0x1.fa7430bea3a46p-2).epsilon(1e-14));
}

TEST_CASE("noise statistics: zero mean, the requested deviation", "[host][sensor]") {
  GaussianSource g(7);
  const int n = 200000;
  double sum = 0, sum2 = 0;
  for (int k = 0; k < n; ++k) {
    const double x = g.normal();
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n, var = sum2 / n - mean * mean;
  CHECK(std::abs(mean) < 0.01);        // 4.5 standard errors
  CHECK(std::abs(var - 1.0) < 0.015);  // ~4.7 standard errors
  // Without noise the measurement is the quantised truth.
  const ScaraModel m;
  const SensorModel quiet;
  SensorData d(quiet);
  const Vector4d q(0.5, -0.5, 0.05, 1.0), qd(0.1, 0.2, 0.3, 0.4);
  const Measurement meas = measure(m, quiet, d, q, qd);
  CHECK(meas.q == quantise(m, quiet, q));
  CHECK(meas.qd == qd);
}
