// A law without initial_state().
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
MONOPOD_SIGNAL_TAG(doubled, "N", "twice the torque");
struct Stateless {
  using scalar = double;
  using inputs = signals<sig::tau<1>>;
  using outputs = signals<signal<doubled, 1>>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
#ifndef MONOPOD_FAILTEST
  state initial_state() const { return {}; }
#endif
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<signal<doubled, 1>>(out) = 2 * get<sig::tau<1>>(in);
  }
};
}  // namespace failtest

int main() {
  using monopod::operator|;
  auto controller = toy::PdLaw{} | failtest::Stateless{};
  (void)controller;
  return 0;
}
