// The block interface: what a block declares, and the accessors of its optional members.
// The concept itself and its one-line check (check_block<B>()) are in <monopod/concepts.hpp>;
// the primitive blocks (UnitDelay, Constant, Saturation, ...) in <monopod/laws/primitives.hpp>.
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

#include <monopod/bus.hpp>
#include <monopod/concepts.hpp>

namespace monopod {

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
// continuous_size_of<B>() (concepts.hpp) is NZ, or 0 for a block without continuous state.
//
// Optional inputs (optional): `using optional_inputs = signals<...>;` lists signals a block
// reads when another block of its chain writes them, and computes for itself otherwise
// (a shared model evaluation: the balance law and the torque map read sig::dip_model when
// laws::FixedModelEvaluation precedes them). The chain checks them as inputs when some
// block produces them (size, algebraic loop; the producer is evaluated first) and does not ask the plant for them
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

}  // namespace monopod
