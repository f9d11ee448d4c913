#include "host/plant/scara.hpp"

#include <cmath>

namespace c30::plant {

ScaraModel with_payload(ScaraModel model, double kg) {
  model.payload = kg;
  return model;
}

ScaraModel with_link_scale(ScaraModel model, double factor) {
  model.mass *= factor;
  model.inertia *= factor;
  return model;
}

double moving_mass(const ScaraModel& model) {
  return model.mass[2] + model.mass[3] + model.payload;
}

double coriolis_coefficient(const ScaraModel& model) {
  const double l1 = model.length[0], l2 = model.length[1], lc2 = model.centroid[1];
  return model.mass[1] * l1 * lc2 + moving_mass(model) * l1 * l2;
}

Vector4d reflected_rotor_inertia(const ScaraModel& model) {
  if (!model.include_rotor_inertia) return Vector4d::Zero();
  return model.gear.cwiseAbs2().cwiseProduct(model.rotor_inertia);
}

namespace {

// The entries of M that are not structurally zero (M13 = M23 = M34 = 0, joint
// order 1..4): the 2×2 block of joints 1, 2, the prismatic axis, joint 4 and its
// coupling I4 to joints 1 and 2. mass_matrix and forward_dynamics both read
// them, so the two agree to the bit.
struct MassEntries {
  double m11, m12, m22, m33, m14, m44;  // m14 = m24 = I4
};

MassEntries mass_entries(const ScaraModel& model, double c2) {
  const double m1 = model.mass[0], m2 = model.mass[1];
  const double l1 = model.length[0], l2 = model.length[1];
  const double lc1 = model.centroid[0], lc2 = model.centroid[1];
  const double I1 = model.inertia[0], I2 = model.inertia[1], I4 = model.inertia[3];
  const double I3 = model.include_i3 ? model.inertia[2] : 0.0;
  const double m34 = moving_mass(model);
  const double K = coriolis_coefficient(model);
  const Vector4d rotor = reflected_rotor_inertia(model);

  // N22: everything outboard of joint 2 that turns with q2 (I4 because q4 is
  // measured in the same sense, I3 only with the flag).
  const double n22 = m2 * lc2 * lc2 + I2 + m34 * l2 * l2 + I3 + I4;
  const double n11 = m1 * lc1 * lc1 + I1 + m2 * l1 * l1 + m34 * l1 * l1 + n22 + 2.0 * K * c2;
  const double n12 = n22 + K * c2;  // coefficient 1 on l1 lc2 c2 [R] (§1.2.2)
  return {n11 + rotor[0], n12, n22 + rotor[1], m34 + rotor[2], I4, I4 + rotor[3]};
}

}  // namespace

Matrix4d mass_matrix(const ScaraModel& model, const Vector4d& q) {
  const MassEntries e = mass_entries(model, std::cos(q[1]));
  Matrix4d M = Matrix4d::Zero();
  M(0, 0) = e.m11;
  M(0, 1) = M(1, 0) = e.m12;
  M(1, 1) = e.m22;
  M(2, 2) = e.m33;
  M(0, 3) = M(3, 0) = e.m14;
  M(1, 3) = M(3, 1) = e.m14;
  M(3, 3) = e.m44;
  return M;
}

Matrix4d coriolis_matrix(const ScaraModel& model, const Vector4d& q, const Vector4d& qd) {
  const double h = coriolis_coefficient(model) * std::sin(q[1]);
  Matrix4d C = Matrix4d::Zero();
  C(0, 0) = -h * qd[1];
  C(0, 1) = -h * (qd[0] + qd[1]);
  C(1, 0) = h * qd[0];
  return C;
}

Vector4d coriolis(const ScaraModel& model, const Vector4d& q, const Vector4d& qd) {
  // V112 q1'q2' + V122 q2'² and V211 q1'² (§1.2.2), the product C q'.
  const double h = coriolis_coefficient(model) * std::sin(q[1]);
  return Vector4d(-h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0], 0.0, 0.0);
}

Vector4d gravity(const ScaraModel& model, const Vector4d& /*q*/) {
  return Vector4d(0.0, 0.0, -model.gravity * moving_mass(model), 0.0);
}

