// ActiveSlip: the planar active SLIP of Terry, Piovan & Byl, Section II.A, eqs. (1)-(2): a
// point mass m on a massless leg whose spring (stiffness k) has the actuated rest length
// l0 + La (the series-elastic actuator's travel La [m] is the input). Stance pins the foot;
// flight is ballistic.
//
// Conventions (Raibert's, as for FRANK, robots/frank/frank.hpp): plane x forward, y up, gravity -y;
// the leg angle theta from the upward vertical, positive clockwise (toward +x):
//     e(theta) = (sin theta, cos theta),  n(theta) = de/dtheta = (cos theta, -sin theta).
// Stance coordinates q = (theta, L) about the foot, which is pinned at the origin of these
// coordinates: the mass is at p = L e(theta), v = q' = (theta', L'); nq = nv = 2, nu = 1.
//
// Lagrangian (stance): T = m (L'^2 + L^2 theta'^2) / 2,
//                      V = m g L cos(theta) + k (L - l0 - La)^2 / 2.
// Euler-Lagrange, in the form of robots/model.hpp (H v' + C = B u + tau_p):
//     H = diag(m L^2, m)
//     C = (2 m L L' theta' - m g L sin(theta),  -m L theta'^2 + m g cos(theta))
//     tau_p = (0, k (l0 - L))       the spring at La = 0 (its energy is in potential_energy)
//     B = (0, k)^T, u = La [m]       the actuated part of the spring force k (l0 + La - L)
// which is, divided through,
//     L''     = -(k/m)(L - l0 - La) - g cos(theta) + L theta'^2                          (1)
//     theta'' = (g sin(theta) - 2 L' theta') / L                                         (2)
// Eq. (2) as printed, theta'' = 2 L' theta'/L - g sin(theta)/L, has both signs flipped for
// angles measured from the upward vertical (the extraction's or the paper's; derived from T
// and V above; docs/modeling.md "FRANK: step-length control").
//
// Eq. (13)'s L_nl: the input La = L_lin + (m/k)(g cos(theta) - L theta'^2) cancels the
// nonlinear terms of (1) and leaves L'' = -(k/m)(L - l0 - L_lin): the leg-length profile of
// laws/frank/step_planner/leg_profile.hpp, with omega^2 = k/m (slip_input()).
//
// Flight: the mass is ballistic; the massless leg is placed at the touchdown angle, so
// touchdown happens when the mass's height reaches l0 cos(theta_td), with the leg at rest
// length and no impact (no unsprung mass). Take-off: the leg force k (l0 + La - L) reaches
// zero. Both transitions are closed form below (touchdown(), world_position/velocity).
//
// Model concept (robots/model.hpp): the stance model, contact point 0 the pinned foot (at
// the origin, its Jacobian zero), com() the mass. Templated on the scalar; parameters are
// doubles. No allocation.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include <monopod/params.hpp>
#include <monopod/robots/model.hpp>

namespace monopod::robots {

struct ActiveSlipParams {
  MONOPOD_PARAMS(ActiveSlipParams,
    (double, m, 7.59, "kg", positive, "point mass (default FRANK's sprung mass mB, Table I)"),
    (double, k, 2389.0, "N/m", positive, "leg spring stiffness (default FRANK's main spring K, Table I)"),
    (double, l0, 0.543, "m", positive, "leg rest length at La = 0 (default FRANK's l0)"),
    (double, g, 9.81, "m/s^2", positive, "gravitational acceleration (magnitude)"))

  void validate() const { params::validate(*this); }
};

template <class S = double>
class ActiveSlip {
 public:
  using Scalar = S;
  static constexpr int nq = 2, nv = 2, nu = 1, contact_points = 1;
  static constexpr int itheta = 0, iL = 1;
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Mat2 = Eigen::Matrix<S, 2, 2>;
  using Input = Eigen::Matrix<S, 1, 1>;

  explicit ActiveSlip(const ActiveSlipParams& p = {}) : p_{p} { params::validate(p_); }
  const ActiveSlipParams& params() const noexcept { return p_; }
  // The leg frequency sqrt(k/m) [rad/s] (laws::SlipProfileParams::omega).
  double omega() const { return std::sqrt(p_.k / p_.m); }

  // ------------------------------------------------------------------ the model concept
  [[nodiscard]] Mat2 mass_matrix(const Vec2& q) const {
    Mat2 H = Mat2::Zero();
    H(itheta, itheta) = S(p_.m) * q(iL) * q(iL);
    H(iL, iL) = S(p_.m);
    return H;
  }
  [[nodiscard]] Vec2 bias(const Vec2& q, const Vec2& v) const {
    using std::cos;
    using std::sin;
    const S m(p_.m), g(p_.g);
    const S L = q(iL), th = q(itheta), dth = v(itheta), dL = v(iL);
    return {S(2) * m * L * dL * dth - m * g * L * sin(th), -m * L * dth * dth + m * g * cos(th)};
  }
  [[nodiscard]] Vec2 passive_forces(const Vec2& q, const Vec2& /*v*/) const {
    return {S(0), S(p_.k) * (S(p_.l0) - q(iL))};
  }
  [[nodiscard]] Eigen::Matrix<S, 2, 1> actuation() const { return {S(0), S(p_.k)}; }

