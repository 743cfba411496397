// Series composition of blocks: a | b | c.
//
// A Chain<Bs...> is flat (a fold over an index sequence, never nested): `chain | block`
// appends. It evaluates every block on one shared bus: first the blocks without direct
// feedthrough (their outputs come from state), then the others in the written order.
// The checks at the join, each one static_assert with a one-line message:
//   - size mismatch: two blocks give one tag different sizes;
//   - algebraic loop: a block reads a signal produced by itself or a later block that has
//     direct feedthrough (close such feedback through UnitDelay or a stateful block);
//   - duplicate output: two blocks write the same signal;
//   - scalar mismatch: blocks use different scalar types.
// A signal that nothing in the chain produces is an external input; the closed-loop runner
// checks that the plant provides it ("missing signal", naming the block that reads it).
#pragma once

#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include <monopod/block.hpp>

namespace monopod {

namespace check {
template <class Reader, class Sig, class Producer>
struct no_algebraic_loop {
  static constexpr bool value = false;
};
template <class First, class Second, class Sig>
struct single_producer {
  static constexpr bool value = false;
};
template <class Block, class Scalar, class ChainScalar>
struct scalars_agree {
  static constexpr bool value = false;
};
}  // namespace check

namespace detail {
// ---- type-list helpers over signals<...> --------------------------------------------
template <class... Ls>
struct concat;
template <>
struct concat<> {
  using type = signals<>;
};
template <class... A>
struct concat<signals<A...>> {
  using type = signals<A...>;
};
template <class... A, class... B, class... Rest>
struct concat<signals<A...>, signals<B...>, Rest...> : concat<signals<A..., B...>, Rest...> {};

template <class Tag, class List>
struct list_has_tag;
template <class Tag, class... Sigs>
struct list_has_tag<Tag, signals<Sigs...>>
    : std::bool_constant<(std::is_same_v<Tag, typename Sigs::tag> || ...)> {};

// Signals of In whose tag is not in Out, first occurrence kept.
template <class In, class Out, class Acc = signals<>>
struct subtract_unique;
template <class Out, class Acc>
struct subtract_unique<signals<>, Out, Acc> {
  using type = Acc;
};
template <class First, class... Rest, class Out, class... Acc>
struct subtract_unique<signals<First, Rest...>, Out, signals<Acc...>>
    : subtract_unique<signals<Rest...>, Out,
                      std::conditional_t<list_has_tag<typename First::tag, Out>::value ||
                                             list_has_tag<typename First::tag, signals<Acc...>>::value,
                                         signals<Acc...>, signals<Acc..., First>>> {};

template <class List>
struct signals_as_tuple;
template <class... Sigs>
struct signals_as_tuple<signals<Sigs...>> {
  using type = std::tuple<Sigs...>;
};

// Index of the block (in Bs...) whose outputs carry Tag, or -1.
template <class Tag, class... Bs>
constexpr int producer_of() {
  constexpr bool hits[] = {list_has_tag<Tag, typename Bs::outputs>::value..., false};
  for (int i = 0; i < static_cast<int>(sizeof...(Bs)); ++i)
    if (hits[i]) return i;
  return -1;
}

template <class Tag, class List>
struct signal_with_tag;
template <class Tag, class First, class... Rest>
struct signal_with_tag<Tag, signals<First, Rest...>>
    : std::conditional<std::is_same_v<Tag, typename First::tag>, First,
                       typename signal_with_tag<Tag, signals<Rest...>>::type> {};
template <class Tag>
struct signal_with_tag<Tag, signals<>> {
  using type = void;
};

// Checks one input Sig of the K-th block Reader against the chain's producers.
template <int K, class Reader, class Sig, class... Bs>
constexpr bool check_input() {
  constexpr int j = producer_of<typename Sig::tag, Bs...>();
  if constexpr (j >= 0) {
    using Producer = std::tuple_element_t<static_cast<std::size_t>(j), std::tuple<Bs...>>;
    using Produced = typename signal_with_tag<typename Sig::tag, typename Producer::outputs>::type;
    static_assert(Produced::size == Sig::size || check::signal_sizes_agree<Reader, Sig, Produced>::value,
                  "monopod: size mismatch: a block's port and the signal it connects to differ in size");
    constexpr bool no_loop = j < K || !Producer::direct_feedthrough;
    static_assert(no_loop || check::no_algebraic_loop<Reader, Sig, Producer>::value,
                  "monopod: algebraic loop: a block reads a signal that it or a later direct-feedthrough "
                  "block computes; close the loop through monopod::UnitDelay");
    return no_loop && Produced::size == Sig::size;
  } else {
    return true;
  }
}

template <int K, class Reader, class... Bs, class... Ins>
constexpr bool check_block_inputs(signals<Ins...>) {
  return (check_input<K, Reader, Ins, Bs...>() && ...);
}

// Outputs of block K must not be written by any earlier block.
template <int K, class Writer, class Sig, class... Bs>
constexpr bool check_output() {
  constexpr int j = producer_of<typename Sig::tag, Bs...>();
  using First = std::tuple_element_t<static_cast<std::size_t>(j), std::tuple<Bs...>>;
  static_assert(j == K || check::single_producer<First, Writer, Sig>::value,
                "monopod: duplicate output: two blocks of a chain write the same signal");
  return j == K;
}
template <int K, class Writer, class... Bs, class... Outs>
constexpr bool check_block_outputs(signals<Outs...>) {
  return (check_output<K, Writer, Outs, Bs...>() && ...);
}

template <class... Bs, std::size_t... K>
constexpr bool check_chain(std::index_sequence<K...>) {
  return ((check_block_inputs<static_cast<int>(K), Bs, Bs...>(typename Bs::inputs{}) &&
           check_block_outputs<static_cast<int>(K), Bs, Bs...>(typename Bs::outputs{})) && ...);
}

template <class First, class... Rest>
struct first_scalar {
  using type = typename First::scalar;
};
}  // namespace detail

template <Block... Bs>
class Chain {
  static_assert(sizeof...(Bs) >= 1, "monopod: a chain holds at least one block");

