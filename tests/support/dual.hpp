// Dual numbers for the derivative tests: Eigen::AutoDiffScalar with a fixed-size derivative
// vector of N directions, and vectors of them seeded or held constant.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace dual_test {

template <int N>
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

// q as duals seeded with the identity: d q_i / d q_k = delta_ik.
template <int N>
Eigen::Matrix<Dual<N>, N, 1> seeded(const Eigen::Matrix<double, N, 1>& q) {
  Eigen::Matrix<Dual<N>, N, 1> out;
  for (int i = 0; i < N; ++i) out(i) = Dual<N>(q(i), N, i);
  return out;
}
// v as duals with zero derivatives.
template <int N, class V>
Eigen::Matrix<Dual<N>, V::RowsAtCompileTime, 1> constant(const V& v) {
  Eigen::Matrix<Dual<N>, V::RowsAtCompileTime, 1> out;
  for (int i = 0; i < v.size(); ++i) out(i) = Dual<N>(v(i));
  return out;
}

}  // namespace dual_test
