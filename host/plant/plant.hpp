// The arm plus its drives as one ODE right-hand side, x' = f(x, u), for the
// integrators of host/sim/. Nothing here integrates or talks to the DSP.
//
// The command u is what the amplifier receives, held constant by the caller:
//   DriveMode::kIdealCurrent: u = joint torque [N·m; N for joint 3] (the DSP's output);
//   DriveMode::kVoltage:      u = armature voltage [V].
#pragma once

#include "host/plant/drive.hpp"
#include "host/plant/scara.hpp"

namespace c30::plant {

struct PlantState {
  Vector4d q = Vector4d::Zero();   // joint positions [rad; m]
  Vector4d qd = Vector4d::Zero();  // joint velocities [rad/s; m/s]
  Vector4d i = Vector4d::Zero();   // armature currents [A]: a state in kVoltage,
                                   // the commanded current in kIdealCurrent
};

struct PlantDerivative {
  Vector4d qd = Vector4d::Zero();   // dq/dt
  Vector4d qdd = Vector4d::Zero();  // d²q/dt²
  Vector4d di = Vector4d::Zero();   // di/dt (zero in kIdealCurrent)
};

// The joint torque the drives apply in this state under this command.
Vector4d applied_torque(const ScaraModel& model, const DriveModel& drive,
                        const PlantState& state, const Vector4d& command);

// f(x, u). Uses `data` as the forward-dynamics workspace.
PlantDerivative plant_derivative(const ScaraModel& model, const DriveModel& drive,
                                 ScaraData& data, const PlantState& state,
                                 const Vector4d& command);

// Total mechanical energy kinetic + potential [J].
double mechanical_energy(const ScaraModel& model, const PlantState& state);

}  // namespace c30::plant
