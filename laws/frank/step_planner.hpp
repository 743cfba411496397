// Umbrella header of FRANK's step-length planner (Terry, Piovan & Byl, Section V): the SLIP
// leg-length profile and its series solution (eqs. 12-16), the body-angle approximations
// (eqs. 20-21), the planner (steps i-v) and its block. See docs/modeling.md, "FRANK".
#pragma once
#include <monopod/laws/frank/step_planner/params.hpp>
#include <monopod/laws/frank/step_planner/slip_series.hpp>
#include <monopod/laws/frank/step_planner/leg_profile.hpp>
#include <monopod/laws/frank/step_planner/body.hpp>
#include <monopod/laws/frank/step_planner/planner.hpp>
#include <monopod/catalog.hpp>

namespace monopod::laws {
// The family's catalog: every block of laws/frank/step_planner/.
struct step_planner_family {
  static constexpr std::string_view name = "frank/step_planner";
  using blocks = type_list<catalog::entry<StepPlannerBlock, "laws/frank/step_planner/planner.hpp",
                                          "the step-length planner: at each take-off, u~ and the leg reference">>;
};
}  // namespace monopod::laws
