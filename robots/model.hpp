// The robot model concept, and the free algorithms every plant builds on.
//
// In the spirit of Pinocchio: a robot is an immutable model object; what a simulator or a
// law needs is asked of it through a small set of named functions, and the algorithms that
// combine them (forward dynamics, generalised contact forces) are free functions here. A new
// robot needs no change to generic code: it satisfies RobotModel and gets ContactPlant
// (robots/contact/contact_plant.hpp), the energy checks and the dual-number derivatives for free.
//
// Conventions: planar, x right, y up, gravity along -y. q has nq entries, v = q' has nv
// (every planar model so far has nq == nv; ContactPlant requires it). Units SI.
//
// Equations of motion (what the functions below mean together):
//     H(q) v' + C(q, v) = B u + tau_p(q, v) + sum_i J_i(q)^T f_i
//   H   mass_matrix(q)            nv x nv, symmetric positive definite
//   C   bias(q, v)                nv       velocity products and gravity (H v' + C = tau)
//   tau_p passive_forces(q, v)    nv       joint springs and dampers (e.g. the DIP's leg
//                                          spring -K q2 - D q2' on the q2 row)
//   B   actuation()               nv x nu  generalised forces of the actuator inputs u
//   J_i contact_jacobian(q, i)    2 x nv   d(contact_position(q, i))/dq: the contact point's
//                                          velocity is J_i v; a force f_i = (fx, fy) [N] ON
//                                          the point does the generalised force J_i^T f_i
//   p_i contact_position(q, i)    2        world position [m] of contact point i,
//                                          i in [0, contact_points)
//   com(q)                        2        whole-robot centre of mass [m]
//   kinetic_energy(q, v)          scalar   v^T H v / 2 [J]
//   potential_energy(q)           scalar   gravity (zero at y = 0) plus the elastic energy
//                                          of the springs in passive_forces [J]
// so that with no damping, no input and no contact the total energy T + V is conserved.
// The compliant contact needs only p_i and J_i v (its force depends on position and
// velocity), so the velocity product dJ_i v is not part of the concept.
//
// Compile-time declarations:
//   using Scalar = S;  static constexpr int nq, nv, nu, contact_points;
// Optional names: a model may declare
//   static constexpr std::array<part, nq> coordinates   name and SI unit of each q_i
// (monopod/signal.hpp's part); the velocities are then "d" + name in unit + "/s", and a
// plant's state_columns() names its events.csv columns with them.
// Optional fast path: a model may provide
//   forward_dynamics(q, v, u, F) -> v'   (u: nu vector, F: 2 x contact_points, column i = f_i)
// (SpringyDip and RigidDip do: a Schur-complement solve of their H); forward_dynamics() below
// uses it when present, and otherwise solves H v' = tau - C by a fixed-size LDL^T.
// Everything is templated on the scalar (dual numbers give derivatives), fixed-size Eigen
// only, no allocation.
//
// Each requirement is a named concept (model_has_mass_matrix, ...; in <monopod/concepts.hpp>
// with the other concepts); check_robot_model<M>() asserts them one by one with a one-line
// message ("monopod: robot model: missing mass_matrix(q)"), and is what entry points such
// as ContactPlant call.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <monopod/concepts.hpp>
#include <monopod/signal.hpp>

