// Dynamics with some generalised coordinates locked: constrained accelerations, constraint
// forces and plastic impact maps, for any model whose constraints are coordinate locks.
//
// A rigid contact at a floating base's foot (q = (x, y, ...), the foot at (x, y)) and a joint
// resting on a hard stop are both locks of coordinates: v_k = 0 for k in the locked set. With
// H v' + C = tau and locks enforced by generalised constraint forces lambda on the locked rows,
//     free rows:   H_ff v'_f = (tau - C)_f,   v'_k = 0 (k locked),
//     lambda = (H v' + C - tau)_locked       (the force the lock applies to coordinate k),
// and a plastic impact that locks the set (impulses Lambda on the locked rows only):
//     H (v+ - v-) = sum_k e_k Lambda_k,  v+_k = 0   =>   H_ff v+_f = (H v-)_f,
// which conserves every momentum whose coordinate is not locked (e.g. the angular momentum
// about a locked foot point, since the foot impulse has no moment about the foot).
// Solved as one N x N SPD system (locked rows and columns replaced by the identity) with the
// fixed-size LDL^T of robots/model.hpp: scalar-generic, no allocation, bounded loops.
#pragma once

#include <array>

#include <Eigen/Core>

#include <monopod/robots/model.hpp>

namespace monopod::robots {

// Which coordinates are locked: locked[k] true for coordinate k.
template <int N>
using LockSet = std::array<bool, static_cast<std::size_t>(N)>;

// x with x_k = 0 for locked k and H_ff x_f = b_f.
template <class S, int N>
[[nodiscard]] Eigen::Matrix<S, N, 1> locked_solve(const Eigen::Matrix<S, N, N>& H, const Eigen::Matrix<S, N, 1>& b,
                                                  const LockSet<N>& locked) {
  Eigen::Matrix<S, N, N> A = H;
  Eigen::Matrix<S, N, 1> r = b;
  for (int k = 0; k < N; ++k) {
    if (!locked[static_cast<std::size_t>(k)]) continue;
    A.row(k).setZero();
    A.col(k).setZero();
    A(k, k) = S(1);
    r(k) = S(0);
  }
  return detail::ldlt_solve<S, N>(A, r);
}

// Post-impact velocity of a plastic impact that locks `locked` (see above).
template <class S, int N>
[[nodiscard]] Eigen::Matrix<S, N, 1> locked_impact(const Eigen::Matrix<S, N, N>& H, const Eigen::Matrix<S, N, 1>& v_minus,
                                                   const LockSet<N>& locked) {
  const Eigen::Matrix<S, N, 1> p = H * v_minus;
  return locked_solve<S, N>(H, p, locked);
}

}  // namespace monopod::robots
