// Integrators and the zero-order-hold stepper: order of convergence, energy
// conservation, the sub-step contract, determinism.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include "host/plant/plant.hpp"
#include "host/sim/integrators.hpp"
#include "host/sim/stepper.hpp"
#include "host_test_util.hpp"

using namespace c30::plant;
using c30::plant::test::frictionless;
using c30::plant::test::max_abs;
namespace hs = c30::hostsim;

namespace {

// A fast, strongly coupled frictionless motion: Coriolis terms matter.
PlantState spinning_state() {
  PlantState s;
  s.q = Vector4d(0.3, -1.2, 0.05, 0.7);
  s.qd = Vector4d(2.0, -3.0, 0.2, 5.0);
  return s;
}

hs::PlantVector run(const ScaraModel& m, const Vector4d& tau, double duration, double h,
                    hs::Method method) {
  ScaraData data;
  PlantState s = spinning_state();
  hs::integrate_held(m, DriveModel{}, data, s, tau, duration, h, method);
  return hs::pack(s);
}

// log2 of the error ratio when h is halved, from errors against a fine reference.
double observed_order(const ScaraModel& m, hs::Method method, double h, double duration) {
  const Vector4d tau(5.0, -2.0, 30.0, 0.1);
  const hs::PlantVector ref = run(m, tau, duration, h / 64.0, hs::Method::kRk4);
  const double e1 = (run(m, tau, duration, h, method) - ref).head<8>().norm();
  const double e2 = (run(m, tau, duration, h / 2.0, method) - ref).head<8>().norm();
  return std::log2(e1 / e2);
}

}  // namespace

TEST_CASE("RK4 and Euler orders on a harmonic oscillator", "[host][integrators]") {
  auto f = [](double, const hs::VectorNd<2>& x) { return hs::VectorNd<2>(x[1], -x[0]); };
  auto error = [&](auto step, double h) {
    hs::VectorNd<2> x(1.0, 0.0);
    const int n = static_cast<int>(std::lround(2.0 / h));
    for (int k = 0; k < n; ++k) x = step(f, k * h, x, h);
    return std::hypot(x[0] - std::cos(2.0), x[1] + std::sin(2.0));
  };
  auto rk4 = [](auto& fn, double t, const hs::VectorNd<2>& x, double h) {
    return hs::rk4_step<2>(fn, t, x, h);
  };
  auto sie = [](auto& fn, double t, const hs::VectorNd<2>& x, double h) {
    return hs::semi_implicit_euler_step<1, 2>(fn, t, x, h);
  };
  auto ee = [](auto& fn, double t, const hs::VectorNd<2>& x, double h) {
    return hs::explicit_euler_step<2>(fn, t, x, h);
  };
  CHECK(error(rk4, 0.02) / error(rk4, 0.01) == Approx(16.0).epsilon(0.05));
  CHECK(error(sie, 0.002) / error(sie, 0.001) == Approx(2.0).epsilon(0.05));
  CHECK(error(ee, 0.002) / error(ee, 0.001) == Approx(2.0).epsilon(0.05));
}

TEST_CASE("RK4 on the SCARA: halving the step cuts the error ~16x", "[host][integrators]") {
  const ScaraModel m = frictionless(with_payload(ScaraModel{}, 5.0));
  const double order = observed_order(m, hs::Method::kRk4, 4e-3, 1.0);
  INFO("observed RK4 order " << order);
  CHECK(order == Approx(4.0).margin(0.25));  // ratio 13.5–19
  // Friction is left out: tanh(v / 1e-3) is smooth but so steep at a velocity
  // zero crossing that the asymptotic order only shows at far smaller steps.
  const double order_sie = observed_order(m, hs::Method::kSemiImplicitEuler, 1e-3, 1.0);
  INFO("observed semi-implicit Euler order " << order_sie);
  CHECK(order_sie == Approx(1.0).margin(0.2));
}

