// Umbrella header of FRANK's hopping laws (Terry, Piovan & Byl): the stance leg-length
// reference, the hip PFL (eq. 19), HOPFL (eqs. 5-11), Raibert's touchdown law (eq. 22), the
// flight law and the current limit (see docs/modeling.md, "FRANK"). The step-length planner
// (Section V) has its own: <monopod/laws/frank/step_planner.hpp>.
#pragma once

#include <monopod/laws/frank/params.hpp>
#include <monopod/laws/frank/stance_jets.hpp>
#include <monopod/laws/frank/leg_length_reference.hpp>
#include <monopod/laws/frank/hip_pfl.hpp>
#include <monopod/laws/frank/hopfl.hpp>
#include <monopod/laws/frank/raibert_touchdown.hpp>
#include <monopod/laws/frank/flight_law.hpp>
#include <monopod/laws/frank/currents.hpp>
#include <monopod/catalog.hpp>

namespace monopod::laws {
// The family's catalog: every block of laws/frank/ (the planner's is step_planner_family).
struct frank_family {
  static constexpr std::string_view name = "frank";
  using blocks = type_list<
      catalog::entry<LegLengthReference, "laws/frank/leg_length_reference.hpp", "FRANK's leg-length reference">,
      catalog::entry<Hopfl, "laws/frank/hopfl.hpp", "FRANK's leg-length feedback linearisation">,
      catalog::entry<HipPfl, "laws/frank/hip_pfl.hpp", "FRANK's hip partial feedback linearisation">,
      catalog::entry<PlannedHip, "laws/frank/hip_pfl.hpp", "eq. (19) with u~ from a signal">,
      catalog::entry<BodyTrim, "laws/frank/hip_pfl.hpp", "integral action on the body angle into u~">,
      catalog::entry<RaibertTouchdown, "laws/frank/raibert_touchdown.hpp", "touchdown leg angle">,
      catalog::entry<FrankFlightLaw, "laws/frank/flight_law.hpp", "FRANK's leg placement in flight">,
      catalog::entry<FrankCurrents, "laws/frank/currents.hpp", "FRANK's motor currents and limit">>;
};
}  // namespace monopod::laws
