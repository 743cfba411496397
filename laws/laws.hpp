// Umbrella header of every law family: balance (ICRA 2021), HOSM, FRANK and its step-length
// planner, and the generic blocks and combinators any chain may use. A program that needs
// one family includes that family's header (it compiles less).
//
// Each family's catalog is one type list in its umbrella header (balance_family,
// hosm_family, frank_family, step_planner_family; primitives_family below); `families` is
// the list of them, which `monopod blocks` and the README's block table are made from.
#pragma once
#include <monopod/laws/balance.hpp>
#include <monopod/laws/hosm.hpp>
#include <monopod/laws/frank.hpp>
#include <monopod/laws/frank/step_planner.hpp>
#include <monopod/laws/primitives.hpp>

#include <monopod/catalog.hpp>
#include <monopod/decimate.hpp>
#include <monopod/rename.hpp>
#include <monopod/switch.hpp>

namespace monopod::laws {
// The generic blocks and combinators, each at a representative instantiation (the ports
// shown are those of these signals and inner blocks).
struct primitives_family {
  static constexpr std::string_view name = "primitives";
  using blocks = type_list<
      catalog::entry<Saturation<sig::tau3_demand, sig::tau3>, "laws/primitives/saturation.hpp", "elementwise limit of a signal, NaN to 0">,
      catalog::entry<UnitDelay<sig::tau3>, "laws/primitives/unit_delay.hpp", "the previous tick's value: the state feedback closes through">,
      catalog::entry<Constant<sig::qc>, "laws/primitives/constant.hpp", "a held value: a set point, an open-loop input">,
      catalog::entry<Renamed<TorqueMap<double>, tag::tau3, tag::tau3_demand>, "rename.hpp",
                     "a block with one port renamed (rename<From, To>(block))">,
      catalog::entry<Decimated<PreviewFilter<2048>>, "decimate.hpp", "a block advanced once every factor ticks">,
      catalog::entry<Switch<AtTime, ZeroInsertion<double>, ZeroInsertion<double>>, "switch.hpp",
                     "one of two blocks or chains, chosen by time or by a signal">>;
};

using families = type_list<primitives_family, balance_family, hosm_family, frank_family, step_planner_family>;
}  // namespace monopod::laws
