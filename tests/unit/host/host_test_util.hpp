// Shared helpers of the host unit tests: seeded random states, comparisons.
#pragma once

#include <random>

#include "host/plant/scara.hpp"

namespace c30::plant::test {

// Random states in the workspace the papers use: angles in [−π, π], d3 in [0, 0.2] m.
class StateSampler {
 public:
  explicit StateSampler(unsigned seed) : rng_(seed) {}
  Vector4d q() {
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159), d3(0.0, 0.2);
    return Vector4d(angle(rng_), angle(rng_), d3(rng_), angle(rng_));
  }
  Vector4d qd(double scale = 3.0) {
    std::uniform_real_distribution<double> v(-scale, scale);
    return Vector4d(v(rng_), v(rng_), 0.1 * v(rng_), v(rng_));
  }

 private:
  std::mt19937 rng_;
};

inline double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

// A model without friction (for energy and Lagrangian identities).
inline ScaraModel frictionless(ScaraModel m) {
  m.viscous.setZero();
  m.coulomb.setZero();
  return m;
}

}  // namespace c30::plant::test
