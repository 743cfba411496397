// Static balance points of the SDIP and the balance-plant coefficients there.
//
// A balance point for a given actuated-joint value qa is a rest configuration (dq = 0)
// with the CoM above the foot, cx = 0 (so L' = -m g cx = 0, eq. 4), and the leg spring
// holding the load: at rest eq. (3) row 2 reads C2 = tau_s = -K q2, i.e.
//   K q2 + g (m2 + m3) cos q1 = 0.
// (The hip torque that holds the torso, tau3 = C3, is whatever it needs to be.)
// Unknowns (q1, q2); qa fixes q3:   Angle::relative  qa = q3        (ICRA 2021),
//                                   Angle::absolute  qa = q1 + q3   (HOSM paper).
// Newton's method with the exact Jacobian: d(m cx)/dqj = H0j (eq. 8 differentiated at
// rest) and d(K q2 + g(m2+m3) cos q1)/dq1 = g H02, /dq2 = K.
//
// Plant coefficients at that point (Gamba & Featherstone, eqs. 11-15; docs/modeling.md "Robots"): with H the eq. (7) matrix,
//   D  = H01 H13 - H11 H03                                   (eq. 12)
//   qa = q3:       Y1 = H01 / D,          Y2 = H11 / (g D)    (eq. 14)
//   qa = q1 + q3:  Y1 = (H01 - H03) / D,  Y2 = (H11 - H13) / (g D)
//   Tc = sqrt(-Y2 / Y1)   [s]   (the zeros of qa' = Y1 L + Y2 L'' are at +-1/Tc)
//   Gv = -1 / (m g Y2)    [m/rad]  (eq. 15; then Y1 = 1/(m g Tc^2 Gv) holds identically)
// For qa = q3, Tc^2 = -H11 / (g H01) = H11 / (m g cy), the rigid toppling time constant.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/scalar.hpp>

