// Springy double inverted pendulum (SDIP): closed-form rigid-body dynamics.
//
// Gamba & Featherstone, "Balancing on a Springy Leg" (ICRA 2021), Sections III-IV, Fig. 1.
// Planar, x right, y up, gravity -y. Three links in the papers' numbering:
//   link 1 = foot / lower leg, link 2 = upper leg, link 3 = torso.
//   joint 1: passive revolute at the ground contact (bottom of link 1, the "foot point");
//   joint 2: passive prismatic along the leg, spring-damper tau_s = -K q2 - D dq2,
//            rest length at q2 = 0, positive q2 extends the leg (length l1 + l2 + q2);
//   joint 3: actuated revolute at the hip (top of link 2).
// All-zero configuration: leg vertical, torso horizontal pointing +x. Positive revolute
// motion is counter-clockwise. Hence, with the foot at p:
//   e1 = (-sin q1, cos q1)            leg unit vector (foot -> hip)
//   r1 = p + c1 e1                    link 1 CoM
//   r2 = p + (l1 + q2 + c2) e1        link 2 CoM (link 2 spans [l1+q2, l1+q2+l2] along e1)
//   h  = p + (l1 + l2 + q2) e1        hip
//   e3 = (cos(q1+q3), sin(q1+q3))     torso direction (absolute angle q1 + q3 from +x)
//   r3 = h + c3 e3                    torso CoM
//
// Two coordinate sets:
//   floating base q = (x, y, q1, q2, q3), (x, y) = foot point, for flight and contact
//     simulation; the ground force acts at the foot, so it enters the x, y rows unchanged;
//   fixed base q = (q1, q2, q3), foot pinned at the origin (the balance controller's model,
//     eq. 3), plus the fictitious joint 0 of eq. (7): a prismatic x joint at the foot that
//     never moves, whose row gives m cx' (eq. 8) and tau0 = m cx'' (eq. 9).
//
// Everything is hand-derived (Lagrange / Jacobian form, see docs/modeling.md, "Robots"):
//   H = sum_i m_i J_i^T J_i + I_i w_i^T w_i,   C = sum_i m_i J_i^T (dJ_i dq) + dV/dq.
// C holds velocity-product and gravity terms only; the spring is a joint force (tau_s),
// as in eq. (3), so forward_dynamics adds it to the q2 row.
//
// The scalar S is a template parameter so that a dual-number type can be used for
// derivatives: trigonometry is called unqualified after `using std::sin;`.
// No heap allocation anywhere (fixed-size Eigen only).
#pragma once

#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/bus.hpp>
#include <monopod/robots/dip/signals.hpp>
#include <monopod/scalar.hpp>
#include <monopod/robots/dip/springy_dip_params.hpp>

