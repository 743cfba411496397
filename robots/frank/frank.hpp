// FRANK, the planar series-elastic hopper (Terry, Piovan & Byl, Fig. 1 and Table I): the
// floating-base Lagrangian model behind the paper's stance dynamics (eq. 3-4), its flight
// dynamics and its impact maps (which the paper omits; derived here, docs/modeling.md "FRANK").
//
// Conventions (Raibert's, as the paper says): plane x forward, y up, gravity -y. Angles from
// the upward vertical, positive clockwise (toward +x):
//   e(a) = (sin a, cos a),  n(a) = de/da = (cos a, -sin a)
//   foot p = (x, y)                 the contact point (contact point 0)
//   leg angle theta, leg length L   hip h = p + L e(theta)
//   leg CoM  r_l = p + d_leg e(theta)   (the unsprung mass ml, inertia Jl, rigid with the foot)
//   body angle phi (absolute)       body CoM r_B = h + l1 e(phi) (mass mB, inertia JB)
//   SEA position La                 the actuator's travel along the leg; positive La
//                                   compresses the main spring
// Generalised coordinates q = (x, y, theta, phi, L, La), v = q', nq = nv = 6.
//
// Elements:
//   main spring (K, preload c_main), between the SEA and the leg, compression
//       delta = l0 - L + La + c_main, force K delta extending the leg, pushing the SEA back;
//   tension spring (kp, preload c_tension) pushing the leg out: force kp (l0 + c_tension - L);
//   the leg's hard stop at L = l0 (the leg cannot extend beyond it; a lock, not a force);
//   SEA: u_leg [A] gives the force nu u_leg on La; its effective mass me is the ball-screw
//       rotor's inertia reflected to La (kinetic energy me La'^2 / 2, no gravity: the rotor
//       spins about the leg axis, in the plane, so it adds no angular momentum about z);
//   hip motor: u_hip [A] gives the torque N Kt u_hip on the body (+phi) and its reaction on
//       the leg (-theta), eq. (4);
//   friction (eq. 4): -b2 L' - f2 s(L') on L, -b1 La' - f1 s(La') on La, with the Coulomb sign
//       smoothed as s(v) = (2/pi) atan(v / w) (w = v_friction for the plant).
//
// Equations of motion in the form of robots/model.hpp: H(q) v' + C(q, v) = B u + tau_p(q, v)
// + J^T f, with J = [I2 0] (the foot is (x, y)). H and C are written out below (Lagrange;
// docs/modeling.md "FRANK" has the derivation; tested against MuJoCo 2.2.2).
// Modes (robots/frank/plant.hpp): stance pins the foot (x, y locked, the paper's state X of eq. 3 is
// (theta, phi, L, La) and rates), flight holds the leg on its stop (L = l0 locked).
//
// The mode accelerations solve only the coupled free rows (stance_acceleration,
// flight_acceleration): the SEA's row is decoupled (H(La, k) = 0 for k != La, H(La, La) = me,
// C_La = 0), so La'' = tau_La / me [m/s^2], and the rest is a 3 x 3 (stance: theta, phi, L) or
// 4 x 4 (flight: x, y, theta, phi) SPD solve. For a dual-number scalar that solve is done in
// Taylor form, factoring only the value part: with H = H0 + H1 e and r = r0 + r1 e (e^2 = 0),
//     H0 a0 = r0,   H0 a1 = r1 - H1 a0                                     (jet_solve)
// applied recursively for nested duals; for a truncated Taylor series in t (robots::Taylor<K>,
// robots/frank/taylor.hpp: HOPFL's and the hip PFL's jets, laws/frank/stance_jets.hpp),
// H0 a_k = r_k - sum_{j=1..k} H_j a_{k-j}, order by order. Exact (the same a as an LDL^T in
// that algebra, to round-off) at a fraction of its cost. Stance does not form the x and y rows
// of H and C (they are locked; constraint_forces uses the full H and C) (docs/modeling.md
// "FRANK: simulation cost"). The stance response overload of stance_acceleration also gives
// d a / d (u_leg, u_hip, La) on the same factorisation (HOPFL's gamma_L and alpha_L).
//
// Templated on the scalar (Taylor series and dual numbers for HOPFL's jounce); parameters are
// doubles, converted where used (kept as doubles for a Taylor series: Frank::Const). No
// allocation.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include <monopod/robots/frank/params.hpp>
#include <monopod/robots/frank/signals.hpp>
#include <monopod/robots/frank/taylor.hpp>
#include <monopod/robots/locked_coordinates.hpp>
#include <monopod/robots/model.hpp>
#include <monopod/scalar.hpp>