namespace monopod::robots {

// Which joint variable the balance controller actuates / tracks.
enum class Angle {
  relative,  // qa = q3, the hip joint angle (ICRA 2021)
  absolute,  // qa = q1 + q3, the torso angle from +x (HOSM paper)
};

// Coefficients of the balance plant qa' = Y1 L + Y2 L'' (Fig. 2 of the ICRA paper).
template <class S>
struct PlantCoefficients {
  S Y1;  // [rad/(kg m^2)]  (qa' per unit L)
  S Y2;  // [rad s^2/(kg m^2)]
  S Tc;  // toppling time constant [s]
  S Gv;  // velocity gain (eq. 15) [m/rad]
};

// D (eq. 12), Y1 and Y2 (eq. 14, or the absolute-angle form) from the entries of the
// eq. (7) inertia matrix (joint 0 = x at the foot). The one place these formulas live: the
// static balance below and the running balance law (laws::plant_ys) both call it.
template <class S>
struct BalanceYs {
  S D, Y1, Y2;
};
template <class S>
[[nodiscard]] BalanceYs<S> balance_ys(const S& H01, const S& H03, const S& H11, const S& H13, const S& g,
                                      Angle angle) noexcept {
  BalanceYs<S> y;
  y.D = H01 * H13 - H11 * H03;
  if (angle == Angle::relative) {
    y.Y1 = H01 / y.D;
    y.Y2 = H11 / (g * y.D);
  } else {
    y.Y1 = (H01 - H03) / y.D;
    y.Y2 = (H11 - H13) / (g * y.D);
  }
  return y;
}

template <class S>
[[nodiscard]] PlantCoefficients<S> plant_coefficients(const S& H01, const S& H03,
                                                      const S& H11, const S& H13,
                                                      const S& m, const S& g, Angle angle) {
  using std::sqrt;
  const BalanceYs<S> y = balance_ys(H01, H03, H11, H13, g, angle);
  PlantCoefficients<S> out;
  out.Y1 = y.Y1;
  out.Y2 = y.Y2;
  out.Tc = sqrt(-out.Y2 / out.Y1);
  out.Gv = S(-1) / (m * g * out.Y2);
  return out;
}

// A balance point: q = (q1, q2, q3) [rad, m, rad] and the plant coefficients there.
template <class S>
struct BalancePoint {
  Eigen::Matrix<S, 3, 1> q;
  S Y1, Y2, Tc, Gv;
  bool converged;  // Newton step fell below the tolerance within max_iterations
  int iterations;
};

namespace detail {
inline std::string angle_name(Angle a) {
  return a == Angle::relative ? "relative, qa = q3" : "absolute, qa = q1 + q3";
}

[[noreturn]] inline void no_balance_point(double qa, Angle angle, const std::string& why) {
  throw std::invalid_argument("no balance point for qa = " + format_number(qa) + " rad (" +
                              angle_name(angle) + "): " + why);
}

// Rigid-leg balance angle q1 for a given q2 (closed form), the starting point of Newton.
// cx = 0 reads -M1 sin q1 + m3 c3 cos(q1 + q3) = 0 with M1 = m1 c1 + m2 a2 + m3 a3.
template <class S>
S rigid_q1(const SpringyDipParams<S>& p, const S& q2, const S& qa, Angle angle) {
  using std::asin;
  using std::atan2;
  using std::cos;
  using std::sin;
  const S M1 = p.m1 * p.c1 + p.m2 * (p.l1 + q2 + p.c2) + p.m3 * (p.l1 + p.l2 + q2);
  const S mc3 = p.m3 * p.c3;
  if (angle == Angle::relative) {
    // tan q1 = m3 c3 cos q3 / (M1 + m3 c3 sin q3); atan2 picks the upright root (cy > 0).
    return atan2(mc3 * cos(qa), M1 + mc3 * sin(qa));
  }
  const S s = mc3 * cos(qa) / M1;  // sin q1
  if (!(monopod::value_of(s) <= 1.0 && monopod::value_of(s) >= -1.0)) {
    no_balance_point(monopod::value_of(qa), angle,
                     "the torso's moment m3 c3 cos(qa) exceeds the leg's M1 = " +
                         format_number(monopod::value_of(M1)) + " kg m at every lean");
  }
  return asin(s);  // the root with the leg above the foot (cos q1 > 0)
}

template <class S>
Eigen::Matrix<S, 3, 1> make_q(const S& q1, const S& q2, const S& qa, Angle angle) {
  return {q1, q2, angle == Angle::relative ? qa : S(qa - q1)};
}

template <class S>
void fill_coefficients(BalancePoint<S>& bp, const Eigen::Matrix<S, 4, 4>& H, const S& m,
                       const S& g, Angle angle) {
  const auto pc = plant_coefficients<S>(H(0, 1), H(0, 3), H(1, 1), H(1, 3), m, g, angle);
  bp.Y1 = pc.Y1;
  bp.Y2 = pc.Y2;
  bp.Tc = pc.Tc;
  bp.Gv = pc.Gv;
}
}  // namespace detail

// Springy leg: solves for (q1, q2). Throws std::invalid_argument naming qa when no balance
// point exists (absolute angle with the torso's moment too large) or Newton leaves the
// finite numbers; returns converged = false if max_iterations is reached first.
template <class S>
[[nodiscard]] BalancePoint<S> balance_point(const SpringyDip<S>& robot, const S& qa,
                                            Angle angle, int max_iterations = 50,
                                            double step_tolerance = 1e-14) {
  using std::abs;
  using std::cos;
  const auto& p = robot.params();
  const S m = robot.total_mass();
  const S w23 = p.g * (p.m2 + p.m3);  // weight the spring carries at q1 = 0 [N]
  S q2 = -w23 / p.K;
  S q1 = detail::rigid_q1(p, q2, qa, angle);
  BalancePoint<S> bp{};
  bp.converged = false;
  bp.iterations = 0;
  const typename SpringyDip<S>::Vec3 rest = SpringyDip<S>::Vec3::Zero();
  for (int it = 1; it <= max_iterations; ++it) {
    bp.iterations = it;
    const auto q = detail::make_q(q1, q2, qa, angle);
    const auto fd = robot.fixed_dynamics(q, rest);
    const auto& H = fd.H;
    const S r1 = m * fd.cx;
    const S r2 = p.K * q2 + w23 * cos(q1);
    const S j11 = angle == Angle::relative ? H(0, 1) : S(H(0, 1) - H(0, 3));
    const S j12 = H(0, 2);
    const S j21 = p.g * H(0, 2);
    const S j22 = p.K;
    const S det = j11 * j22 - j12 * j21;
    const S d1 = (r1 * j22 - j12 * r2) / det;
    const S d2 = (j11 * r2 - j21 * r1) / det;
    q1 -= d1;
    q2 -= d2;
    if (!std::isfinite(monopod::value_of(q1)) || !std::isfinite(monopod::value_of(q2))) {
      detail::no_balance_point(monopod::value_of(qa), angle, "Newton diverged");
    }
    if (std::abs(monopod::value_of(d1)) <= step_tolerance &&
        std::abs(monopod::value_of(d2)) <= step_tolerance) {
      bp.converged = true;
      break;
    }
  }
  bp.q = detail::make_q(q1, q2, qa, angle);
  detail::fill_coefficients(bp, robot.fixed_dynamics(bp.q, rest).H, m, p.g, angle);
  return bp;
}

// Rigid leg: q2 is the locked value, only q1 is solved (cx = 0); the spring equation is
// replaced by the lock's constraint force. q in the result is (q1, q2_locked, q3).
template <class S>
[[nodiscard]] BalancePoint<S> balance_point(const RigidDip<S>& robot, const S& qa,
                                            Angle angle, int max_iterations = 50,
                                            double step_tolerance = 1e-14) {
  const auto& springy = robot.springy();
  const auto& p = springy.params();
  const S m = springy.total_mass();
  const S q2 = robot.q2_locked();
  BalancePoint<S> bp{};
  // The closed form is exact here (q2 known); one Newton check keeps the reporting uniform.
  S q1 = detail::rigid_q1(p, q2, qa, angle);
  bp.converged = false;
  bp.iterations = 0;
  const typename SpringyDip<S>::Vec3 rest = SpringyDip<S>::Vec3::Zero();
  for (int it = 1; it <= max_iterations; ++it) {
    bp.iterations = it;
    const auto q = detail::make_q(q1, q2, qa, angle);
    const auto fd = springy.fixed_dynamics(q, rest);
    const auto& H = fd.H;
    const S r1 = m * fd.cx;
    const S j11 = angle == Angle::relative ? H(0, 1) : S(H(0, 1) - H(0, 3));
    const S d1 = r1 / j11;
    q1 -= d1;
    if (!std::isfinite(monopod::value_of(q1))) {
      detail::no_balance_point(monopod::value_of(qa), angle, "Newton diverged");
    }
    if (std::abs(monopod::value_of(d1)) <= step_tolerance) {
      bp.converged = true;
      break;
    }
  }
  bp.q = detail::make_q(q1, q2, qa, angle);
  detail::fill_coefficients(bp, springy.fixed_dynamics(bp.q, rest).H, m, p.g, angle);
  return bp;
}

}  // namespace monopod::robots
