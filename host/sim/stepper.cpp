#include "host/sim/stepper.hpp"

#include <cmath>
#include <stdexcept>

namespace c30::hostsim {

using plant::PlantState;
using plant::Vector4d;

PlantVector pack(const PlantState& state) {
  PlantVector x;
  x << state.q, state.qd, state.i;
  return x;
}

PlantState unpack(const PlantVector& x) {
  PlantState s;
  s.q = x.segment<4>(0);
  s.qd = x.segment<4>(4);
  s.i = x.segment<4>(8);
  return s;
}

int substeps_per_sample(const StepperConfig& config) {
  if (!(config.substep > 0.0) || !(config.sample_period > 0.0)) {
    throw std::invalid_argument("stepper: sample period and sub-step must be positive");
  }
  const double ratio = config.sample_period / config.substep;
  const double n = std::round(ratio);
  if (!(n >= 1.0 && n <= 1e6) || std::abs(ratio - n) > 1e-9 * ratio) {  // (1e6: far beyond any use, inside an int)
    throw std::invalid_argument("stepper: the sub-step must divide the sample period, at most 1e6 times");
  }
  return static_cast<int>(n);
}

namespace {

// One step of `method` for a state laid out [q; q'; ...] (semi-implicit Euler
// needs the four positions first).
template <int N, class F>
VectorNd<N> step_with(Method method, F&& f, const VectorNd<N>& x, double h) {
  switch (method) {
    case Method::kRk4: return rk4_step<N>(f, 0.0, x, h);
    case Method::kSemiImplicitEuler: return semi_implicit_euler_step<4, N>(f, 0.0, x, h);
    case Method::kExplicitEuler: return explicit_euler_step<N>(f, 0.0, x, h);
  }
  throw std::invalid_argument("integrate_step: unknown method");
}

}  // namespace

void integrate_step(const plant::ScaraModel& model, const plant::DriveModel& drive,
                    plant::ScaraData& data, PlantState& state, const Vector4d& command,
                    double h, Method method) {
  if (drive.mode == plant::DriveMode::kIdealCurrent) {
    // The currents are the command's, not a state (di/dt = 0): only [q; q']
    // is integrated, element for element as the whole vector would be.
    using Mechanical = VectorNd<8>;
    auto f = [&](double /*t*/, const Mechanical& x) {
      Mechanical dx;
      dx.head<4>() = x.tail<4>();
      dx.tail<4>() = plant::forward_dynamics(model, data, x.head<4>(), x.tail<4>(), command);
      return dx;
    };
    Mechanical x;
    x << state.q, state.qd;
    const Mechanical next = step_with<8>(method, f, x, h);
    state.q = next.head<4>();
    state.qd = next.tail<4>();
    return;
  }
  auto f = [&](double /*t*/, const PlantVector& x) {
    const plant::PlantDerivative d = plant::plant_derivative(model, drive, data, unpack(x), command);
    PlantVector dx;
    dx << d.qd, d.qdd, d.di;
    return dx;
  };
  state = unpack(step_with<12>(method, f, pack(state), h));
}

void integrate_held(const plant::ScaraModel& model, const plant::DriveModel& drive,
                    plant::ScaraData& data, PlantState& state, const Vector4d& command,
                    double duration, double h, Method method) {
  if (!(h > 0.0)) throw std::invalid_argument("integrate_held: step must be positive");
  // Count steps up front (no accumulated t += h drift).
  const double ratio = duration / h;
  const long full = static_cast<long>(std::floor(ratio + 1e-9));
  for (long k = 0; k < full; ++k) integrate_step(model, drive, data, state, command, h, method);
  const double rest = duration - static_cast<double>(full) * h;
  if (rest > 1e-12 * h) integrate_step(model, drive, data, state, command, rest, method);
}

void advance_sample(const plant::ScaraModel& model, const plant::DriveModel& drive,
                    plant::ScaraData& data, PlantState& state, const Vector4d& command,
                    const StepperConfig& config) {
  const int n = substeps_per_sample(config);
  const double h = config.sample_period / n;
  if (drive.mode == plant::DriveMode::kIdealCurrent) {
    state.i = plant::current_for_torque(model, command);
  }
  for (int k = 0; k < n; ++k) integrate_step(model, drive, data, state, command, h, config.method);
}

}  // namespace c30::hostsim
