// A float block chained to a double block.
#include <monopod/laws/primitives/unit_delay.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

int main() {
  using namespace monopod;
#ifdef MONOPOD_FAILTEST
  auto chain = toy::PdLaw{} | UnitDelay<sig::tau<1>, float>{};
#else
  auto chain = toy::PdLaw{} | UnitDelay<sig::tau<1>, double>{};
#endif
  (void)chain;
  return 0;
}
