#include "host/plant/drive.hpp"

namespace c30::plant {

Vector4d current_for_torque(const ScaraModel& model, const Vector4d& tau) {
  return tau.cwiseQuotient(model.gear.cwiseProduct(model.torque_constant));
}

Vector4d torque_for_current(const ScaraModel& model, const Vector4d& current) {
  return model.gear.cwiseProduct(model.torque_constant).cwiseProduct(current);
}

Vector4d back_emf(const ScaraModel& model, const Vector4d& qd) {
  return model.back_emf_constant.cwiseProduct(model.gear).cwiseProduct(qd);
}

Vector4d clamp_voltage(const DriveModel& drive, const Vector4d& voltage) {
  return voltage.cwiseMin(drive.voltage_limit).cwiseMax(-drive.voltage_limit);
}

Vector4d armature_current_rate(const ScaraModel& model, const DriveModel& drive,
                               const Vector4d& current, const Vector4d& voltage,
                               const Vector4d& qd) {
  const Vector4d v = clamp_voltage(drive, voltage);
  return (v - model.armature_resistance.cwiseProduct(current) - back_emf(model, qd))
      .cwiseQuotient(drive.inductance);
}

Vector4d steady_state_voltage(const ScaraModel& model, const Vector4d& tau, const Vector4d& qd) {
  return model.armature_resistance.cwiseProduct(current_for_torque(model, tau)) +
         back_emf(model, qd);
}

Vector4d back_emf_damping(const ScaraModel& model) {
  return model.gear.cwiseAbs2()
      .cwiseProduct(model.torque_constant)
      .cwiseProduct(model.back_emf_constant)
      .cwiseQuotient(model.armature_resistance);
}

}  // namespace c30::plant
