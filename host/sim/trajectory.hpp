// Reference trajectories A–D: the project's stand-ins for the paper's figure-only
// trajectory sets (controls.md §1.4 [A]; docs/experiments.md). Positions,
// velocities and accelerations are analytic. All start at rest at q = 0
// (joint 3 in metres, the others in radians) and are evaluated on [0, 3] s;
// before t = 0 they return the t = 0 point, after their end the held value.
//
//   Q_A = (π/2, π/3, 0.10 m, π/2),  s(τ) = 10τ³ − 15τ⁴ + 6τ⁵
//   A: quintic rest-to-rest 0 → Q_A in [0, 1] s, hold until 3 s
//   B: Q_A (1 − cos πt) / 2                       (2 s period; q'(0) = 0, q''(0) ≠ 0)
//   C: A_C (sin πt − ½ sin 2πt), A_C = (0.8, 0.6, 0.05, 1.0)   (q'(0) = q''(0) = 0)
//   D: quintic 0 → Q_A in [0, 1] s, Q_A → 0 in [1, 2] s, hold until 3 s
#pragma once

#include <optional>
#include <string_view>

#include "host/plant/scara.hpp"

namespace c30::hostsim {

enum class TrajectoryId : int { kA, kB, kC, kD };

struct ReferencePoint {
  plant::Vector4d q = plant::Vector4d::Zero();
  plant::Vector4d qd = plant::Vector4d::Zero();
  plant::Vector4d qdd = plant::Vector4d::Zero();
};

inline constexpr double kTrajectoryDuration = 3.0;  // [s], every set

plant::Vector4d trajectory_target_a();     // Q_A
plant::Vector4d trajectory_amplitude_c();  // A_C

// The minimum-jerk quintic s(τ) on [0, 1] and its τ-derivatives (clamped outside).
struct Quintic {
  double s, ds, dds;
};
Quintic quintic(double tau);

ReferencePoint reference(TrajectoryId id, double t);

// "A", "B", "C", "D" (either case) → id.
std::optional<TrajectoryId> trajectory_from_name(std::string_view name);
char trajectory_name(TrajectoryId id);

}  // namespace c30::hostsim
