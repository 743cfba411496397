// ImplicitTrapezoidal: the trapezoidal rule (Crank-Nicolson), order 2, A-stable, for stiff
// systems such as the compliant ground contact (Kn = 8.5e6 N/m^1.5). It plays the role of
// MATLAB's ode23t, which the Gamba & Featherstone papers used at rtol 1e-6.
//
//     x1 = x0 + h/2 (f(t0, x0) + f(t1, x1)),   t1 = t0 + h.
//
// Tableau (as a 2-stage Lobatto IIIA method):  0 | 0 0;  1 | 1/2 1/2;  b = 1/2 1/2.
//
// Newton: simplified Newton on G(x1) = x1 - x0 - h/2 (f0 + f(t1, x1)) with the iteration
// matrix M = I - (h/2) J, factored once with PartialPivLU<Matrix<S,N,N>> and reused while h
// and J stay the same. J = df/dx comes from f.jacobian(t, x, J) when the system has that
// member (detected by the HasJacobian concept), else from forward differences with
// increments sqrt(eps * max(1e-5, x_j^2)) (as in Hairer's RADAU5). J is kept across steps and
// re-evaluated when Newton fails with a stale J (MATLAB ode15s/ode23t policy), at the start
// of the step after a solve that needed 4 or more iterations with a stale J, after reset(),
// and on the first step.
//   Predictor: when the step continues the last accepted step (x is its end point, also
//   across a reset() that kept x), that step's cubic Hermite interpolant extrapolated to
//   t0 + h (TrapezoidalOptions::extrapolate_predictor); else x1^0 = x0 + h M^-1 f0 (one
//   linearly implicit step: stable and already of order 2 for autonomous f with exact J,
//   so Newton usually stops after one or two iterations even for h |lambda| >> 1).
//   Stopping rule (HNW II, IV.8 (8.10)-(8.12)): with the rate theta_k = |dx_k| / |dx_{k-1}|
//   and eta_k = theta_k / (1 - theta_k) (eta_0 = max(eta of the last solve, eps)^0.8), stop
//   when eta_k |dx_k| <= kappa, kappa = max(10 eps / rtol, min(0.03, sqrt(rtol))), in the
//   weighted RMS norm of step_status.hpp; fail when theta_k >= 0.99, when the predicted
//   final correction theta^(kmax-k)/(1-theta)|dx_k| exceeds kappa, or after
//   newton_max_iterations iterations; a correction at the rounding floor (weighted norm
//   <= 16 eps / rtol) also counts as converged. Finally f1 = f(t1, x1) is evaluated at the converged
//   x1 (not taken from the formula), so the next step starts from a true derivative.
//
// Local error estimate (adaptive step() only): Simpson's rule minus the trapezoidal rule on
// the step's cubic Hermite interpolant. With xm = (x0 + x1)/2 + h/8 (f0 - f1) and
// fm = f(t0 + h/2, xm),  le = (2h/3) (fm - (f0 + f1)/2) = -h^3/12 x''' + O(h^4), which is
// the trapezoidal rule's leading local error. It needs no step history (so it works right
// after reset(), e.g. at every zero-order-hold controller tick) at one extra evaluation
// of f. For stiff components the raw estimate is too large by about |h lambda|; it is
// filtered as M^-1 le (Shampine's filter; HNW II, IV.8 (8.20)), which leaves non-stiff
// components unchanged to O(h). Accept when its weighted RMS <= 1; h_new = h * clamp(0.9
// err^(-1/3), 0.2, 5), with h kept when the ratio is in [1, 1.2] so M need not be refactored
// (as RADAU5), and no growth right after a rejection. A failed Newton solve halves h.
// A step that would leave more than one step before t_limit is shortened to divide the
// rest evenly (h = remaining / ceil(remaining / 1.01 h), TrapezoidalOptions::divide_evenly):
// the interval ends without a short last step, and h repeats from step to step and from
// one call's t_limit to the next (a closed loop's controller ticks), so M is factored again
// only when the error control changes h. M factored for h_lu serves a step of h while
// |h - h_lu| <= lu_reuse_ratio h_lu (default: the rounding of remaining / n).
//
// API difference from Rk4: the fixed-h step is step_fixed(f, t, x, h) and step(f, t, x,
// t_limit) is adaptive, exactly as in the embedded RK pairs (the two share one signature,
// so they cannot both be called step). On a Newton failure step_fixed covers [t, t + h]
// with halved sub-steps (at most max_substep_halvings halvings) before it gives up.
//
// Sizes: state N (compile-time), scalar S; times in seconds. All buffers are members.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>

