// Umbrella header of the robots family: the robot model concept and the generic contact
// plant; the springy and rigid double inverted pendulums, their signal tags, eq. (7) fixed
// model, parameter presets and static balance points.
#pragma once

#include <monopod/robots/contact_plant.hpp>
#include <monopod/robots/dip_fixed_model.hpp>
#include <monopod/robots/dip_signals.hpp>
#include <monopod/robots/floating_plant.hpp>
#include <monopod/robots/model.hpp>
#include <monopod/robots/presets.hpp>
#include <monopod/robots/rigid_dip.hpp>
#include <monopod/robots/springy_dip.hpp>
#include <monopod/robots/static_balance.hpp>
