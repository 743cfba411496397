// A gain scheduler reads the torque that a PD law computes with the scheduled gain, in the
// same evaluation: a cycle of direct-feedthrough blocks, which no evaluation order can
// resolve. Through UnitDelay (the control build) the scheduler reads the previous tick's
// torque and the loop is legal.
#include "euler.hpp"
#include <monopod/laws/primitives/unit_delay.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
MONOPOD_SIGNAL_TAG(gain, "-", "a scheduled gain");
using gain_sig = signal<gain, 1>;
#ifdef MONOPOD_FAILTEST
using torque_seen = sig::tau<1>;
#else
using torque_seen = UnitDelay<sig::tau<1>>::delayed_signal;
#endif
struct UsesTorque {
  using scalar = double;
  using inputs = signals<torque_seen>;
  using outputs = signals<gain_sig>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<gain_sig>(out) = 1.0 + 0.0 * get<torque_seen>(in);
  }
};
// tau = g (kp (1 - q) - kd dq): reads the scheduled gain.
struct ScaledPd {
  using scalar = double;
  using inputs = signals<sig::q<1>, sig::dq<1>, gain_sig>;
  using outputs = signals<sig::tau<1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::tau<1>>(out) = get<gain_sig>(in) * (12.0 * (1.0 - get<sig::q<1>>(in)) - 3.0 * get<sig::dq<1>>(in));
  }
};
}  // namespace failtest

int main() {
  using monopod::operator|;
#ifdef MONOPOD_FAILTEST
  auto controller = failtest::UsesTorque{} | failtest::ScaledPd{};
#else
  auto controller = failtest::UsesTorque{} | failtest::ScaledPd{} | monopod::UnitDelay<monopod::sig::tau<1>>{};
#endif
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, controller, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