#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/stepper.hpp>

namespace monopod::integrators {

struct TrapezoidalOptions {
  int newton_max_iterations = 7;  // per solve (RADAU5's default)
  int max_substep_halvings = 10;  // step_fixed: smallest sub-step is h / 2^10
  // The iteration matrix I - (h_lu/2) J factored for h_lu is reused for a step of h while
  // |h - h_lu| <= lu_reuse_ratio * h_lu: simplified Newton with a slightly wrong h, which
  // converges to the same x1, at a rate of about |h - h_lu| / h_lu per iteration on the
  // stiff components. The default accepts the rounding differences of evenly divided
  // intervals (remaining / n from step to step); 0 refactors whenever h changes.
  double lu_reuse_ratio = 1e-6;
  // step(): a step that would leave more than one step to t_limit is shortened so that
  // the remaining interval is divided into equal steps (h = remaining / ceil(remaining /
  // h)): no short last step before t_limit, and the same h from step to step (and from
  // one controller tick to the next), so the factored matrix is reused.
  bool divide_evenly = true;
  // Newton's starting point when the step continues the last accepted one (x is its end
  // point): that step's cubic Hermite interpolant extrapolated to t + h (O(h^4) for smooth
  // solutions, as RADAU5 extrapolates its collocation polynomial). Otherwise, and with
  // false, the linearly implicit step x + h M^-1 f0.
  bool extrapolate_predictor = true;

  void validate() const {
    if (newton_max_iterations < 1)
      throw std::invalid_argument("newton_max_iterations = " +
                                  std::to_string(newton_max_iterations) + ", should be >= 1");
    if (max_substep_halvings < 0 || max_substep_halvings > 30)
      throw std::invalid_argument("max_substep_halvings = " +
                                  std::to_string(max_substep_halvings) +
                                  ", should be in [0, 30]");
    if (!(lu_reuse_ratio >= 0.0 && lu_reuse_ratio <= 0.5))
      throw std::invalid_argument("lu_reuse_ratio = " + std::to_string(lu_reuse_ratio) +
                                  ", should be in [0, 0.5]");
  }
};

template <int N, class S = double>
class ImplicitTrapezoidal {
 public:
  static constexpr int order = 2;
  static constexpr int size = N;
  static constexpr bool adaptive = true;
  using scalar = S;
  using vector = Eigen::Matrix<S, N, 1>;
  using matrix = Eigen::Matrix<S, N, N>;

  static constexpr double safety = 0.9, fac_min = 0.2, fac_max = 5.0;
  static constexpr double hold_low = 1.0, hold_high = 1.2;
  static constexpr int max_even_steps = 64;  // divide_evenly: only over at most this many steps

  explicit ImplicitTrapezoidal(AdaptiveOptions options = {}, TrapezoidalOptions newton = {})
      : opts_{options}, nopts_{newton} {
    opts_.validate();
    nopts_.validate();
    detail::check_size<N, S>();
    h_ = S(opts_.h_initial);
    using std::max;
    using std::min;
    using std::sqrt;
    const double eps = std::numeric_limits<double>::epsilon();
    kappa_ = S(max(10.0 * eps / opts_.rtol, min(0.03, sqrt(opts_.rtol))));
  }

  // One ACCEPTED adaptive step from (t, x), never past t_limit (>= t); see the header for
  // the error estimate and controller. On failure (t, x) are unchanged.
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

