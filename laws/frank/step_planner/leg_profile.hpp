// SlipLegProfile: the stance leg-length trajectory of the active SLIP (Terry, Piovan & Byl,
// eq. 1 and Section III.B; Piovan & Byl's two-element actuation) for a plan (La0, t_s),
// with its four time derivatives (HOPFL's reference and feedforward jounce), its take-off
// time and the SLIP leg angle along it by the perturbation series (laws/frank/step_planner/slip_series.hpp).
//
// With the SLIP's nonlinear leg terms cancelled (the L_nl of eq. 13) the leg obeys
//     L'' = -omega^2 (L - l0 - L_lin(t)),   L(0) = l0,  L'(0) = Ltd (after the touchdown impact)
// and L_lin (eq. 13's piecewise linear part) is, with tau the time since touchdown:
//     from 0 at sign(La0) v_max until |L_lin| = |La0| or tau = t_s;  held to t_s;
//     then at +v_max until L_lin = La_max;  then held.
// On each of these (up to 4) pieces L_lin'' = 0, so exactly
//     L = l0 + L_lin + A cos(omega s) + B sin(omega s),   s the time into the piece,
// which is the form r + a cos(omega s + beta) + v s the series expects (r = l0 + L_lin at the
// piece's start, v its slope). L, L' and L'' are continuous; L''' jumps by omega^2 times the
// slope change at a corner (HOPFL's error dynamics take the step; docs/modeling.md).
// Take-off: the first tau > 0 where L rises through l0 (FRANK's leg reaching its stop).
//
// A plain value type (no allocation, bounded loops), used by the step-length planner and by
// PlannedLegReference (laws/frank/step_planner/planner.hpp). theta here is the SLIP angle with the
// hip law's constant input u~ (eq. 20): theta'' = theta''_SLIP + u~.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

#include <monopod/laws/frank/step_planner/params.hpp>
#include <monopod/laws/frank/step_planner/slip_series.hpp>

namespace monopod::laws {

struct SlipPlan {
  double La0 = 0.02;      // m
  double ts = 0.08;       // s
  double u_tilde = 0.0;   // rad/s^2
};

class SlipLegProfile {
 public:
  static constexpr int max_pieces = 4;
  struct Piece {
    double t0 = 0, Llin0 = 0, slope = 0, A = 0, B = 0;
  };

  SlipLegProfile() = default;
  SlipLegProfile(double l0, const SlipProfileParams& p, double Ltd, const SlipPlan& plan) { build(l0, p, Ltd, plan); }

  void build(double l0, const SlipProfileParams& p, double Ltd, const SlipPlan& plan) {
    l0_ = l0;
    w_ = p.omega;
    n_ = 0;
    double t = 0, Llin = 0, L = l0, dL = Ltd;
    const auto add = [&](double slope, double duration) {
      Piece& q = pieces_[static_cast<std::size_t>(n_++)];
      q.t0 = t;
      q.Llin0 = Llin;
      q.slope = slope;
      q.A = L - l0 - Llin;
      q.B = (dL - slope) / w_;
      if (!std::isfinite(duration)) return;
      const double c = std::cos(w_ * duration), s = std::sin(w_ * duration);
      t += duration;
      Llin += slope * duration;
      L = l0 + Llin + q.A * c + q.B * s;
      dL = slope + w_ * (-q.A * s + q.B * c);
    };
    const double sgn = plan.La0 >= 0 ? 1.0 : -1.0;
    const double ts = std::max(plan.ts, 0.0);
    const double d1 = std::min(std::abs(plan.La0) / p.v_max, ts);
    if (d1 > 0) add(sgn * p.v_max, d1);
    if (ts > t) add(0.0, ts - t);
    if (Llin < p.La_max) add(p.v_max, (p.La_max - Llin) / p.v_max);
    add(0.0, INFINITY);
  }

  int pieces() const noexcept { return n_; }
  const Piece& piece(int i) const { return pieces_[static_cast<std::size_t>(i)]; }
  int piece_at(double tau) const {
    int i = 0;
    while (i + 1 < n_ && tau >= pieces_[static_cast<std::size_t>(i + 1)].t0) ++i;
    return i;
  }

  // (L, L', L'', L''', L'''') at tau since touchdown.
  Eigen::Matrix<double, 5, 1> at(double tau) const {
    const Piece& q = pieces_[static_cast<std::size_t>(piece_at(tau))];
    const double s = tau - q.t0;
    const double c = std::cos(w_ * s), sn = std::sin(w_ * s);
    const double h = q.A * c + q.B * sn, dh = w_ * (-q.A * sn + q.B * c);
    Eigen::Matrix<double, 5, 1> r;
    r << l0_ + q.Llin0 + q.slope * s + h, q.slope + dh, -w_ * w_ * h, -w_ * w_ * dh, w_ * w_ * w_ * w_ * h;
    return r;
  }
  double length(double tau) const { return at(tau)(0); }
  // L_lin(tau), the piecewise linear part of eq. (13) (the active SLIP's actuator travel
  // without its L_nl: robots::ActiveSlip::slip_input).
  double linear_part(double tau) const {
    const Piece& q = pieces_[static_cast<std::size_t>(piece_at(tau))];
    return q.Llin0 + q.slope * (tau - q.t0);
  }