  [[nodiscard]] Vec2 contact_position(const Vec2& /*q*/, int /*i*/) const { return Vec2::Zero(); }
  [[nodiscard]] Mat2 contact_jacobian(const Vec2& /*q*/, int /*i*/) const { return Mat2::Zero(); }
  [[nodiscard]] Vec2 com(const Vec2& q) const { return q(iL) * e_of(q(itheta)); }

  [[nodiscard]] S kinetic_energy(const Vec2& q, const Vec2& v) const {
    return S(0.5 * p_.m) * (v(iL) * v(iL) + q(iL) * q(iL) * v(itheta) * v(itheta));
  }
  // Gravity (zero at the foot's height) plus the spring's energy at La = 0 [J].
  [[nodiscard]] S potential_energy(const Vec2& q) const {
    using std::cos;
    const S ext = q(iL) - S(p_.l0);
    return S(p_.m * p_.g) * q(iL) * cos(q(itheta)) + S(0.5 * p_.k) * ext * ext;
  }

  // ------------------------------------------------------------------ stance and flight
  // (theta'', L'') of eqs. (1)-(2) at the actuator travel La [m], through the concept's
  // generic solve (H, C, B, tau_p above).
  [[nodiscard]] Vec2 stance_acceleration(const Vec2& q, const Vec2& v, const S& La) const {
    const Input u{La};
    return generic_forward_dynamics(*this, q, v, u, Eigen::Matrix<S, 2, 1>::Zero());
  }
  // Eq. (13): La = L_lin + L_nl, L_nl = (m/k)(g cos(theta) - L theta'^2), under which
  // L'' = -(k/m)(L - l0 - L_lin).
  [[nodiscard]] S slip_input(const Vec2& q, const Vec2& v, const S& L_lin) const {
    using std::cos;
    return L_lin + S(p_.m / p_.k) * (S(p_.g) * cos(q(itheta)) - q(iL) * v(itheta) * v(itheta));
  }
  // The stance integrated by classical RK4 over [t0, t0 + T] in n equal steps, with the
  // actuator's travel La(t, q, v) [m] given; visit(i, t, q, v) before each step and after the
  // last (i = 0..n). The reference the SLIP series and figures are checked against (the
  // planner integrates its own stance model).
  template <class Input, class Visit>
  void integrate_stance(double t0, double T, int n, Vec2& q, Vec2& v, Input&& La, Visit&& visit) const {
    const double h = T / n;
    const auto f = [&](double tt, const Vec2& a, const Vec2& b, Vec2& da, Vec2& db) {
      da = b;
      db = stance_acceleration(a, b, La(tt, a, b));
    };
    for (int i = 0; i < n; ++i) {
      const double t = t0 + i * h;
      visit(i, t, q, v);
      Vec2 k1q, k1v, k2q, k2v, k3q, k3v, k4q, k4v;
      f(t, q, v, k1q, k1v);
      f(t + h / 2, q + h / 2 * k1q, v + h / 2 * k1v, k2q, k2v);
      f(t + h / 2, q + h / 2 * k2q, v + h / 2 * k2v, k3q, k3v);
      f(t + h, q + h * k3q, v + h * k3v, k4q, k4v);
      q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    visit(n, t0 + T, q, v);
  }

  // The leg force along the leg [N] (positive pushes the mass away from the foot): take-off
  // when it reaches zero.
  [[nodiscard]] S leg_force(const Vec2& q, const S& La) const { return S(p_.k) * (S(p_.l0) + La - q(iL)); }

  // World position and velocity of the mass from a stance state, the foot at (foot_x, 0).
  [[nodiscard]] Vec2 world_position(const Vec2& q, const S& foot_x) const { return Vec2{foot_x, S(0)} + com(q); }
  [[nodiscard]] Vec2 world_velocity(const Vec2& q, const Vec2& v) const {
    return v(iL) * e_of(q(itheta)) + q(iL) * v(itheta) * n_of(q(itheta));
  }

  // Ballistic flight from (p, p') at t = 0 to the touchdown at leg angle theta_td: the first
  // time the mass comes down through the height l0 cos(theta_td). ok = false when it never does.
  struct Touchdown {
    bool ok = false;
    S t = S(0), foot_x = S(0);
    Vec2 q = Vec2::Zero(), v = Vec2::Zero();  // stance coordinates at touchdown (L = l0)
  };
  [[nodiscard]] Touchdown touchdown(const Vec2& p, const Vec2& dp, const S& theta_td) const {
    using std::cos;
    using std::sin;
    using std::sqrt;
    Touchdown td;
    const S g(p_.g), l0(p_.l0);
    const S h = l0 * cos(theta_td);
    const S disc = dp(1) * dp(1) + S(2) * g * (p(1) - h);
    if (!(disc >= S(0))) return td;
    td.t = (dp(1) + sqrt(disc)) / g;
    const Vec2 pt{p(0) + dp(0) * td.t, h};
    const Vec2 vt{dp(0), dp(1) - g * td.t};
    td.foot_x = pt(0) - l0 * sin(theta_td);
    td.q << theta_td, l0;
    // p' = L' e + L theta' n with e, n orthonormal
    td.v << vt.dot(n_of(theta_td)) / l0, vt.dot(e_of(theta_td));
    td.ok = true;
    return td;
  }

 private:
  static Vec2 e_of(const S& a) {
    using std::cos;
    using std::sin;
    return {sin(a), cos(a)};
  }
  static Vec2 n_of(const S& a) {
    using std::cos;
    using std::sin;
    return {cos(a), -sin(a)};
  }
  ActiveSlipParams p_;
};

}  // namespace monopod::robots