TEST_CASE("energy is conserved with no input and no friction (RK4, 0.1 ms, 10 s)",
          "[host][integrators]") {
  for (double gravity : {0.0, kStandardGravity}) {
    INFO("gravity " << gravity);
    ScaraModel m = frictionless(with_payload(ScaraModel{}, 5.0));
    m.gravity = gravity;
    ScaraData data;
    PlantState s = spinning_state();
    const double e0 = mechanical_energy(m, s);
    const double ke0 = kinetic_energy(m, s.q, s.qd);
    double worst = 0.0, ke_max = ke0;
    hs::StepperConfig config;  // 1 ms samples of 10 RK4 sub-steps of 0.1 ms
    for (int k = 0; k < 10000; ++k) {
      hs::advance_sample(m, DriveModel{}, data, s, Vector4d::Zero(), config);
      worst = std::max(worst, std::abs(mechanical_energy(m, s) - e0));
      ke_max = std::max(ke_max, kinetic_energy(m, s.q, s.qd));
    }
    INFO("max |E - E0| = " << worst << " J, max KE " << ke_max << " J");
    // Tolerance: 1e-10 of the largest kinetic energy reached. With gravity the
    // quill free-falls ~490 m in 10 s and KE grows to ~42 kJ (RK4 integrates the
    // constant-acceleration part exactly). Measured: 2e-13 J of 6.9 J without
    // gravity, 1.4e-7 J of 4.2e4 J with it (3e-12 relative).
    CHECK(worst <= 1e-10 * ke_max);
  }
}

TEST_CASE("semi-implicit Euler keeps an oscillator's energy bounded, explicit Euler does not",
          "[host][integrators]") {
  // On the SCARA, semi-implicit Euler in (q, q') is not symplectic (M depends on q,
  // so q' is not the canonical momentum); it is a first-order comparison method only.
  auto f = [](double, const hs::VectorNd<2>& x) { return hs::VectorNd<2>(x[1], -x[0]); };
  hs::VectorNd<2> a(1.0, 0.0), b(1.0, 0.0);
  double worst_sie = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 100 s at h = 0.01
    a = hs::semi_implicit_euler_step<1, 2>(f, 0.0, a, 0.01);
    b = hs::explicit_euler_step<2>(f, 0.0, b, 0.01);
    worst_sie = std::max(worst_sie, std::abs(a.squaredNorm() - 1.0));
  }
  CHECK(worst_sie < 0.011);                          // O(h), no drift
  CHECK(b.squaredNorm() == Approx(std::pow(1.0001, 10000)).epsilon(1e-9));  // (1 + h²)^n growth
}

TEST_CASE("zero-order hold: one sample = the held command over T", "[host][integrators]") {
  const ScaraModel m = with_payload(ScaraModel{}, 3.0);
  const Vector4d tau(20.0, -8.0, 10.0, 0.05);
  ScaraData data;
  PlantState a = spinning_state(), b = spinning_state();
  hs::StepperConfig config;
  for (int k = 0; k < 20; ++k) hs::advance_sample(m, DriveModel{}, data, a, tau, config);
  for (int k = 0; k < 200; ++k) hs::integrate_step(m, DriveModel{}, data, b, tau, 1e-4, hs::Method::kRk4);
  CHECK(max_abs(hs::pack(a).head<8>() - hs::pack(b).head<8>()) == 0.0);
  // Same inputs, same outputs: the stepper is deterministic.
  PlantState c = spinning_state();
  for (int k = 0; k < 20; ++k) hs::advance_sample(m, DriveModel{}, data, c, tau, config);
  CHECK(hs::pack(c) == hs::pack(a));
}

TEST_CASE("the sub-step must divide the sample period", "[host][integrators]") {
  hs::StepperConfig config;
  CHECK(hs::substeps_per_sample(config) == 10);
  config.substep = 0.25e-3;
  CHECK(hs::substeps_per_sample(config) == 4);
  config.substep = 0.3e-3;
  CHECK_THROWS_AS(hs::substeps_per_sample(config), std::invalid_argument);
  config.substep = 0.0;
  CHECK_THROWS_AS(hs::substeps_per_sample(config), std::invalid_argument);
  config.substep = 2e-3;
  CHECK_THROWS_AS(hs::substeps_per_sample(config), std::invalid_argument);
}

TEST_CASE("pack and unpack are inverse", "[host][integrators]") {
  PlantState s;
  s.q = Vector4d(1, 2, 3, 4);
  s.qd = Vector4d(5, 6, 7, 8);
  s.i = Vector4d(9, 10, 11, 12);
  const hs::PlantVector x = hs::pack(s);
  for (int k = 0; k < 12; ++k) CHECK(x[k] == k + 1);
  const PlantState t = hs::unpack(x);
  CHECK(t.q == s.q);
  CHECK(t.qd == s.qd);
  CHECK(t.i == s.i);
}
