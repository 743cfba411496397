// The toy pipeline: a damped oscillator plant and a PD law, the smallest complete example
// of a plant and a block (used by the `damped-oscillator` scenario, the core tests and the
// compile-fail tests).
//
// DampedOscillator: m x'' + c x' + k x = tau, state (x, v) [m, m/s].
//   in  sig::tau<1> [N] (named part "tau"); out sig::q<1> [m] ("x"), sig::dq<1> [m/s] ("v").
// PdLaw: tau = kp (r - x) - kd v, constant reference r [m]; direct feedthrough, stateless.
#pragma once

#include <array>

#include <monopod/monopod.hpp>

namespace toy {
using namespace monopod;

// The oscillator's coordinate: position x [m], velocity v [m/s], force tau [N].
struct x_part {
  static constexpr std::array parts = std::to_array<part>({{"x", "m"}});
};
struct v_part {
  static constexpr std::array parts = std::to_array<part>({{"v", "m/s"}});
};
struct force_part {
  static constexpr std::array parts = std::to_array<part>({{"tau", "N"}});
};
using position = parts_signal<tag::q, 1, x_part>;
using velocity = parts_signal<tag::dq, 1, v_part>;
using force = parts_signal<tag::tau, 1, force_part>;

// m x'' + c x' + k x = tau. State (x, v). Outputs q<1>, dq<1>; input tau<1>.
struct DampedOscillator {
  using scalar = double;
  static constexpr int state_size = 2;
  using inputs = signals<force>;
  using outputs = signals<position, velocity>;
  double m = 1.0, c = 0.2, k = 4.0;

  template <class In>
  void derivative(double, const Vec<double, 2>& x, const In& u, Vec<double, 2>& dx) const {
    dx(0) = x(1);
    dx(1) = (get<sig::tau<1>>(u) - c * x(1) - k * x(0)) / m;
  }
  template <class Out>
  void output(double, const Vec<double, 2>& x, Out& y) const {
    get<sig::q<1>>(y) = x(0);
    get<sig::dq<1>>(y) = x(1);
  }
};

// tau = kp (r - q) - kd dq with a constant reference r.
struct PdLaw {
  using scalar = double;
  using inputs = signals<sig::q<1>, sig::dq<1>>;
  using outputs = signals<sig::tau<1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  double kp = 12.0, kd = 3.0, reference = 1.0;

  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::tau<1>>(out) = kp * (reference - get<sig::q<1>>(in)) - kd * get<sig::dq<1>>(in);
  }
};
}  // namespace toy
