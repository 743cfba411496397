// Rigid-leg double inverted pendulum: SpringyDip with the prismatic joint 2 locked.
//
// ICRA 2021, Section III: "the rigid-leg robot is obtained from the springy-leg robot by
// locking joint 2 in the position it takes when the robot is balanced". Locking a joint at
// q2 = const, dq2 = ddq2 = 0 removes its row and column from H and its entry from C; the
// remaining rows are exact (the deleted row only gives the constraint force on joint 2).
//
//   floating q = (x, y, q1, q3)   [m, m, rad, rad]; H 4x4, C 4, tau = (fx, fy, 0, tau3)
//   fixed    q = (q1, q3);         H 2x2, C 2, tau = (0, tau3)
//   joint 0  eq. (7) with joint 2 deleted: 3x3 over (0, 1, 3).
// Robot model (robots/model.hpp), floating base: nq = nv = 4, nu = 1 (tau3 on the q3 row),
// one contact point, the foot (x, y), J = [I2 0]; no passive forces (the spring is locked);
// potential_energy = gravity only. Same actuation signal (sig::tau3) as SpringyDip; sensors
// sig::q<2>, sig::dq<2> = (q1, q3) and their rates, sig::foot, sig::foot_force.
// Allocation-free, const, scalar-templated like SpringyDip.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::robots {

template <class S>
class RigidDip {
 public:
  using Scalar = S;
  using Springy = SpringyDip<S>;
  using Params = SpringyDipParams<S>;
  static constexpr int floating_dofs = 4;
  static constexpr int fixed_dofs = 2;
  // Model concept sizes (floating base).
  static constexpr int nq = 4, nv = 4, nu = 1, contact_points = 1;
  using actuation_signal = sig::tau3;
  using sensor_signals = signals<sig::dip_q<2>, sig::dip_dq<2>, sig::foot, sig::foot_force>;
  static constexpr int ix = 0, iy = 1, i1 = 2, i3 = 3;
  // Names and units of q (robots/model.hpp): the foot point, then the two joints.
  static constexpr std::array coordinates = std::to_array<part>({{"x", "m"}, {"y", "m"}, {"q1", "rad"}, {"q3", "rad"}});

  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Vec4 = Eigen::Matrix<S, 4, 1>;
  using Mat2 = Eigen::Matrix<S, 2, 2>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using Mat4 = Eigen::Matrix<S, 4, 4>;

  // Eq. (7) restricted to joints (0, 1, 3).
  struct FixedDynamics {
    Mat3 H;
    Vec3 C;
    S cx;  // CoM x relative to the foot [m]
  };

  // q2_locked [m]: the spring deflection at which joint 2 is frozen (see
  // static_balance.hpp, balance_point(), for the paper's choice).
  RigidDip(const Params& params, const S& q2_locked) : springy_(params), q2_(q2_locked) {}
  RigidDip(const Springy& springy, const S& q2_locked) : springy_(springy), q2_(q2_locked) {}

  [[nodiscard]] const Springy& springy() const { return springy_; }
  [[nodiscard]] const Params& params() const { return springy_.params(); }
  [[nodiscard]] S q2_locked() const { return q2_; }
  [[nodiscard]] S total_mass() const { return springy_.total_mass(); }

  // Springy coordinates of a rigid state (dq2 = 0).
  [[nodiscard]] typename Springy::Vec5 expand(const Vec4& q) const {
    typename Springy::Vec5 out;
    out << q(0), q(1), q(2), q2_, q(3);
    return out;
  }
  [[nodiscard]] typename Springy::Vec5 expand_velocity(const Vec4& dq) const {
    typename Springy::Vec5 out;
    out << dq(0), dq(1), dq(2), S(0), dq(3);
    return out;
  }
  [[nodiscard]] Vec3 expand_fixed(const Vec2& q) const { return Vec3(q(0), q2_, q(1)); }
  [[nodiscard]] Vec3 expand_fixed_velocity(const Vec2& dq) const {
    return Vec3(dq(0), S(0), dq(1));
  }

  // ---------------------------------------------------------------- floating base
  [[nodiscard]] Mat4 mass_matrix(const Vec4& q) const {
    return drop<4>(springy_.mass_matrix(expand(q)), Springy::i2);
  }
  [[nodiscard]] Vec4 bias(const Vec4& q, const Vec4& dq) const {
    return drop<4>(springy_.bias(expand(q), expand_velocity(dq)), Springy::i2);
  }
  [[nodiscard]] Vec4 forward_dynamics(const Vec4& q, const Vec4& dq, const S& tau3,
                                      const Vec2& foot_force) const {
    Vec4 rhs = -bias(q, dq);
    rhs(ix) += foot_force(0);
    rhs(iy) += foot_force(1);
    rhs(i3) += tau3;
    return detail::floating_solve<S, 2>(mass_matrix(q), rhs);
  }
  [[nodiscard]] Vec4 forward_dynamics(const Vec4& q, const Vec4& dq, const Eigen::Matrix<S, 1, 1>& u,
                                      const Vec2& foot_force) const {
    return forward_dynamics(q, dq, u(0), foot_force);
  }
  [[nodiscard]] Vec4 passive_forces(const Vec4& /*q*/, const Vec4& /*dq*/) const { return Vec4::Zero(); }
  [[nodiscard]] Vec4 actuation() const {
    Vec4 B = Vec4::Zero();
    B(i3) = S(1);
    return B;
  }
  [[nodiscard]] Vec2 contact_position(const Vec4& q, int /*i*/) const { return foot_position(q); }
  [[nodiscard]] Eigen::Matrix<S, 2, 4> contact_jacobian(const Vec4& /*q*/, int /*i*/) const {
    Eigen::Matrix<S, 2, 4> J = Eigen::Matrix<S, 2, 4>::Zero();
    J(0, ix) = S(1);
    J(1, iy) = S(1);
    return J;
  }
  template <class Out>
  void sense(const Vec4& q, const Vec4& dq, const Vec2& foot_force, Out& y) const {
    get<sig::q<2>>(y) = q.template tail<2>();
    get<sig::dq<2>>(y) = dq.template tail<2>();
    get<sig::foot>(y) << q(ix), q(iy), dq(ix), dq(iy);
    get<sig::foot_force>(y) = foot_force;
  }

