// Switch<Selector, A, B>: one of two sub-chains drives the same outputs, chosen each
// evaluation by a selector: a gain schedule, a pole switch, a stance/flight law.
//
//     switch_at(3.374, zeros_landing | law_landing, zeros_tracking | law_tracking)
//     switch_on<sig::mode>(flight_law, stance_law)      // B while the mode signal is non-zero
//
// A and B (blocks or chains) must write the same signals; the switch reads what either
// reads plus what the selector reads. Both keep their own state; every tick both advance
// (update) on the bus the active one filled, so the inactive branch's windows and held
// values stay current and a switch back is bumpless where the branches allow it. Evaluate
// the switch at a time event or a located mode change (hybrid.hpp) so the integrator never
// steps across it. Direct feedthrough if either branch has it or the selector reads an
// input. Blocks with continuous state are not allowed inside (one readable error).
#pragma once

#include <type_traits>
#include <utility>

#include <monopod/compose.hpp>

namespace monopod {

namespace check {
template <class A, class B>
struct switch_branches_write_the_same_signals {
  static constexpr bool value = false;
};
template <class A, class B>
struct switch_branches_are_discrete {
  static constexpr bool value = false;
};
}  // namespace check

namespace detail {
template <class L1, class L2>
struct same_tag_set;
template <class... A, class L2>
struct same_tag_set<signals<A...>, L2> {
  static constexpr bool value =
      sizeof...(A) == L2::count && (list_has_tag<typename A::tag, L2>::value && ... && true);
};
}  // namespace detail

// The selectors. A selector declares its inputs and `bool second(const In&, double t)`.
struct AtTime {
  using inputs = signals<>;
  double t_switch = 0.0;  // s: B from this time on
  template <class In>
  bool second(const In&, double t) const noexcept {
    return t >= t_switch;
  }
};
template <class Sig>
struct OnSignal {
  using inputs = signals<Sig>;
  template <class In>
  bool second(const In& in, double) const noexcept {
    return get<Sig>(in) != 0;
  }
};

template <class Selector, class A, class B>
struct Switch {
  using first_type = decltype(as_chain(std::declval<A>()));
  using second_type = decltype(as_chain(std::declval<B>()));
  using scalar = typename first_type::scalar;
  using outputs = typename first_type::outputs;
  using inputs = typename detail::subtract_unique<
      typename detail::concat<typename first_type::inputs, typename second_type::inputs,
                              typename Selector::inputs>::type,
      outputs>::type;
  using optional_inputs = typename detail::subtract_unique<
      typename detail::concat<typename first_type::optional_inputs, typename second_type::optional_inputs>::type,
      outputs>::type;
  static constexpr bool direct_feedthrough =
      first_type::direct_feedthrough || second_type::direct_feedthrough || Selector::inputs::count > 0;
  static_assert(detail::same_tag_set<typename first_type::outputs, typename second_type::outputs>::value ||
                    check::switch_branches_write_the_same_signals<first_type, second_type>::value,
                "monopod: Switch: the two branches must write the same signals");
  static_assert((first_type::continuous_size == 0 && second_type::continuous_size == 0) ||
                    check::switch_branches_are_discrete<first_type, second_type>::value,
                "monopod: Switch: a branch holds a block with continuous state");

  struct state {
    typename first_type::state first;
    typename second_type::state second;
  };

  Selector selector;
  first_type first;
  second_type second;

  state initial_state() const { return state{first.initial_state(), second.initial_state()}; }
  int preroll_ticks() const { return std::max(first.preroll_ticks(), second.preroll_ticks()); }

  // Which branch drives the outputs at (in, t).
  template <class In>
  bool second_active(const In& in, double t) const noexcept {
    return selector.second(in, t);
  }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double t) const {
    if (selector.second(in, t)) {
      second.evaluate(s.second, out.underlying_bus(), t);
    } else {
      first.evaluate(s.first, out.underlying_bus(), t);
    }
  }
  template <class In>
  void update(state& s, const In& in, double t, double dt) const {
    first.update(s.first, in.underlying_bus(), t, dt);
    second.update(s.second, in.underlying_bus(), t, dt);
  }
};

template <class A, class B>
auto switch_at(double t_switch, A a, B b) {
  using SA = decltype(as_chain(std::declval<A>()));
  using SB = decltype(as_chain(std::declval<B>()));
  return Switch<AtTime, A, B>{AtTime{t_switch}, SA{as_chain(std::move(a))}, SB{as_chain(std::move(b))}};
}
template <class Sig, class A, class B>
auto switch_on(A a, B b) {
  using SA = decltype(as_chain(std::declval<A>()));
  using SB = decltype(as_chain(std::declval<B>()));
  return Switch<OnSignal<Sig>, A, B>{OnSignal<Sig>{}, SA{as_chain(std::move(a))}, SB{as_chain(std::move(b))}};
}

}  // namespace monopod
