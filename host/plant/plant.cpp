#include "host/plant/plant.hpp"

namespace c30::plant {

Vector4d applied_torque(const ScaraModel& model, const DriveModel& drive,
                        const PlantState& state, const Vector4d& command) {
  if (drive.mode == DriveMode::kVoltage) return torque_for_current(model, state.i);
  // Ideal current drive: i_cmd = tau/(N K_a) realised exactly, so tau = N K_a i_cmd = command.
  return command;
}

PlantDerivative plant_derivative(const ScaraModel& model, const DriveModel& drive,
                                 ScaraData& data, const PlantState& state,
                                 const Vector4d& command) {
  PlantDerivative d;
  d.qd = state.qd;
  d.qdd = forward_dynamics(model, data, state.q, state.qd,
                           applied_torque(model, drive, state, command));
  if (drive.mode == DriveMode::kVoltage) {
    d.di = armature_current_rate(model, drive, state.i, command, state.qd);
  }
  return d;
}

double mechanical_energy(const ScaraModel& model, const PlantState& state) {
  return kinetic_energy(model, state.q, state.qd) + potential_energy(model, state.q);
}

}  // namespace c30::plant
