// Umbrella header of the balance family (Featherstone, ICRA 2021): the angular-momentum
// balance controller of the springy-leg double inverted pendulum,
//     Command | PreviewFilter | ZeroInsertion | BalanceLaw | TorqueMap
// with its pole placement, the shared model evaluation, the sampled torque, the lag
// reference, and the landing laws (flight foot placement, take-off spin null, the first-flight
// latch and the spring-damping stance law).
// See docs/modeling.md, "Balance laws".
#pragma once
#include <monopod/laws/balance/signals.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/laws/balance/zero_insertion.hpp>
#include <monopod/laws/balance/fixed_model_evaluation.hpp>
#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/torque_map.hpp>
#include <monopod/laws/balance/icra_balance.hpp>
#include <monopod/laws/balance/lag_reference.hpp>
#include <monopod/laws/balance/sampled_torque.hpp>
#include <monopod/laws/balance/flight_foot_placement.hpp>
#include <monopod/laws/balance/takeoff_spin_null.hpp>
#include <monopod/laws/balance/first_flight_latch.hpp>
#include <monopod/laws/balance/spring_mode_balance.hpp>
#include <monopod/catalog.hpp>

namespace monopod::laws {
// The family's catalog: every block of laws/balance/, in the order `monopod blocks` lists them.
struct balance_family {
  static constexpr std::string_view name = "balance";
  using blocks = type_list<
      catalog::entry<Command<double>, "laws/balance/command.hpp", "the command schedule qc and its look-ahead">,
      catalog::entry<PreviewFilter<2048>, "laws/balance/preview_filter.hpp", "acausal preview filter of the command">,
      catalog::entry<ZeroInsertion<double>, "laws/balance/zero_insertion.hpp", "zeros of the closed loop">,
      catalog::entry<FixedModelEvaluation<double>, "laws/balance/fixed_model_evaluation.hpp",
                     "the eq. (7) model, evaluated once per tick for the law and the torque map">,
      catalog::entry<BalanceLaw<double, robots::Angle::relative>, "laws/balance/balance_law.hpp",
                     "pole-placement balance law, n = 3">,
      catalog::entry<BalanceLaw<double, robots::Angle::relative, robots::RigidDip<double>>,
                     "laws/balance/balance_law.hpp", "the same on the rigid leg, n = 2">,
      catalog::entry<TorqueMap<double>, "laws/balance/torque_map.hpp", "L''' to the hip torque tau3">,
      catalog::entry<LagReference, "laws/balance/lag_reference.hpp", "linear theory's response q_t">,
      catalog::entry<SampledTorque<double>, "laws/balance/sampled_torque.hpp", "the 1 kHz sampled torque">,
      catalog::entry<FlightFootPlacement<>, "laws/balance/flight_foot_placement.hpp",
                     "hip torque in flight that places the foot for the next touchdown">,
      catalog::entry<TakeoffSpinNull<>, "laws/balance/takeoff_spin_null.hpp",
                     "hip torque in the rebound that removes the spin about the CoM before lift-off">,
      catalog::entry<FirstFlightLatch, "laws/balance/first_flight_latch.hpp",
                     "1 from the first located lift-off on: first landing or a later one">,
      catalog::entry<SpringModeBalance<>, "laws/balance/spring_mode_balance.hpp",
                     "stance balance law with two more gains that damp the spring's bounce, n = 6">>;
};
}  // namespace monopod::laws
