// Umbrella header of the robots family: the springy and rigid double inverted pendulums,
// their parameter presets and static balance points.
#pragma once

#include <monopod/robots/presets.hpp>
#include <monopod/robots/rigid_dip.hpp>
#include <monopod/robots/springy_dip.hpp>
#include <monopod/robots/static_balance.hpp>
