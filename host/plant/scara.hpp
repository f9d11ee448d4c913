// The SCARA arm of Han 1996 (paper 001) as a constant model, a mutable
// workspace and free functions (Pinocchio/Drake style; style.md item 9).
//
// Joint order 1..4 is index 0..3: q = (q1 [rad], q2 [rad], d3 [m, positive
// DOWN], q4 [rad, same sense as q1, q2]). Generalised forces: N·m for the
// revolute joints, N for joint 3. Equations of motion (controls.md §1.2.2):
//
//   M(q) q'' + C(q,q') q' + g(q) + F(q') = tau
//
// M includes the reflected rotor inertia diag(N² J_m) when
// ScaraModel::include_rotor_inertia is set (the default; controls.md §1.2.7
// item 4). Every reading of the OCR taken here is listed in docs/experiments.md.
#pragma once

#include <Eigen/Core>

#include <array>

namespace c30::plant {

using Eigen::Matrix4d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using Eigen::Vector4d;
using Matrix34d = Eigen::Matrix<double, 3, 4>;

// How sgn(v) of the Coulomb term is evaluated (controls.md §1.2.6).
enum class FrictionSign : int {
  kSmooth,  // tanh(v / coulomb_velocity): continuous, what the integrators want (default)
  kExact,   // sgn(v) with sgn(0) = 0: discontinuous, for checks against hand calculations
};

// Payloads of the paper's experiments (kg): §1.1, §1.4.
inline constexpr std::array<double, 4> kPaperPayloadsKg{0.0, 3.0, 5.0, 10.0};
inline constexpr double kStandardGravity = 9.81;  // m/s², the value controls.md uses

// Everything constant about the arm. A default-constructed model is the paper's
// arm with no payload, I3 excluded (Han's form), rotor inertia included.
struct ScaraModel {
  // Table 2 (controls.md §1.2.3). I_i about the vertical axis through the COM.
  Vector4d mass{15.067, 8.994, 3.0, 1.0};      // m1..m4 [kg]
  Vector4d length{0.35, 0.30, 0.175, 0.007};   // l1..l4 [m]; only l1, l2 enter the dynamics
  Vector4d inertia{0.1538, 0.0674, 0.045, 0.0016};  // I1..I4 [kg·m²]
  Vector2d centroid{0.175, 0.15};              // lc1, lc2 = l/2 [m]: not tabulated [R]
  double payload = 0.0;                        // point mass on the joint-4 axis [kg] (§1.2.4)
  bool include_i3 = false;                     // add I3 to N11, N12, N22 (§1.2.5 flag) [A]
  double gravity = kStandardGravity;           // [m/s²], acting along −z (i.e. +d3)
  double base_height = 0.0;                    // d1 [m]: not given, kinematics only [A]
  double tool_offset = 0.0;                    // d4 [m]: not given, kinematics only [A]

  // Friction (controls.md §1.2.6, values not in the paper) [A].
  Vector4d viscous{1.0, 0.5, 5.0, 0.05};       // f_i [N·m·s/rad; N·s/m for joint 3]
  Vector4d coulomb{0.5, 0.3, 2.0, 0.02};       // k_i [N·m; N for joint 3]
  FrictionSign friction_sign = FrictionSign::kSmooth;
  double coulomb_velocity = 1e-3;              // tanh width [rad/s or m/s]

