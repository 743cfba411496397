// Umbrella header of the robots family: the robot model concept and its free algorithms
// (robots/model.hpp, locked_coordinates.hpp); the contact parts (the compliant ground law,
// ContactPlant, ContactPhasePlant); the springy and rigid double inverted pendulums, their
// signal tags, eq. (7) fixed model, parameter presets, static balance points and spring
// failure; FRANK (the SEA hopper) and its hybrid plant; the active SLIP model; the toy
// damped oscillator and its PD law.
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
#include <monopod/robots/toy/damped_oscillator.hpp>

#include <monopod/catalog.hpp>

// The families' catalogs: each folder's plants (blocks of a closed loop), robot models
// (what `monopod inspect` and `balance-point` know; the CLI name is the type's, in kebab
// case) and laws, at a representative instantiation. `families` is the list of them; a
// header that defines a plant, a model or a block in no list fails tests/cli/catalog_headers.
namespace monopod::robots {
struct dip_family {
  static constexpr std::string_view name = "dip";
  using plants = type_list<catalog::entry<PassiveFailurePlant<SpringyDip<double>>, "robots/dip/passive_failure.hpp",
                                          "the springy DIP on compliant ground whose spring can fail once">>;
  using models = type_list<
      catalog::entry<SpringyDip<double>, "robots/dip/springy_dip.hpp",
                     "springy double inverted pendulum (ICRA 2021, Fig. 1)">,
      catalog::entry<RigidDip<double>, "robots/dip/rigid_dip.hpp",
                     "the same robot with the leg spring locked at its static balance for qa = 0 (ICRA 2021, Sec. III)">>;
};
struct contact_family {
  static constexpr std::string_view name = "contact";
  using plants = type_list<
      catalog::entry<ContactPlant<SpringyDip<double>>, "robots/contact/contact_plant.hpp",
                     "a robot model on compliant ground: the springy-leg DIP">,
      catalog::entry<ContactPlant<RigidDip<double>>, "robots/contact/contact_plant.hpp",
                     "the same over the rigid-leg DIP, joint 2 locked">,
      catalog::entry<ContactPhasePlant<ContactPlant<SpringyDip<double>>>, "robots/contact/contact_phase_plant.hpp",
                     "a contact plant with its stance/flight phase as a located mode">>;
};
struct frank_family {
  static constexpr std::string_view name = "frank";
  using plants = type_list<catalog::entry<FrankPlant<double>, "robots/frank/plant.hpp",
                                          "FRANK on rigid ground, stance and flight with impact maps">>;
  using models = type_list<catalog::entry<Frank<double>, "robots/frank/frank.hpp",
                                          "FRANK, the series-elastic hopper (Terry, Piovan & Byl, Fig. 1, Table I); "
                                          "q = (x, y, theta, phi, L, La)">>;
};
struct slip_family {
  static constexpr std::string_view name = "slip";
  using models = type_list<catalog::entry<ActiveSlip<double>, "robots/slip/active_slip.hpp",
                                          "the active SLIP (Terry, Piovan & Byl, eqs. 1-2) in stance, FRANK's mB, K, l0; "
                                          "q = (theta, L) about the foot">>;
};
struct toy_family {
  static constexpr std::string_view name = "toy";
  using plants = type_list<catalog::entry<toy::DampedOscillator, "robots/toy/damped_oscillator.hpp",
                                          "a damped oscillator, the smallest complete plant">>;
  using blocks = type_list<catalog::entry<toy::PdLaw, "robots/toy/damped_oscillator.hpp",
                                          "PD law on a constant reference, the smallest complete block">>;
};

using families = type_list<dip_family, contact_family, frank_family, slip_family, toy_family>;
}  // namespace monopod::robots
