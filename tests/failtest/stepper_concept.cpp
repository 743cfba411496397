// A hand-written stepper whose step() reports success as an int: the loop must reject it
// with one line (a stepper returns a StepStatus), not read its int as a status.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
struct IntEuler {
  template <class F, class X>
#ifdef MONOPOD_FAILTEST
  int step(F& f, double& t, X& x, double h) {
#else
  monopod::integrators::StepStatus step(F& f, double& t, X& x, double h) {
#endif
    X dx;
    f(t, x, dx);
    x += h * dx;
    t += h;
    return {};
  }
};
}  // namespace failtest

int main() {
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{}, failtest::IntEuler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
