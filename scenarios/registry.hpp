// The scenarios `monopod list` shows and `monopod run NAME` runs, in that order; the CLI
// tests and the figure step (`monopod run` runs the scenario's plot.py when it has one)
// follow `monopod list`, hence this list.
//
// A scenario is one folder, scenarios/foo_bar/ for `monopod run foo-bar`:
//   params.hpp      its params and summary structs (MONOPOD_PARAMS) and `struct FooBar {
//                   name, description, using params, using summary, static
//                   Outcome<summary> run(const params&, const std::filesystem::path&); }`
//                   (see scenario.hpp). Light: only what `list` and `run` need;
//   simulation.hpp  the closed loop and its figures (included by run.cpp and the tests);
//   run.cpp         the definition of FooBar::run: runs, writes the logs (its own
//                   translation unit in the scenarios library, picked up by the build);
//   config.toml     `monopod run foo-bar --print-config` (checked by cli:scenario_folders);
//   plot.py         the figures (optional; run by `monopod run` on the output folder);
//   test*.cpp       its doctest tests (tests/scenario/CMakeLists.txt builds them);
// and one line here: #include its params.hpp below and add FooBar to `all`.
// cli:scenario_folders checks that every folder with a run.cpp is listed here.
#pragma once

#include <scenarios/damped_oscillator/damped_oscillator.hpp>
#include <scenarios/frank_hopping/params.hpp>
#include <scenarios/frank_step_length/params.hpp>
#include <scenarios/hosm_spring_failure/params.hpp>
#include <scenarios/scenario.hpp>
#include <scenarios/springy_leg/params.hpp>

namespace monopod::scenarios {

using all = scenario_list<SpringyLeg, DampedOscillator, HosmSpringFailure, HosmLandingMap, FrankHopping,
                         FrankStepLength>;

}  // namespace monopod::scenarios