Vector4d friction(const ScaraModel& model, const Vector4d& qd) {
  Vector4d sign;
  for (int j = 0; j < 4; ++j) {
    if (model.friction_sign == FrictionSign::kSmooth) {
      sign[j] = std::tanh(qd[j] / model.coulomb_velocity);
    } else {
      sign[j] = qd[j] > 0.0 ? 1.0 : (qd[j] < 0.0 ? -1.0 : 0.0);
    }
  }
  return model.viscous.cwiseProduct(qd) + model.coulomb.cwiseProduct(sign);
}

Vector4d inverse_dynamics(const ScaraModel& model, const Vector4d& q, const Vector4d& qd,
                          const Vector4d& qdd) {
  return mass_matrix(model, q) * qdd + coriolis(model, q, qd) + gravity(model, q) +
         friction(model, qd);
}

Vector4d forward_dynamics(const ScaraModel& model, ScaraData& data, const Vector4d& q,
                          const Vector4d& qd, const Vector4d& tau) {
  const MassEntries e = mass_entries(model, std::cos(q[1]));
  Matrix4d& M = data.M;  // only the structurally non-zero entries are written
  M(0, 0) = e.m11;
  M(0, 1) = M(1, 0) = e.m12;
  M(1, 1) = e.m22;
  M(2, 2) = e.m33;
  M(0, 3) = M(3, 0) = M(1, 3) = M(3, 1) = e.m14;
  M(3, 3) = e.m44;
  data.bias = coriolis(model, q, qd) + gravity(model, q) + friction(model, qd);
  const Vector4d b = tau - data.bias;

  // M = L Lᵀ in closed form. The zeros of M are zeros of L (L31 = L32 = L43 = 0):
  // joint 3 is a 1×1 factor of its own, joints 1, 2, 4 a dense 3×3 one. Column
  // by column and in the order of a general 4×4 Cholesky factorisation and
  // substitution (Eigen's LLT, which this replaced), only without the terms that
  // are products with a structural zero, so q'' is the same to the bit.
  Matrix4d& L = data.L;
  const double l11 = std::sqrt(e.m11);
  const double l21 = e.m12 / l11;
  const double l41 = e.m14 / l11;
  const double l22 = std::sqrt(e.m22 - l21 * l21);
  const double l42 = (e.m14 - l41 * l21) / l22;
  const double l33 = std::sqrt(e.m33);
  const double l44 = std::sqrt(e.m44 - (l41 * l41 + l42 * l42));
  L(0, 0) = l11;
  L(1, 0) = l21;
  L(3, 0) = l41;
  L(1, 1) = l22;
  L(3, 1) = l42;
  L(2, 2) = l33;
  L(3, 3) = l44;

  // L y = b, then Lᵀ q'' = y.
  const double y1 = b[0] / l11;
  const double y2 = (b[1] - l21 * y1) / l22;
  const double y3 = b[2] / l33;
  const double y4 = (b[3] - (l41 * y1 + l42 * y2)) / l44;
  Vector4d& qdd = data.qdd;
  qdd[3] = y4 / l44;
  qdd[2] = y3 / l33;
  qdd[1] = (y2 - l42 * qdd[3]) / l22;
  qdd[0] = (y1 - (l21 * qdd[1] + l41 * qdd[3])) / l11;
  return qdd;
}

double kinetic_energy(const ScaraModel& model, const Vector4d& q, const Vector4d& qd) {
  return 0.5 * qd.dot(mass_matrix(model, q) * qd);
}

double potential_energy(const ScaraModel& model, const Vector4d& q) {
  return -moving_mass(model) * model.gravity * q[2];
}

ToolPose forward_kinematics(const ScaraModel& model, const Vector4d& q) {
  const double l1 = model.length[0], l2 = model.length[1];
  ToolPose pose;
  pose.position = Vector3d(l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1]),
                           l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1]),
                           model.base_height - q[2] - model.tool_offset);
  pose.yaw = q[0] + q[1] + q[3];
  return pose;
}

Matrix34d position_jacobian(const ScaraModel& model, const Vector4d& q) {
  const double l1 = model.length[0], l2 = model.length[1];
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Matrix34d J = Matrix34d::Zero();
  J(0, 0) = -l1 * s1 - l2 * s12;
  J(0, 1) = -l2 * s12;
  J(1, 0) = l1 * c1 + l2 * c12;
  J(1, 1) = l2 * c12;
  J(2, 2) = -1.0;
  return J;
}

}  // namespace c30::plant
