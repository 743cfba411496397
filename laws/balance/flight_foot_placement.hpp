// FlightFootPlacement<Src>: the hip torque in flight that places the foot for the next
// touchdown, for the springy double inverted pendulum (SpringyDip, floating base).
// Derivation: docs/modeling.md, "A landing law: foot placement in flight".
//
// In flight no external force but gravity acts, so the CoM moves ballistically (c_x'' = 0,
// c_y'' = -g) and the angular momentum about the CoM, H_c, is constant: the hip torque can
// change neither. What it changes is the shape, and with it where the foot is relative to
// the CoM at touchdown, c_x - p_x =: cx. The angular momentum about the touchdown point,
// which the stance law inherits (the compliant ground force passes through the foot), is
//     L_td = H_c + m (cx vy_td - cy vx),                                          (1)
// vx the constant horizontal CoM speed, vy_td < 0 the vertical CoM speed at touchdown
// (energy: vy_td^2 = vy^2 + 2 g y_foot if the shape is held), cy the CoM height above the foot.
// Targets, clamped to |cx*| <= cx_limit:
//   Target::zero_momentum: the offset that lands with L_td = 0,
//     cx* = (m cy vx - H_c) / (m vy_td);                                          (2)
//   Target::com_over_foot: cx* = 0;
//   Target::stance_effort: the offset that minimises the horizontal ground force the stance
//     law (BalanceLaw, Fig. 2's linear plant with its gains k) will demand after touchdown,
//     J = int_0^inf (L''')^2 dt = x0^T P x0,  A^T P + P A = -k k^T,  L''' = k . x,
//     x = (L, L', L'', qa - u) and A the closed loop of eqs. 13, 16. At touchdown
//     x0 = a + b cx with a = (H_c - m cy vx, 0, -m g vx, qa_td - u), b = (m vy_td, -m g, 0, 0)
//     (L' = -m g cx, L'' = -m g cx' with the foot stopped, qa_td = qa + qa' T_td, T_td the
//     ballistic time to touchdown), so  cx* = -(b^T P a) / (b^T P b).             (2')
//     The ground force is what a landing saturates (friction cone, unilateral contact).
// The law is an output linearisation of y = cx - cx* on the free-flight dynamics
//     H v' + C = e_q3 tau3 + e_q2 tau_s   (no contact force),  v' = a0 + b tau3,
//     y'' = -p_x'' = -(a0_x + b_x tau3)   (c_x'' = 0 in flight)
// with y'' = -wn^2 y - 2 zeta wn y' (cx* is constant in free flight but for the small drift
// of cy; it is treated as constant):
//     tau3 = -(a0_x - wn^2 y - 2 zeta wn y') / b_x,    |tau3| <= tau_max.             (3)
// b_x (the foot's horizontal acceleration per N m of hip torque) vanishes only in folded
// shapes; |b_x| <= 1e-9 * |b| is Fault::singular_configuration with tau3 = 0.
// Floating-base state from the sensors: q = (foot x, foot y, q1, q2, q3),
// v = (foot x', foot y', q1', q2', q3') (q1 absolute, from an IMU, as the papers assume).
// Spring force tau_s [N]: SpringSource::model uses the robot's -K q2 - D q2';
// SpringSource::signal reads sig::tau_s (the HOSM estimate or the measured force).
//
// Ports (the same outputs as TorqueMap, so that a monopod::Switch can swap the two)
//   inputs   sig::q<3>, sig::dq<3>   [rad, m; rad/s, m/s]  q1 (absolute), q2, q3 and rates
//            sig::foot               [m, m/s] (x, y, x', y') of the foot
//            sig::u                  [rad] the stance law's input (ZeroInsertion), for stance_effort
//            sig::tau_s              [N]  only with SpringSource::signal
//   outputs  sig::tau3               [N m] hip torque
//            sig::ddq<3>             [rad/s^2, m/s^2, rad/s^2] predicted (q1'', q2'', q3'')
//            sig::torque_status      fault bits (non-finite / implausible input, singular)
//   direct feedthrough: yes. Stateless. No allocation.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>
#include <Eigen/LU>  // the Lyapunov solve of the stance_effort target, at construction

#include <monopod/block.hpp>
#include <monopod/laws/balance/signals.hpp>
#include <monopod/laws/balance/torque_map.hpp>  // SpringSource
#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::laws {

struct FlightFootPlacementParams {
  enum class Target { zero_momentum, com_over_foot, stance_effort };
  Target target = Target::zero_momentum;
  double wn = 25.0;        // rad/s, bandwidth of the cx loop
  double zeta = 1.0;       // -, its damping ratio
  double cx_limit = 0.05;  // m, |cx*| at most this
  double tau_max = std::numeric_limits<double>::infinity();  // N m, hip torque limit
  double vy_min = 0.1;     // m/s, |vy_td| used in (2) at least this (a touchdown is coming)
  // stance_effort: the stance law's linear plant (qa' = Y1 L + Y2 L'') and gains
  double Y1 = 0.0, Y2 = 0.0;
  double kdd = 0.0, kd = 0.0, kL = 0.0, kq = 0.0;

