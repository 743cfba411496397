// The scenarios `monopod list` shows and `monopod run NAME` runs, in that order; the CLI
// tests and the figure step (scripts/quickstart.sh runs scenarios/plots/NAME.py when it
// exists) follow `monopod list`, hence this list.
//
// Adding a scenario Foo:
//   1. scenarios/foo.hpp: its params and summary structs (MONOPOD_PARAMS), the simulation,
//      and `struct Foo { name, description, using params, using summary, static
//      Outcome<summary> run(const params&, const std::filesystem::path&); }` (see
//      scenario.hpp); #include it below. Include only what list/run need: a scenario with
//      a heavy simulation keeps those structs in a light header of their own, as
//      springy_leg_params.hpp does (measured: 3.5 s less for the CLI's run.cpp);
//   2. apps/monopod/scenarios/foo.cpp: the definition of Foo::run (its own translation
//      unit, picked up by the CLI's CMakeLists);
//   3. one line here: add Foo to `all`.
#pragma once

#include <monopod/scenarios/damped_oscillator.hpp>
#include <monopod/scenarios/frank_hopping_params.hpp>
#include <monopod/scenarios/frank_step_length_params.hpp>
#include <monopod/scenarios/hosm_spring_failure_params.hpp>
#include <monopod/scenarios/scenario.hpp>
#include <monopod/scenarios/springy_leg_params.hpp>

namespace monopod::scenarios {

using all = scenario_list<SpringyLeg, DampedOscillator, HosmSpringFailure, HosmLandingMap, FrankHopping,
                         FrankStepLength>;

}  // namespace monopod::scenarios
