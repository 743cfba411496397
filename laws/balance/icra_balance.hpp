// The ICRA 2021 balance controller as one chain, built in one place:
//     Command | PreviewFilter<N> | ZeroInsertion | FixedModelEvaluation | BalanceLaw<A> | TorqueMap
// (FixedModelEvaluation: the eq. (7) model once per evaluation, read by the law and the torque
// map; without it each would evaluate it, with the same result.)
// Gamba & Featherstone, "Balancing on a Springy Leg", ICRA 2021, Sections IV-V: the
// command qc (a Schedule), the acausal preview filter over an N-sample window of period
// `tick` with Tc(qa) from the robot's static balance over [qa_min, qa_max], the two zeros,
// the pole-placement law (poles lambda1..3, lambda4 = -1/Tc) and the torque map.
// Ports of the chain: inputs sig::q<n>, sig::dq<n> (n = Robot::fixed_dofs); outputs include
// sig::tau3 (the hip torque) and every intermediate signal (qc, af, u, L, qa, tc, Lddd, ...).
// Works for SpringyDip and RigidDip. Throws std::invalid_argument (from the Tc table) when
// the robot cannot balance somewhere in [qa_min, qa_max].
#pragma once

#include <monopod/compose.hpp>
#include <monopod/switch.hpp>
#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/fixed_model_evaluation.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/laws/balance/torque_map.hpp>
#include <monopod/laws/balance/zero_insertion.hpp>

namespace monopod::laws {

struct IcraBalanceOptions {
  BalancePoles<double> poles{-20.0, -20.0, -20.0};  // rad/s, lambda1..3
  double zero2 = -20.0, zero3 = -20.0;              // rad/s, the inserted zeros
  double qa_min = -1.3, qa_max = 1.3;               // rad, range of the Tc(qa) table
};

namespace detail {
// Command | PreviewFilter<N>, the window's Tc(qa) from the robot's static balance.
template <int N, Angle A, class Robot, int Cap>
auto command_and_preview(const Robot& robot, const Schedule<double, Cap>& schedule, double tick,
                         const IcraBalanceOptions& o) {
  const PreviewFilter<N> filter{tick, balanced_tc_table(robot, A, o.qa_min, o.qa_max)};
  return Command<double, Cap>{schedule, filter.preview_horizon()} | filter;
}
}  // namespace detail

template <int N, Angle A = Angle::relative, class Robot, int Cap = 16>
[[nodiscard]] auto icra_balance(const Robot& robot, const Schedule<double, Cap>& schedule, double tick,
                                const IcraBalanceOptions& o = {}) {
  return detail::command_and_preview<N, A>(robot, schedule, tick, o) | ZeroInsertion<double>{o.zero2, o.zero3} |
         FixedModelEvaluation<double, Robot>{robot} | BalanceLaw<double, A, Robot>{robot, o.poles} |
         TorqueMap<double, Robot>{robot};
}

// The same chain with the poles and zeros switched at t_switch (the paper's landing poles
// (-20, -7, -7) until the command sequence starts, then (-20, -20, -20)): the zero
// insertion and the balance law of each phase sit in a monopod::Switch; the command, the
// preview window and the torque map are shared. Add a time event at t_switch to the loop
// so that no integrator step straddles the switch.
template <int N, Angle A = Angle::relative, class Robot, int Cap = 16>
[[nodiscard]] auto icra_balance_switched(const Robot& robot, const Schedule<double, Cap>& schedule, double tick,
                                         const IcraBalanceOptions& before, double t_switch,
                                         const IcraBalanceOptions& after) {
  return detail::command_and_preview<N, A>(robot, schedule, tick, before) | FixedModelEvaluation<double, Robot>{robot} |
         switch_at(t_switch,
                   ZeroInsertion<double>{before.zero2, before.zero3} | BalanceLaw<double, A, Robot>{robot, before.poles},
                   ZeroInsertion<double>{after.zero2, after.zero3} | BalanceLaw<double, A, Robot>{robot, after.poles}) |
         TorqueMap<double, Robot>{robot};
}

template <int N, class Robot, Angle A = Angle::relative, int Cap = 16>
using IcraBalance = decltype(icra_balance<N, A>(std::declval<const Robot&>(), std::declval<const Schedule<double, Cap>&>(), 1.0));

}  // namespace monopod::laws
