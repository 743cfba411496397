// Umbrella header of the laws family: the ICRA 2021 balance controller
//     Command | PreviewFilter | ZeroInsertion | BalanceLaw | TorqueMap
// (see docs/modeling.md, "Balance laws").
#pragma once

#include <monopod/laws/signals.hpp>
#include <monopod/laws/pole_placement.hpp>
#include <monopod/laws/command.hpp>
#include <monopod/laws/preview_filter.hpp>
#include <monopod/laws/zero_insertion.hpp>
#include <monopod/laws/fixed_model_evaluation.hpp>
#include <monopod/laws/balance_law.hpp>
#include <monopod/laws/torque_map.hpp>
#include <monopod/laws/icra_balance.hpp>
#include <monopod/laws/lag_reference.hpp>
#include <monopod/laws/hosm_observer.hpp>
#include <monopod/laws/sampled_torque.hpp>