namespace monopod::robots {

namespace detail {

// Solves A x = b for a small symmetric positive definite A (N = 2 or 3) by LDL^T without
// pivoting: H is SPD by construction, so pivoting buys nothing. Written out by hand
// because the generic loop and Eigen::LDLT both cost several times more at these sizes.
template <class S, int N>
Eigen::Matrix<S, N, 1> spd_solve(const Eigen::Matrix<S, N, N>& A,
                                 const Eigen::Matrix<S, N, 1>& b) {
  static_assert(N == 2 || N == 3, "spd_solve is written out for 2x2 and 3x3 only");
  if constexpr (N == 2) {
    const S inv_d0 = S(1) / A(0, 0);
    const S l10 = A(1, 0) * inv_d0;
    const S d1 = A(1, 1) - l10 * A(1, 0);
    const S x1 = (b(1) - l10 * b(0)) / d1;
    return {b(0) * inv_d0 - l10 * x1, x1};
  } else {
    const S inv_d0 = S(1) / A(0, 0);
    const S l10 = A(1, 0) * inv_d0;
    const S l20 = A(2, 0) * inv_d0;
    const S d1 = A(1, 1) - l10 * A(1, 0);
    const S inv_d1 = S(1) / d1;
    const S l21 = (A(2, 1) - l20 * A(1, 0)) * inv_d1;
    const S d2 = A(2, 2) - l20 * A(2, 0) - l21 * l21 * d1;
    const S y1 = b(1) - l10 * b(0);
    const S y2 = b(2) - l20 * b(0) - l21 * y1;
    const S x2 = y2 / d2;
    const S x1 = y1 * inv_d1 - l21 * x2;
    const S x0 = b(0) * inv_d0 - l10 * x1 - l20 * x2;
    return {x0, x1, x2};
  }
}

// Floating-base solve H ddq = rhs exploiting H = [m I2, B; B^T, Hj] (the foot block is
// m I because (x, y) is a point every link translates with): eliminate the foot rows
// (Schur complement Hj - B^T B / m, still SPD) and solve the N joint rows.
template <class S, int N>
Eigen::Matrix<S, N + 2, 1> floating_solve(const Eigen::Matrix<S, N + 2, N + 2>& H,
                                          const Eigen::Matrix<S, N + 2, 1>& rhs) {
  const S inv_m = S(1) / H(0, 0);
  const Eigen::Matrix<S, 2, N> B = H.template block<2, N>(0, 2);
  Eigen::Matrix<S, N, N> schur;
  Eigen::Matrix<S, N, 1> rj;
  for (int i = 0; i < N; ++i) {
    rj(i) = rhs(2 + i) - (B(0, i) * rhs(0) + B(1, i) * rhs(1)) * inv_m;
    for (int j = 0; j < N; ++j)
      schur(i, j) = H(2 + i, 2 + j) - (B(0, i) * B(0, j) + B(1, i) * B(1, j)) * inv_m;
  }
  Eigen::Matrix<S, N + 2, 1> out;
  out.template tail<N>() = spd_solve<S, N>(schur, rj);
  for (int r = 0; r < 2; ++r) {
    S v = rhs(r);
    for (int i = 0; i < N; ++i) v -= B(r, i) * out(2 + i);
    out(r) = v * inv_m;
  }
  return out;
}

// The floating-base solve of SpringyDip::forward_dynamics: the same Schur complement of the
// foot block as floating_solve<S, 3>, with 1/m given (the robot keeps it), and the 3x3
// joint system solved by cofactors, x = adj(S) r / det(S): one division, and the products
// independent of each other, where LDL^T chains three divisions (d0, d1, d2). S is SPD
// (det > 0); both are backward stable for it to a few ulp times its condition number.
template <class S>
Eigen::Matrix<S, 5, 1> floating_solve_cofactor(const Eigen::Matrix<S, 5, 5>& H, const Eigen::Matrix<S, 5, 1>& rhs,
                                               const S& inv_m) {
  const Eigen::Matrix<S, 2, 3> B = H.template block<2, 3>(0, 2);
  S a[3][3];  // the Schur complement's upper triangle
  S r[3];
  for (int i = 0; i < 3; ++i) {
    r[i] = rhs(2 + i) - (B(0, i) * rhs(0) + B(1, i) * rhs(1)) * inv_m;
    for (int j = i; j < 3; ++j) a[i][j] = H(2 + i, 2 + j) - (B(0, i) * B(0, j) + B(1, i) * B(1, j)) * inv_m;
  }
  const S c00 = a[1][1] * a[2][2] - a[1][2] * a[1][2];
  const S c01 = a[0][2] * a[1][2] - a[0][1] * a[2][2];
  const S c02 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
  const S c11 = a[0][0] * a[2][2] - a[0][2] * a[0][2];
  const S c12 = a[0][1] * a[0][2] - a[0][0] * a[1][2];
  const S c22 = a[0][0] * a[1][1] - a[0][1] * a[0][1];
  const S inv_det = S(1) / (a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02);
  Eigen::Matrix<S, 5, 1> out;
  out(2) = (c00 * r[0] + c01 * r[1] + c02 * r[2]) * inv_det;
  out(3) = (c01 * r[0] + c11 * r[1] + c12 * r[2]) * inv_det;
  out(4) = (c02 * r[0] + c12 * r[1] + c22 * r[2]) * inv_det;
  for (int k = 0; k < 2; ++k) out(k) = (rhs(k) - (B(k, 0) * out(2) + B(k, 1) * out(3) + B(k, 2) * out(4))) * inv_m;
  return out;
}

inline std::string format_number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
}  // namespace detail

// SpringyDip<S>: equations of motion of the SDIP in floating-base and fixed-base form.
//
//   floating:  H(q) ddq + C(q, dq) = (fx, fy, 0, tau_s, tau3),  q = (x, y, q1, q2, q3)
//              [m, m, rad, m, rad]; H 5x5, C 5 (gravity included, spring NOT included).
//   fixed:     eq. (3): H ddq + C = (0, tau_s, tau3),  q = (q1, q2, q3).
//   joint 0:   eq. (7): 4x4 over (0, 1, 2, 3); H0 = floating H with the y row/column
//              deleted, C0 = floating C without the y entry (evaluated with dx = dy = 0).
// Identities (tested): H row q1 . dq = L, the angular momentum about the foot (eq. 6);
// H row x . dq = m cx' (eq. 8); C_q1 at rest = m g cx (so eq. 4, L' = -m g cx, follows).
//
// Robot model (robots/model.hpp), floating base: nq = nv = 5, nu = 1 (u = tau3 on the q3 row,
// B = e_q3), one contact point, the foot (x, y), with J = [I2 0]; passive_forces = the
// spring-damper tau_s on the q2 row; potential_energy = gravity + K q2^2 / 2.
//   actuation_signal  sig::tau3 [N m]
//   sensor_signals    sig::q<3>, sig::dq<3>   joints (q1, q2, q3), q1 absolute (an IMU)
//                     sig::foot               (x, y, dx, dy) of the foot [m, m/s]
//                     sig::foot_force         ground force on the foot (fx, fy) [N]
// Immutable after construction; all member functions are const and allocation-free.
template <class S>
class SpringyDip {
 public:
  using Scalar = S;
  using Params = SpringyDipParams<S>;
  static constexpr int floating_dofs = 5;
  static constexpr int fixed_dofs = 3;
  // Model concept sizes (floating base).
  static constexpr int nq = 5, nv = 5, nu = 1, contact_points = 1;
  using actuation_signal = sig::tau3;
  using sensor_signals = signals<sig::dip_q<3>, sig::dip_dq<3>, sig::foot, sig::foot_force>;
  // Indices into the floating-base vectors.
  static constexpr int ix = 0, iy = 1, i1 = 2, i2 = 3, i3 = 4;
  // Names and units of q (robots/model.hpp): the foot point, then the three joints.
  static constexpr std::array coordinates =
      std::to_array<part>({{"x", "m"}, {"y", "m"}, {"q1", "rad"}, {"q2", "m"}, {"q3", "rad"}});

  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Vec4 = Eigen::Matrix<S, 4, 1>;
  using Vec5 = Eigen::Matrix<S, 5, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  using Mat4 = Eigen::Matrix<S, 4, 4>;
  using Mat5 = Eigen::Matrix<S, 5, 5>;

