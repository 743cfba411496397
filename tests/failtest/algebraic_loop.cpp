// A gain scheduler reads the torque that the PD law after it computes in the same tick.
// Through UnitDelay (the control build) the loop is legal; directly it is an algebraic loop.
#include "euler.hpp"
#include <monopod/laws/primitives/unit_delay.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
MONOPOD_SIGNAL_TAG(gain, "-", "a scheduled gain");
#ifdef MONOPOD_FAILTEST
using torque_seen = sig::tau<1>;
#else
using torque_seen = UnitDelay<sig::tau<1>>::delayed_signal;
#endif
struct UsesTorque {
  using scalar = double;
  using inputs = signals<torque_seen>;
  using outputs = signals<signal<gain, 1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<signal<gain, 1>>(out) = 1.0 + 0.0 * get<torque_seen>(in);
  }
};
}  // namespace failtest

int main() {
#ifdef MONOPOD_FAILTEST
  using monopod::operator|;
  auto controller = failtest::UsesTorque{} | toy::PdLaw{};
#else
  using monopod::operator|;
  auto controller = failtest::UsesTorque{} | toy::PdLaw{} | monopod::UnitDelay<monopod::sig::tau<1>>{};
#endif
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, controller, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
