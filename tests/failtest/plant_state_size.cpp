// A plant that forgets its state size: the closed loop must reject it with one line naming
// the missing declaration (concepts.hpp, check_plant), not with an error inside the stepper.
#include <monopod/integrators/rk4.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
struct Sizeless {
  using scalar = double;
#ifndef MONOPOD_FAILTEST
  static constexpr int state_size = 2;
#endif
  using inputs = signals<toy::force>;
  using outputs = signals<toy::position, toy::velocity>;
  toy::DampedOscillator physics{};

  template <class In>
  void derivative(double t, const Vec<double, 2>& x, const In& u, Vec<double, 2>& dx) const {
    physics.derivative(t, x, u, dx);
  }
  template <class Out>
  void output(double t, const Vec<double, 2>& x, Out& y) const {
    physics.output(t, x, y);
  }
};
}  // namespace failtest

int main() {
  monopod::sim::ClosedLoop loop{failtest::Sizeless{}, toy::PdLaw{}, monopod::integrators::Rk4<2>{}};
  loop.reset(0.0, decltype(loop)::vector::Zero());
  return static_cast<int>(loop.step());
}