  // Eq. (7): joint-space inertia and bias of the fixed-base robot extended by the
  // fictitious x joint 0, ordered (0, 1, 2, 3). Joint 0 never moves (ddq0 = 0); its row
  // gives tau0 = m cx'' (eq. 9) and H0j dqj = m cx' (eq. 8).
  struct FixedDynamics {
    Mat4 H;
    Vec4 C;
    S cx;  // CoM x relative to the foot [m] = H(y, q1)/m (rotating about the foot by dq1
           // moves m c by m (-cy, cx) dq1), from the same trigonometry as H and C
  };

  explicit SpringyDip(const Params& params) : p_(params) {
    p_.validate();
    inv_m_ = S(1) / total_mass();
  }

  [[nodiscard]] const Params& params() const { return p_; }
  [[nodiscard]] S total_mass() const { return p_.m1 + p_.m2 + p_.m3; }

  // Leg spring-damper force on joint 2 [N]: tau_s = -K q2 - D dq2 (eq. 3).
  [[nodiscard]] S spring_force(const S& q2, const S& dq2) const {
    return -p_.K * q2 - p_.D * dq2;
  }

  // ---------------------------------------------------------------- floating base
  // Joint-space inertia matrix H(q), 5x5, symmetric positive definite.
  [[nodiscard]] Mat5 mass_matrix(const Vec5& q) const { return mass_matrix_of(trig(q(i1), q(i2), q(i3))); }