  [[nodiscard]] Vec2 com(const Vec4& q) const { return springy_.com(expand(q)); }
  [[nodiscard]] Vec2 com_velocity(const Vec4& q, const Vec4& dq) const {
    return springy_.com_velocity(expand(q), expand_velocity(dq));
  }
  [[nodiscard]] S angular_momentum_about_foot(const Vec4& q, const Vec4& dq) const {
    return springy_.angular_momentum_about_foot(expand(q), expand_velocity(dq));
  }
  [[nodiscard]] Vec2 foot_position(const Vec4& q) const { return q.template head<2>(); }
  [[nodiscard]] Vec2 foot_velocity(const Vec4& /*q*/, const Vec4& dq) const {
    return dq.template head<2>();
  }
  [[nodiscard]] S kinetic_energy(const Vec4& q, const Vec4& dq) const {
    return S(0.5) * dq.dot(mass_matrix(q) * dq);
  }
  // Gravity only: the locked spring stores a constant K q2^2 / 2, left out.
  [[nodiscard]] S potential_energy(const Vec4& q) const {
    return springy_.params().g * total_mass() * com(q)(1);
  }

  // ---------------------------------------------------------------- fixed base
  [[nodiscard]] Mat2 mass_matrix_fixed(const Vec2& q) const {
    return drop<2>(springy_.mass_matrix_fixed(expand_fixed(q)), 1);
  }
  [[nodiscard]] Vec2 bias_fixed(const Vec2& q, const Vec2& dq) const {
    return drop<2>(springy_.bias_fixed(expand_fixed(q), expand_fixed_velocity(dq)), 1);
  }
  [[nodiscard]] FixedDynamics fixed_dynamics(const Vec2& q, const Vec2& dq) const {
    const auto full = springy_.fixed_dynamics(expand_fixed(q), expand_fixed_velocity(dq));
    return {drop<3>(full.H, 2), drop<3>(full.C, 2), full.cx};
  }
  [[nodiscard]] Vec2 com_fixed(const Vec2& q) const {
    return springy_.com_fixed(expand_fixed(q));
  }
  [[nodiscard]] S angular_momentum_fixed(const Vec2& q, const Vec2& dq) const {
    return springy_.angular_momentum_fixed(expand_fixed(q), expand_fixed_velocity(dq));
  }

 private:
  // Deletes row and column k of an (N+1)x(N+1) matrix, or entry k of an N+1 vector.
  template <int N, class Derived>
  static auto drop(const Eigen::MatrixBase<Derived>& a, int k) {
    using Out = std::conditional_t<Derived::ColsAtCompileTime == 1, Eigen::Matrix<S, N, 1>,
                                   Eigen::Matrix<S, N, N>>;
    Out out;
    if constexpr (Derived::ColsAtCompileTime == 1) {
      for (int i = 0, r = 0; i < N + 1; ++i) {
        if (i != k) out(r++) = a(i);
      }
    } else {
      for (int i = 0, r = 0; i < N + 1; ++i) {
        if (i == k) continue;
        for (int j = 0, c = 0; j < N + 1; ++j) {
          if (j != k) out(r, c++) = a(i, j);
        }
        ++r;
      }
    }
    return out;
  }

  Springy springy_;
  S q2_;
};

// The floating rigid robot's state (x, y, q1, q3, their rates, the contact's tangential
// deformation u) from the floating springy robot's (x, y, q1, q2, q3, rates, u: the first 11
// components of x) by an instantaneous lock of joint 2. The rates keep the momenta conjugate
// to (x, y, q1, q3) -- the linear momentum and the angular momentum about the foot -- so a
// spring still moving hands the rigid robot the same momentum: H_rr dq_r = (H dq)_r over
// the rows r = (x, y, q1, q3).
template <class S, class Vector>
[[nodiscard]] Eigen::Matrix<S, 9, 1> lock_joint2(const SpringyDip<S>& robot, const Vector& x) {
  const Eigen::Matrix<S, 5, 5> H = robot.mass_matrix(x.template head<5>());
  const Eigen::Matrix<S, 5, 1> momentum = H * x.template segment<5>(5);
  constexpr int keep[4] = {0, 1, 2, 4};
  Eigen::Matrix<S, 4, 4> Hrr;
  Eigen::Matrix<S, 4, 1> pr;
  for (int i = 0; i < 4; ++i) {
    pr(i) = momentum(keep[i]);
    for (int j = 0; j < 4; ++j) Hrr(i, j) = H(keep[i], keep[j]);
  }
  const Eigen::Matrix<S, 4, 1> dqr = Hrr.ldlt().solve(pr);
  Eigen::Matrix<S, 9, 1> xr;
  xr << x(0), x(1), x(2), x(4), dqr, x(10);
  return xr;
}

}  // namespace monopod::robots
