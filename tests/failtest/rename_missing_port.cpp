// Renaming a signal the block has no port for.
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
MONOPOD_SIGNAL_TAG(tau_raw, "N", "torque before a limit");
}

int main() {
#ifdef MONOPOD_FAILTEST
  auto law = monopod::rename<monopod::sig::ddq<1>, failtest::tau_raw>(toy::PdLaw{});
#else
  auto law = monopod::rename<monopod::sig::tau<1>, failtest::tau_raw>(toy::PdLaw{});
#endif
  (void)law;
  return 0;
}