  // Bias C(q, dq), 5: velocity products + gravity, so that H ddq + C = tau.
  // Independent of x, y, dx, dy (translation of the whole robot creates no such terms).
  [[nodiscard]] Vec5 bias(const Vec5& q, const Vec5& dq) const { return bias_of(trig(q(i1), q(i2), q(i3)), dq); }

  // H(q) and C(q, dq) together, from one trigonometry (two sincos instead of four): what a
  // caller that needs both should use. The same values as mass_matrix(q) and bias(q, dq).
  struct MassMatrixAndBias {
    Mat5 H;
    Vec5 C;
  };
  [[nodiscard]] MassMatrixAndBias mass_matrix_and_bias(const Vec5& q, const Vec5& dq) const {
    const Trig t = trig(q(i1), q(i2), q(i3));
    return {mass_matrix_of(t), bias_of(t, dq)};
  }

  // ddq from H ddq + C = (fx, fy, 0, tau_s, tau3), 5. tau3 [N m] is the hip torque,
  // foot_force [N] the ground force on the foot point (zero in flight). Solved on the Schur
  // complement of the foot block, by cofactors (detail::floating_solve_cofactor, one
  // division; the LDL^T of detail::floating_solve chained four, 1/m included):
  // Eigen::LDLT<5x5> with pivoting took ~180 ns of a 200 ns call, this takes a few tens.
  // The trigonometry is evaluated once for H and C.
  [[nodiscard]] Vec5 forward_dynamics(const Vec5& q, const Vec5& dq, const S& tau3,
                                      const Vec2& foot_force) const {
    const Trig t = trig(q(i1), q(i2), q(i3));
    Vec5 rhs = -bias_of(t, dq);
    rhs(ix) += foot_force(0);
    rhs(iy) += foot_force(1);
    rhs(i2) += spring_force(q(i2), dq(i2));
    rhs(i3) += tau3;
    return detail::floating_solve_cofactor<S>(mass_matrix_of(t), rhs, inv_m_);
  }

  // The model concept's form of the same fast path: u = (tau3), F = the foot force.
  [[nodiscard]] Vec5 forward_dynamics(const Vec5& q, const Vec5& dq, const Eigen::Matrix<S, 1, 1>& u,
                                      const Vec2& foot_force) const {
    return forward_dynamics(q, dq, u(0), foot_force);
  }

  // Passive joint forces: the leg spring-damper tau_s on the q2 row (eq. 3).
  [[nodiscard]] Vec5 passive_forces(const Vec5& q, const Vec5& dq) const {
    Vec5 tau = Vec5::Zero();
    tau(i2) = spring_force(q(i2), dq(i2));
    return tau;
  }
  // B (5 x 1): the hip torque acts on the q3 row only.
  [[nodiscard]] Eigen::Matrix<S, 5, 1> actuation() const {
    Eigen::Matrix<S, 5, 1> B = Eigen::Matrix<S, 5, 1>::Zero();
    B(i3) = S(1);
    return B;
  }
  // Contact point 0 is the foot, whose position is the base coordinates (x, y).
  [[nodiscard]] Vec2 contact_position(const Vec5& q, int /*i*/) const { return foot_position(q); }
  [[nodiscard]] Eigen::Matrix<S, 2, 5> contact_jacobian(const Vec5& /*q*/, int /*i*/) const {
    Eigen::Matrix<S, 2, 5> J = Eigen::Matrix<S, 2, 5>::Zero();
    J(0, ix) = S(1);
    J(1, iy) = S(1);
    return J;
  }
  // Writes sensor_signals from the floating state and the foot force (column 0 of F).
  template <class Out>
  void sense(const Vec5& q, const Vec5& dq, const Vec2& foot_force, Out& y) const {
    get<sig::q<3>>(y) = q.template tail<3>();
    get<sig::dq<3>>(y) = dq.template tail<3>();
    get<sig::foot>(y) << q(ix), q(iy), dq(ix), dq(iy);
    get<sig::foot_force>(y) = foot_force;
  }

