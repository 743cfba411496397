// The block concept.
//
// A block is a plain type with immutable parameters (validated in its constructor) and a
// separate state type. It declares
//     using scalar  = S;                          // the scalar its values use
//     using inputs  = monopod::signals<...>;      // ports it reads
//     using outputs = monopod::signals<...>;      // ports it writes
//     static constexpr bool direct_feedthrough;   // do outputs depend on inputs right now?
//     struct state { ... };                       // fixed size, copyable (may be empty)
//     state initial_state() const;
//     template <class In, class Out>
//     void output(const state&, const In& in, Out& out, double t) const;   // pure
// and optionally, when it has discrete state,
//     template <class In>
//     void update(state&, const In& in, double t, double dt) const;       // one tick
// `in` and `out` are port views: get<sig::q<3>>(in) reads a declared input and
// get<sig::tau3>(out) = ... writes a declared output. A block with direct_feedthrough ==
// false must compute its outputs from its state alone (a delay, an observer's estimate).
#pragma once

#include <concepts>

#include <monopod/bus.hpp>

namespace monopod {

template <class B>
concept Block = requires(const B& b) {
  typename B::scalar;
  typename B::inputs;
  typename B::outputs;
  typename B::state;
  { B::direct_feedthrough } -> std::convertible_to<bool>;
  { b.initial_state() } -> std::same_as<typename B::state>;
};

template <class B, class In>
concept HasUpdate = requires(const B& b, typename B::state& s, const In& in, double t) {
  b.update(s, in, t, t);
};

// Marks a signal as the previous tick's value of another: the output of UnitDelay.
template <class Tag>
struct delayed {
  static constexpr const char* label = Tag::label;
  static constexpr const char* unit = Tag::unit;
  static constexpr const char* description = "previous tick's value";
};

// UnitDelay<Sig>: y[k] = x[k-1], the explicit state through which feedback closes.
// Ports: in Sig, out signal<delayed<Sig::tag>, Sig::size>. No direct feedthrough.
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

// Constant<Sig>: y = value. A source block (a held set point, an open-loop torque).
// Ports: out Sig. No inputs, no direct feedthrough, no state.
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
