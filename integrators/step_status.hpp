// Types shared by every monopod integrator: the step status, the work counters, the
// options of the adaptive steppers, the record of the last step (with its cubic Hermite
// interpolant, used for event location). The system and stepper concepts are in
// <monopod/concepts.hpp>: a system is any callable f(S t, const Eigen::Matrix<S, N, 1>& x,
// Eigen::Matrix<S, N, 1>& dxdt) that writes dx/dt at (t, x); a struct may also offer
// f.jacobian(t, x, J) (J = df/dx, N x N), which ImplicitTrapezoidal then uses instead of
// finite differences. Time t is in seconds; the state's units are the system's own.
//
// Real-time rules (DESIGN.md): nothing here allocates, throws in the hot path, or loops
// without a bound. Faults in the loop come back as a StepStatus, never as a NaN state.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace monopod::integrators {

// Outcome of one step call. On anything but `ok` the stepper leaves (t, x) exactly as
// they were before the call, so a NaN is never passed on.
enum class StepStatus : std::uint8_t {
  ok,                   // the step (or steps) were taken
  nonfinite_state,      // f returned a non-finite derivative, or the new state was non-finite
  step_size_underflow,  // the controller asked for h < h_min, or t + h == t in floating point
  too_many_rejections,  // more than max_rejections trial steps were rejected in one call
  newton_failed,        // the implicit solve did not converge, even on the smallest step tried
};

// The names, in enum order; found by argument-dependent lookup, they also make StepStatus a
// typed choice of the parameter system (a summary field writes "newton_failed").
constexpr std::array<std::string_view, 5> monopod_choice_names(StepStatus) noexcept {
  return {"ok", "nonfinite_state", "step_size_underflow", "too_many_rejections", "newton_failed"};
}
[[nodiscard]] constexpr const char* to_string(StepStatus s) noexcept {
  const auto i = static_cast<std::size_t>(s);
  return i < monopod_choice_names(s).size() ? monopod_choice_names(s)[i].data() : "unknown";
}

// Work counters, cumulative since construction or reset_stats(). rhs_evals counts every
// call of f, including those spent on finite-difference Jacobians; jacobian_evals counts
// Jacobians formed (user-supplied or finite-difference).
struct StepStats {
  long accepted = 0, rejected = 0, rhs_evals = 0, jacobian_evals = 0, newton_iterations = 0;
  long lu_factorizations = 0;  // implicit steppers: iteration matrices factored
};

// Options of the adaptive steppers (DormandPrince54, BogackiShampine32, ImplicitTrapezoidal).
// The local error of each component i is weighted by sc_i = atol + rtol * max(|x0_i|, |x1_i|)
// (Hairer, Norsett & Wanner, Solving ODEs I, 2nd ed., II.4 eq. (4.10)); a step is accepted
// when the RMS of the weighted error is <= 1. Step sizes are in seconds.
struct AdaptiveOptions {
  double rtol = 1e-6;       // relative tolerance (-)
  double atol = 1e-9;       // absolute tolerance, in the state's units, same for all components
  double h_initial = 1e-4;  // first trial step (s)
  double h_min = 1e-12;     // smallest step the controller may ask for (s)
  double h_max = 1e-2;      // largest step (s)
  int max_rejections = 60;  // rejected trials allowed within one step() call

  // Throws std::invalid_argument naming the first bad value, e.g. "rtol = -1, should be > 0".
  void validate() const {
    auto fail = [](const char* name, double v, const std::string& should) {
      std::ostringstream os;
      os << name << " = " << v << ", should be " << should;
      throw std::invalid_argument(os.str());
    };
    // Written as !(v > 0) so that NaN is rejected too.
    if (!(rtol > 0.0) || !std::isfinite(rtol)) fail("rtol", rtol, "> 0");
    if (!(atol > 0.0) || !std::isfinite(atol)) fail("atol", atol, "> 0");
    if (!(h_min > 0.0) || !std::isfinite(h_min)) fail("h_min", h_min, "> 0");
    if (!(h_max >= h_min) || !std::isfinite(h_max)) {
      std::ostringstream s;
      s << ">= h_min = " << h_min;
      fail("h_max", h_max, s.str());
    }
    if (!(h_initial >= h_min && h_initial <= h_max)) {
      std::ostringstream s;
      s << "in [h_min, h_max] = [" << h_min << ", " << h_max << "]";
      fail("h_initial", h_initial, s.str());
    }
    if (max_rejections < 1) fail("max_rejections", max_rejections, ">= 1");
  }
};

// The last accepted step: end points, states and derivatives f0 = f(t0, x0), f1 = f(t1, x1).
// interpolate() is the cubic Hermite polynomial through (x0, f0) and (x1, f1): exact for
// cubic solutions and O(h^4) accurate otherwise, which is what event location needs
// (HNW I, II.6). `valid` is false until a step has been taken.
template <int N, class S = double>
struct StepRecord {
  using vector = Eigen::Matrix<S, N, 1>;
  S t0{0}, t1{0};
  vector x0 = vector::Zero(), x1 = vector::Zero(), f0 = vector::Zero(), f1 = vector::Zero();
  bool valid = false;

  [[nodiscard]] vector interpolate(S t) const {
    const S h = t1 - t0;
    if (h == S(0)) return x0;
    const S th = (t - t0) / h;
    const S om = S(1) - th;
    // Hermite basis functions: h00 + h01 = 1, and the h10/h11 terms carry the slopes.
    const S h00 = (S(1) + S(2) * th) * om * om;
    const S h10 = th * om * om;
    const S h01 = th * th * (S(3) - S(2) * th);
    const S h11 = -th * th * om;
    return h00 * x0 + h01 * x1 + (h * h10) * f0 + (h * h11) * f1;
  }
};

namespace detail {

// RMS of e_i / (atol + rtol * max(|a_i|, |b_i|)): the error norm of HNW I, II.4 (4.11).
// RMS rather than max so that the tolerance means the same thing whatever N is.
template <int N, class S>
[[nodiscard]] S weighted_rms(const Eigen::Matrix<S, N, 1>& e, const Eigen::Matrix<S, N, 1>& a,
                             const Eigen::Matrix<S, N, 1>& b, S atol, S rtol) {
  S sum(0);
  for (int i = 0; i < N; ++i) {
    using std::abs;
    using std::max;
    const S sc = atol + rtol * max(abs(a[i]), abs(b[i]));
    const S r = e[i] / sc;
    sum += r * r;
  }
  using std::sqrt;
  return sqrt(sum / S(N));
}

// Repeated stepper.step(f, t, x, t_end) until t == t_end exactly: the advance_to of every
// adaptive stepper. Bounded: each accepted step advances t by at least min(h_min, t_end - t),
// and a step that would not change t is step_size_underflow. On a failure (t, x) are those
// after the last accepted step.
template <class Stepper, class F, class S, class Vector>
StepStatus advance_by_steps(Stepper& stepper, F& f, S& t, Vector& x, S t_end) {
  if (!(t_end >= t)) return StepStatus::step_size_underflow;
  while (t < t_end) {
    const StepStatus s = stepper.step(f, t, x, t_end);
    if (s != StepStatus::ok) return s;
  }
  return StepStatus::ok;
}

}  // namespace detail

}  // namespace monopod::integrators
