// Esdirk32: an explicit-first-stage, singly diagonally implicit Runge-Kutta pair of order 3
// with an embedded order-2 solution, 4 stages, L-stable and stiffly accurate: ESDIRK3(2)4L[2]SA,
// the implicit part of ARK3(2)4L[2]SA in C. A. Kennedy & M. H. Carpenter, "Additive Runge-Kutta
// schemes for convection-diffusion-reaction equations", Appl. Numer. Math. 44 (2003) 139-181,
// Table 3 (the implicit tableau). For stiff systems such as the compliant ground contact, where
// the trapezoidal rule (order 2) is held to short steps by its accuracy.
//
// Tableau (gamma = 1767732205903/4055673282236 = 0.4358665215...):
//     c      | A
//     0      | 0
//     2 gamma| gamma                     gamma
//     3/5    | 2746238789719/10658868560708  -640167445237/6845629431997  gamma
//     1      | 1471266399579/7840856788654  -4482444167858/7529755066697  11266239266428/11593286722821  gamma
//     b      = the last row (stiffly accurate: x1 is the last stage)
//     bhat   = 2756255671327/12835298489170  -10771552573575/22201958757719
//              9247589265047/10645013368117   2193209047091/5459859503100
// Order conditions (tests/integrators): b satisfies those of order 3, bhat those of order 2;
// stage order 2 (sum_j a_ij c_j = c_i^2 / 2). Stability function R(z) = 1 + z b^T (I - z A)^-1 1,
// R(-inf) = 0 (L-stable).
//
// Each implicit stage i = 2, 3, 4 solves  z_i = s_i + h gamma f(t + c_i h, z_i),
// s_i = x + h sum_{j<i} a_ij k_j,  by simplified Newton with the one iteration matrix
// M = I - h gamma J (the same for every stage), factored once per h with PartialPivLU and kept
// while h and J stay (as ImplicitTrapezoidal, trapezoidal.hpp: the same Jacobian policy,
// stopping rule, LU reuse and even division of intervals). The stage derivative is taken from
// the stage equation, k_i = (z_i - s_i) / (h gamma), not from another evaluation of f (stable for
// stiff components, HNW II, IV.8); f(t1, x1) is evaluated once at the end for the next step and
// the step record. Newton's start for stage i: the last step's cubic Hermite extrapolated to
// t + c_i h when the step continues it (TrapezoidalOptions::extrapolate_predictor), else
// s_i + h gamma k_{i-1}.
//
// Local error: le = M^-1 h sum_j (b_j - bhat_j) k_j (the embedded difference, filtered as the
// trapezoidal rule's estimate is: Shampine's filter, HNW II, IV.8 (8.20)). Accept when its
// weighted RMS <= 1; h_new = h clamp(0.9 err^(-1/3), 0.2, 5) (embedded order 2), h kept when
// the ratio is in [1, 1.2] (the factored matrix stays), no growth right after a rejection, a
// failed Newton solve halves h.
//
// Dense output: the step's cubic Hermite interpolant through (x0, f0), (x1, f1) (StepRecord),
// O(h^4): as accurate as the order-3 step. Sizes: state N (compile-time), scalar S; seconds.
// No allocation; bounded loops.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/LU>

#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/stepper.hpp>
#include <monopod/integrators/trapezoidal.hpp>

namespace monopod::integrators {

struct Esdirk32Tableau {
  static constexpr int stages = 4;
  static constexpr int order = 3;
  static constexpr int embedded_order = 2;
  static constexpr double gamma = 1767732205903.0 / 4055673282236.0;
  static constexpr double c[stages] = {0.0, 2.0 * gamma, 3.0 / 5.0, 1.0};
  static constexpr double a[stages][stages] = {
      {0.0, 0.0, 0.0, 0.0},
      {gamma, gamma, 0.0, 0.0},
      {2746238789719.0 / 10658868560708.0, -640167445237.0 / 6845629431997.0, gamma, 0.0},
      {1471266399579.0 / 7840856788654.0, -4482444167858.0 / 7529755066697.0,
       11266239266428.0 / 11593286722821.0, gamma}};
  static constexpr double b[stages] = {a[3][0], a[3][1], a[3][2], a[3][3]};
  static constexpr double bhat[stages] = {2756255671327.0 / 12835298489170.0, -10771552573575.0 / 22201958757719.0,
                                          9247589265047.0 / 10645013368117.0, 2193209047091.0 / 5459859503100.0};
};

// The Newton options are the trapezoidal rule's (TrapezoidalOptions).
template <int N, class S = double>
class Esdirk32 {
 public:
  using tableau = Esdirk32Tableau;
  static constexpr int order = tableau::order;
  static constexpr int embedded_order = tableau::embedded_order;
  static constexpr int stages = tableau::stages;
  static constexpr int size = N;
  static constexpr bool adaptive = true;
  using scalar = S;
  using vector = Eigen::Matrix<S, N, 1>;
  using matrix = Eigen::Matrix<S, N, N>;

