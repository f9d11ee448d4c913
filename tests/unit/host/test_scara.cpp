// The SCARA model against controls.md §1.2: its tabulated numbers, the unit-test
// vector of §1.2.3, and identities that need no library (SPD, Ṁ − 2C skew,
// Lagrange's equations by finite differences, inverse∘forward, payload as
// ΔL·JᵀJ, parameter scaling).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "host/plant/scara.hpp"
#include "host_test_util.hpp"

using namespace c30::plant;
using c30::plant::test::frictionless;
using c30::plant::test::max_abs;
using c30::plant::test::StateSampler;

namespace {

ScaraModel link_only(double payload = 0.0) {
  ScaraModel m = with_payload(ScaraModel{}, payload);
  m.include_rotor_inertia = false;
  return m;
}

// Rel. error ≤ 1e-6 on numbers printed with 6–7 significant digits (T1.1).
bool close6(double a, double b) { return std::abs(a - b) <= 1e-6 * std::abs(b) + 5e-7; }

const double kHalfPi = std::numbers::pi / 2.0;

// Calls f(model) for every paper payload with and without rotor inertia and I3.
template <typename F>
void for_each_model_variant(F f) {
  for (double payload : kPaperPayloadsKg) {
    for (bool rotor : {false, true}) {
      for (bool i3 : {false, true}) {
        ScaraModel m = with_payload(ScaraModel{}, payload);
        m.include_rotor_inertia = rotor;
        m.include_i3 = i3;
        f(m);
      }
    }
  }
}

}  // namespace

TEST_CASE("derived numbers of controls.md §1.2.3 for 0, 5, 10 kg", "[host][scara]") {
  struct Row {
    double payload, a1, n11_0, n12_0, n12_90, n22, n33, K, g3;
  };
  const Row rows[] = {
      {0.0, 2.838357, 4.622727, 1.523550, 0.631365, 0.631365, 4.0, 0.892185, -39.24},
      {5.0, 3.900857, 6.735227, 2.498550, 1.081365, 1.081365, 9.0, 1.417185, -88.29},
      {10.0, 4.963357, 8.847727, 3.473550, 1.531365, 1.531365, 14.0, 1.942185, -137.34},
  };
  for (const Row& r : rows) {
    INFO("payload " << r.payload);
    const ScaraModel m = link_only(r.payload);
    const Matrix4d m0 = mass_matrix(m, Vector4d(0.3, 0.0, 0.05, 0.7));
    const Matrix4d m90 = mass_matrix(m, Vector4d(0.3, kHalfPi, 0.05, 0.7));
    CHECK(close6(m90(0, 0), r.a1));
    CHECK(close6(m0(0, 0), r.n11_0));
    CHECK(close6(m0(0, 1), r.n12_0));
    CHECK(close6(m90(0, 1), r.n12_90));
    CHECK(close6(m0(1, 1), r.n22));
    CHECK(close6(m90(1, 1), r.n22));
    CHECK(close6(m0(2, 2), r.n33));
    CHECK(close6(coriolis_coefficient(m), r.K));
    CHECK(close6(gravity(m, Vector4d::Zero())[2], r.g3));
    CHECK(m0(0, 3) == 0.0016);
    CHECK(m0(1, 3) == 0.0016);
    CHECK(m0(3, 3) == 0.0016);
    CHECK(m0(0, 2) == 0.0);
    CHECK(m0(1, 2) == 0.0);
    CHECK(m0(2, 3) == 0.0);
  }
}

TEST_CASE("unit-test vector of §1.2.3: C(q,q')q' at 0 and 5 kg", "[host][scara]") {
  const Vector4d q(0.3, -1.2, 0.05, 0.7), qd(1.0, -0.5, 0.2, 2.0);
  const Vector4d c5 = coriolis(link_only(5.0), q, qd);
  CHECK(close6(c5[0], -0.990654));
  CHECK(close6(c5[1], -1.320872));
  CHECK(c5[2] == 0.0);
  CHECK(c5[3] == 0.0);
  const Vector4d c0 = coriolis(link_only(0.0), q, qd);
  CHECK(close6(c0[0], -0.623663));
  CHECK(close6(c0[1], -0.831551));
  // Rotor inertia is diagonal and constant, so it adds no Coriolis terms.
  CHECK(max_abs(coriolis(with_payload(ScaraModel{}, 5.0), q, qd) - c5) == 0.0);
  // The matrix form gives the same product.
  CHECK(max_abs(coriolis_matrix(link_only(5.0), q, qd) * qd - c5) < 1e-15);
  // g at the same point, 5 kg: only the prismatic axis.
  CHECK(max_abs(gravity(link_only(5.0), q) - Vector4d(0, 0, -88.29, 0)) < 1e-12);
}

