// Umbrella header of the balance family (Featherstone, ICRA 2021): the angular-momentum
// balance controller of the springy-leg double inverted pendulum,
//     Command | PreviewFilter | ZeroInsertion | BalanceLaw | TorqueMap
// with its pole placement, the shared model evaluation, the sampled torque, the lag
// reference, and the landing laws (flight foot placement, take-off spin null).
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
