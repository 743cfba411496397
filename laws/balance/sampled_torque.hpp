// SampledTorque<S>: the hip torque of a balance controller sampled and held once per tick,
// with the one-tick prediction that keeps it stable while the foot is unloaded.
//
// Why (docs/modeling.md, "A sampled controller at 1 kHz"). The balance law and the torque
// map (Gamba & Featherstone, ICRA 2021, eqs. 16 and 21) assume the foot pinned to the
// ground. While the ground carries the foot, sampling them at 1 kHz and holding the torque
// is as good as the continuous controller: the designed poles (-20 rad/s, -1/Tc) are slow
// next to the tick. When the normal force drops to zero (on a fast ramp the foot unloads
// for tens of ms while still in the contact's deformation zone) tau3 turns the leg about a
// free foot, far more easily than the pinned model expects, and the same law becomes a very
// fast loop: in the held-torque run the torque of tick k + 1 responded to that of tick k
// with the factor G = d tau_{k+1} / d tau_k = -8.5 (measured, ratios -5.7 to -11 tick to
// tick), a loop of rate lambda = (1 - G)/h = 9.5e3 1/s. Continuous, that loop is a fast stable pole; sampled,
// |G| > 1 and the torque diverges within 5 ticks.
//
// What it does. Plain sampling applies tau_k = F(x_k), the controller's demand at the tick's
// start. The prediction applies the demand at the state the held torque itself produces
// one tick on, linearised in the torque: tau_k = F(x_k) + G (tau_k - tau_{k-1}), i.e.
//     tau_k = tau_{k-1} + (F(x_k) - tau_{k-1}) / (1 - G)
// (backward Euler of the fast loop: it lands on the loop's slow manifold instead of
// overshooting it). For a loop of rate lambda sampled at h, G = 1 - lambda h, so the step is
// 1 / (lambda h); the torque's error then shrinks by 1 - lambda_true / lambda per tick:
// stable for any true rate in (0, 2 lambda), one-tick convergence at lambda_true = lambda.
// Where lambda h <= 1 plain sampling is already stable (G >= 0) and the step is 1. While
// the foot is loaded the fast loop does not exist: tau_k = F(x_k), plain zero-order hold.
// Alone at 1 kHz this is not enough on the springy-leg scenario (the touchdown after an
// unloading is sampled mid-impact); with the law and torque map at >= 5 kHz it is (see the
// docs). lambda is a measured property of the robot on its ground, `unloaded_rate`.
//
// Equation:  tau_k = tau_{k-1} + a_k (tau3_demand_k - tau_{k-1}),
//            a_k = 1 if fy > fy_min (loaded), a_k = min(1, 1 / (unloaded_rate h)) otherwise.
//
// Ports
//   inputs   sig::tau3_demand [N m]  1   the torque map's output (renamed onto this tag)
//            sig::foot_force  [N]    2   ground force on the foot (fx, fy), fy the normal force
//   outputs  sig::tau3        [N m]  1   the torque applied over the tick
//   direct feedthrough: yes. Discrete state: tau_{k-1} (the torque applied last tick).
// Disabled (`enabled` false) it passes tau3_demand through, so that one chain type serves the
// continuous and the sampled modes. Meant for a zero-order-hold loop: evaluated inside a
// tick (continuous mode) it would still read the tick's previous torque.
#pragma once

#include <string_view>

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/signals.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(tau3_demand, "N m", "hip torque demanded by the torque map (before laws::SampledTorque)");
}  // namespace tag
namespace sig {
using tau3_demand = signal<tag::tau3_demand, 1>;
}  // namespace sig
}  // namespace monopod

namespace monopod::laws {

template <class S = double>
struct SampledTorque {
  static constexpr std::string_view name = "sampled_torque";  // chain.named<"sampled_torque">()
  using scalar = S;
  using inputs = signals<sig::tau3_demand, sig::foot_force>;
  using outputs = signals<sig::tau3>;
  static constexpr bool direct_feedthrough = true;

  struct state {
    S applied = S(0);     // N m, tau_{k-1}
    bool started = false; // false until the first tick: then tau_{k-1} is not known
  };

  // unloaded_rate [1/s] (> 0): the rate of the fast loop while unloaded; tick [s] (> 0): the
  // period this block is sampled at; fy_min [N] (>= 0).
  SampledTorque(bool enabled, S unloaded_rate, S tick, S fy_min = S(0))
      : enabled_(enabled), lambda_(unloaded_rate), fy_min_(fy_min) {
    const double l = monopod::value_of(unloaded_rate), h = monopod::value_of(tick), f = monopod::value_of(fy_min);
    if (!(l > 0.0) || !std::isfinite(l))
      throw std::invalid_argument("unloaded_rate = " + detail::number(l) + ", should be finite and > 0 (1/s)");
    if (!(h > 0.0) || !std::isfinite(h))
      throw std::invalid_argument("tick = " + detail::number(h) + ", should be finite and > 0 (s)");
    step_ = l * h > 1.0 ? S(1) / (unloaded_rate * tick) : S(1);
    if (!(f >= 0.0) || !std::isfinite(f))
      throw std::invalid_argument("fy_min = " + detail::number(f) + ", should be finite and >= 0 (N)");
  }

  state initial_state() const { return {}; }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double) const {
    get<sig::tau3>(out) = applied(s, in);
  }
  template <class In>
  void update(state& s, const In& in, double, double) const {
    const S tau = applied(s, in);
    if (detail::finite(tau)) {
      s.applied = tau;
      s.started = true;
    }
  }

  [[nodiscard]] bool enabled() const noexcept { return enabled_; }
  // The step a_k of an unloaded tick.
  [[nodiscard]] S unloaded_step() const noexcept { return step_; }

 private:
  template <class In>
  [[nodiscard]] S applied(const state& s, const In& in) const {
    const S demand = get<sig::tau3_demand>(in);
    if (!enabled_ || !s.started || get<sig::foot_force>(in)(1) > fy_min_) return demand;
    return s.applied + step_ * (demand - s.applied);
  }

  bool enabled_;
  S lambda_, fy_min_, step_ = S(1);
};

}  // namespace monopod::laws