namespace monopod::robots {

namespace frank_detail {
// A forward-mode dual number with a fixed-size derivative vector (Eigen::AutoDiffScalar<
// Eigen::Matrix<V, N, 1>>, possibly nested): value() of type V, derivatives() of N entries.
template <class S>
concept fixed_dual = requires(const S& s) {
  s.value();
  s.derivatives();
  requires std::remove_cvref_t<decltype(s.derivatives())>::RowsAtCompileTime > 0;
};

// sin x and cos x together; for a dual x = x0 + x1 e, (sin x0 + cos x0 x1 e, cos x0 - sin x0 x1 e),
// recursively: one sin/cos pair of doubles for any nesting depth.
template <class S>
void sincos_of(const S& x, S& s, S& c) {
  if constexpr (is_taylor<S>) {
    sincos(x, s, c);
  } else if constexpr (fixed_dual<S>) {
    using V = std::remove_cvref_t<decltype(x.value())>;
    using D = std::remove_cvref_t<decltype(x.derivatives())>;
    V sv, cv;
    sincos_of<V>(x.value(), sv, cv);
    const D ds = x.derivatives() * cv;
    const D dc = x.derivatives() * (-sv);
    s = S(sv, ds);
    c = S(cv, dc);
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}

// The LDL^T of a small SPD matrix of doubles, factored once and applied to several right-hand
// sides (robots/model.hpp's ldlt_solve, split in two).
template <int n>
struct SmallLdlt {
  Eigen::Matrix<double, n, n> L = Eigen::Matrix<double, n, n>::Identity();
  Eigen::Matrix<double, n, 1> d = Eigen::Matrix<double, n, 1>::Zero();
  void factor(const Eigen::Matrix<double, n, n>& A) {
    for (int j = 0; j < n; ++j) {
      double dj = A(j, j);
      for (int k = 0; k < j; ++k) dj -= L(j, k) * L(j, k) * d(k);
      d(j) = dj;
      for (int i = j + 1; i < n; ++i) {
        double lij = A(i, j);
        for (int k = 0; k < j; ++k) lij -= L(i, k) * L(j, k) * d(k);
        L(i, j) = lij / dj;
      }
    }
  }
  Eigen::Matrix<double, n, 1> solve(Eigen::Matrix<double, n, 1> x) const {
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < i; ++k) x(i) -= L(i, k) * x(k);
    for (int i = 0; i < n; ++i) x(i) /= d(i);
    for (int i = n - 1; i >= 0; --i)
      for (int k = i + 1; k < n; ++k) x(i) -= L(k, i) * x(k);
    return x;
  }
};

// A0 x = b for the dual matrix A whose double part A0 is factored in F (see jet_solve).
template <class S, int n>
Eigen::Matrix<S, n, 1> jet_solve_with(const SmallLdlt<n>& F, const Eigen::Matrix<S, n, n>& A,
                                      const Eigen::Matrix<S, n, 1>& b) {
  if constexpr (std::is_same_v<S, double>) {
    return F.solve(b);
  } else {
    using V = std::remove_cvref_t<decltype(std::declval<const S&>().value())>;
    using D = std::remove_cvref_t<decltype(std::declval<const S&>().derivatives())>;
    constexpr int nd = D::RowsAtCompileTime;
    Eigen::Matrix<V, n, n> A0;
    Eigen::Matrix<V, n, 1> b0;
    for (int i = 0; i < n; ++i) {
      b0(i) = b(i).value();
      for (int j = 0; j < n; ++j) A0(i, j) = A(i, j).value();
    }
    const Eigen::Matrix<V, n, 1> x0 = jet_solve_with<V, n>(F, A0, b0);
    std::array<Eigen::Matrix<V, n, 1>, nd> xd;
    for (int k = 0; k < nd; ++k) {
      Eigen::Matrix<V, n, 1> r;
      for (int i = 0; i < n; ++i) {
        V ri = b(i).derivatives()(k);
        for (int j = 0; j < n; ++j) ri -= A(i, j).derivatives()(k) * x0(j);
        r(i) = ri;
      }
      xd[static_cast<std::size_t>(k)] = jet_solve_with<V, n>(F, A0, r);
    }
    Eigen::Matrix<S, n, 1> x;
    for (int i = 0; i < n; ++i) {
      D dx;
      for (int k = 0; k < nd; ++k) dx(k) = xd[static_cast<std::size_t>(k)](i);
      x(i) = S(x0(i), dx);
    }
    return x;
  }
}

// Duals over double, nested to any depth.
template <class S>
constexpr bool dual_over_double() {
  if constexpr (std::is_same_v<S, double>) {
    return true;
  } else if constexpr (fixed_dual<S>) {
    return dual_over_double<std::remove_cvref_t<decltype(std::declval<const S&>().value())>>();
  } else {
    return false;
  }
}

// x = A^-1 b for a small SPD A (n x n). A dual A = A0 + sum_k A_k e_k (e_j e_k = 0):
// A0 x0 = b0, A0 x_k = b_k - A_k x0, exact in the dual algebra, recursively for nested duals,
// with the double part of A factored once for all of them. Other scalars: the LDL^T of
// robots/model.hpp in that scalar.
template <class S, int n>
Eigen::Matrix<S, n, 1> jet_solve(const Eigen::Matrix<S, n, n>& A, const Eigen::Matrix<S, n, 1>& b) {
  if constexpr (is_taylor<S>) {
    // A truncated Taylor series (robots/frank/taylor.hpp): sum_j A_j x_{k-j} = b_k, so
    // A_0 x_k = b_k - sum_{j=1..k} A_j x_{k-j}, order by order on one factorisation of A_0.
    constexpr int K = S::order;
    Eigen::Matrix<double, n, n> A0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A0(i, j) = A(i, j)[0];
    SmallLdlt<n> F;
    F.factor(A0);
    std::array<Eigen::Matrix<double, n, 1>, K + 1> xk;
    for (int k = 0; k <= K; ++k) {
      Eigen::Matrix<double, n, 1> r;
      for (int i = 0; i < n; ++i) {
        double ri = b(i)[k];
        for (int j = 1; j <= k; ++j)
          for (int m = 0; m < n; ++m) ri -= A(i, m)[j] * xk[static_cast<std::size_t>(k - j)](m);
        r(i) = ri;
      }
      xk[static_cast<std::size_t>(k)] = F.solve(r);
    }
    Eigen::Matrix<S, n, 1> x;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k <= K; ++k) x(i)[k] = xk[static_cast<std::size_t>(k)](i);
    return x;
  } else if constexpr (fixed_dual<S> && dual_over_double<S>()) {
    Eigen::Matrix<double, n, n> A0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) A0(i, j) = value_of(A(i, j));
    SmallLdlt<n> F;
    F.factor(A0);
    return jet_solve_with<S, n>(F, A, b);
  } else {
    return detail::ldlt_solve<S, n>(A, b);
  }
}
}  // namespace frank_detail

