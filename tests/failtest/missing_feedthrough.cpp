// A law that forgets to say whether it has direct feedthrough.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
struct Forgetful {
  using scalar = double;
  using inputs = signals<sig::q<1>>;
  using outputs = signals<sig::tau<1>>;
#ifndef MONOPOD_FAILTEST
  static constexpr bool direct_feedthrough = true;
#endif
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::tau<1>>(out) = -get<sig::q<1>>(in);
  }
};
}  // namespace failtest

int main() {
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, failtest::Forgetful{}, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
