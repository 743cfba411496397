// Setting a sensor the controller does not read.
#include <monopod/robots/toy/damped_oscillator.hpp>

int main() {
  using namespace monopod;
  Controller ctrl{toy::PdLaw{}, 1e-3};
  ctrl.initialize(0.0);
#ifdef MONOPOD_FAILTEST
  ctrl.input<sig::ddq<1>>() = 1.0;
#else
  ctrl.input<sig::q<1>>() = 1.0;
#endif
  return static_cast<int>(ctrl.tick());
}