template <class S = double>
class Frank {
 public:
  using Scalar = S;
  static constexpr int nq = 6, nv = 6, nu = 2, contact_points = 1;
  // Coordinate indices; inputs (u_leg, u_hip).
  static constexpr int ix = 0, iy = 1, itheta = 2, iphi = 3, iL = 4, iLa = 5;
  static constexpr int ileg = 0, ihip = 1;
  // Names and units of q (robots/model.hpp), the sensor signal's parts.
  static constexpr std::array coordinates = frank_parts::q::parts;
  using Vec6 = Eigen::Matrix<S, 6, 1>;
  using Mat6 = Eigen::Matrix<S, 6, 6>;
  using Vec2 = Eigen::Matrix<S, 2, 1>;
  using Input = Eigen::Matrix<S, 2, 1>;

  explicit Frank(const FrankParams& p = {}) : p_{p} { params::validate(p_); }
  // The type the parameters enter the formulas as: double for a Taylor series (a constant
  // times a series is cheaper than the product of two series, and the same numbers), S
  // otherwise.
  using Const = std::conditional_t<is_taylor<S>, double, S>;

  const FrankParams& params() const noexcept { return p_; }

  // ------------------------------------------------------------------ the model concept
  [[nodiscard]] Mat6 mass_matrix(const Vec6& q) const { return mass_matrix(q, trig(q)); }

  // C(q, v): velocity products and gravity (H v' + C = tau).
  [[nodiscard]] Vec6 bias(const Vec6& q, const Vec6& v) const { return bias(q, v, trig(q)); }

