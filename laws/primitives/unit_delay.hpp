// UnitDelay<Sig>: the previous tick's value of a signal, the explicit state through which
// feedback closes (a chain rejects a cycle of direct-feedthrough blocks as an algebraic
// loop; a UnitDelay on the cycle breaks it).
//
//   y[k] = x[k-1],  y[0] = initial
//
// Ports: in Sig (size Sig::size, the unit of Sig's tag); out delayed<Sig::tag> (same size
// and unit). No direct feedthrough: the output is the state; update() stores the input.
// Discrete state: the held value.
#pragma once

#include <monopod/bus.hpp>
#include <monopod/signal.hpp>

namespace monopod {

// Marks a signal as the previous tick's value of another: the output of UnitDelay.
template <class Tag>
struct delayed {
  static constexpr const char* label = Tag::label;
  static constexpr const char* unit = Tag::unit;
  static constexpr const char* description = "previous tick's value";
};

template <class Sig, class S = double>
struct UnitDelay {
  using scalar = S;
  using delayed_signal = signal<delayed<typename Sig::tag>, Sig::size>;
  using inputs = signals<Sig>;
  using outputs = signals<delayed_signal>;
  static constexpr bool direct_feedthrough = false;
  struct state {
    value_t<Sig, S> previous = detail::zero_value<value_t<Sig, S>>();
  };
  value_t<Sig, S> initial = detail::zero_value<value_t<Sig, S>>();

  state initial_state() const { return state{initial}; }
  template <class In, class Out>
  void output(const state& s, const In&, Out& out, double) const {
    get<delayed_signal>(out) = s.previous;
  }
  template <class In>
  void update(state& s, const In& in, double, double) const {
    s.previous = get<Sig>(in);
  }
};

}  // namespace monopod
