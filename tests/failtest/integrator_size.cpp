// An RK4 sized for a 3-state plant on the 2-state oscillator.
#include <monopod/integrators/rk4.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

int main() {
#ifdef MONOPOD_FAILTEST
  monopod::integrators::Rk4<3> integrator;
#else
  monopod::integrators::Rk4<2> integrator;
#endif
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{}, integrator};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