  // Spring forces (conservative part of tau_p): -dV_springs/dq.
  [[nodiscard]] Vec6 spring_forces(const Vec6& q) const {
    Vec6 f = Vec6::Zero();
    const S main = Const(p_.K) * main_compression(q);
    f(iL) = main + Const(p_.kp) * (Const(p_.l0 + p_.c_tension) - q(iL));
    f(iLa) = -main;
    return f;
  }

  // Friction on L and La (eq. 4), Coulomb sign smoothed by (2/pi) atan(v / width).
  [[nodiscard]] Vec6 friction_forces(const Vec6& v, double width) const {
    Vec6 f = Vec6::Zero();
    f(iL) = -Const(p_.b2) * v(iL) - Const(p_.f2) * smooth_sign(v(iL), width);
    f(iLa) = -Const(p_.b1) * v(iLa) - Const(p_.f1) * smooth_sign(v(iLa), width);
    return f;
  }

  // tau_p: springs plus the plant's friction (width v_friction).
  [[nodiscard]] Vec6 passive_forces(const Vec6& q, const Vec6& v) const {
    return spring_forces(q) + friction_forces(v, p_.v_friction);
  }

  // B: u = (u_leg, u_hip) [A] -> generalised forces.
  [[nodiscard]] Eigen::Matrix<S, 6, 2> actuation() const {
    Eigen::Matrix<S, 6, 2> B = Eigen::Matrix<S, 6, 2>::Zero();
    B(iLa, ileg) = S(p_.nu);
    B(itheta, ihip) = -S(p_.N * p_.Kt);
    B(iphi, ihip) = S(p_.N * p_.Kt);
    return B;
  }

  [[nodiscard]] Vec2 contact_position(const Vec6& q, int /*i*/) const { return {q(ix), q(iy)}; }
  [[nodiscard]] Eigen::Matrix<S, 2, 6> contact_jacobian(const Vec6& /*q*/, int /*i*/) const {
    Eigen::Matrix<S, 2, 6> J = Eigen::Matrix<S, 2, 6>::Zero();
    J(0, ix) = S(1);
    J(1, iy) = S(1);
    return J;
  }

  [[nodiscard]] Vec2 hip(const Vec6& q) const { return foot(q) + q(iL) * e_of(q(itheta)); }
  [[nodiscard]] Vec2 leg_com(const Vec6& q) const { return foot(q) + S(p_.d_leg) * e_of(q(itheta)); }
  [[nodiscard]] Vec2 body_com(const Vec6& q) const { return hip(q) + S(p_.l1) * e_of(q(iphi)); }
  [[nodiscard]] Vec2 com(const Vec6& q) const {
    return (S(p_.ml) * leg_com(q) + S(p_.mB) * body_com(q)) / S(p_.ml + p_.mB);
  }

  [[nodiscard]] S kinetic_energy(const Vec6& q, const Vec6& v) const {
    return S(0.5) * v.dot(mass_matrix(q) * v);
  }
  // Gravity (zero at y = 0) plus the elastic energy of both springs [J].
  [[nodiscard]] S potential_energy(const Vec6& q) const {
    const S delta = main_compression(q);
    const S ext = S(p_.l0 + p_.c_tension) - q(iL);
    return S(p_.g) * (S(p_.ml) * leg_com(q)(1) + S(p_.mB) * body_com(q)(1)) + S(0.5 * p_.K) * delta * delta +
           S(0.5 * p_.kp) * ext * ext;
  }