  static constexpr double safety = 0.9, fac_min = 0.2, fac_max = 5.0;
  static constexpr double hold_low = 1.0, hold_high = 1.2;
  static constexpr int max_even_steps = 64;

  explicit Esdirk32(AdaptiveOptions options = {}, TrapezoidalOptions newton = {}) : opts_{options}, nopts_{newton} {
    opts_.validate();
    nopts_.validate();
    detail::check_size<N, S>();
    h_ = S(opts_.h_initial);
    using std::max;
    using std::min;
    using std::sqrt;
    const double eps = std::numeric_limits<double>::epsilon();
    kappa_ = S(max(10.0 * eps / opts_.rtol, min(0.03, sqrt(opts_.rtol))));
    for (auto& k : k_) k.setZero();
  }

  // One ACCEPTED adaptive step from (t, x), never past t_limit (>= t). On failure (t, x) are
  // unchanged.
  template <class F>
  StepStatus step(F& f, S& t, vector& x, S t_limit) {
    detail::check_system<F, N, S>();
    if (!(t_limit >= t)) return StepStatus::step_size_underflow;
    if (t_limit == t) return StepStatus::ok;
    if (!derivative_at(f, t, x)) return StepStatus::nonfinite_state;

    S h = h_;
    bool rejected_before = false;
    for (int trial = 0;; ++trial) {
      const S remaining = t_limit - t;
      S h_try = h;
      bool clipped = false;
      if (S(1.01) * h >= remaining && remaining <= S(opts_.h_max)) {
        h_try = remaining;
        clipped = true;
      } else if (nopts_.divide_evenly && remaining <= S(max_even_steps) * h) {
        using std::ceil;
        const S n = ceil(remaining / (S(1.01) * h));
        h_try = remaining / n;
        clipped = h_try < h;
      }
      if (t + h_try == t) return StepStatus::step_size_underflow;

      const bool solved = solve(f, t, x, h_try);
      S err(0);
      bool ok = solved && estimate_error(h_try, x, err);
      if (solved && !ok) err = S(std::numeric_limits<double>::infinity());
      if (ok && err <= S(1)) {
        const S t_new = clipped && h_try == remaining ? t_limit : t + h_try;
        f(t_new, x1_, f1_);
        ++stats_.rhs_evals;
        if (f1_.allFinite()) {
          accept(t, x, t_new);
          using std::cbrt;
          using std::max;
          using std::min;
          const S fac_raw = err > S(0) ? S(safety) / cbrt(err) : S(fac_max);
          S fac = std::clamp(fac_raw, S(fac_min), rejected_before ? S(1) : S(fac_max));
          if (fac >= S(hold_low) && fac <= S(hold_high)) fac = S(1);
          S h_next = h_try * fac;
          if (clipped && h_try < h) h_next = max(h_next, min(h, h_try * fac_raw));
          h_ = std::clamp(h_next, S(opts_.h_min), S(opts_.h_max));
          return StepStatus::ok;
        }
        ok = false;
        err = S(std::numeric_limits<double>::infinity());
      }

      ++stats_.rejected;
      rejected_before = true;
      const bool newton_trouble = !solved;
      if (trial + 1 > opts_.max_rejections) {
        h_ = std::max(h_try * S(fac_min), S(opts_.h_min));
        return newton_trouble ? StepStatus::newton_failed : StepStatus::too_many_rejections;
      }
      using std::cbrt;
      using std::isfinite;
      using std::max;
      if (newton_trouble || !isfinite(err)) {
        h = h_try * S(0.5);
      } else {
        h = h_try * max(S(fac_min), S(safety) / cbrt(err));
      }
      if (h < S(opts_.h_min)) {
        h_ = S(opts_.h_min);
        return newton_trouble ? StepStatus::newton_failed : StepStatus::step_size_underflow;
      }
    }
  }

  template <class F>
  StepStatus advance_to(F& f, S& t, vector& x, S t_end) {
    detail::check_system<F, N, S>();
    return detail::advance_by_steps(*this, f, t, x, t_end);
  }

