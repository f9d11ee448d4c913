// Reference trajectories A–D: analytic derivatives against finite differences,
// boundary values of the stand-ins of controls.md §1.4.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "host/sim/trajectory.hpp"
#include "host_test_util.hpp"

using c30::plant::Vector4d;
using c30::plant::test::max_abs;
using namespace c30::hostsim;

namespace {
constexpr TrajectoryId kAll[] = {TrajectoryId::kA, TrajectoryId::kB, TrajectoryId::kC,
                                 TrajectoryId::kD};
}

TEST_CASE("trajectory derivatives match central differences", "[host][trajectory]") {
  const double h = 1e-5;
  for (TrajectoryId id : kAll) {
    INFO("trajectory " << trajectory_name(id));
    for (int k = 1; k < 300; ++k) {
      const double t = 0.01 * k + 0.0037;  // off the segment joints at 1 s and 2 s
      const ReferencePoint p = reference(id, t);
      const ReferencePoint a = reference(id, t + h), b = reference(id, t - h);
      REQUIRE(max_abs(p.qd - (a.q - b.q) / (2 * h)) < 1e-7);
      REQUIRE(max_abs(p.qdd - (a.qd - b.qd) / (2 * h)) < 1e-6);
    }
  }
}

TEST_CASE("trajectories start at rest at zero and are continuous", "[host][trajectory]") {
  for (TrajectoryId id : kAll) {
    INFO("trajectory " << trajectory_name(id));
    const ReferencePoint p0 = reference(id, 0.0);
    CHECK(max_abs(p0.q) < 1e-15);
    CHECK(max_abs(p0.qd) < 1e-15);
    // Position and velocity continuous everywhere, including the joints of A and D.
    for (double t : {0.0, 1.0, 2.0}) {
      const ReferencePoint a = reference(id, t - 1e-9), b = reference(id, t + 1e-9);
      CHECK(max_abs(a.q - b.q) < 1e-7);
      CHECK(max_abs(a.qd - b.qd) < 1e-6);
    }
  }
  // B starts with a jump in acceleration (q''(0) ≠ 0); A, C, D do not.
  CHECK(reference(TrajectoryId::kB, 0.0).qdd.isApprox(
      0.5 * std::numbers::pi * std::numbers::pi * trajectory_target_a()));
  CHECK(max_abs(reference(TrajectoryId::kA, 0.0).qdd) == 0.0);
  CHECK(max_abs(reference(TrajectoryId::kC, 0.0).qdd) < 1e-15);
  CHECK(max_abs(reference(TrajectoryId::kD, 0.0).qdd) == 0.0);
}

TEST_CASE("stand-in end points and holds", "[host][trajectory]") {
  const Vector4d qa = trajectory_target_a();
  CHECK(qa.isApprox(Vector4d(std::numbers::pi / 2, std::numbers::pi / 3, 0.10, std::numbers::pi / 2)));
  // A: at Q_A from 1 s, held to 3 s.
  for (double t : {1.0, 1.5, 3.0, 4.0}) {
    const ReferencePoint p = reference(TrajectoryId::kA, t);
    CHECK(max_abs(p.q - qa) < 1e-15);
    CHECK(max_abs(p.qd) == 0.0);
  }
  // Quintic midpoint: half way, peak velocity 1.875/s.
  CHECK(reference(TrajectoryId::kA, 0.5).q.isApprox(0.5 * qa));
  CHECK(reference(TrajectoryId::kA, 0.5).qd.isApprox(1.875 * qa));
  // B: 2 s period, Q_A at 1 s.
  CHECK(reference(TrajectoryId::kB, 1.0).q.isApprox(qa));
  CHECK(max_abs(reference(TrajectoryId::kB, 2.0).q) < 1e-15);
  // C: q'(0) = q''(0) = 0 and zero at 1 s and 2 s.
  CHECK(max_abs(reference(TrajectoryId::kC, 1.0).q) < 1e-15);
  CHECK(max_abs(reference(TrajectoryId::kC, 2.0).q) < 1e-15);
  CHECK(max_abs(reference(TrajectoryId::kC, 0.0).qd) < 1e-15);
  // D: Q_A at 1 s, back to zero from 2 s.
  CHECK(max_abs(reference(TrajectoryId::kD, 1.0).q - qa) < 1e-15);
  for (double t : {2.0, 2.5, 3.0}) CHECK(max_abs(reference(TrajectoryId::kD, t).q) < 1e-15);
  CHECK(reference(TrajectoryId::kD, 1.5).q.isApprox(0.5 * qa));
  CHECK(reference(TrajectoryId::kD, 1.5).qd.isApprox(-1.875 * qa));
}

TEST_CASE("trajectory names", "[host][trajectory]") {
  for (TrajectoryId id : kAll) {
    const char name[2] = {trajectory_name(id), 0};
    CHECK(trajectory_from_name(name) == id);
  }
  CHECK(trajectory_from_name("c") == TrajectoryId::kC);
  CHECK_FALSE(trajectory_from_name("E").has_value());
  CHECK_FALSE(trajectory_from_name("AB").has_value());
}