  [[nodiscard]] Vec2 foot_position(const Vec5& q) const { return q.template head<2>(); }
  [[nodiscard]] Vec2 foot_velocity(const Vec5& /*q*/, const Vec5& dq) const {
    return dq.template head<2>();
  }

  // Whole-robot CoM [m], world frame.
  [[nodiscard]] Vec2 com(const Vec5& q) const {
    return q.template head<2>() + com_offset(q(i1), q(i2), q(i3));
  }
  // CoM velocity [m/s] = (H row x, H row y) . dq / m.
  [[nodiscard]] Vec2 com_velocity(const Vec5& q, const Vec5& dq) const {
    const Mat5 H = mass_matrix(q);
    return Vec2(H.row(ix).dot(dq), H.row(iy).dot(dq)) / total_mass();
  }
  // Angular momentum [kg m^2/s] about the fixed point that momentarily coincides with the
  // foot, using absolute velocities: L = sum m_i (r_i - p) x v_i + I_i w_i = H row q1 . dq.
  [[nodiscard]] S angular_momentum_about_foot(const Vec5& q, const Vec5& dq) const {
    const Trig t = trig(q(i1), q(i2), q(i3));
    S H11, H12, H13;
    joint_row1(t, H11, H12, H13);
    return t.hx1 * dq(ix) + t.hy1 * dq(iy) + H11 * dq(i1) + H12 * dq(i2) + H13 * dq(i3);
  }

  [[nodiscard]] S kinetic_energy(const Vec5& q, const Vec5& dq) const {
    return S(0.5) * dq.dot(mass_matrix(q) * dq);
  }
  // Gravity (zero at y = 0 for every mass) plus spring energy K q2^2 / 2 [J].
  [[nodiscard]] S potential_energy(const Vec5& q) const {
    return p_.g * total_mass() * com(q)(1) + S(0.5) * p_.K * q(i2) * q(i2);
  }

  // ---------------------------------------------------------------- fixed base
  // Eq. (3): H (3x3) and C (3) of the robot pinned at the foot, q = (q1, q2, q3).
  [[nodiscard]] Mat3 mass_matrix_fixed(const Vec3& q) const {
    const Trig t = trig(q(0), q(1), q(2));
    Mat3 H;
    fill_joint_block(t, H);
    H.template triangularView<Eigen::StrictlyLower>() = H.transpose();
    return H;
  }
  [[nodiscard]] Vec3 bias_fixed(const Vec3& q, const Vec3& dq) const {
    const Trig t = trig(q(0), q(1), q(2));
    Vec3 C;
    joint_bias(t, dq(0), dq(1), dq(2), C(0), C(1), C(2));
    return C;
  }
  // ddq of eq. (3) with the spring on joint 2 and hip torque tau3 [N m].
  [[nodiscard]] Vec3 forward_dynamics_fixed(const Vec3& q, const Vec3& dq,
                                            const S& tau3) const {
    Vec3 rhs = -bias_fixed(q, dq);
    rhs(1) += spring_force(q(1), dq(1));
    rhs(2) += tau3;
    return detail::spd_solve<S, 3>(mass_matrix_fixed(q), rhs);
  }

  // Eq. (7), ordered (0, 1, 2, 3).
  [[nodiscard]] FixedDynamics fixed_dynamics(const Vec3& q, const Vec3& dq) const {
    FixedDynamics out;
    fixed_dynamics_into(q, dq, out.H, out.C, out.cx);
    return out;
  }
  // The same written in place (a caller's own H, C, cx: no copy of the result).
  void fixed_dynamics_into(const Vec3& q, const Vec3& dq, Mat4& H, Vec4& C, S& cx) const {
    const Trig t = trig(q(0), q(1), q(2));
    const S m23 = p_.m2 + p_.m3;
    H(0, 0) = total_mass();
    H(0, 1) = t.hx1;
    H(0, 2) = -m23 * t.s1;
    H(0, 3) = t.hx3;
    fill_joint_block(t, H.template bottomRightCorner<3, 3>());
    H.template triangularView<Eigen::StrictlyLower>() = H.transpose();
    C(0) = weighted_bias_acceleration(t, dq(0), dq(1), dq(2))(0);
    joint_bias(t, dq(0), dq(1), dq(2), C(1), C(2), C(3));
    cx = t.hy1 * inv_m_;
  }

