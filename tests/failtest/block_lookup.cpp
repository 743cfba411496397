// Asking a chain for a block type it does not hold.
#include <monopod/laws/primitives/unit_delay.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

int main() {
  using namespace monopod;
  auto chain = toy::PdLaw{} | UnitDelay<sig::tau<1>>{};
#ifdef MONOPOD_FAILTEST
  const auto& b = chain.block<UnitDelay<sig::q<1>>>();
#else
  const auto& b = chain.block<UnitDelay<sig::tau<1>>>();
#endif
  (void)b;
  return 0;
}