  // Angular momentum about the point P [N m s], counter-clockwise positive (z up out of
  // the plane; the angles are clockwise-positive, so the bodies' spins enter as -Jl theta',
  // -JB phi'). About the foot point: angular_momentum_about_foot.
  [[nodiscard]] S angular_momentum_about(const Vec6& q, const Vec6& v, const Vec2& P) const {
    const Vec2 rl = leg_com(q) - P, rB = body_com(q) - P;
    const Vec2 vl = leg_com_velocity(q, v), vB = body_com_velocity(q, v);
    return S(p_.ml) * (rl(0) * vl(1) - rl(1) * vl(0)) + S(p_.mB) * (rB(0) * vB(1) - rB(1) * vB(0)) -
           S(p_.Jl) * v(itheta) - S(p_.JB) * v(iphi);
  }
  [[nodiscard]] S angular_momentum_about_foot(const Vec6& q, const Vec6& v) const {
    return angular_momentum_about(q, v, foot(q));
  }
  [[nodiscard]] Vec2 linear_momentum(const Vec6& q, const Vec6& v) const {
    return S(p_.ml) * leg_com_velocity(q, v) + S(p_.mB) * body_com_velocity(q, v);
  }
  [[nodiscard]] Vec2 leg_com_velocity(const Vec6& q, const Vec6& v) const {
    return Vec2{v(ix), v(iy)} + S(p_.d_leg) * v(itheta) * n_of(q(itheta));
  }
  [[nodiscard]] Vec2 hip_velocity(const Vec6& q, const Vec6& v) const {
    return Vec2{v(ix), v(iy)} + v(iL) * e_of(q(itheta)) + q(iL) * v(itheta) * n_of(q(itheta));
  }
  [[nodiscard]] Vec2 body_com_velocity(const Vec6& q, const Vec6& v) const {
    return hip_velocity(q, v) + S(p_.l1) * v(iphi) * n_of(q(iphi));
  }

  // ------------------------------------------------------------------ modes
  // Main spring compression delta = l0 - L + La + c_main [m].
  [[nodiscard]] S main_compression(const Vec6& q) const { return Const(p_.l0 + p_.c_main) - q(iL) + q(iLa); }

  // tau = B u + springs + friction of width w, with B's three non-zero entries written out
  // (the same sums, in the same order, as actuation() * u + spring_forces + friction_forces).
  [[nodiscard]] Vec6 applied_forces(const Vec6& q, const Vec6& v, const Input& u, double width) const {
    const Vec6 sp = spring_forces(q), fr = friction_forces(v, width);
    const Const nkt(p_.N * p_.Kt);
    Vec6 tau;
    tau(ix) = S(0);
    tau(iy) = S(0);
    tau(itheta) = -nkt * u(ihip);
    tau(iphi) = nkt * u(ihip);
    tau(iL) = sp(iL) + fr(iL);
    tau(iLa) = Const(p_.nu) * u(ileg) + sp(iLa) + fr(iLa);
    return tau;
  }

  static constexpr LockSet<6> stance_locks{true, true, false, false, false, false};
  static constexpr LockSet<6> flight_locks{false, false, false, false, true, false};
  static constexpr LockSet<6> pinned_on_stop_locks{true, true, false, false, true, false};