  // Advance (t, x) by exactly h with no error control (order tests). newton_failed leaves
  // (t, x) as they were.
  template <class F>
  StepStatus step_fixed(F& f, S& t, vector& x, S h) {
    detail::check_system<F, N, S>();
    if (h == S(0)) return StepStatus::ok;
    if (!(h > S(0))) return StepStatus::step_size_underflow;
    if (!derivative_at(f, t, x)) return StepStatus::nonfinite_state;
    if (!solve(f, t, x, h)) {
      ++stats_.rejected;
      return StepStatus::newton_failed;
    }
    f(t + h, x1_, f1_);
    ++stats_.rhs_evals;
    if (!f1_.allFinite()) return StepStatus::nonfinite_state;
    accept(t, x, t + h);
    return StepStatus::ok;
  }

  [[nodiscard]] S suggested_step() const noexcept { return h_; }
  // Forget the cached derivative (f may have jumped); keep J, the factorisation and h.
  void reset() noexcept {
    cache_valid_ = false;
    jac_fresh_ = false;
    eta_prev_ = S(1);
  }
  void invalidate_jacobian() noexcept {
    reset();
    jac_valid_ = false;
    lu_valid_ = false;
  }
  [[nodiscard]] const StepStats& stats() const noexcept { return stats_; }
  void reset_stats() noexcept { stats_ = {}; }
  [[nodiscard]] const StepRecord<N, S>& last_step() const noexcept { return record_; }
  [[nodiscard]] const AdaptiveOptions& options() const noexcept { return opts_; }
  [[nodiscard]] const TrapezoidalOptions& newton_options() const noexcept { return nopts_; }

 private:
  template <class F>
  bool derivative_at(F& f, S t, const vector& x) {
    if (!(cache_valid_ && t == cache_t_ && x == cache_x_)) {
      f(t, x, f0_);
      ++stats_.rhs_evals;
      cache_valid_ = false;
      if (!f0_.allFinite()) return false;
      cache_valid_ = true;
      cache_t_ = t;
      cache_x_ = x;
    }
    return true;
  }

  template <class F>
  void evaluate_jacobian(F& f, S t, const vector& x) {
    if constexpr (HasJacobian<F, N, S>) {
      f.jacobian(t, x, J_);
    } else {
      using std::max;
      using std::sqrt;
      const S eps = S(std::numeric_limits<S>::epsilon());
      xj_ = x;
      for (int j = 0; j < N; ++j) {
        const S xj = x[j];
        S d = sqrt(eps * max(S(1e-5), xj * xj));
        xj_[j] = xj + d;
        d = xj_[j] - xj;
        f(t, xj_, fj_);
        ++stats_.rhs_evals;
        J_.col(j) = (fj_ - f0_) / d;
        xj_[j] = xj;
      }
    }
    ++stats_.jacobian_evals;
    jac_valid_ = true;
    jac_fresh_ = true;
    lu_valid_ = false;
  }

  [[nodiscard]] bool lu_fits(S h) const {
    using std::abs;
    return h == h_lu_ || abs(h - h_lu_) <= S(nopts_.lu_reuse_ratio) * h_lu_;
  }

  bool factor(S h) {
    M_ = matrix::Identity() - (h * S(tableau::gamma)) * J_;
    if (!M_.allFinite()) return false;
    lu_.compute(M_);
    ++stats_.lu_factorizations;
    lu_valid_ = true;
    h_lu_ = h;
    return true;
  }

  // The stages over [t, t + h] (k_[0] = f0_ = f(t, x)); x1_ the last stage. With a stale J
  // that fails, J is refreshed at (t, x) and the stages tried once more.
  template <class F>
  bool solve(F& f, S t, const vector& x, S h) {
    if (!jac_valid_) evaluate_jacobian(f, t, x);
    for (int pass = 0; pass < 2; ++pass) {
      if (!lu_valid_ || !lu_fits(h)) {
        if (!factor(h)) {
          if (jac_fresh_) return false;
          evaluate_jacobian(f, t, x);
          continue;
        }
      }
      if (stages_from(f, t, x, h)) return true;
      if (jac_fresh_) return false;
      evaluate_jacobian(f, t, x);
    }
    return false;
  }