  // The take-off time: the first tau in (0, t_max] where L rises through l0 (NaN: none).
  // Scan at 8 ms for the first bracket, then safeguarded Newton on L - l0 inside it (L' from
  // the same closed form; a step that leaves the bracket bisects instead), at most 60
  // iterations, to a step below 1e-15 s or a bracket below 1e-14 s: the root to round-off
  // (the bisection this replaces took 36 halvings to 1e-13 s; this takes about 5 evaluations).
  double takeoff_time(double t_max = 0.5) const {
    constexpr double dt = 0.008;
    double ta = 1e-4, ga = length(ta) - l0_;
    for (double tb = ta + dt; tb <= t_max + 1e-12; tb += dt) {
      const double gb = length(tb) - l0_;
      if (ga < 0 && gb >= 0) return refine_root(ta, tb);
      ta = tb;
      ga = gb;
    }
    return NAN;
  }
  // The same scan with 36 halvings of the bracket (1e-13 s) instead: the reference the Newton
  // refinement is benchmarked against (bench/bench_frank_planner.cpp).
  double takeoff_time_bisection(double t_max = 0.5) const {
    constexpr double dt = 0.008;
    double ta = 1e-4, ga = length(ta) - l0_;
    for (double tb = ta + dt; tb <= t_max + 1e-12; tb += dt) {
      const double gb = length(tb) - l0_;
      if (ga < 0 && gb >= 0) {
        for (int k = 0; k < 36; ++k) {
          const double tm = 0.5 * (ta + tb);
          (length(tm) - l0_ < 0 ? ta : tb) = tm;
        }
        return 0.5 * (ta + tb);
      }
      ta = tb;
      ga = gb;
    }
    return NAN;
  }
  // The root of L - l0 in [ta, tb] with L(ta) < l0 <= L(tb).
  double refine_root(double ta, double tb) const {
    double x = tb;
    for (int k = 0; k < 60; ++k) {
      const auto r = at(x);
      const double gx = r(0) - l0_;
      if (gx == 0) return x;
      (gx < 0 ? ta : tb) = x;
      double xn = r(1) > 0 ? x - gx / r(1) : NAN;
      if (!(xn > ta && xn < tb)) xn = 0.5 * (ta + tb);
      const double step = std::abs(xn - x);
      x = xn;
      if (step < 1e-15 || tb - ta < 1e-14) break;
    }
    return x;
  }

  // The SLIP angle along the profile (eq. 12 per piece, eq. 20's u~ carried through the
  // series): from (theta0, theta0') at touchdown. Fills `series` for pieces [0, upto].
  template <int N>
  void angle_series(double theta0, double dtheta0, double u_tilde, double g, int upto,
                    std::array<SlipSeries<N>, max_pieces>& series) const {
    double th = theta0, dth = dtheta0;
    for (int i = 0; i <= upto && i < n_; ++i) {
      const Piece& q = pieces_[static_cast<std::size_t>(i)];
      typename SlipSeries<N>::Input in;
      in.r = l0_ + q.Llin0;
      in.a = std::hypot(q.A, q.B);
      in.beta = std::atan2(-q.B, q.A);
      in.w = w_;
      in.v = q.slope;
      in.g = g;
      in.u_tilde = u_tilde;
      const double L = l0_ + q.Llin0 + q.A, dL = q.slope + w_ * q.B;
      in.u0 = L * th;
      in.du0 = dL * th + L * dth;
      series[static_cast<std::size_t>(i)].compute(in);
      if (i + 1 < n_ && i < upto) series[static_cast<std::size_t>(i)].angle(pieces_[static_cast<std::size_t>(i + 1)].t0 - q.t0, th, dth);
    }
  }
  template <int N>
  void angle(const std::array<SlipSeries<N>, max_pieces>& series, double tau, double& theta, double& dtheta) const {
    const int i = piece_at(tau);
    series[static_cast<std::size_t>(i)].angle(tau - pieces_[static_cast<std::size_t>(i)].t0, theta, dtheta);
  }

 private:
  double l0_ = 0.543, w_ = 17.7;
  int n_ = 0;
  std::array<Piece, max_pieces> pieces_{};
};

}  // namespace monopod::laws
