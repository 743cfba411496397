// Constant<Sig>: a source block (a held set point, an open-loop torque).
//
//   y = value
//
// Ports: out Sig (size Sig::size, the unit of Sig's tag); no inputs. No direct feedthrough,
// no state.
#pragma once

#include <monopod/bus.hpp>
#include <monopod/signal.hpp>

namespace monopod {

template <class Sig, class S = double>
struct Constant {
  using scalar = S;
  using inputs = signals<>;
  using outputs = signals<Sig>;
  static constexpr bool direct_feedthrough = false;
  struct state {};
  value_t<Sig, S> value = detail::zero_value<value_t<Sig, S>>();

  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In&, Out& out, double) const {
    get<Sig>(out) = value;
  }
};

}  // namespace monopod
