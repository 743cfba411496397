// The wiring checks of a closed loop: plant, controller chain and stepper fit together.
//
//   - plant concept: the plant declares scalar, inputs, outputs, state_size (concepts.hpp);
//   - missing signal: a block reads a signal that neither the plant nor a block provides
//     (time, sig::t, is always there);
//   - size mismatch: a block's port and the plant output it connects to differ in size;
//   - missing signal, for the plant: a plant input no block writes;
//   - stepper concept: the integrator steps the loop's state vector (concepts.hpp);
//   - integrator size: a sized integrator (Rk4<N>, ...) has N = plant state + controller
//     continuous states (sim::state_size<Plant, Controller>).
// Each is one static_assert with a one-line message, the offending block or signal named in
// the note. `LoopWiring<P, Chain, Integrator>::ok` is true when all passed (and the chain's own
// join checks, compose.hpp): the runner instantiates its evaluation code only then, so a
// wiring error gives its one line and nothing else.
#pragma once

#include <type_traits>
#include <utility>

#include <monopod/compose.hpp>
#include <monopod/concepts.hpp>
#include <monopod/type_list.hpp>
#include <monopod/types.hpp>

namespace monopod::sim {

namespace check {
template <class Integrator, int IntegratorSize, int LoopSize>
struct integrator_sized_for_loop {
  static constexpr bool value = false;
};
}  // namespace check

namespace detail {
// A block input must come from the chain or from the plant's outputs (or be time).
template <class Block, class Sig, class ChainOutputs, class PlantOutputs>
constexpr bool check_provided() {
  using Tag = typename Sig::tag;
  constexpr bool from_plant = monopod::detail::list_has_tag<Tag, PlantOutputs>::value;
  constexpr bool ok = std::is_same_v<Tag, tag::t> || from_plant ||
                      monopod::detail::list_has_tag<Tag, ChainOutputs>::value;
  static_assert(ok || monopod::check::signal_is_provided<Block, Sig>::value,
                "monopod: missing signal: a block reads a signal that neither the plant nor a block provides");
  if constexpr (from_plant) {
    using Found = typename monopod::detail::signal_with_tag<Tag, PlantOutputs>::type;
    static_assert(Found::size == Sig::size || monopod::check::signal_sizes_agree<Block, Sig, Found>::value,
                  "monopod: size mismatch: a block's port and the signal it connects to differ in size");
    return Found::size == Sig::size;
  } else {
    return ok;
  }
}
template <class Block, class ChainOutputs, class PlantOutputs, class... Ins>
constexpr bool check_block_provided(signals<Ins...>) {
  return (check_provided<Block, Ins, ChainOutputs, PlantOutputs>() && ...);
}
template <class ChainT, class PlantOutputs, class... Bs>
constexpr bool check_all_provided(const std::tuple<Bs...>*) {
  return (check_block_provided<Bs, typename ChainT::outputs, PlantOutputs>(typename Bs::inputs{}) && ...);
}
template <class PlantT, class ChainOutputs, class... Ins>
constexpr bool check_plant_inputs(signals<Ins...>) {
  return (check_provided<PlantT, Ins, ChainOutputs, signals<>>() && ...);
}
}  // namespace detail

template <class P, class Chain, class Integrator>
struct LoopWiring {
  static constexpr bool plant_ok = check_plant<P>();

  // The plant's state size, 0 for a plant that fails its check (which then reports the one
  // error, not every use of P::state_size after it).
  static constexpr int plant_size = plant_ok ? plant_state_size<P> : 0;
  static constexpr int size = plant_size + Chain::continuous_size;

  static constexpr bool signals_ok = [] {
    if constexpr (plant_ok && Chain::wiring_ok) {
      return detail::check_all_provided<Chain, typename P::outputs>(
                 static_cast<const typename Chain::blocks_type*>(nullptr)) &&
             detail::check_plant_inputs<P, typename Chain::outputs>(typename P::inputs{});
    } else {
      return false;
    }
  }();

  static constexpr bool integrator_size_ok = [] {
    if constexpr (requires { Integrator::size; }) {
      static_assert(Integrator::size == size ||
                        check::integrator_sized_for_loop<Integrator, Integrator::size, size>::value,
                    "monopod: integrator size: the integrator's N is not the loop's state size "
                    "(plant state + controller continuous states); use sim::state_size<Plant, Controller>");
      return Integrator::size == size;
    } else {
      return true;
    }
  }();

  static constexpr bool stepper_ok = [] {
    if constexpr (plant_ok && integrator_size_ok) {
      return integrators::check_stepper<Integrator, Vec<typename P::scalar, size>>();
    } else {
      return false;
    }
  }();

  static constexpr bool ok = plant_ok && signals_ok && integrator_size_ok && stepper_ok;
};

}  // namespace monopod::sim
