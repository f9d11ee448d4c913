// DC drives of the SCARA (controls.md §1.2.7). Units, per joint (index 0..3):
//   current i [A], armature voltage V [V], inductance L_a [H], resistance R_a [Ω],
//   torque constant K_a [N·m/A] and back-emf constant K_b [V·s/rad] on the MOTOR
//   side; joint torque tau [N·m] (joint 3: force [N]); joint velocity q' [rad/s]
//   (joint 3: [m/s]); gear N = motor rad per joint rad (joint 3: per m).
//
//   motor → joint torque:  tau = N K_a i
//   back-emf at the motor: e = K_b N q'
//   armature (voltage mode): L_a di/dt = V − R_a i − K_b N q',  |V| ≤ V_limit
//
// kIdealCurrent is the paper's "ideal drive" and the default: the amplifier
// realises the commanded current exactly and at once (i = i_cmd), so K_b, R_a
// and L_a do not enter the loop. kVoltage models a voltage source instead; that
// adds the back-emf damping N² K_a K_b / R_a and changes the plant completely
// (§1.2.7 item 2), so it is an option for experiments, not the default.
#pragma once

#include "host/plant/scara.hpp"

namespace c30::plant {

enum class DriveMode : int {
  kIdealCurrent,  // command = joint torque; i = tau / (N K_a); tau applied exactly (default)
  kVoltage,       // command = armature voltage; the current is a state (armature dynamics)
};

struct DriveModel {
  DriveMode mode = DriveMode::kIdealCurrent;
  // L_a is not in Table 3 [A]: chosen for an electrical time constant L_a/R_a
  // of 0.5 ms on every joint (a typical small servo motor).
  Vector4d inductance{0.75e-3, 2.1e-3, 4.5e-3, 10.0e-3};  // [H]
  // The supply limit is not in the paper [A]: ±150 V on every joint. The
  // steady-state need R_a i + K_b N q' along the §1.4 trajectories with ideal
  // tracking peaks at 104 V (joint 1, trajectory C, 10 kg; docs/experiments.md).
  Vector4d voltage_limit = Vector4d::Constant(150.0);     // [V]
};

// i_cmd = tau / (N K_a): the DSP's torque command as a current command [A].
Vector4d current_for_torque(const ScaraModel& model, const Vector4d& tau);
// tau = N K_a i [N·m or N].
Vector4d torque_for_current(const ScaraModel& model, const Vector4d& current);
// e = K_b N q' [V].
Vector4d back_emf(const ScaraModel& model, const Vector4d& qd);
// V clamped to ±voltage_limit.
Vector4d clamp_voltage(const DriveModel& drive, const Vector4d& voltage);
// di/dt = (clamp(V) − R_a i − K_b N q') / L_a [A/s].
Vector4d armature_current_rate(const ScaraModel& model, const DriveModel& drive,
                               const Vector4d& current, const Vector4d& voltage,
                               const Vector4d& qd);
// The steady-state voltage that produces torque tau at velocity q':
// V = R_a tau / (N K_a) + K_b N q' (an amplifier's feed-forward; the headroom check of §1.2.7).
Vector4d steady_state_voltage(const ScaraModel& model, const Vector4d& tau, const Vector4d& qd);
// The damping a voltage source adds at the joint, N² K_a K_b / R_a [N·m·s/rad; N·s/m].
Vector4d back_emf_damping(const ScaraModel& model);

}  // namespace c30::plant
