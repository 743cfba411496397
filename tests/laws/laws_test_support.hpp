// Helpers shared by the laws tests: a plain RK4 and the closed-loop char-poly.
#pragma once

#include <Eigen/Core>

namespace laws_test {

// Classical RK4, f(t, x, dx).
template <int N, class F>
void rk4_step(F&& f, double t, Eigen::Matrix<double, N, 1>& x, double h) {
  using V = Eigen::Matrix<double, N, 1>;
  V k1, k2, k3, k4;
  f(t, x, k1);
  f(t + h / 2, (x + h / 2 * k1).eval(), k2);
  f(t + h / 2, (x + h / 2 * k2).eval(), k3);
  f(t + h, (x + h * k3).eval(), k4);
  x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// Coefficients c0..c4 of det(sI - A) (c4 = 1) by Faddeev-LeVerrier (exact recurrences, no
// root finding: the right tool for repeated roots).
inline Eigen::Matrix<double, 5, 1> char_poly(const Eigen::Matrix4d& A) {
  Eigen::Matrix<double, 5, 1> c;
  c(4) = 1.0;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int k = 1; k <= 4; ++k) {
    M = A * M + c(4 - k + 1) * Eigen::Matrix4d::Identity();
    c(4 - k) = -(A * M).trace() / k;
  }
  return c;
}

}  // namespace laws_test