  // CoM relative to the foot [m] and its velocity [m/s], fixed base.
  [[nodiscard]] Vec2 com_fixed(const Vec3& q) const { return com_offset(q(0), q(1), q(2)); }
  [[nodiscard]] Vec2 com_velocity_fixed(const Vec3& q, const Vec3& dq) const {
    const Trig t = trig(q(0), q(1), q(2));
    const S m23 = p_.m2 + p_.m3;
    const S vx = t.hx1 * dq(0) - m23 * t.s1 * dq(1) + t.hx3 * dq(2);
    const S vy = t.hy1 * dq(0) + m23 * t.c1 * dq(1) + t.hy3 * dq(2);
    return Vec2(vx, vy) / total_mass();
  }
  // Eq. (6): L = H11 dq1 + H12 dq2 + H13 dq3, angular momentum about the foot.
  [[nodiscard]] S angular_momentum_fixed(const Vec3& q, const Vec3& dq) const {
    const Trig t = trig(q(0), q(1), q(2));
    S H11, H12, H13;
    joint_row1(t, H11, H12, H13);
    return H11 * dq(0) + H12 * dq(1) + H13 * dq(2);
  }

 private:
  // Configuration-dependent quantities shared by H, C and the kinematics.
  struct Trig {
    S s1, c1;    // sin q1, cos q1
    S s3, c3;    // sin q3, cos q3 (relative torso angle)
    S s13, c13;  // sin(q1+q3), cos(q1+q3) (absolute torso angle)
    S a2, a3;    // distances from the foot along e1: link 2 CoM, hip
    S mom1;      // first moment of mass along the leg: m1 c1 + m2 a2 + m3 a3
    S hx1, hy1;  // H(x, q1), H(y, q1) = d(m c)/dq1
    S hx3, hy3;  // H(x, q3), H(y, q3)
  };

  [[nodiscard]] Mat5 mass_matrix_of(const Trig& t) const {
    Mat5 H;
    const S m = total_mass();
    const S m23 = p_.m2 + p_.m3;
    H(ix, ix) = m;
    H(ix, iy) = S(0);
    H(iy, iy) = m;
    H(ix, i1) = t.hx1;
    H(iy, i1) = t.hy1;
    H(ix, i2) = -m23 * t.s1;
    H(iy, i2) = m23 * t.c1;
    H(ix, i3) = t.hx3;
    H(iy, i3) = t.hy3;
    fill_joint_block(t, H.template bottomRightCorner<3, 3>());
    H.template triangularView<Eigen::StrictlyLower>() = H.transpose();
    return H;
  }

  [[nodiscard]] Vec5 bias_of(const Trig& t, const Vec5& dq) const {
    Vec5 C;
    const Vec2 a = weighted_bias_acceleration(t, dq(i1), dq(i2), dq(i3));
    C(ix) = a(0);
    C(iy) = a(1) + total_mass() * p_.g;
    joint_bias(t, dq(i1), dq(i2), dq(i3), C(i1), C(i2), C(i3));
    return C;
  }

  [[nodiscard]] Trig trig(const S& q1, const S& q2, const S& q3) const {
    using std::cos;
    using std::sin;
    Trig t;
    t.s1 = sin(q1);
    t.c1 = cos(q1);
    t.s3 = sin(q3);
    t.c3 = cos(q3);
    t.s13 = t.s1 * t.c3 + t.c1 * t.s3;
    t.c13 = t.c1 * t.c3 - t.s1 * t.s3;
    t.a2 = p_.l1 + q2 + p_.c2;
    t.a3 = p_.l1 + p_.l2 + q2;
    t.mom1 = p_.m1 * p_.c1 + p_.m2 * t.a2 + p_.m3 * t.a3;
    // d r_i/dq1 = z x (r_i - p): n1 = (-c1, -s1) along the leg, n3 = (-s13, c13) torso.
    const S mc3 = p_.m3 * p_.c3;
    t.hx3 = -mc3 * t.s13;
    t.hy3 = mc3 * t.c13;
    t.hx1 = -t.mom1 * t.c1 + t.hx3;
    t.hy1 = -t.mom1 * t.s1 + t.hy3;
    return t;
  }