  void validate() const {
    const auto bad = [](const char* n, double v, const char* should) {
      throw std::invalid_argument(std::string(n) + " = " + std::to_string(v) + ", should be " + should);
    };
    if (!(wn > 0.0) || !std::isfinite(wn)) bad("wn", wn, "finite and > 0 (rad/s)");
    if (!(zeta > 0.0) || !std::isfinite(zeta)) bad("zeta", zeta, "finite and > 0");
    if (!(cx_limit >= 0.0) || !std::isfinite(cx_limit)) bad("cx_limit", cx_limit, "finite and >= 0 (m)");
    if (!(tau_max > 0.0)) bad("tau_max", tau_max, "> 0 (N m; infinity for no limit)");
    if (!(vy_min > 0.0) || !std::isfinite(vy_min)) bad("vy_min", vy_min, "finite and > 0 (m/s)");
    if (target == Target::stance_effort) {
      if (!std::isfinite(Y1) || Y1 == 0.0) bad("Y1", Y1, "finite and non-zero (the stance plant)");
      if (!std::isfinite(Y2)) bad("Y2", Y2, "finite");
    }
  }
};

namespace detail {
template <SpringSource Src>
struct flight_inputs {
  using type = signals<sig::q<3>, sig::dq<3>, sig::foot, sig::u>;
};
template <>
struct flight_inputs<SpringSource::signal> {
  using type = signals<sig::q<3>, sig::dq<3>, sig::foot, sig::u, sig::tau_s>;
};
// P of A^T P + P A = -k k^T for the stance closed loop (Kronecker form, at construction).
// A template so that only the translation units that construct the law compile the 16 x 16
// solve (an inline function would be compiled by every one that includes the header).
template <class Params>
Eigen::Matrix4d stance_effort_gramian(const Params& p) {
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0, 0, 0, 1, 0, p.kL, p.kd, p.kdd, p.kq, p.Y1, 0, p.Y2, 0;
  const Eigen::Vector4d k(p.kL, p.kd, p.kdd, p.kq);
  const Eigen::Matrix4d Q = k * k.transpose();
  Eigen::Matrix<double, 16, 16> K = Eigen::Matrix<double, 16, 16>::Zero();
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  // vec(A^T P + P A) = (I x A^T + A^T x I) vec(P), column-major vec
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i == j) K.block<4, 4>(4 * j, 4 * j) += A.transpose();
      K.block<4, 4>(4 * i, 4 * j) += A(j, i) * I;
    }
  Eigen::Matrix<double, 16, 1> q;
  for (int j = 0; j < 4; ++j) q.segment<4>(4 * j) = -Q.col(j);
  const Eigen::Matrix<double, 16, 1> x = K.fullPivLu().solve(q);
  Eigen::Matrix4d P;
  for (int j = 0; j < 4; ++j) P.col(j) = x.segment<4>(4 * j);
  return 0.5 * (P + P.transpose());
}
}  // namespace detail

template <SpringSource Src = SpringSource::model>
struct FlightFootPlacement {
  static constexpr std::string_view name = "flight_foot_placement";
  using scalar = double;
  using inputs = typename detail::flight_inputs<Src>::type;
  using outputs = signals<sig::tau3, sig::ddq<3>, sig::torque_status>;
  static constexpr bool direct_feedthrough = true;
  using Params = FlightFootPlacementParams;
  using Robot = robots::SpringyDip<double>;
  using Vec3 = Eigen::Vector3d;
  using Vec5 = Eigen::Matrix<double, 5, 1>;
  struct state {};

  FlightFootPlacement(const Robot& robot, const Params& p) : robot_(robot), p_(p) {
    p_.validate();
    if (p_.target == Params::Target::stance_effort) {
      P_ = detail::stance_effort_gramian(p_);
      if (!P_.allFinite() || !(P_(0, 0) > 0.0))
        throw std::invalid_argument("stance plant (Y1, Y2) and gains: the closed loop should be stable");
    }
  }
  [[nodiscard]] const Eigen::Matrix4d& effort_gramian() const noexcept { return P_; }
  state initial_state() const { return {}; }

  // What the law sees and decides, for tests and logs.
  struct Solution {
    double tau3 = 0.0;       // N m
    Vec3 ddq = Vec3::Zero(); // predicted joint accelerations
    double cx = 0.0;         // m, CoM x - foot x
    double dcx = 0.0;        // m/s
    double cx_target = 0.0;  // m, cx*
    double H_c = 0.0;        // N m s, angular momentum about the CoM
    double vy_td = 0.0;      // m/s, predicted vertical CoM speed at touchdown
    Fault fault = Fault::none;
  };

