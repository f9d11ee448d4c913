#include "host/sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace c30::hostsim {

using plant::Vector4d;
using std::numbers::pi;

Vector4d trajectory_target_a() { return Vector4d(pi / 2.0, pi / 3.0, 0.10, pi / 2.0); }
Vector4d trajectory_amplitude_c() { return Vector4d(0.8, 0.6, 0.05, 1.0); }

Quintic quintic(double tau) {
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  if (tau >= 1.0) return {1.0, 0.0, 0.0};
  const double t2 = tau * tau, t3 = t2 * tau;
  return {t3 * (10.0 - 15.0 * tau + 6.0 * t2),     // 10τ³ − 15τ⁴ + 6τ⁵
          t2 * (30.0 - 60.0 * tau + 30.0 * t2),    // 30τ² − 60τ³ + 30τ⁴
          tau * (60.0 - 180.0 * tau + 120.0 * t2)};  // 60τ − 180τ² + 120τ³
}

namespace {

// Scaled profile on a segment of length 1 s: q = from + (to − from) s(t − t0).
ReferencePoint quintic_segment(const Vector4d& from, const Vector4d& to, double t0, double t) {
  const Quintic s = quintic(t - t0);  // segment length 1 s, so d/dt = d/dτ
  const Vector4d delta = to - from;
  return {from + s.s * delta, s.ds * delta, s.dds * delta};
}

}  // namespace

ReferencePoint reference(TrajectoryId id, double t) {
  const Vector4d qa = trajectory_target_a();
  const double tc = std::max(t, 0.0);
  switch (id) {
    case TrajectoryId::kA: return quintic_segment(Vector4d::Zero(), qa, 0.0, tc);
    case TrajectoryId::kB: {
      if (t < 0.0) return {};
      return {0.5 * (1.0 - std::cos(pi * t)) * qa, 0.5 * pi * std::sin(pi * t) * qa,
              0.5 * pi * pi * std::cos(pi * t) * qa};
    }
    case TrajectoryId::kC: {
      if (t < 0.0) return {};
      const Vector4d a = trajectory_amplitude_c();
      return {(std::sin(pi * t) - 0.5 * std::sin(2.0 * pi * t)) * a,
              pi * (std::cos(pi * t) - std::cos(2.0 * pi * t)) * a,
              pi * pi * (-std::sin(pi * t) + 2.0 * std::sin(2.0 * pi * t)) * a};
    }
    case TrajectoryId::kD:
      if (tc <= 1.0) return quintic_segment(Vector4d::Zero(), qa, 0.0, tc);
      return quintic_segment(qa, Vector4d::Zero(), 1.0, tc);
  }
  return {};
}

std::optional<TrajectoryId> trajectory_from_name(std::string_view name) {
  if (name.size() != 1) return std::nullopt;
  switch (name[0]) {
    case 'A': case 'a': return TrajectoryId::kA;
    case 'B': case 'b': return TrajectoryId::kB;
    case 'C': case 'c': return TrajectoryId::kC;
    case 'D': case 'd': return TrajectoryId::kD;
    default: return std::nullopt;
  }
}

char trajectory_name(TrajectoryId id) {
  switch (id) {
    case TrajectoryId::kA: return 'A';
    case TrajectoryId::kB: return 'B';
    case TrajectoryId::kC: return 'C';
    case TrajectoryId::kD: return 'D';
  }
  return '?';
}

}  // namespace c30::hostsim