  template <class F>
  bool stages_from(F& f, S t, const vector& x, S h) {
    k_[0] = f0_;
    const S hg = h * S(tableau::gamma);
    const bool continues = nopts_.extrapolate_predictor && record_.valid && record_.t1 == t &&
                           record_.t1 > record_.t0 && record_.x1 == x;
    for (int i = 1; i < stages; ++i) {
      s_ = x;
      for (int j = 0; j < i; ++j) s_ += (h * S(tableau::a[i][j])) * k_[static_cast<std::size_t>(j)];
      const S ti = t + S(tableau::c[i]) * h;
      if (continues) {
        // The last step's cubic Hermite at ti, as an increment from x (h00 + h01 = 1).
        const S hp = record_.t1 - record_.t0;
        const S th = (ti - record_.t0) / hp, om = S(1) - th;
        const S h01m1 = th * th * (S(3) - S(2) * th) - S(1), h10 = th * om * om, h11 = -th * th * om;
        z_ = x + h01m1 * (record_.x1 - record_.x0) + (hp * h10) * record_.f0 + (hp * h11) * record_.f1;
      } else {
        z_ = s_ + hg * k_[static_cast<std::size_t>(i - 1)];
      }
      if (!z_.allFinite()) z_ = s_ + hg * k_[static_cast<std::size_t>(i - 1)];
      if (!newton(f, ti, x, hg)) return false;
      k_[static_cast<std::size_t>(i)] = (z_ - s_) / hg;
      if (!k_[static_cast<std::size_t>(i)].allFinite()) return false;
    }
    x1_ = z_;
    return x1_.allFinite();
  }

  // Simplified Newton for z_ = s_ + hg f(ti, z_), the trapezoidal rule's stopping rule.
  template <class F>
  bool newton(F& f, S ti, const vector& x, S hg) {
    using std::max;
    using std::pow;
    const S eps = S(std::numeric_limits<S>::epsilon());
    S eta = pow(max(eta_prev_, eps), S(0.8));
    S norm_prev(0);
    const int kmax = nopts_.newton_max_iterations;
    for (int k = 0; k < kmax; ++k) {
      f(ti, z_, fz_);
      ++stats_.rhs_evals;
      ++stats_.newton_iterations;
      if (!fz_.allFinite()) return false;
      res_ = z_ - s_ - hg * fz_;
      dz_ = lu_.solve(-res_);
      z_ += dz_;
      if (!z_.allFinite()) return false;
      const S norm = detail::weighted_rms<N, S>(dz_, x, z_, S(opts_.atol), S(opts_.rtol));
      const S floor = S(16) * eps / S(opts_.rtol);
      bool converged = norm <= floor;
      if (!converged && k > 0) {
        const S theta = norm / norm_prev;
        if (!(theta < S(0.99))) return false;
        eta = theta / (S(1) - theta);
      }
      converged = converged || eta * norm <= kappa_;
      if (!converged && k > 0 && pow(norm / norm_prev, S(kmax - 1 - k)) * eta * norm > max(kappa_, floor))
        return false;
      if (converged) {
        eta_prev_ = eta;
        if (k >= 3 && !jac_fresh_) jac_valid_ = false;
        return true;
      }
      norm_prev = norm;
    }
    return false;
  }

  bool estimate_error(S h, const vector& x, S& err) {
    res_.setZero();
    for (int j = 0; j < stages; ++j) {
      const double e = tableau::b[j] - tableau::bhat[j];
      res_ += (h * S(e)) * k_[static_cast<std::size_t>(j)];
    }
    le_ = lu_.solve(res_);
    err = detail::weighted_rms<N, S>(le_, x, x1_, S(opts_.atol), S(opts_.rtol));
    using std::isfinite;
    return isfinite(err);
  }

  void accept(S& t, vector& x, S t_new) {
    record_.t0 = t;
    record_.x0 = x;
    record_.f0 = f0_;
    record_.t1 = t_new;
    record_.x1 = x1_;
    record_.f1 = f1_;
    record_.valid = true;
    f0_ = f1_;
    cache_valid_ = true;
    cache_t_ = t_new;
    cache_x_ = x1_;
    x = x1_;
    t = t_new;
    jac_fresh_ = false;
    ++stats_.accepted;
  }

  AdaptiveOptions opts_;
  TrapezoidalOptions nopts_;
  S h_{0};
  S kappa_{1e-3};
  S eta_prev_{1};
  matrix J_ = matrix::Zero(), M_ = matrix::Identity();
  Eigen::PartialPivLU<matrix> lu_{matrix::Identity().eval()};
  S h_lu_{0};
  bool jac_valid_ = false, jac_fresh_ = false, lu_valid_ = false;
  std::array<vector, stages> k_{};
  vector f0_ = vector::Zero(), f1_ = vector::Zero(), x1_ = vector::Zero();
  vector s_ = vector::Zero(), z_ = vector::Zero(), fz_ = vector::Zero(), dz_ = vector::Zero();
  vector res_ = vector::Zero(), le_ = vector::Zero(), xj_ = vector::Zero(), fj_ = vector::Zero();
  bool cache_valid_ = false;
  S cache_t_{0};
  vector cache_x_ = vector::Zero();
  StepRecord<N, S> record_{};
  StepStats stats_{};
};

}  // namespace monopod::integrators
