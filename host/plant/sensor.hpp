// Joint sensors: resolver quantisation and optional seeded Gaussian noise.
//
// The resolver sits on the MOTOR shaft: 8096 pulses per motor revolution, as
// printed in the paper (probably a typo for 8192; taken literally, controls.md
// §1.1 and §6 item 15). Through the gear the joint-side step is
//   2π / (pulses · N)  = 7.76e-6 rad (j1), 9.70e-6 rad (j2), 3.88e-6 m (j3,
//   under the 200 rad/m lead assumption), 1.035e-5 rad (j4).
// Order of operations in measure(): q_meas = quantise(q + n_q), q'_meas = q' + n_q'
// (electrical noise ahead of the converter). Velocity is passed through (plus
// noise): a DSP that wants the paper's backward difference computes it itself.
//
// Noise is deterministic for a seed on every platform: std::mt19937_64 (fully
// specified by the standard) with our own 53-bit uniform and Box–Muller
// transform, not std::normal_distribution (whose algorithm is unspecified).
#pragma once

#include <cstdint>
#include <random>

#include "host/plant/scara.hpp"

namespace c30::plant {

inline constexpr double kPaperResolverPulsesPerRev = 8096.0;

enum class Quantisation : int {
  kNone,     // pass the angle through
  kFloor,    // a counter: count = floor(θ_m / step), reading = count · step (default)
  kNearest,  // round to the nearest step (zero-mean error)
};

struct SensorModel {
  double pulses_per_rev = kPaperResolverPulsesPerRev;  // per MOTOR revolution
  Quantisation quantisation = Quantisation::kFloor;
  Vector4d position_noise = Vector4d::Zero();  // standard deviation [rad; m] at the joint
  Vector4d velocity_noise = Vector4d::Zero();  // standard deviation [rad/s; m/s]
  std::uint64_t seed = 1;
};

// Deterministic standard-normal source.
class GaussianSource {
 public:
  explicit GaussianSource(std::uint64_t seed = 1) : engine_(seed) {}
  void reseed(std::uint64_t seed);
  double uniform();  // (0, 1), 53 bits
  double normal();   // N(0, 1)

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0.0;
};

// Mutable sensor state: the noise generator.
struct SensorData {
  explicit SensorData(const SensorModel& sensor) : noise(sensor.seed) {}
  GaussianSource noise;
};

struct Measurement {
  Vector4d q = Vector4d::Zero();
  Vector4d qd = Vector4d::Zero();
};

// Joint-side resolution 2π / (pulses · N) [rad; m].
Vector4d joint_resolution(const ScaraModel& model, const SensorModel& sensor);
// The quantised reading of q (no noise).
Vector4d quantise(const ScaraModel& model, const SensorModel& sensor, const Vector4d& q);
// One sample of every joint sensor.
Measurement measure(const ScaraModel& model, const SensorModel& sensor, SensorData& data,
                    const Vector4d& q, const Vector4d& qd);

}  // namespace c30::plant
