// Rk4: the classical fixed-step Runge-Kutta method of order 4 (Kutta 1901; HNW I, II.1,
// Table 1.2). Tableau:
//
//     0   |
//     1/2 | 1/2
//     1/2 | 0    1/2
//     1   | 0    0    1
//     ----+-------------------
//         | 1/6  1/3  1/3  1/6
//
// Four evaluations of f per step, no error estimate, no derivative cache (the state may be
// changed between steps by an impact map or a controller tick without telling the stepper).
// Sizes: state N (compile-time), scalar S; t and h in seconds.
//
// Use it for non-stiff systems at a step chosen by the user (for example the controller
// period). For the stiff ground contact prefer ImplicitTrapezoidal (trapezoidal.hpp).
#pragma once

#include <Eigen/Core>

#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/stepper.hpp>

namespace monopod::integrators {

template <int N, class S = double>
class Rk4 {
 public:
  static constexpr int order = 4;
  static constexpr int size = N;
  static constexpr bool adaptive = false;
  using scalar = S;
  using vector = Eigen::Matrix<S, N, 1>;

  // One step of size h from (t, x); on `ok`, t += h and x is the new state. On
  // nonfinite_state (t, x) are unchanged.
  template <class F>
  StepStatus step(F& f, S& t, vector& x, S h) {
    detail::check_system<F, N, S>();
    detail::check_size<N, S>();
    const S h2 = h / S(2);
    f(t, x, k1_);
    xs_ = x + h2 * k1_;
    f(t + h2, xs_, k2_);
    xs_ = x + h2 * k2_;
    f(t + h2, xs_, k3_);
    xs_ = x + h * k3_;
    f(t + h, xs_, k4_);
    stats_.rhs_evals += 4;
    xs_ = x + (h / S(6)) * (k1_ + S(2) * (k2_ + k3_) + k4_);
    // One finiteness test on the result suffices: a NaN or Inf in any stage reaches it
    // (a stage Inf may cancel only into NaN, never into a finite number).
    if (!xs_.allFinite()) {
      ++stats_.rejected;
      return StepStatus::nonfinite_state;
    }
    x = xs_;
    t += h;
    ++stats_.accepted;
    return StepStatus::ok;
  }

  [[nodiscard]] const StepStats& stats() const noexcept { return stats_; }
  void reset_stats() noexcept { stats_ = {}; }

 private:
  vector k1_ = vector::Zero(), k2_ = vector::Zero(), k3_ = vector::Zero(), k4_ = vector::Zero();
  vector xs_ = vector::Zero();
  StepStats stats_{};
};

}  // namespace monopod::integrators
