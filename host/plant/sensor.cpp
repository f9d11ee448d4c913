#include "host/plant/sensor.hpp"

#include <cmath>
#include <numbers>

namespace c30::plant {

void GaussianSource::reseed(std::uint64_t seed) {
  engine_.seed(seed);
  has_spare_ = false;
  spare_ = 0.0;
}

double GaussianSource::uniform() {
  // 53 random bits, shifted by half an ulp so the result is never 0 (log(0)).
  const std::uint64_t bits = engine_() >> 11;
  return (static_cast<double>(bits) + 0.5) * 0x1.0p-53;
}

double GaussianSource::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  const double u1 = uniform(), u2 = uniform();
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  has_spare_ = true;
  return radius * std::cos(angle);
}

Vector4d joint_resolution(const ScaraModel& model, const SensorModel& sensor) {
  return (2.0 * std::numbers::pi / sensor.pulses_per_rev) * model.gear.cwiseInverse();
}

Vector4d quantise(const ScaraModel& model, const SensorModel& sensor, const Vector4d& q) {
  if (sensor.quantisation == Quantisation::kNone) return q;
  const Vector4d step = joint_resolution(model, sensor);
  Vector4d out;
  for (int j = 0; j < 4; ++j) {
    const double counts = q[j] / step[j];
    out[j] = (sensor.quantisation == Quantisation::kFloor ? std::floor(counts)
                                                          : std::nearbyint(counts)) *
             step[j];
  }
  return out;
}

Measurement measure(const ScaraModel& model, const SensorModel& sensor, SensorData& data,
                    const Vector4d& q, const Vector4d& qd) {
  Vector4d noisy_q = q, noisy_qd = qd;
  for (int j = 0; j < 4; ++j) {
    if (sensor.position_noise[j] != 0.0) noisy_q[j] += sensor.position_noise[j] * data.noise.normal();
  }
  for (int j = 0; j < 4; ++j) {
    if (sensor.velocity_noise[j] != 0.0) noisy_qd[j] += sensor.velocity_noise[j] * data.noise.normal();
  }
  Measurement m;
  m.q = quantise(model, sensor, noisy_q);
  m.qd = noisy_qd;
  return m;
}

}  // namespace c30::plant