      const Solve solved = solve(f, t, x, h_try);
      S err(0);
      bool ok = solved == Solve::converged;
      if (ok) {
        ok = estimate_error(f, t, x, h_try, err);
        if (!ok) err = S(std::numeric_limits<double>::infinity());
      }
      if (ok && err <= S(1)) {
        accept(t, x, clipped && h_try == remaining ? t_limit : t + h_try);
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

      ++stats_.rejected;
      rejected_before = true;
      const bool newton_trouble = solved != Solve::converged;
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

  // Repeated step() until t == t_end exactly (bounded; see detail::advance_by_steps).
  template <class F>
  StepStatus advance_to(F& f, S& t, vector& x, S t_end) {
    detail::check_system<F, N, S>();
    return detail::advance_by_steps(*this, f, t, x, t_end);
  }

  // Advance (t, x) by exactly h with no error control. If Newton fails, [t, t + h] is
  // covered by sub-steps halved up to max_substep_halvings times; then newton_failed and
  // (t, x) restored to their values at entry. last_step() is the last sub-step.
  template <class F>
  StepStatus step_fixed(F& f, S& t, vector& x, S h) {
    detail::check_system<F, N, S>();
    if (h == S(0)) return StepStatus::ok;
    if (!(h > S(0))) return StepStatus::step_size_underflow;  // forward in time only
    const S t_start = t, t_end = t + h;
    x_start_ = x;
    S hs = h;
    int halvings = 0;
    // Bounded: each pass either completes a sub-step of at least h / 2^max_halvings or
    // halves hs, which can happen at most max_substep_halvings times.
    for (;;) {
      if (!derivative_at(f, t, x)) {
        restore(t, x, t_start);
        return StepStatus::nonfinite_state;
      }
      const S remaining = t_end - t;
      const bool last = S(1.01) * hs >= remaining;
      const S h_try = last ? remaining : hs;
      if (t + h_try == t) {
        restore(t, x, t_start);
        return StepStatus::step_size_underflow;
      }
      if (solve(f, t, x, h_try) == Solve::converged) {
        accept(t, x, last ? t_end : t + h_try);
        if (last) return StepStatus::ok;
        continue;
      }
      ++stats_.rejected;
      if (++halvings > nopts_.max_substep_halvings) {
        restore(t, x, t_start);
        return StepStatus::newton_failed;
      }
      hs = h_try * S(0.5);
    }
  }

  [[nodiscard]] S suggested_step() const noexcept { return h_; }
  // Forget the cached derivative (f may have jumped, e.g. at a controller tick). The
  // Jacobian is kept as the Newton matrix: a stale one costs iterations, not accuracy, and
  // solve() re-evaluates it when Newton fails to converge with it. The step size is kept.
  void reset() noexcept {
    cache_valid_ = false;
    jac_fresh_ = false;
    eta_prev_ = S(1);
  }
  // Forget the Jacobian too: for a system that changed so much that the old one would
  // mislead Newton (a different plant, an impact map).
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
  enum class Solve : std::uint8_t { converged, failed };

  void restore(S& t, vector& x, S t_start) {
    t = t_start;
    x = x_start_;
  }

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
      using std::abs;
      using std::max;
      using std::sqrt;
      const S eps = S(std::numeric_limits<S>::epsilon());
      xj_ = x;
      for (int j = 0; j < N; ++j) {
        const S xj = x[j];
        S d = sqrt(eps * max(S(1e-5), xj * xj));
        xj_[j] = xj + d;
        d = xj_[j] - xj;  // the increment actually represented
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
    M_ = matrix::Identity() - (h / S(2)) * J_;
    if (!M_.allFinite()) return false;
    lu_.compute(M_);
    ++stats_.lu_factorizations;
    lu_valid_ = true;
    h_lu_ = h;
    return true;
  }

  // Newton solve for x1_ (and f1_) over [t, t + h]; f0_ must hold f(t, x).
  template <class F>
  Solve solve(F& f, S t, const vector& x, S h) {
    if (!jac_valid_) evaluate_jacobian(f, t, x);
    for (int pass = 0; pass < 2; ++pass) {
      if (!lu_valid_ || !lu_fits(h)) {
        if (!factor(h)) {
          if (jac_fresh_) return Solve::failed;
          evaluate_jacobian(f, t, x);
          continue;
        }
      }
      if (newton(f, t, x, h)) return Solve::converged;
      // A stale J is the usual reason: refresh it at (t, x) and try once more.
      if (jac_fresh_) return Solve::failed;
      evaluate_jacobian(f, t, x);
    }
    return Solve::failed;
  }

  template <class F>
  bool newton(F& f, S t, const vector& x, S h) {
    const S t1 = t + h;
    if (nopts_.extrapolate_predictor && record_.valid && record_.t1 == t && record_.t1 > record_.t0 &&
        record_.x1 == x) {
      // The last step's cubic Hermite one step ahead, as an increment from x (h00 + h01 = 1):
      // x1 = x + (h01 - 1)(x1p - x0p) + hp (h10 f0p + h11 f1p), so a component that the
      // last step left constant (zero slopes) stays exactly constant.
      const S hp = record_.t1 - record_.t0;
      const S th = (t1 - record_.t0) / hp, om = S(1) - th;
      const S h01m1 = th * th * (S(3) - S(2) * th) - S(1), h10 = th * om * om, h11 = -th * th * om;
      x1_ = x + h01m1 * (record_.x1 - record_.x0) + (hp * h10) * record_.f0 + (hp * h11) * record_.f1;
    } else {
      dx_ = lu_.solve(h * f0_);
      x1_ = x + dx_;
    }
    if (!x1_.allFinite()) return false;
    using std::max;
    using std::pow;
    const S eps = S(std::numeric_limits<S>::epsilon());
    S eta = pow(max(eta_prev_, eps), S(0.8));
    S norm_prev(0);
    const int kmax = nopts_.newton_max_iterations;
    for (int k = 0; k < kmax; ++k) {
      f(t1, x1_, f1_);
      ++stats_.rhs_evals;
      ++stats_.newton_iterations;
      if (!f1_.allFinite()) return false;
      res_ = x1_ - x - (h / S(2)) * (f0_ + f1_);
      dx_ = lu_.solve(-res_);
      x1_ += dx_;
      if (!x1_.allFinite()) return false;
      const S norm = detail::weighted_rms<N, S>(dx_, x, x1_, S(opts_.atol), S(opts_.rtol));
      // At the rounding floor (|dx_i| <~ 16 eps |x_i|) the contraction can no longer be
      // measured, and a very tight rtol would otherwise never let the test below pass.
      const S floor = S(16) * eps / S(opts_.rtol);
      bool converged = norm <= floor;
      if (!converged && k > 0) {
        const S theta = norm / norm_prev;
        if (!(theta < S(0.99))) return false;
        eta = theta / (S(1) - theta);
      }
      converged = converged || eta * norm <= kappa_;
      // Give up early when the contraction cannot reach kappa within the iterations left.
      if (!converged && k > 0 &&
          pow(norm / norm_prev, S(kmax - 1 - k)) * eta * norm > max(kappa_, floor))
        return false;
      if (converged) {
        eta_prev_ = eta;
        // A slow solve with a J from an earlier step: refresh J at the next step's start
        // (cheaper than the iterations, and than the failure that tends to follow).
        if (k >= 3 && !jac_fresh_) jac_valid_ = false;
        f(t1, x1_, f1_);
        ++stats_.rhs_evals;
        return f1_.allFinite();
      }
      norm_prev = norm;
    }
    return false;
  }

  // Filtered Simpson-minus-trapezoid estimate (see header); false if non-finite.
  template <class F>
  bool estimate_error(F& f, S t, const vector& x, S h, S& err) {
    xm_ = S(0.5) * (x + x1_) + (h / S(8)) * (f0_ - f1_);
    f(t + h / S(2), xm_, fm_);
    ++stats_.rhs_evals;
    if (!fm_.allFinite()) return false;
    res_ = (S(2) * h / S(3)) * (fm_ - S(0.5) * (f0_ + f1_));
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
  Eigen::PartialPivLU<matrix> lu_{matrix::Identity().eval()};  // defined storage before the first Jacobian
  S h_lu_{0};
  bool jac_valid_ = false, jac_fresh_ = false, lu_valid_ = false;
  vector f0_ = vector::Zero(), f1_ = vector::Zero(), x1_ = vector::Zero(), dx_ = vector::Zero();
  vector res_ = vector::Zero(), xm_ = vector::Zero(), fm_ = vector::Zero(), le_ = vector::Zero();
  vector xj_ = vector::Zero(), fj_ = vector::Zero(), x_start_ = vector::Zero();
  bool cache_valid_ = false;
  S cache_t_{0};
  vector cache_x_ = vector::Zero();
  StepRecord<N, S> record_{};
  StepStats stats_{};
};

}  // namespace monopod::integrators
