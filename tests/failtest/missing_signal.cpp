// The plant provides q but not dq; the PD law reads dq.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
struct PositionOnly : toy::DampedOscillator {
#ifdef MONOPOD_FAILTEST
  using outputs = signals<sig::q<1>>;
#endif
};
}  // namespace failtest

int main() {
  monopod::sim::ClosedLoop loop{failtest::PositionOnly{}, toy::PdLaw{}, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
