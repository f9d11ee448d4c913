// Fixed-step one-step integrators for x' = f(t, x) on fixed-size Eigen vectors.
// They know nothing about the arm: host/sim/stepper.hpp binds them to the plant.
//
//   rk4_step                 classical 4th-order Runge–Kutta (global error O(h⁴))
//   explicit_euler_step      forward Euler (O(h)), for reference only
//   semi_implicit_euler_step symplectic (semi-implicit) Euler (O(h)): for a state
//                            laid out as [positions (P); velocities (P); other],
//                            velocities and other states are advanced with
//                            f(t, x_n) first, then positions with the NEW velocities.
#pragma once

#include <Eigen/Core>

namespace c30::hostsim {

template <int N>
using VectorNd = Eigen::Matrix<double, N, 1>;

template <int N, class F>
VectorNd<N> rk4_step(F&& f, double t, const VectorNd<N>& x, double h) {
  const VectorNd<N> k1 = f(t, x);
  const VectorNd<N> k2 = f(t + 0.5 * h, VectorNd<N>(x + (0.5 * h) * k1));
  const VectorNd<N> k3 = f(t + 0.5 * h, VectorNd<N>(x + (0.5 * h) * k2));
  const VectorNd<N> k4 = f(t + h, VectorNd<N>(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

template <int N, class F>
VectorNd<N> explicit_euler_step(F&& f, double t, const VectorNd<N>& x, double h) {
  return x + h * f(t, x);
}

template <int P, int N, class F>
VectorNd<N> semi_implicit_euler_step(F&& f, double t, const VectorNd<N>& x, double h) {
  static_assert(N >= 2 * P, "state must hold P positions followed by P velocities");
  const VectorNd<N> dx = f(t, x);
  VectorNd<N> next = x;
  next.template tail<N - P>() += h * dx.template tail<N - P>();
  next.template head<P>() += h * next.template segment<P>(P);
  return next;
}

}  // namespace c30::hostsim