TEST_CASE("reflected rotor inertia N² J_m and REC2's nominal D̂", "[host][scara]") {
  const Vector4d r = reflected_rotor_inertia(ScaraModel{});
  CHECK(close6(r[0], 0.50031));
  CHECK(close6(r[1], 0.087898));  // §1.2.7 prints 0.08790
  CHECK(close6(r[2], 0.35316));
  CHECK(close6(r[3], 0.01269));
  ScaraModel off;
  off.include_rotor_inertia = false;
  CHECK(reflected_rotor_inertia(off) == Vector4d::Zero());
  // D̂ = diag M(q2 = 90°, no payload) + N² J_m (§1.3.5), printed to 4 decimals.
  const Vector4d dhat = mass_matrix(ScaraModel{}, Vector4d(0, kHalfPi, 0, 0)).diagonal();
  const Vector4d printed(3.3387, 0.7193, 4.3532, 0.0143);
  CHECK(max_abs(dhat - printed) < 5e-5);
}

TEST_CASE("M is symmetric positive definite at random states", "[host][scara]") {
  StateSampler s(11);
  for_each_model_variant([&](const ScaraModel& m) {
    for (int k = 0; k < 200; ++k) {
      const Matrix4d M = mass_matrix(m, s.q());
      REQUIRE(M == M.transpose());
      Eigen::SelfAdjointEigenSolver<Matrix4d> eig(M);
      REQUIRE(eig.eigenvalues().minCoeff() > 1e-4);
    }
  });
}

TEST_CASE("Mdot - 2C is skew-symmetric (central difference of M along q')", "[host][scara]") {
  StateSampler s(12);
  for (double payload : kPaperPayloadsKg) {
    const ScaraModel m = with_payload(ScaraModel{}, payload);
    for (int k = 0; k < 100; ++k) {
      const Vector4d q = s.q(), qd = s.qd();
      const double eps = 1e-6;
      const Matrix4d mdot =
          (mass_matrix(m, q + eps * qd) - mass_matrix(m, q - eps * qd)) / (2.0 * eps);
      const Matrix4d n = mdot - 2.0 * coriolis_matrix(m, q, qd);
      REQUIRE(max_abs(n + n.transpose()) < 1e-8);
      // Passivity: x'(Mdot - 2C)x = 0 for any x, in particular q'.
      REQUIRE(std::abs(qd.dot(n * qd)) < 1e-8);
    }
  }
}

TEST_CASE("inverse dynamics satisfies Lagrange's equations (finite differences)", "[host][scara]") {
  // tau = d/dt(∂T/∂q') − ∂T/∂q + ∂V/∂q + F, with ∂T/∂q' = M q', differenced numerically.
  StateSampler s(13);
  const ScaraModel m = with_payload(ScaraModel{}, 5.0);
  for (int k = 0; k < 100; ++k) {
    const Vector4d q = s.q(), qd = s.qd(), qdd = s.qd(10.0);
    const double eps = 1e-6;
    const Matrix4d mdot = (mass_matrix(m, q + eps * qd) - mass_matrix(m, q - eps * qd)) / (2 * eps);
    Vector4d dT_dq, dV_dq;
    for (int j = 0; j < 4; ++j) {
      const Vector4d e = Vector4d::Unit(j) * eps;
      dT_dq[j] = (kinetic_energy(m, q + e, qd) - kinetic_energy(m, q - e, qd)) / (2 * eps);
      dV_dq[j] = (potential_energy(m, q + e) - potential_energy(m, q - e)) / (2 * eps);
    }
    const Vector4d lagrange =
        mass_matrix(m, q) * qdd + mdot * qd - dT_dq + dV_dq + friction(m, qd);
    REQUIRE(max_abs(inverse_dynamics(m, q, qd, qdd) - lagrange) < 1e-7);
    REQUIRE(max_abs(gravity(m, q) - dV_dq) < 1e-7);
  }
}

