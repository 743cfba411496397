// A block reads dq without declaring it among its inputs.
#include "euler.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
using namespace monopod;
struct Sneaky : toy::PdLaw {
  using inputs = signals<sig::q<1>>;
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
#ifdef MONOPOD_FAILTEST
    get<sig::tau<1>>(out) = -get<sig::q<1>>(in) - get<sig::dq<1>>(in);
#else
    get<sig::tau<1>>(out) = -get<sig::q<1>>(in);
#endif
  }
};
}  // namespace failtest

int main() {
  monopod::sim::ClosedLoop loop{toy::DampedOscillator{}, failtest::Sneaky{}, toy::Euler{}};
  loop.reset(0.0, monopod::Vec<double, 2>::Zero());
  return static_cast<int>(loop.step());
}
