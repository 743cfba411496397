// The plant publishes q with 2 components; the PD law reads q with 1.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
struct TwoPositions : toy::DampedOscillator {
#ifdef MONOPOD_FAILTEST
  using outputs = signals<sig::q<2>, sig::dq<1>>;
  template <class Out>
  void output(double, const Vec<double, 2>& x, Out& y) const {
    get<sig::q<2>>(y) = x;
    get<sig::dq<1>>(y) = x(1);
  }
#endif
};
}  // namespace failtest

int main() {
  monopod::sim::ClosedLoop loop{failtest::TwoPositions{}, toy::PdLaw{}, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
