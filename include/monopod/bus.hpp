// A bus: one value per named signal, laid out flat. get<Sig>(bus) reaches a value by tag.
//
// The checks made here are the ones every port access goes through:
//   - "missing signal": the bus has no signal with Sig's tag;
//   - "size mismatch":  it has the tag with another size.
// Each is one static_assert whose note names the bus lookup and the signal.
#pragma once

#include <concepts>
#include <type_traits>

#include <monopod/signal.hpp>
#include <monopod/type_list.hpp>

namespace monopod {

namespace detail {
template <class T>
constexpr T zero_value() {
  if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
    return T{};
  } else if constexpr (requires { T::Zero(); }) {
    return T::Zero();  // Eigen leaves default-constructed storage uninitialised
  } else {
    return T(0);  // a scalar class type (a dual number)
  }
}

template <class S, class Sig>
struct slot {
  value_t<Sig, S> value = zero_value<value_t<Sig, S>>();
};

}  // namespace detail

// Compile-time diagnostics. Their names appear in the compiler's note, with the block
// and signal types filled in, under the one-line static_assert message.
namespace check {
template <class Where, class Sig>
struct signal_is_provided {
  static constexpr bool value = false;
};
template <class Where, class Sig, class Provided>
struct signal_sizes_agree {
  static constexpr bool value = false;
};
template <class Block, class Sig>
struct port_is_declared {
  static constexpr bool value = false;
};
template <class Where, class... Sigs>
struct signals_are_unique {
  static constexpr bool value = false;
};
}  // namespace check

template <class S, class... Sigs>
struct bus : detail::slot<S, Sigs>... {
  using scalar = S;
  using list = signals<Sigs...>;
  static_assert(detail::tags_unique<Sigs...>() || check::signals_are_unique<bus, Sigs...>::value,
                "monopod: duplicate signal: two signals of a bus carry the same tag");

  template <class Tag>
  static constexpr int index_of = detail::index_of_tag<Tag, Sigs...>();
  template <class Sig>
  static constexpr bool has = index_of<typename Sig::tag> >= 0;
};

template <class S, class List>
struct bus_of_impl;
template <class S, class... Sigs>
struct bus_of_impl<S, signals<Sigs...>> {
  using type = bus<S, Sigs...>;
};
template <class S, class List>
using bus_of = typename bus_of_impl<S, List>::type;

// Static lookup with the two port checks. `Where` names the block doing the lookup.
template <class Where, class Sig, class S, class... Sigs>
constexpr bool check_lookup() {
  constexpr int i = detail::index_of_tag<typename Sig::tag, Sigs...>();
  if constexpr (i < 0) {
    static_assert(i >= 0 || check::signal_is_provided<Where, Sig>::value,
                  "monopod: missing signal: a block reads a signal that nothing before it provides");
    return false;
  } else {
    using Found = typename detail::nth<i, Sigs...>::type;
    static_assert(Found::size == Sig::size || check::signal_sizes_agree<Where, Sig, Found>::value,
                  "monopod: size mismatch: a block's port and the signal it connects to differ in size");
    return Found::size == Sig::size;
  }
}

template <class Sig, class S, class... Sigs>
constexpr value_t<Sig, S>& get(bus<S, Sigs...>& b) noexcept {
  constexpr bool ok = check_lookup<bus<S, Sigs...>, Sig, S, Sigs...>();
  if constexpr (ok) {
    using Found = typename detail::nth<detail::index_of_tag<typename Sig::tag, Sigs...>(), Sigs...>::type;
    return static_cast<detail::slot<S, Found>&>(b).value;
  } else {
    return *static_cast<value_t<Sig, S>*>(nullptr);  // unreachable: a static_assert fired
  }
}
template <class Sig, class S, class... Sigs>
constexpr const value_t<Sig, S>& get(const bus<S, Sigs...>& b) noexcept {
  return get<Sig>(const_cast<bus<S, Sigs...>&>(b));
}

// A block's window onto a larger bus: it may reach only the signals in List. Reaching one
// outside it is a "signal not declared" error naming the block. Costs one reference.
template <class Block, class Bus, class List, bool Mutable>
class port_view;

template <class Block, class Bus, class... Declared, bool Mutable>
class port_view<Block, Bus, signals<Declared...>, Mutable> {
 public:
  using bus_type = std::conditional_t<Mutable, Bus, const Bus>;
  using scalar = typename Bus::scalar;
  constexpr explicit port_view(bus_type& b) noexcept : bus_{b} {}

  template <class Sig>
  constexpr decltype(auto) get() const noexcept {
    constexpr int i = detail::index_of_tag<typename Sig::tag, Declared...>();
    static_assert(i >= 0 || check::port_is_declared<Block, Sig>::value,
                  "monopod: undeclared port: a block reaches a signal missing from its inputs/outputs lists");
    return monopod::get<Sig>(bus_);
  }
  // The whole bus, for combinators that evaluate a sub-chain in place (monopod::Switch);
  // a block reaches its ports through get<Sig>, never through this.
  constexpr bus_type& underlying_bus() const noexcept { return bus_; }
  // Sig is declared here and carried by the bus (for a block's optional inputs, block.hpp).
  template <class Sig>
  static constexpr bool provides =
      detail::index_of_tag<typename Sig::tag, Declared...>() >= 0 && std::remove_const_t<Bus>::template has<Sig>;

 private:
  bus_type& bus_;
};

template <class Sig, class Block, class Bus, class List, bool M>
constexpr decltype(auto) get(const port_view<Block, Bus, List, M>& v) noexcept {
  return v.template get<Sig>();
}

// Whether get<Sig>(view) may be called on a block's input view: the view declares Sig and
// its bus carries it (port_view, a renamed view), or it is a bus that carries Sig. A block
// tests its optional inputs with it (`if constexpr (provides_v<Sig, In>)`, block.hpp).
template <class Sig, class View>
constexpr bool provides() {
  using V = std::remove_cvref_t<View>;
  if constexpr (requires { { V::template provides<Sig> } -> std::convertible_to<bool>; }) {
    return V::template provides<Sig>;
  } else if constexpr (requires { { V::template has<Sig> } -> std::convertible_to<bool>; }) {
    return V::template has<Sig>;
  } else {
    return false;
  }
}
template <class Sig, class View>
inline constexpr bool provides_v = provides<Sig, View>();

}  // namespace monopod