namespace monopod::robots {

// ---------------------------------------------------------------- algorithms
namespace detail {
// Solves A x = b for a symmetric positive definite N x N matrix by LDL^T without pivoting
// (H is SPD by construction, so pivoting buys nothing). Fixed size, scalar-generic (dual
// numbers pass through), bounded loops, no allocation.
template <class S, int N>
Eigen::Matrix<S, N, 1> ldlt_solve(const Eigen::Matrix<S, N, N>& A, const Eigen::Matrix<S, N, 1>& b) {
  Eigen::Matrix<S, N, N> L = Eigen::Matrix<S, N, N>::Identity();
  Eigen::Matrix<S, N, 1> d;
  for (int j = 0; j < N; ++j) {
    S dj = A(j, j);
    for (int k = 0; k < j; ++k) dj -= L(j, k) * L(j, k) * d(k);
    d(j) = dj;
    for (int i = j + 1; i < N; ++i) {
      S lij = A(i, j);
      for (int k = 0; k < j; ++k) lij -= L(i, k) * L(j, k) * d(k);
      L(i, j) = lij / dj;
    }
  }
  Eigen::Matrix<S, N, 1> x = b;
  for (int i = 0; i < N; ++i)
    for (int k = 0; k < i; ++k) x(i) -= L(i, k) * x(k);
  for (int i = 0; i < N; ++i) x(i) /= d(i);
  for (int i = N - 1; i >= 0; --i)
    for (int k = i + 1; k < N; ++k) x(i) -= L(k, i) * x(k);
  return x;
}
}  // namespace detail

// Velocity of contact point i [m/s]: J_i(q) v.
template <RobotModel M>
[[nodiscard]] Eigen::Matrix<typename M::Scalar, 2, 1> contact_velocity(const M& m, const model_config_t<M>& q,
                                                                      const model_velocity_t<M>& v, int i) {
  return m.contact_jacobian(q, i) * v;
}

// Generalised force of inputs, passive elements and contact forces: B u + tau_p + sum J_i^T f_i.
template <RobotModel M>
[[nodiscard]] model_velocity_t<M> generalized_forces(const M& m, const model_config_t<M>& q,
                                                     const model_velocity_t<M>& v, const model_input_t<M>& u,
                                                     const model_contact_forces_t<M>& f) {
  model_velocity_t<M> tau = m.actuation() * u + m.passive_forces(q, v);
  for (int i = 0; i < M::contact_points; ++i) tau += m.contact_jacobian(q, i).transpose() * f.col(i);
  return tau;
}

// v' from H v' = B u + tau_p + sum J_i^T f_i - C by the generic LDL^T, ignoring any fast path
// (the reference the fast paths are tested against).
template <RobotModel M>
[[nodiscard]] model_velocity_t<M> generic_forward_dynamics(const M& m, const model_config_t<M>& q,
                                                           const model_velocity_t<M>& v,
                                                           const model_input_t<M>& u,
                                                           const model_contact_forces_t<M>& f) {
  const model_velocity_t<M> rhs = generalized_forces(m, q, v, u, f) - m.bias(q, v);
  return detail::ldlt_solve<typename M::Scalar, M::nv>(m.mass_matrix(q), rhs);
}

// v': the model's own forward_dynamics when it has one, else the generic solve.
template <RobotModel M>
[[nodiscard]] model_velocity_t<M> forward_dynamics(const M& m, const model_config_t<M>& q,
                                                   const model_velocity_t<M>& v, const model_input_t<M>& u,
                                                   const model_contact_forces_t<M>& f) {
  if constexpr (model_has_forward_dynamics<M>) {
    return m.forward_dynamics(q, v, u, f);
  } else {
    return generic_forward_dynamics(m, q, v, u, f);
  }
}

// Total mechanical energy T + V [J] (a contact's elastic energy is not included).
template <RobotModel M>
[[nodiscard]] typename M::Scalar mechanical_energy(const M& m, const model_config_t<M>& q,
                                                   const model_velocity_t<M>& v) {
  return m.kinetic_energy(q, v) + m.potential_energy(q);
}

// ---------------------------------------------------------------- column names
// The columns of (q, v): each coordinate, then its rate ("d" + name, unit + "/s"; a unit of
// "-" gives "1/s").
template <class M>
  requires model_names_coordinates<M> && (M::nq == M::nv)
std::vector<column> coordinate_columns() {
  std::vector<column> c;
  for (const auto& p : M::coordinates) c.push_back({p.name, p.unit});
  for (const auto& p : M::coordinates)
    c.push_back({std::string("d") + p.name, std::string(p.unit) == "-" ? "1/s" : std::string(p.unit) + "/s"});
  return c;
}

}  // namespace monopod::robots
