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

// What every block must have, checked one member at a time so that a block missing one
// gets one line naming it (see check_block below); the concept is the conjunction.
template <class B>
concept HasPorts = requires {
  typename B::inputs;
  typename B::outputs;
};
template <class B>
concept Block = HasPorts<B> && requires(const B& b) {
  typename B::scalar;
  typename B::state;
  { B::direct_feedthrough } -> std::convertible_to<bool>;
  { b.initial_state() } -> std::same_as<typename B::state>;
};

template <class B, class In>
concept HasUpdate = requires(const B& b, typename B::state& s, const In& in, double t) {
  b.update(s, in, t, t);
};

// Continuous block state (optional). A block with continuous state declares
//     static constexpr int continuous_size = NZ;                        // > 0
//     Eigen::Matrix<S, NZ, 1> initial_continuous() const;
//     template <class In, class Out>
//     void output(const state&, const Eigen::Matrix<S, NZ, 1>& z, const In&, Out&, double t) const;
//     template <class In>
//     void derivative(const state&, const Eigen::Matrix<S, NZ, 1>& z, const In&,
//                     Eigen::Matrix<S, NZ, 1>& dz, double t) const;
// The closed loop joins every block's z to the plant's state into one fixed-size vector that
// its integrator advances (see closed_loop.hpp); discrete update() stays for sampled parts.
template <class B>
constexpr int continuous_size_of() {
  if constexpr (requires { B::continuous_size; }) {
    return B::continuous_size;
  } else {
    return 0;
  }
}

// Optional inputs (optional): `using optional_inputs = signals<...>;` lists signals a block
// reads when an earlier block of its chain writes them, and computes for itself otherwise
// (a shared model evaluation: the balance law and the torque map read sig::dip_model when
// laws::FixedModelEvaluation precedes them). The chain checks them as inputs when some
// block produces them (order, size, algebraic loop) and does not ask the plant for them
// when none does. In output()/update() the block tests `if constexpr (provides_v<Sig, In>)`
// before get<Sig>(in).
template <class B>
struct optional_inputs_of {
  using type = signals<>;
};
template <class B>
  requires requires { typename B::optional_inputs; }
struct optional_inputs_of<B> {
  using type = typename B::optional_inputs;
};

// Warm-up (optional): a block whose discrete state is a window of past inputs (a preview
// buffer) declares `int preroll_ticks() const`; the chain's prime() then runs that many
// ticks of the plant-independent blocks before t0, so the window is full at t0.
template <class B>
int preroll_ticks_of(const B& b) {
  if constexpr (requires { { b.preroll_ticks() } -> std::convertible_to<int>; }) {
    return b.preroll_ticks();
  } else {
    return 0;
  }
}

namespace check {
template <class B>
struct block_declares_scalar { static constexpr bool value = false; };
template <class B>
struct block_declares_state { static constexpr bool value = false; };
template <class B>
struct block_declares_direct_feedthrough { static constexpr bool value = false; };
template <class B>
struct block_has_initial_state { static constexpr bool value = false; };
template <class B>
struct block_has_continuous_interface { static constexpr bool value = false; };
}  // namespace check

// The block concept, one member at a time: the first missing member gives the one error,
// naming the block in the note (check::block_declares_...<B>).
template <class B>
constexpr bool check_block() {
  if constexpr (!requires { typename B::scalar; }) {
    static_assert(check::block_declares_scalar<B>::value,
                  "monopod: block concept: a block must declare `using scalar = S;`");
    return false;
  } else if constexpr (!requires { typename B::state; }) {
    static_assert(check::block_declares_state<B>::value,
                  "monopod: block concept: a block must declare `struct state {...};` (may be empty)");
    return false;
  } else if constexpr (!requires { { B::direct_feedthrough } -> std::convertible_to<bool>; }) {
    static_assert(check::block_declares_direct_feedthrough<B>::value,
                  "monopod: block concept: a block must declare `static constexpr bool direct_feedthrough`");
    return false;
  } else if constexpr (!requires(const B& b) { { b.initial_state() } -> std::same_as<typename B::state>; }) {
    static_assert(check::block_has_initial_state<B>::value,
                  "monopod: block concept: a block must have `state initial_state() const`");
    return false;
  } else if constexpr (continuous_size_of<B>() > 0 &&
                       !requires(const B& b) {
                         { b.initial_continuous() } -> std::convertible_to<Eigen::Matrix<typename B::scalar, continuous_size_of<B>(), 1>>;
                       }) {
    static_assert(check::block_has_continuous_interface<B>::value,
                  "monopod: block concept: a block with continuous_size > 0 must have initial_continuous(), "
                  "output(s, z, in, out, t) and derivative(s, z, in, dz, t)");
    return false;
  } else {
    return true;
  }
}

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