  // Drives (Table 3, decoded as controls.md §1.2.7 [R]); motor-side quantities.
  Vector4d gear{100.0, 80.0, 200.0, 75.0};     // N_i = 1/r_i: motor rad per joint rad (joint 3: per m [A])
  Vector4d rotor_inertia{5.0031e-5, 1.3734e-5, 0.8829e-5, 0.2256e-5};  // J_m [kg·m²]
  Vector4d torque_constant{0.214839, 0.200124, 0.200124, 0.176580};   // K_a [N·m/A]
  Vector4d back_emf_constant{0.2005352, 0.2005352, 0.2005352, 0.1766620};  // K_b [V·s/rad]
  Vector4d armature_resistance{1.5, 4.2, 9.0, 20.0};                   // R_a [Ω]
  bool include_rotor_inertia = true;           // add diag(N² J_m) to M [A, recommended]
};

// The same arm carrying `kg` at the end effector (equivalent to m4 + ΔL, §1.2.4).
ScaraModel with_payload(ScaraModel model, double kg);
// The true plant with the link masses m1..m4 and inertias I1..I4 scaled by
// `factor` (1.05, 1.10 for the paper's 5 %/10 % uncertainty; 0.95, 0.90 for the
// other side). Payload, rotor, drive and friction parameters are not scaled:
// they are not "inertia parameters" of the links (controls.md §6 item 14).
ScaraModel with_link_scale(ScaraModel model, double factor);

// Derived constants (controls.md §1.2.2, §1.2.3).
double moving_mass(const ScaraModel& model);            // m34 = m3 + m4 + payload [kg]
double coriolis_coefficient(const ScaraModel& model);   // K = m2 l1 lc2 + m34 l1 l2 [kg·m²]
Vector4d reflected_rotor_inertia(const ScaraModel& model);  // N² J_m (zero if excluded)

// The mutable workspace of forward_dynamics (no allocation; fixed-size types).
// forward_dynamics writes only the entries of M that are not zero by the arm's
// structure; the others keep the zeros they start with.
struct ScaraData {
  Matrix4d M = Matrix4d::Zero();     // mass matrix at the last q
  Vector4d bias = Vector4d::Zero();  // C q' + g + F at the last (q, q')
  Vector4d qdd = Vector4d::Zero();   // last result
};

// M(q), symmetric positive definite; includes N² J_m if include_rotor_inertia.
Matrix4d mass_matrix(const ScaraModel& model, const Vector4d& q);
// The Christoffel-consistent Coriolis/centrifugal MATRIX C(q,q') (§1.2.2), so
// that Ṁ − 2C is skew-symmetric:
//   C = [[−K s2 q2', −K s2 (q1'+q2'), 0, 0], [K s2 q1', 0, 0, 0], 0, 0].
Matrix4d coriolis_matrix(const ScaraModel& model, const Vector4d& q, const Vector4d& qd);
// The Coriolis/centrifugal VECTOR C(q,q') q'.
Vector4d coriolis(const ScaraModel& model, const Vector4d& q, const Vector4d& qd);
// g(q) = ∂V/∂q = (0, 0, −m34 g, 0): the generalised force gravity needs to be held.
Vector4d gravity(const ScaraModel& model, const Vector4d& q);
// F(q') = f ⊙ q' + k ⊙ sgn(q') with sgn chosen by model.friction_sign.
Vector4d friction(const ScaraModel& model, const Vector4d& qd);
// tanh(x), as the smooth Coulomb term evaluates it: by its Taylor series
// through x⁹ where |x| < 2^-6, libm's tanh elsewhere. An arm holding still
// keeps q' within ~1e-5 of 0, |x| < 2^-6 at the default width, where glibc's
// tanh takes its slow expm1 path (docs/performance.md, "Twelfth round"); the
// series' remainder there is below 1e-20 relative, so the result is within an
// ulp of tanh (tests/unit/host/test_scara.cpp checks it against tanhl).
double coulomb_tanh(double x);
// tau = M q'' + C q' + g + F.
Vector4d inverse_dynamics(const ScaraModel& model, const Vector4d& q, const Vector4d& qd,
                          const Vector4d& qdd);
// q'' = M⁻¹ (tau − C q' − g − F); fills data.M, data.bias, data.qdd.
Vector4d forward_dynamics(const ScaraModel& model, ScaraData& data, const Vector4d& q,
                          const Vector4d& qd, const Vector4d& tau);

// ½ q'ᵀ M q' (links and, if included, rotors) [J].
double kinetic_energy(const ScaraModel& model, const Vector4d& q, const Vector4d& qd);
// −m34 g d3 [J]: zero with the quill up (d3 = 0); links 1, 2 move horizontally.
double potential_energy(const ScaraModel& model, const Vector4d& q);

// Tool point and yaw (controls.md §1.2.1):
//   x = l1 c1 + l2 c12, y = l1 s1 + l2 s12, z = d1 − d3 − d4, yaw = q1 + q2 + q4.
struct ToolPose {
  Vector3d position = Vector3d::Zero();  // [m]
  double yaw = 0.0;                      // [rad]
};
ToolPose forward_kinematics(const ScaraModel& model, const Vector4d& q);
// ∂(x, y, z)/∂q: the translational Jacobian of the tool point (Eq. 7 uses only these rows).
Matrix34d position_jacobian(const ScaraModel& model, const Vector4d& q);

}  // namespace c30::plant