 public:
  using scalar = typename detail::first_scalar<Bs...>::type;
  using outputs = typename detail::concat<typename Bs::outputs...>::type;
  using inputs = typename detail::subtract_unique<typename detail::concat<typename Bs::inputs...>::type,
                                                  outputs>::type;
  using blocks_type = std::tuple<Bs...>;
  static constexpr bool direct_feedthrough = (Bs::direct_feedthrough || ...);
  static constexpr std::size_t size = sizeof...(Bs);
  // True when every join check passed; the evaluation code is only instantiated then, so
  // a wiring error yields its one static_assert and nothing else.
  static constexpr bool wiring_ok = detail::check_chain<Bs...>(std::index_sequence_for<Bs...>{});

  struct state {
    std::tuple<typename Bs::state...> blocks;
  };

  constexpr explicit Chain(Bs... bs) : blocks_{std::move(bs)...} {
    static_assert(((std::is_same_v<typename Bs::scalar, scalar> ||
                    check::scalars_agree<Bs, typename Bs::scalar, scalar>::value) && ...),
                  "monopod: scalar mismatch: the blocks of a chain use different scalar types");
    [[maybe_unused]] constexpr bool checked = wiring_ok;  // runs the join checks here
  }
  constexpr explicit Chain(std::tuple<Bs...> bs) : Chain(std::make_from_tuple<Chain>(std::move(bs))) {}

  state initial_state() const {
    return std::apply([](const Bs&... b) { return state{{b.initial_state()...}}; }, blocks_);
  }

  // Computes every block's outputs on `bus`, which must hold the chain's inputs and outputs.
  template <class Bus>
  void evaluate(const state& s, Bus& bus, double t) const {
    if constexpr (wiring_ok) {
      evaluate_pass<false>(s, bus, t, std::index_sequence_for<Bs...>{});
      evaluate_pass<true>(s, bus, t, std::index_sequence_for<Bs...>{});
    }
  }

  // One discrete tick of every block that has state to advance.
  template <class Bus>
  void update(state& s, const Bus& bus, double t, double dt) const {
    if constexpr (wiring_ok) update_all(s, bus, t, dt, std::index_sequence_for<Bs...>{});
  }

  const blocks_type& blocks() const noexcept { return blocks_; }
  template <std::size_t I>
  const auto& block() const noexcept {
    return std::get<I>(blocks_);
  }

 private:
  template <bool Feedthrough, class Bus, std::size_t... K>
  void evaluate_pass(const state& s, Bus& bus, double t, std::index_sequence<K...>) const {
    (evaluate_one<Feedthrough, K>(s, bus, t), ...);
  }
  template <bool Feedthrough, std::size_t K, class Bus>
  void evaluate_one(const state& s, Bus& bus, double t) const {
    using B = std::tuple_element_t<K, blocks_type>;
    if constexpr (B::direct_feedthrough == Feedthrough) {
      const port_view<B, Bus, typename B::inputs, false> in{bus};
      const port_view<B, Bus, typename B::outputs, true> out{bus};
      std::get<K>(blocks_).output(std::get<K>(s.blocks), in, out, t);
    }
  }
  template <class Bus, std::size_t... K>
  void update_all(state& s, const Bus& bus, double t, double dt, std::index_sequence<K...>) const {
    (update_one<K>(s, bus, t, dt), ...);
  }
  template <std::size_t K, class Bus>
  void update_one(state& s, const Bus& bus, double t, double dt) const {
    using B = std::tuple_element_t<K, blocks_type>;
    using In = port_view<B, Bus, typename B::inputs, false>;
    if constexpr (HasUpdate<B, In>) {
      const In in{bus};
      std::get<K>(blocks_).update(std::get<K>(s.blocks), in, t, dt);
    }
  }

  blocks_type blocks_;
};

template <class T>
struct is_chain : std::false_type {};
template <class... Bs>
struct is_chain<Chain<Bs...>> : std::true_type {};

template <Block A, Block B>
  requires(!is_chain<A>::value && !is_chain<B>::value)
constexpr auto operator|(A a, B b) {
  return Chain<A, B>{std::move(a), std::move(b)};
}
template <class... As, Block B>
  requires(!is_chain<B>::value)
constexpr auto operator|(Chain<As...> a, B b) {
  return Chain<As..., B>{std::tuple_cat(a.blocks(), std::tuple<B>{std::move(b)})};
}
template <class... As, class... Bs>
constexpr auto operator|(Chain<As...> a, Chain<Bs...> b) {
  return Chain<As..., Bs...>{std::tuple_cat(a.blocks(), b.blocks())};
}

// A single block used where a chain is expected.
template <Block B>
constexpr auto as_chain(B b) {
  if constexpr (is_chain<B>::value) {
    return b;
  } else {
    return Chain<B>{std::move(b)};
  }
}

}  // namespace monopod
