// Adaptive explicit Runge-Kutta pairs on one generic engine, EmbeddedRk<Tableau, N, S>:
//
//   BogackiShampine32<N, S>  order 3 with an order-2 error estimate, 4 stages, FSAL
//                            (P. Bogacki & L. F. Shampine, "A 3(2) pair of Runge-Kutta
//                            formulas", Appl. Math. Lett. 2(4), 1989; MATLAB's ode23)
//   DormandPrince54<N, S>    order 5 with an order-4 error estimate, 7 stages, FSAL
//                            (J. R. Dormand & P. J. Prince, "A family of embedded Runge-Kutta
//                            formulae", J. Comput. Appl. Math. 6(1), 1980; DOPRI5, ode45)
//
// Both propagate the higher-order solution (local extrapolation) and use the difference to
// the embedded one as the local error estimate. FSAL ("first same as last"): the last stage
// is f(t1, x1), so an accepted step costs stages - 1 evaluations of f; the cached
// derivative is reused only when the next call starts from bit-identical (t, x), and
// reset() drops it after a discontinuity in f (e.g. a zero-order-hold controller tick).
//
// Error norm: RMS of e_i / (atol + rtol max(|x0_i|, |x1_i|)) (HNW I, II.4 (4.11)); accept
// when <= 1. Step-size control: the PI controller of Hairer's DOPRI5 code (HNW I, II.4 and
// Gustafsson 1991):  h_new = h * clamp(0.9 err^-(1/k - 0.75 beta) err_prev^beta, 0.2, 10),
// k = embedded order + 1, beta = 0.04, err_prev = max(err of the last accepted step, 1e-4);
// after a rejection h_new = h * max(0.2, 0.9 err^(-1/k)) and the next accepted step may not
// grow. Sizes: state N (compile-time), scalar S; times in seconds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/stepper.hpp>

namespace monopod::integrators {

// Butcher tableaux. c: nodes, a: stage matrix (strictly lower triangular), b: propagated
// weights, bhat: embedded weights. A tableau type is any struct with these members.
struct BogackiShampine32Tableau {
  static constexpr int stages = 4;
  static constexpr int order = 3;
  static constexpr int embedded_order = 2;
  static constexpr bool fsal = true;
  //     0   |
  //     1/2 | 1/2
  //     3/4 | 0     3/4
  //     1   | 2/9   1/3   4/9
  //     ----+-----------------------
  //     b   | 2/9   1/3   4/9   0
  //     bhat| 7/24  1/4   1/3   1/8
  static constexpr double c[stages] = {0.0, 1.0 / 2.0, 3.0 / 4.0, 1.0};
  static constexpr double a[stages][stages] = {
      {0.0, 0.0, 0.0, 0.0},
      {1.0 / 2.0, 0.0, 0.0, 0.0},
      {0.0, 3.0 / 4.0, 0.0, 0.0},
      {2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0}};
  static constexpr double b[stages] = {2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0, 0.0};
  static constexpr double bhat[stages] = {7.0 / 24.0, 1.0 / 4.0, 1.0 / 3.0, 1.0 / 8.0};
};

struct DormandPrince54Tableau {
  static constexpr int stages = 7;
  static constexpr int order = 5;
  static constexpr int embedded_order = 4;
  static constexpr bool fsal = true;
  //  0    |
  //  1/5  | 1/5
  //  3/10 | 3/40        9/40
  //  4/5  | 44/45      -56/15       32/9
  //  8/9  | 19372/6561 -25360/2187  64448/6561  -212/729
  //  1    | 9017/3168  -355/33      46732/5247   49/176   -5103/18656
  //  1    | 35/384      0           500/1113     125/192  -2187/6784    11/84
  //  -----+------------------------------------------------------------------------
  //  b    | 35/384      0           500/1113     125/192  -2187/6784    11/84     0
  //  bhat | 5179/57600  0           7571/16695   393/640  -92097/339200 187/2100  1/40
  static constexpr double c[stages] = {0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0};
  static constexpr double a[stages][stages] = {
      {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0, 0.0},
      {44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0, 0.0},
      {19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0, 0.0},
      {9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0,
       0.0},
      {35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0, 0.0}};
  static constexpr double b[stages] = {35.0 / 384.0,     0.0, 500.0 / 1113.0, 125.0 / 192.0,
                                       -2187.0 / 6784.0, 11.0 / 84.0, 0.0};
  static constexpr double bhat[stages] = {5179.0 / 57600.0,     0.0,           7571.0 / 16695.0,
                                          393.0 / 640.0,        -92097.0 / 339200.0,
                                          187.0 / 2100.0,       1.0 / 40.0};
};

template <class Tableau, int N, class S = double>
class EmbeddedRk {
 public:
  static constexpr int order = Tableau::order;
  static constexpr int embedded_order = Tableau::embedded_order;
  static constexpr int stages = Tableau::stages;
  static constexpr bool fsal = Tableau::fsal;
  static constexpr int size = N;
  static constexpr bool adaptive = true;
  using scalar = S;
  using vector = Eigen::Matrix<S, N, 1>;
  using tableau = Tableau;