  // v' in stance (foot pinned: x'' = y'' = 0), friction width w (plant: v_friction): the
  // free rows (theta, phi, L) solved together, La'' = tau_La / me (see the header).
  [[nodiscard]] Vec6 stance_acceleration(const Vec6& q, const Vec6& v, const Input& u, double width) const {
    const Trig tr = trig(q);
    return free_rows_solve<3>(mass_matrix(q, tr, false), applied_forces(q, v, u, width) - bias(q, v, tr, false),
                              {itheta, iphi, iL});
  }
  [[nodiscard]] Vec6 stance_acceleration(const Vec6& q, const Vec6& v, const Input& u) const {
    return stance_acceleration(q, v, u, p_.v_friction);
  }
  // The stance accelerations' first-order response at (q, v) (doubles): the columns
  //     d a / d u_leg,  d a / d u_hip  [m/s^2 per A],   d a / d La  [1/s^2],
  // exact, since a is affine in u and in La: tau = B u + ... enters linearly, La only through
  // the main spring (d tau_L / d La = K, d tau_La / d La = -K) and H, C do not depend on u or
  // La. The free rows: H_ff^-1 times those columns of tau on one factorisation of H_ff; the
  // SEA's row: (nu, 0, -K) / me. Returns a = stance_acceleration(q, v, u, width) (the same
  // operations, so the same numbers) and writes the response.
  Vec6 stance_acceleration(const Vec6& q, const Vec6& v, const Input& u, double width,
                           Eigen::Matrix<S, 6, 3>& response) const
    requires std::is_same_v<S, double>
  {
    const Trig tr = trig(q);
    const Mat6 H = mass_matrix(q, tr, false);
    const Vec6 r = applied_forces(q, v, u, width) - bias(q, v, tr, false);
    constexpr std::array<int, 3> free{itheta, iphi, iL};
    Eigen::Matrix<double, 3, 3> A;
    Eigen::Matrix<double, 3, 1> b;
    for (int i = 0; i < 3; ++i) {
      b(i) = r(free[static_cast<std::size_t>(i)]);
      for (int j = 0; j < 3; ++j) A(i, j) = H(free[static_cast<std::size_t>(i)], free[static_cast<std::size_t>(j)]);
    }
    frank_detail::SmallLdlt<3> F;
    F.factor(A);
    const Eigen::Matrix<double, 3, 1> af = F.solve(b);
    const Eigen::Matrix<double, 6, 2> B = actuation();
    Eigen::Matrix<double, 6, 3> dtau = Eigen::Matrix<double, 6, 3>::Zero();
    dtau.leftCols<2>() = B;
    dtau(iL, 2) = p_.K;
    dtau(iLa, 2) = -p_.K;
    response.setZero();
    for (int c = 0; c < 3; ++c) {
      Eigen::Matrix<double, 3, 1> bc;
      for (int i = 0; i < 3; ++i) bc(i) = dtau(free[static_cast<std::size_t>(i)], c);
      const Eigen::Matrix<double, 3, 1> xc = F.solve(bc);
      for (int i = 0; i < 3; ++i) response(free[static_cast<std::size_t>(i)], c) = xc(i);
      response(iLa, c) = dtau(iLa, c) / p_.me;
    }
    Vec6 a = Vec6::Zero();
    for (int i = 0; i < 3; ++i) a(free[static_cast<std::size_t>(i)]) = af(i);
    a(iLa) = r(iLa) / S(p_.me);
    return a;
  }
  // v' in flight (leg on its stop: L'' = 0).
  [[nodiscard]] Vec6 flight_acceleration(const Vec6& q, const Vec6& v, const Input& u) const {
    const Trig tr = trig(q);
    return free_rows_solve<4>(mass_matrix(q, tr), applied_forces(q, v, u, p_.v_friction) - bias(q, v, tr),
                              {ix, iy, itheta, iphi});
  }
  // Constraint forces of the locks at acceleration a: lambda = H a + C - tau on every row
  // (non-zero on the locked rows only, up to round-off). Stance: rows x, y are the ground
  // force on the foot (fx, fy); flight: row L is the stop's force on the leg (<= 0 while the
  // stop holds it).
  [[nodiscard]] Vec6 constraint_forces(const Vec6& q, const Vec6& v, const Input& u, const Vec6& a) const {
    return mass_matrix(q) * a + bias(q, v) - applied_forces(q, v, u, p_.v_friction);
  }

  // Touchdown (plastic, no slip): the foot stops; the impulse acts at the foot only. The leg
  // is free to compress (the stop cannot pull), so L is unlocked; should the result extend
  // the leg (L'+ > 0, the stop would push back) the stop is locked as well.
  [[nodiscard]] Vec6 touchdown_velocity(const Vec6& q, const Vec6& v_minus) const {
    const Mat6 H = mass_matrix(q);
    Vec6 v = locked_impact<S, 6>(H, v_minus, stance_locks);
    if (value_of(v(iL)) > 0.0) v = locked_impact<S, 6>(H, v_minus, pinned_on_stop_locks);
    return v;
  }
  // Take-off: the leg reaches its stop at L' > 0 and stops against it (a plastic internal
  // impact, impulse on the L row only) and the foot, pulled up with the body, leaves the
  // ground (no ground impulse: the ground cannot pull).
  [[nodiscard]] Vec6 takeoff_velocity(const Vec6& q, const Vec6& v_minus) const {
    return locked_impact<S, 6>(mass_matrix(q), v_minus, flight_locks);
  }

  // (2/pi) atan(v / w): the smoothed Coulomb sign, in (-1, 1) (monopod::atan_of: dual
  // numbers included, without allocation).
  [[nodiscard]] static S smooth_sign(const S& v, double w) {
    if constexpr (is_taylor<S>) {
      return (2.0 / std::numbers::pi) * atan(v / w);
    } else {
      return S(2.0 / std::numbers::pi) * atan_of(S(v / S(w)));
    }
  }

