// The list of scenarios. Each lives in its own translation unit.
#include "../scenario.hpp"
#include "scenarios.hpp"

namespace monopod::cli {

std::span<const Scenario> scenarios() {
  static const Scenario all[] = {
      {"springy-leg", "ICRA 2021: landing, bounce and fast tracking on a springy leg, against a rigid leg",
       &springy_leg_defaults, &run_springy_leg},
      {"damped-oscillator", "Toy pipeline: PD law on a damped oscillator, against its closed form",
       &damped_oscillator_defaults, &run_damped_oscillator},
  };
  return all;
}

}  // namespace monopod::cli
