// A Switch whose branches write different signals.
#include <monopod/laws/primitives/unit_delay.hpp>
#include <monopod/robots/toy/damped_oscillator.hpp>

int main() {
  using namespace monopod;
#ifdef MONOPOD_FAILTEST
  auto sw = switch_at(1.0, toy::PdLaw{}, UnitDelay<sig::q<1>>{});
#else
  auto sw = switch_at(1.0, toy::PdLaw{}, toy::PdLaw{});
#endif
  (void)sw;
  return 0;
}