TEST_CASE("forward and inverse dynamics are inverse to each other", "[host][scara]") {
  StateSampler s(14);
  ScaraData data;
  for (double payload : kPaperPayloadsKg) {
    const ScaraModel m = with_payload(ScaraModel{}, payload);
    for (int k = 0; k < 200; ++k) {
      const Vector4d q = s.q(), qd = s.qd(), qdd = s.qd(20.0);
      const Vector4d tau = inverse_dynamics(m, q, qd, qdd);
      REQUIRE(max_abs(forward_dynamics(m, data, q, qd, tau) - qdd) < 1e-10);
      REQUIRE(data.qdd == forward_dynamics(m, data, q, qd, tau));
      const Vector4d tau2 = s.qd(50.0);
      REQUIRE(max_abs(inverse_dynamics(m, q, qd, forward_dynamics(m, data, q, qd, tau2)) - tau2) <
              1e-10);
    }
  }
}

TEST_CASE("forward dynamics' elimination on M's zeros agrees with a general solver", "[host][scara]") {
  // forward_dynamics solves M q'' = b without a general solver, using M's
  // zeros; a general 4×4 Cholesky solve of mass_matrix must give the same q''
  // to rounding, for every model flag.
  StateSampler s(19);
  ScaraData data;
  for_each_model_variant([&](const ScaraModel& m) {
    for (int k = 0; k < 100; ++k) {
      const Vector4d q = s.q(), qd = s.qd(), tau = s.qd(50.0);
      const Vector4d qdd = forward_dynamics(m, data, q, qd, tau);
      REQUIRE(data.M == mass_matrix(m, q));
      REQUIRE(data.bias == coriolis(m, q, qd) + gravity(m, q) + friction(m, qd));
      const Vector4d expect = Eigen::LLT<Matrix4d>(data.M).solve(tau - data.bias);
      REQUIRE(max_abs(qdd - expect) < 1e-13 * max_abs(expect));
    }
  });
}

TEST_CASE("power balance: dE/dt = q'ᵀ(tau − F)", "[host][scara]") {
  StateSampler s(15);
  ScaraData data;
  const ScaraModel m = with_payload(ScaraModel{}, 3.0);
  for (int k = 0; k < 50; ++k) {
    const Vector4d q = s.q(), qd = s.qd(), tau = s.qd(20.0);
    const Vector4d qdd = forward_dynamics(m, data, q, qd, tau);
    const double eps = 1e-6;
    auto energy = [&](double t) {
      const Vector4d qt = q + t * qd + 0.5 * t * t * qdd, qdt = qd + t * qdd;
      return kinetic_energy(m, qt, qdt) + potential_energy(m, qt);
    };
    const double de_dt = (energy(eps) - energy(-eps)) / (2 * eps);
    REQUIRE(de_dt == Approx(qd.dot(tau - friction(m, qd))).margin(1e-6));
  }
}

TEST_CASE("payload m4 + ΔL equals D + ΔL·JᵀJ with the translational Jacobian (T1.2)",
          "[host][scara]") {
  StateSampler s(16);
  const double dl = 5.0;
  const ScaraModel m0 = link_only(0.0), m5 = link_only(dl);
  const Eigen::Vector3d gvec(0.0, 0.0, 9.81);  // Eq. 3 sign: holding force up
  for (int k = 0; k < 100; ++k) {
    const Vector4d q = s.q(), qd = s.qd();
    const Matrix34d J = position_jacobian(m0, q);
    // dJ/dt analytically (the payload's Coriolis term ΔL·Jᵀ J̇ q').
    const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
    const double c12 = std::cos(q[0] + q[1]), s12 = std::sin(q[0] + q[1]);
    const double l1 = m0.length[0], l2 = m0.length[1], w12 = qd[0] + qd[1];
    Matrix34d Jdot = Matrix34d::Zero();
    Jdot(0, 0) = -l1 * c1 * qd[0] - l2 * c12 * w12;
    Jdot(0, 1) = -l2 * c12 * w12;
    Jdot(1, 0) = -l1 * s1 * qd[0] - l2 * s12 * w12;
    Jdot(1, 1) = -l2 * s12 * w12;
    REQUIRE(max_abs(mass_matrix(m5, q) - (mass_matrix(m0, q) + dl * J.transpose() * J)) < 1e-10);
    REQUIRE(max_abs(coriolis(m5, q, qd) - (coriolis(m0, q, qd) + dl * J.transpose() * Jdot * qd)) <
            1e-10);
    REQUIRE(max_abs(gravity(m5, q) - (gravity(m0, q) + dl * J.transpose() * gvec)) < 1e-10);
  }
}

