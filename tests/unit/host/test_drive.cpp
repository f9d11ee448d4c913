// DC drives: the ideal current drive (default) and the voltage-driven armature.
#include <catch2/catch.hpp>

#include <cmath>

#include "host/plant/drive.hpp"
#include "host/plant/plant.hpp"
#include "host/sim/integrators.hpp"
#include "host/sim/stepper.hpp"
#include "host/sim/trajectory.hpp"
#include "host_test_util.hpp"

using namespace c30::plant;
using c30::plant::test::max_abs;
namespace hs = c30::hostsim;

TEST_CASE("torque per ampere at the joint, N K_a (controls.md §1.2.7)", "[host][drive]") {
  const ScaraModel m;
  const Vector4d per_amp = torque_for_current(m, Vector4d::Ones());
  CHECK(per_amp[0] == Approx(21.4839));
  CHECK(per_amp[1] == Approx(16.00992));
  CHECK(per_amp[2] == Approx(40.0248));
  CHECK(per_amp[3] == Approx(13.2435));
  const Vector4d tau(120.0, -40.0, 80.0, 0.5);
  CHECK(max_abs(torque_for_current(m, current_for_torque(m, tau)) - tau) < 1e-12);
}

TEST_CASE("back-emf damping of a voltage source, N² K_a K_b / R_a", "[host][drive]") {
  const Vector4d d = back_emf_damping(ScaraModel{});
  // §1.2.7 prints 287, 61, 178, 8.8.
  CHECK(d[0] == Approx(287.0).epsilon(0.002));
  CHECK(d[1] == Approx(61.0).epsilon(0.005));
  CHECK(d[2] == Approx(178.0).epsilon(0.005));  // 178.36
  CHECK(d[3] == Approx(8.8).epsilon(0.005));
}

TEST_CASE("ideal current drive: the command is the joint torque, exactly", "[host][drive]") {
  const ScaraModel m;
  const DriveModel ideal;
  REQUIRE(ideal.mode == DriveMode::kIdealCurrent);
  PlantState s;
  s.qd = Vector4d(1, 2, 0.1, 3);
  s.i = Vector4d(9, 9, 9, 9);  // ignored: the current loop is ideal
  const Vector4d tau(10, -5, 40, 0.2);
  CHECK(applied_torque(m, ideal, s, tau) == tau);
  ScaraData data;
  CHECK(plant_derivative(m, ideal, data, s, tau).di == Vector4d::Zero());
  hs::advance_sample(m, ideal, data, s, tau, hs::StepperConfig{});
  CHECK(max_abs(s.i - current_for_torque(m, tau)) < 1e-15);  // the commanded current, recorded
}

TEST_CASE("voltage drive: armature equation, time constant and voltage limit", "[host][drive]") {
  const ScaraModel m;
  DriveModel drive;
  drive.mode = DriveMode::kVoltage;
  const Vector4d qd(0.5, -1.0, 0.1, 2.0);
  const Vector4d i(1.0, 2.0, -1.0, 0.5), v(20.0, -10.0, 5.0, 40.0);
  const Vector4d expect = (v - m.armature_resistance.cwiseProduct(i) -
                           m.back_emf_constant.cwiseProduct(m.gear).cwiseProduct(qd))
                              .cwiseQuotient(drive.inductance);
  CHECK(max_abs(armature_current_rate(m, drive, i, v, qd) - expect) < 1e-9);
  CHECK(max_abs(back_emf(m, qd) - Vector4d(10.02676, -16.042816, 4.010704, 26.49930)) < 1e-5);

  // The limit clamps the applied voltage symmetrically.
  const Vector4d huge(1e3, -1e3, 50.0, -200.0);
  CHECK(clamp_voltage(drive, huge) == Vector4d(150.0, -150.0, 50.0, -150.0));
  CHECK(armature_current_rate(m, drive, i, huge, qd) ==
        armature_current_rate(m, drive, i, clamp_voltage(drive, huge), qd));

  // Locked rotor (q' = 0): i(t) = V/R (1 − exp(−t R/L)). Integrate the armature alone.
  auto f = [&](double, const hs::VectorNd<4>& cur) {
    return hs::VectorNd<4>(armature_current_rate(m, drive, cur, v, Vector4d::Zero()));
  };
  hs::VectorNd<4> cur = Vector4d::Zero();
  const double tau_e = 0.5e-3;  // L/R = 0.5 ms on every joint (assumption, drive.hpp)
  for (int k = 0; k < 500; ++k) cur = hs::rk4_step<4>(f, 0.0, cur, tau_e / 500.0);
  const Vector4d final_current = v.cwiseQuotient(m.armature_resistance);
  CHECK(max_abs(cur - final_current * (1.0 - std::exp(-1.0))) < 1e-9);
}

