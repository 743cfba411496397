// Two PD laws both write tau.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

int main() {
  using monopod::operator|;
#ifdef MONOPOD_FAILTEST
  auto controller = toy::PdLaw{} | toy::PdLaw{};
#else
  auto controller = toy::PdLaw{};
#endif
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, controller, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