  // The controller's constants (see the header comment).
  static constexpr double safety = 0.9, fac_min = 0.2, fac_max = 10.0, beta = 0.04;
  // Shrink factor after a non-finite trial stage: the likeliest cause is a step far past
  // the stability limit, so shrink hard rather than trust an error estimate of Inf.
  static constexpr double fac_nonfinite = 0.25;

  explicit EmbeddedRk(AdaptiveOptions options = {}) : opts_{options} {
    opts_.validate();
    detail::check_size<N, S>();
    static_assert(!fsal || Tableau::c[stages - 1] == 1.0,
                  "monopod::integrators: an FSAL tableau must end with c = 1");
    h_ = S(opts_.h_initial);
    for (auto& k : k_) k.setZero();  // copies of a fresh stepper read defined values
  }

  // One ACCEPTED step from (t, x), never past t_limit (which must be >= t). Rejected trials
  // are retried with a smaller step, at most max_rejections times. On `ok` (t, x) is the new
  // point (t == t_limit exactly when the step reached it); otherwise (t, x) are unchanged.
  // A non-finite trial stage counts as a rejection (h *= 0.25) unless f(t, x) itself is
  // non-finite, which is reported at once as nonfinite_state.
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
      // Stretch by up to 1 % to land on t_limit rather than leave a sliver for the next step.
      if (S(1.01) * h >= remaining && remaining <= S(opts_.h_max)) {
        h_try = remaining;
        clipped = true;
      }
      if (t + h_try == t) return StepStatus::step_size_underflow;

      const bool finite = attempt(f, t, x, h_try);
      const S err = finite ? error_norm(x) : S(0);
      if (finite && err <= S(1)) {
        accept(f, t, x, clipped ? t_limit : t + h_try);
        using std::max;
        using std::min;
        using std::pow;
        // PI controller on accepted steps (HNW I, II.4, as in DOPRI5).
        const S k = S(embedded_order + 1);
        const S alpha = S(1) / k - S(0.75 * beta);
        const S fac_raw = err > S(0) ? S(safety) * pow(err, -alpha) * pow(err_prev_, S(beta))
                                     : S(fac_max);
        const S fac = std::clamp(fac_raw, S(fac_min), rejected_before ? S(1) : S(fac_max));
        S h_next = h_try * fac;
        // A step shortened to land on t_limit says nothing against the step the controller
        // had planned: do not let the short step throttle the next one.
        if (clipped && h_try < h) h_next = max(h_next, min(h, h_try * fac_raw));
        h_ = std::clamp(h_next, S(opts_.h_min), S(opts_.h_max));
        err_prev_ = max(err, S(1e-4));
        return StepStatus::ok;
      }