TEST_CASE("payload raises exactly the inertia terms it should", "[host][scara]") {
  const Vector4d q(0.4, 0.9, 0.1, -0.3);
  const double c2 = std::cos(q[1]), l1 = 0.35, l2 = 0.30;
  const Matrix4d base = mass_matrix(ScaraModel{}, q);
  for (double dl : {3.0, 5.0, 10.0}) {
    const Matrix4d d = mass_matrix(with_payload(ScaraModel{}, dl), q) - base;
    CHECK(d(0, 0) == Approx(dl * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * c2)).epsilon(1e-12));
    CHECK(d(0, 1) == Approx(dl * (l2 * l2 + l1 * l2 * c2)).epsilon(1e-12));
    CHECK(d(1, 1) == Approx(dl * l2 * l2).epsilon(1e-12));
    CHECK(d(2, 2) == Approx(dl).epsilon(1e-12));
    // A point mass on the joint-4 axis adds nothing about that axis (§1.2.4).
    CHECK(d(3, 3) == 0.0);
    CHECK(d(0, 3) == 0.0);
    CHECK(d(1, 3) == 0.0);
    CHECK(gravity(with_payload(ScaraModel{}, dl), q)[2] == Approx(-9.81 * (4.0 + dl)));
  }
}

TEST_CASE("link-parameter scaling for the 5 % / 10 % uncertainty cases", "[host][scara]") {
  StateSampler s(17);
  for (double factor : {0.90, 0.95, 1.05, 1.10}) {
    const ScaraModel scaled = with_link_scale(ScaraModel{}, factor);
    CHECK(scaled.mass == factor * ScaraModel{}.mass);
    CHECK(scaled.inertia == factor * ScaraModel{}.inertia);
    CHECK(scaled.rotor_inertia == ScaraModel{}.rotor_inertia);
    CHECK(scaled.viscous == ScaraModel{}.viscous);
    // M is linear in the link masses and inertias: the link part scales exactly.
    const Vector4d q = s.q();
    const Matrix4d rotor = reflected_rotor_inertia(ScaraModel{}).asDiagonal();
    CHECK(max_abs((mass_matrix(scaled, q) - rotor) - factor * (mass_matrix(ScaraModel{}, q) - rotor)) <
          1e-12);
  }
  // The payload is not a link parameter: it is not scaled.
  CHECK(with_link_scale(with_payload(ScaraModel{}, 5.0), 1.1).payload == 5.0);
}

TEST_CASE("I3 flag adds I3 to N11, N12, N22 only", "[host][scara]") {
  ScaraModel with_i3;
  with_i3.include_i3 = true;
  const Vector4d q(0.2, -0.7, 0.03, 1.1);
  const Matrix4d d = mass_matrix(with_i3, q) - mass_matrix(ScaraModel{}, q);
  Matrix4d expect = Matrix4d::Zero();
  expect(0, 0) = expect(0, 1) = expect(1, 0) = expect(1, 1) = 0.045;
  CHECK(max_abs(d - expect) < 1e-15);
}

