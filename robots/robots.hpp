// Umbrella header of the robots family: the robot model concept and the generic contact
// plant; the springy and rigid double inverted pendulums, their signal tags, eq. (7) fixed
// model, parameter presets and static balance points; FRANK (the SEA hopper), its hybrid
// plant and the coordinate-lock dynamics it uses.
#pragma once

#include <monopod/robots/active_slip.hpp>
#include <monopod/robots/contact_plant.hpp>
#include <monopod/robots/dip_fixed_model.hpp>
#include <monopod/robots/dip_signals.hpp>
#include <monopod/robots/floating_plant.hpp>
#include <monopod/robots/frank.hpp>
#include <monopod/robots/frank_plant.hpp>
#include <monopod/robots/locked_coordinates.hpp>
#include <monopod/robots/model.hpp>
#include <monopod/robots/presets.hpp>
#include <monopod/robots/rigid_dip.hpp>
#include <monopod/robots/springy_dip.hpp>
#include <monopod/robots/static_balance.hpp>