  [[nodiscard]] Solution solve(const Vec3& qj, const Vec3& dqj, const Eigen::Vector4d& foot, double tau_s_in,
                               double u = 0.0) const {
    Solution r;
    if (const Fault bad = detail::input_faults(qj, dqj, foot, tau_s_in, u); any(bad)) {
      r.fault = bad;
      return r;
    }
    Vec5 q, v;
    q << foot(0), foot(1), qj;
    v << foot(2), foot(3), dqj;
    const double m = robot_.total_mass(), g = robot_.params().g;
    const Eigen::Matrix<double, 5, 5> H = robot_.mass_matrix(q);
    const Vec5 C = robot_.bias(q, v);
    const double tau_s = Src == SpringSource::model ? robot_.spring_force(qj(1), dqj(1)) : tau_s_in;
    Vec5 rhs0 = -C;
    rhs0(Robot::i2) += tau_s;
    Vec5 e3 = Vec5::Zero();
    e3(Robot::i3) = 1.0;
    const Vec5 a0 = robots::detail::floating_solve<double, 3>(H, rhs0);
    const Vec5 b = robots::detail::floating_solve<double, 3>(H, e3);
    // CoM relative to the foot and its rate; the CoM velocity is H(x..y, :) v / m (eq. 8).
    const Eigen::Vector2d c = robot_.com(q) - q.head<2>();
    const Eigen::Vector2d vc = H.topRows<2>() * v / m;
    r.cx = c(0);
    r.dcx = vc(0) - v(0);
    // Angular momentum about the foot point with absolute velocities is H(q1, :) v; about the
    // CoM it is that less the CoM's own m (c - p) x v_c.
    const double L_foot = H.row(Robot::i1).dot(v);
    r.H_c = L_foot - m * (c(0) * vc(1) - c(1) * vc(0));
    const double vy2 = vc(1) * vc(1) + 2.0 * g * std::max(foot(1), 0.0);
    r.vy_td = -std::max(std::sqrt(vy2), p_.vy_min);
    double target = 0.0;
    if (p_.target == Params::Target::zero_momentum) target = (m * c(1) * vc(0) - r.H_c) / (m * r.vy_td);
    if (p_.target == Params::Target::stance_effort) {
      const double t_td = (vc(1) + std::sqrt(vy2)) / g;  // foot height y_f + vy T - g T^2 / 2 = 0
      const double qa_td = qj(0) + qj(2) + (dqj(0) + dqj(2)) * t_td;
      const Eigen::Vector4d a(r.H_c - m * c(1) * vc(0), 0.0, -m * g * vc(0), qa_td - u);
      const Eigen::Vector4d bb(m * r.vy_td, -m * g, 0.0, 0.0);
      target = -bb.dot(P_ * a) / bb.dot(P_ * bb);
    }
    r.cx_target = std::clamp(target, -p_.cx_limit, p_.cx_limit);
    const double y = r.cx - r.cx_target;
    const double ydd = -p_.wn * p_.wn * y - 2.0 * p_.zeta * p_.wn * r.dcx;
    if (!(std::abs(b(0)) > 1e-9 * b.norm())) {
      r.fault = Fault::singular_configuration;
      return r;
    }
    // y'' = c_x'' - p_x'' with m c_x'' = H(x, :) v' + C(x) = 0 in flight: y'' = -(a0_x + b_x tau3).
    const double tau = -(ydd + a0(0)) / b(0);
    r.tau3 = std::clamp(tau, -p_.tau_max, p_.tau_max);
    const Vec5 a = a0 + b * r.tau3;
    r.ddq = a.tail<3>();
    if (!std::isfinite(r.tau3) || !r.ddq.allFinite()) {
      Solution z;
      z.fault = Fault::nonfinite_output;
      return z;
    }
    return r;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    double tau_s = 0.0;
    if constexpr (Src == SpringSource::signal) tau_s = get<sig::tau_s>(in);
    const Solution r = solve(get<sig::q<3>>(in), get<sig::dq<3>>(in), get<sig::foot>(in), tau_s, get<sig::u>(in));
    get<sig::tau3>(out) = r.tau3;
    get<sig::ddq<3>>(out) = r.ddq;
    get<sig::torque_status>(out) = r.fault;
  }

  [[nodiscard]] const Robot& robot() const noexcept { return robot_; }
  [[nodiscard]] const Params& params() const noexcept { return p_; }

 private:
  Robot robot_;
  Params p_;
  Eigen::Matrix4d P_ = Eigen::Matrix4d::Zero();
};

}  // namespace monopod::laws
