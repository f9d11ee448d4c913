// Advancing the SCARA plant in time: a fixed integration sub-step inside each
// sample period, with the amplifier command held constant over the sample
// (zero-order hold, controls.md §1.3.7). No DSP link here: the caller supplies
// the command for each sample.
#pragma once

#include "host/plant/plant.hpp"
#include "host/sim/integrators.hpp"

namespace c30::hostsim {

enum class Method : int {
  kRk4,                // default
  kSemiImplicitEuler,  // for comparison (1st order, symplectic)
  kExplicitEuler,      // for comparison (1st order)
};

struct StepperConfig {
  double sample_period = 1e-3;  // T [s], the controller's period (paper: 1 ms)
  double substep = 1e-4;        // h [s]; must divide T (default 0.1 ms, 10 per sample)
  Method method = Method::kRk4;
};

// The plant state as one vector for the integrators: [q; q'; i].
using PlantVector = VectorNd<12>;
PlantVector pack(const plant::PlantState& state);
plant::PlantState unpack(const PlantVector& x);

// T / h as an integer; throws std::invalid_argument unless h > 0 divides T
// (to 1e-9 relative).
int substeps_per_sample(const StepperConfig& config);

// One integration step of length h with `command` held.
void integrate_step(const plant::ScaraModel& model, const plant::DriveModel& drive,
                    plant::ScaraData& data, plant::PlantState& state,
                    const plant::Vector4d& command, double h, Method method);

// Integrates `duration` with `command` held, in steps of h (the last step is
// shortened if h does not divide the duration).
void integrate_held(const plant::ScaraModel& model, const plant::DriveModel& drive,
                    plant::ScaraData& data, plant::PlantState& state,
                    const plant::Vector4d& command, double duration, double h, Method method);

// One sample period with the command zero-order held. In kIdealCurrent mode
// state.i is set to the commanded current i = tau / (N K_a) for the record.
void advance_sample(const plant::ScaraModel& model, const plant::DriveModel& drive,
                    plant::ScaraData& data, plant::PlantState& state,
                    const plant::Vector4d& command, const StepperConfig& config);

}  // namespace c30::hostsim