TEST_CASE("voltage drive: the quill sinks at the back-emf terminal velocity", "[host][drive]") {
  // With V = 0 the armature is shorted: gravity on joint 3 is balanced by the
  // back-emf damping N²K_aK_b/R_a plus viscous and Coulomb friction.
  ScaraModel m;
  DriveModel drive;
  drive.mode = DriveMode::kVoltage;
  ScaraData data;
  PlantState s;
  hs::StepperConfig config;
  // Mechanical time constant (m34 + N²J_m)/(damping) ≈ 24 ms: 0.8 s is 33 of them.
  for (int k = 0; k < 800; ++k) hs::advance_sample(m, drive, data, s, Vector4d::Zero(), config);
  const double damping = back_emf_damping(m)[2] + m.viscous[2];
  const double v_terminal = (moving_mass(m) * m.gravity - m.coulomb[2]) / damping;
  CHECK(s.qd[2] == Approx(v_terminal).epsilon(1e-6));
  // Steady state: the motor force (from the back-emf current) holds what friction does not.
  CHECK(torque_for_current(m, s.i)[2] ==
        Approx(gravity(m, s.q)[2] + m.viscous[2] * s.qd[2] + m.coulomb[2]).epsilon(1e-6));
  // The other joints stay at rest.
  CHECK(s.qd.cwiseAbs().maxCoeff() == Approx(std::abs(s.qd[2])));
  CHECK(std::abs(s.qd[0]) < 1e-12);
}

TEST_CASE("voltage drive fed the steady-state voltage settles to the torque", "[host][drive]") {
  const ScaraModel m;
  const Vector4d tau(50.0, -20.0, -39.24, 0.3), qd(0.5, -0.2, 0.0, 1.0);
  const Vector4d v = steady_state_voltage(m, tau, qd);
  DriveModel drive;
  drive.mode = DriveMode::kVoltage;
  // At i = tau/(N K_a) the armature is in equilibrium.
  CHECK(max_abs(armature_current_rate(m, drive, current_for_torque(m, tau), v, qd)) < 1e-9);
}

TEST_CASE("voltage headroom: trajectories A-D fit the default supply limit", "[host][drive]") {
  // Ideal tracking (tau = inverse dynamics of the reference) up to 10 kg; the
  // table in docs/experiments.md comes from the same computation.
  const DriveModel drive;
  for (double payload : kPaperPayloadsKg) {
    const ScaraModel m = with_payload(ScaraModel{}, payload);
    Vector4d peak = Vector4d::Zero();
    for (auto id : {hs::TrajectoryId::kA, hs::TrajectoryId::kB, hs::TrajectoryId::kC,
                    hs::TrajectoryId::kD}) {
      for (int k = 0; k <= 3000; ++k) {
        const hs::ReferencePoint r = hs::reference(id, 1e-3 * k);
        const Vector4d tau = inverse_dynamics(m, r.q, r.qd, r.qdd);
        peak = peak.cwiseMax(steady_state_voltage(m, tau, r.qd).cwiseAbs());
      }
    }
    INFO("payload " << payload << " kg: peak |V| " << peak.transpose());
    CHECK((peak.array() < 0.75 * drive.voltage_limit.array()).all());
    CHECK(peak[0] > 100.0);  // trajectory C on joint 1 would not fit a 100 V supply
  }
}
