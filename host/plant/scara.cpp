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

namespace {

// C(q, q') q' from sin q2 (coriolis(), forward_dynamics()).
Vector4d coriolis_at(const ScaraModel& model, double s2, const Vector4d& qd) {
  // V112 q1'q2' + V122 q2'² and V211 q1'² (§1.2.2), the product C q'.
  const double h = coriolis_coefficient(model) * s2;
  return Vector4d(-h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0], 0.0, 0.0);
}

}  // namespace

Vector4d coriolis(const ScaraModel& model, const Vector4d& q, const Vector4d& qd) {
  return coriolis_at(model, std::sin(q[1]), qd);
}

Vector4d gravity(const ScaraModel& model, const Vector4d& /*q*/) {
  return Vector4d(0.0, 0.0, -model.gravity * moving_mass(model), 0.0);
}

double coulomb_tanh(double x) {
  if (std::fabs(x) >= 0x1p-6) return std::tanh(x);
  // tanh x = x - x³/3 + 2x⁵/15 - 17x⁷/315 + 62x⁹/2835 - ...: the sum of the
  // terms after x is below 1e-4 of x here, so its rounding errors cost
  // little beside the last addition's half ulp.
  const double x2 = x * x;
  return x + x * x2 * (-1.0 / 3.0 + x2 * (2.0 / 15.0 + x2 * (-17.0 / 315.0 + x2 * (62.0 / 2835.0))));
}

Vector4d friction(const ScaraModel& model, const Vector4d& qd) {
  Vector4d sign;
  for (int j = 0; j < 4; ++j) {
    if (model.friction_sign == FrictionSign::kSmooth) {
      sign[j] = coulomb_tanh(qd[j] / model.coulomb_velocity);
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
  // Both of q2 here, side by side: the compiler makes them one sincos call.
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const MassEntries e = mass_entries(model, c2);
  Matrix4d& M = data.M;  // only the structurally non-zero entries are written
  M(0, 0) = e.m11;
  M(0, 1) = M(1, 0) = e.m12;
  M(1, 1) = e.m22;
  M(2, 2) = e.m33;
  M(0, 3) = M(3, 0) = M(1, 3) = M(3, 1) = e.m14;
  M(3, 3) = e.m44;
  data.bias = coriolis_at(model, s2, qd) + gravity(model, q) + friction(model, qd);
  const Vector4d b = tau - data.bias;

  // M q'' = b by symmetric Gaussian elimination on M's zeros (M13 = M23 = M34 =
  // 0), pivoting on joint 3, 4, 2, then 1. M is symmetric positive definite, so
  // every pivot order is stable; in this one only the last pivot depends on q.
  // Joint 4 is coupled to joints 1 and 2 by the same I4: eliminating it lowers
  // their whole 2×2 block by sigma = I4²/m44.
  const double r44 = 1.0 / e.m44;
  const double l4 = e.m14 * r44;
  const double sigma = e.m14 * l4;
  const double a11 = e.m11 - sigma, a12 = e.m12 - sigma, a22 = e.m22 - sigma;
  const double r22 = 1.0 / a22;
  const double b1 = b[0] - l4 * b[3], b2 = b[1] - l4 * b[3];
  const double t = a12 * r22;
  Vector4d& qdd = data.qdd;
  qdd[0] = (b1 - t * b2) / (a11 - t * a12);
  qdd[1] = (b2 - a12 * qdd[0]) * r22;
  qdd[2] = b[2] / e.m33;
  qdd[3] = (b[3] - e.m14 * (qdd[0] + qdd[1])) * r44;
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
