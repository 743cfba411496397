// Umbrella header of the robots family: the robot model concept and its free algorithms
// (robots/model.hpp, locked_coordinates.hpp); the contact parts (the compliant ground law,
// ContactPlant, ContactPhasePlant); the springy and rigid double inverted pendulums, their
// signal tags, eq. (7) fixed model, parameter presets, static balance points and spring
// failure; FRANK (the SEA hopper) and its hybrid plant; the active SLIP model.
#pragma once

#include <monopod/robots/model.hpp>
#include <monopod/robots/locked_coordinates.hpp>
#include <monopod/robots/contact/compliant.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/contact/contact_phase_plant.hpp>
#include <monopod/robots/dip/signals.hpp>
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/fixed_model.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>
#include <monopod/robots/dip/passive_failure.hpp>
#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/frank/plant.hpp>
#include <monopod/robots/slip/active_slip.hpp>