      ++stats_.rejected;
      rejected_before = true;
      if (trial + 1 > opts_.max_rejections) {
        h_ = std::max(h_try * S(fac_min), S(opts_.h_min));
        return finite ? StepStatus::too_many_rejections : StepStatus::nonfinite_state;
      }
      using std::max;
      using std::pow;
      const S k = S(embedded_order + 1);
      h = finite ? h_try * max(S(fac_min), S(safety) * pow(err, S(-1) / k))
                 : h_try * S(fac_nonfinite);
      if (h < S(opts_.h_min)) {
        h_ = S(opts_.h_min);
        return finite ? StepStatus::step_size_underflow : StepStatus::nonfinite_state;
      }
    }
  }

  // Repeated step() until t == t_end exactly (bounded; see detail::advance_by_steps).
  template <class F>
  StepStatus advance_to(F& f, S& t, vector& x, S t_end) {
    detail::check_system<F, N, S>();
    return detail::advance_by_steps(*this, f, t, x, t_end);
  }

  // One step of exactly h with no error control (order tests, fixed-rate loops). Keeps the
  // FSAL cache and the step record; does not touch the adaptive step size.
  template <class F>
  StepStatus step_fixed(F& f, S& t, vector& x, S h) {
    detail::check_system<F, N, S>();
    if (h == S(0)) return StepStatus::ok;
    if (!derivative_at(f, t, x)) return StepStatus::nonfinite_state;
    if (!attempt(f, t, x, h)) {
      ++stats_.rejected;
      return StepStatus::nonfinite_state;
    }
    accept(f, t, x, t + h);
    return StepStatus::ok;
  }

  // The step size the controller will try next (s).
  [[nodiscard]] S suggested_step() const noexcept { return h_; }
  // Forget the cached derivative (FSAL) and the controller history. The step size is kept:
  // after a mild discontinuity (a controller tick) the error test corrects it if needed.
  void reset() noexcept {
    cache_valid_ = false;
    err_prev_ = S(1e-4);
  }
  [[nodiscard]] const StepStats& stats() const noexcept { return stats_; }
  void reset_stats() noexcept { stats_ = {}; }
  [[nodiscard]] const StepRecord<N, S>& last_step() const noexcept { return record_; }
  [[nodiscard]] const AdaptiveOptions& options() const noexcept { return opts_; }

 private:
  // k_[0] = f(t, x), evaluated unless the FSAL cache holds exactly this point.
  template <class F>
  bool derivative_at(F& f, S t, const vector& x) {
    if (!(cache_valid_ && t == cache_t_ && x == cache_x_)) {
      f(t, x, k_[0]);
      ++stats_.rhs_evals;
      cache_valid_ = false;
      if (!k_[0].allFinite()) return false;
      cache_valid_ = true;
      cache_t_ = t;
      cache_x_ = x;
    }
    return true;
  }

  // Stages 1..s-1 from k_[0]; x1_ = propagated solution, err_ = h * sum (b - bhat) k.
  // Returns false if any stage or the result is non-finite.
  template <class F>
  bool attempt(F& f, S t, const vector& x, S h) {
    for (int i = 1; i < stages; ++i) {
      xs_ = x;
      for (int j = 0; j < i; ++j)
        if (Tableau::a[i][j] != 0.0) xs_ += (h * S(Tableau::a[i][j])) * k_[j];
      f(t + S(Tableau::c[i]) * h, xs_, k_[i]);
      ++stats_.rhs_evals;
      if (!k_[i].allFinite()) return false;
    }
    if constexpr (fsal) {
      x1_ = xs_;  // the last stage state is the solution (a[s-1] == b)
    } else {
      x1_ = x;
      for (int j = 0; j < stages; ++j)
        if (Tableau::b[j] != 0.0) x1_ += (h * S(Tableau::b[j])) * k_[j];
    }
    err_.setZero();
    for (int j = 0; j < stages; ++j) {
      const double e = Tableau::b[j] - Tableau::bhat[j];
      if (e != 0.0) err_ += (h * S(e)) * k_[j];
    }
    return x1_.allFinite() && err_.allFinite();
  }

  [[nodiscard]] S error_norm(const vector& x0) const {
    return detail::weighted_rms<N, S>(err_, x0, x1_, S(opts_.atol), S(opts_.rtol));
  }

  template <class F>
  void accept(F& f, S& t, vector& x, S t_new) {
    record_.t0 = t;
    record_.x0 = x;
    record_.f0 = k_[0];
    record_.t1 = t_new;
    record_.x1 = x1_;
    if constexpr (fsal) {
      k_[0] = k_[stages - 1];
    } else {
      // The next step needs f(t1, x1) anyway, and the record's Hermite interpolant needs it
      // now: evaluate it here, once.
      f(t_new, x1_, k_[0]);
      ++stats_.rhs_evals;
    }
    record_.f1 = k_[0];
    cache_valid_ = k_[0].allFinite();
    cache_t_ = t_new;
    cache_x_ = x1_;
    record_.valid = true;
    x = x1_;
    t = t_new;
    ++stats_.accepted;
  }

  AdaptiveOptions opts_;
  S h_{0};
  S err_prev_{1e-4};
  std::array<vector, stages> k_{};
  vector xs_ = vector::Zero(), x1_ = vector::Zero(), err_ = vector::Zero();
  bool cache_valid_ = false;
  S cache_t_{0};
  vector cache_x_ = vector::Zero();
  StepRecord<N, S> record_{};
  StepStats stats_{};
};

// Named types (rather than aliases) so that error messages and overloads say which method.
template <int N, class S = double>
class BogackiShampine32 final : public EmbeddedRk<BogackiShampine32Tableau, N, S> {
 public:
  using EmbeddedRk<BogackiShampine32Tableau, N, S>::EmbeddedRk;
};

template <int N, class S = double>
class DormandPrince54 final : public EmbeddedRk<DormandPrince54Tableau, N, S> {
 public:
  using EmbeddedRk<DormandPrince54Tableau, N, S>::EmbeddedRk;
};

}  // namespace monopod::integrators