 private:
  // sin and cos of theta, phi and theta - phi, shared by H and C (one sin/cos pair per angle,
  // for dual numbers too: frank_detail::sincos_of).
  struct Trig {
    S st, ct, sp, cp, s_tp, c_tp;
  };
  static Trig trig(const Vec6& q) {
    Trig t;
    frank_detail::sincos_of(q(itheta), t.st, t.ct);
    frank_detail::sincos_of(q(iphi), t.sp, t.cp);
    t.s_tp = t.st * t.cp - t.ct * t.sp;
    t.c_tp = t.ct * t.cp + t.st * t.sp;
    return t;
  }
  // with_base = false leaves the x and y rows and columns zero (stance locks them).
  Mat6 mass_matrix(const Vec6& q, const Trig& tr, bool with_base = true) const {
    const S L = q(iL);
    const Const mB(p_.mB), ml(p_.ml), d(p_.d_leg), l1(p_.l1);
    Mat6 H = Mat6::Zero();
    if (with_base) {
      const Const m = mB + ml;
      const S a = ml * d + mB * L;  // first moment about the foot along the leg
      const S &st = tr.st, &ct = tr.ct, &sp = tr.sp, &cp = tr.cp;
      H(ix, ix) = m;
      H(iy, iy) = m;
      H(ix, itheta) = a * ct;
      H(iy, itheta) = -a * st;
      H(ix, iphi) = mB * l1 * cp;
      H(iy, iphi) = -mB * l1 * sp;
      H(ix, iL) = mB * st;
      H(iy, iL) = mB * ct;
    }
    H(itheta, itheta) = ml * d * d + Const(p_.Jl) + mB * L * L;
    H(itheta, iphi) = mB * L * l1 * tr.c_tp;
    H(iphi, iphi) = mB * l1 * l1 + Const(p_.JB);
    H(iphi, iL) = mB * l1 * tr.s_tp;
    H(iL, iL) = mB;
    H(iLa, iLa) = S(p_.me);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < i; ++j) H(i, j) = H(j, i);
    return H;
  }

  // with_base = false skips the x and y rows (zero): stance locks them, and they are its
  // costliest rows.
  Vec6 bias(const Vec6& q, const Vec6& v, const Trig& tr, bool with_base = true) const {
    const S L = q(iL);
    const S dth = v(itheta), dph = v(iphi), dL = v(iL);
    const Const mB(p_.mB), ml(p_.ml), d(p_.d_leg), l1(p_.l1), g(p_.g), two(2);
    const S &st = tr.st, &ct = tr.ct, &sp = tr.sp, &cp = tr.cp, &s_tp = tr.s_tp, &c_tp = tr.c_tp;
    const S dth2 = dth * dth, dph2 = dph * dph;
    Vec6 C;
    if (with_base) {
      C(ix) = -ml * d * dth2 * st + mB * (two * dL * dth * ct - L * dth2 * st - l1 * dph2 * sp);
      C(iy) = -ml * d * dth2 * ct + mB * (-two * dL * dth * st - L * dth2 * ct - l1 * dph2 * cp) + (mB + ml) * g;
    } else {
      C(ix) = C(iy) = S(0);
    }
    C(itheta) = two * mB * L * dL * dth + mB * L * l1 * dph2 * s_tp - g * (ml * d + mB * L) * st;
    C(iphi) = mB * l1 * (two * dL * dth * c_tp - L * dth2 * s_tp) - g * mB * l1 * sp;
    C(iL) = -mB * (L * dth2 + l1 * dph2 * c_tp) + g * mB * ct;
    C(iLa) = S(0);
    return C;
  }

  // a with H_ff a_f = r_f on the n coupled free rows f, a_La = r_La / me, zero elsewhere (the
  // locked rows): locked_solve's result for a lock set that leaves La free, by the structure
  // of H (see the header).
  template <int n>
  Vec6 free_rows_solve(const Mat6& H, const Vec6& r, const std::array<int, n>& free) const {
    Eigen::Matrix<S, n, n> A;
    Eigen::Matrix<S, n, 1> b;
    for (int i = 0; i < n; ++i) {
      const int fi = free[static_cast<std::size_t>(i)];
      b(i) = r(fi);
      for (int j = 0; j < n; ++j) A(i, j) = H(fi, free[static_cast<std::size_t>(j)]);
    }
    const Eigen::Matrix<S, n, 1> af = frank_detail::jet_solve<S, n>(A, b);
    Vec6 a = Vec6::Zero();
    for (int i = 0; i < n; ++i) a(free[static_cast<std::size_t>(i)]) = af(i);
    a(iLa) = r(iLa) / S(p_.me);
    return a;
  }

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
  static Vec2 foot(const Vec6& q) { return {q(ix), q(iy)}; }

  FrankParams p_;
};

}  // namespace monopod::robots