TEST_CASE("friction: the smooth sign is tanh within an ulp, the series near 0", "[host][scara]") {
  // Reference: long double tanhl (64-bit significand), rounded to double
  // only for the ulp; the series is used below 2^-6, libm's tanh above.
  const auto ulps_off = [](double x) {
    const long double exact = tanhl(static_cast<long double>(x));
    const double ulp = std::nextafter(std::fabs(static_cast<double>(exact)), INFINITY) -
                       std::fabs(static_cast<double>(exact));
    return static_cast<double>(std::fabs(static_cast<long double>(coulomb_tanh(x)) - exact) / ulp);
  };
  std::mt19937_64 random(20261215);
  for (int e = 6; e <= 60; ++e) {  // |x| in [2^-e-1, 2^-e): the series' whole range, and tiny values
    for (int i = 0; i < 2000; ++i) {
      const double x = std::ldexp(std::uniform_real_distribution<double>(0.5, 1.0)(random), -e) * (i % 2 ? -1 : 1);
      if (std::fabs(x) >= 0x1p-6) continue;
      INFO("x = " << x);
      REQUIRE(ulps_off(x) <= 1.0);
      REQUIRE(coulomb_tanh(-x) == -coulomb_tanh(x));
    }
  }
  CHECK(coulomb_tanh(0.0) == 0.0);
  CHECK(coulomb_tanh(1e-300) == 1e-300);
  // Above the threshold it is libm's tanh itself, and the two sides meet:
  // monotone across 2^-6.
  for (const double x : {0x1p-6, 0.1, 1.0, -3.0, 25.0}) CHECK(coulomb_tanh(x) == std::tanh(x));
  const double below = std::nextafter(0x1p-6, 0.0);
  CHECK(coulomb_tanh(below) <= coulomb_tanh(0x1p-6));
  CHECK(ulps_off(below) <= 1.0);
  // friction() uses it: a joint creeping at 1e-6 rad/s.
  ScaraModel m;
  const Vector4d creep = Vector4d::Constant(1e-6);
  CHECK(friction(m, creep)[0] == 1.0 * 1e-6 + 0.5 * coulomb_tanh(1e-6 / m.coulomb_velocity));
}

TEST_CASE("friction: viscous plus Coulomb, smooth and exact sign", "[host][scara]") {
  ScaraModel m;
  const Vector4d fast(2.0, -1.0, 0.5, -3.0);
  const Vector4d expect = m.viscous.cwiseProduct(fast) +
                          m.coulomb.cwiseProduct(Vector4d(1.0, -1.0, 1.0, -1.0));
  CHECK(max_abs(friction(m, fast) - expect) < 1e-12);  // tanh(≥ 500) = 1 to double precision
  CHECK(friction(m, Vector4d::Zero()) == Vector4d::Zero());
  const Vector4d slow = Vector4d::Constant(1e-3);  // one tanh width
  CHECK(friction(m, slow)[0] == Approx(1.0 * 1e-3 + 0.5 * std::tanh(1.0)));
  m.friction_sign = FrictionSign::kExact;
  CHECK(max_abs(friction(m, fast) - expect) == 0.0);
  CHECK(friction(m, Vector4d::Zero()) == Vector4d::Zero());
  CHECK(friction(m, slow)[0] == Approx(1e-3 + 0.5));
}

TEST_CASE("forward kinematics and its position Jacobian", "[host][scara]") {
  ScaraModel m;
  m.base_height = 0.8;
  m.tool_offset = 0.05;
  const ToolPose home = forward_kinematics(m, Vector4d::Zero());
  CHECK(home.position.isApprox(Vector3d(0.65, 0.0, 0.75)));
  const ToolPose p = forward_kinematics(m, Vector4d(kHalfPi, -kHalfPi, 0.1, 0.3));
  CHECK(p.position.x() == Approx(0.30).margin(1e-15));
  CHECK(p.position.y() == Approx(0.35));
  CHECK(p.position.z() == Approx(0.65));  // d3 down
  CHECK(p.yaw == Approx(0.3));            // q4 in the sense of q1, q2
  StateSampler s(18);
  for (int k = 0; k < 50; ++k) {
    const Vector4d q = s.q();
    Matrix34d fd;
    for (int j = 0; j < 4; ++j) {
      const Vector4d e = Vector4d::Unit(j) * 1e-6;
      fd.col(j) = (forward_kinematics(m, q + e).position - forward_kinematics(m, q - e).position) / 2e-6;
    }
    REQUIRE(max_abs(position_jacobian(m, q) - fd) < 1e-8);
  }
}