  // Row q1 of the joint block: H11, H12, H13.
  void joint_row1(const Trig& t, S& H11, S& H12, S& H13) const {
    const S mc3 = p_.m3 * p_.c3;
    H11 = p_.m1 * p_.c1 * p_.c1 + p_.m2 * t.a2 * t.a2 +
          p_.m3 * (t.a3 * t.a3 + p_.c3 * p_.c3) + S(2) * mc3 * t.a3 * t.s3 + p_.I1 + p_.I2 +
          p_.I3;
    H12 = mc3 * t.c3;
    H13 = mc3 * (p_.c3 + t.a3 * t.s3) + p_.I3;
  }

  // Upper triangle of the (q1, q2, q3) block of H.
  template <class Block>
  void fill_joint_block(const Trig& t, Block&& B) const {
    const S mc3 = p_.m3 * p_.c3;
    S H11, H12, H13;
    joint_row1(t, H11, H12, H13);
    B(0, 0) = H11;
    B(0, 1) = H12;
    B(0, 2) = H13;
    B(1, 1) = p_.m2 + p_.m3;
    B(1, 2) = mc3 * t.c3;
    B(2, 2) = mc3 * p_.c3 + p_.I3;
  }

  // sum_i m_i (dJ_i dq): the mass-weighted CoM accelerations at ddq = 0. With e1, n1 the
  // leg unit vector and its q1 derivative, and w3 = dq1 + dq3:
  //   a1 = -c1 dq1^2 e1,  a2 = -a2 dq1^2 e1 + 2 dq1 dq2 n1,
  //   a3 = -a3 dq1^2 e1 + 2 dq1 dq2 n1 - c3 w3^2 e3.
  [[nodiscard]] Vec2 weighted_bias_acceleration(const Trig& t, const S& dq1, const S& dq2,
                                                const S& dq3) const {
    const S w3 = dq1 + dq3;
    const S k_e1 = -t.mom1 * dq1 * dq1;
    const S k_n1 = S(2) * (p_.m2 + p_.m3) * dq1 * dq2;
    const S k_e3 = -p_.m3 * p_.c3 * w3 * w3;
    // e1 = (-s1, c1), n1 = (-c1, -s1), e3 = (c13, s13)
    return Vec2(-k_e1 * t.s1 - k_n1 * t.c1 + k_e3 * t.c13,
                k_e1 * t.c1 - k_n1 * t.s1 + k_e3 * t.s13);
  }

  // Joint rows of C (identical for floating and fixed base): J_i^T columns q1..q3 dotted
  // with the bias accelerations above, plus gravity g * H(y, qj).
  void joint_bias(const Trig& t, const S& dq1, const S& dq2, const S& dq3, S& C1, S& C2,
                  S& C3) const {
    const S w3 = dq1 + dq3;
    const S mc3 = p_.m3 * p_.c3;
    const S m2a2_m3a3 = p_.m2 * t.a2 + p_.m3 * t.a3;
    const S d12 = dq1 * dq2;
    const S d11 = dq1 * dq1;
    C1 = S(2) * d12 * (m2a2_m3a3 + mc3 * t.s3) + mc3 * t.a3 * t.c3 * (w3 * w3 - d11) +
         p_.g * t.hy1;
    C2 = -m2a2_m3a3 * d11 - mc3 * w3 * w3 * t.s3 + p_.g * (p_.m2 + p_.m3) * t.c1;
    C3 = mc3 * (S(2) * d12 * t.s3 - t.a3 * d11 * t.c3) + p_.g * t.hy3;
  }

  // (sum m_i (r_i - p)) / m.
  [[nodiscard]] Vec2 com_offset(const S& q1, const S& q2, const S& q3) const {
    const Trig t = trig(q1, q2, q3);
    const S mc3 = p_.m3 * p_.c3;
    return Vec2(-t.mom1 * t.s1 + mc3 * t.c13, t.mom1 * t.c1 + mc3 * t.s13) / total_mass();
  }

  Params p_;
  S inv_m_;  // 1 / total_mass()
};

}  // namespace monopod::robots
