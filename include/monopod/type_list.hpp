// Compile-time lists: the signal lists (signals<...>) that ports, buses and chains are built
// from, and the type packs of a chain's blocks. Everything here is a type-level function,
// evaluated by the compiler; nothing reaches the hot loop.
//
// Over signals<...> (a signal is found by its tag, whatever its size):
//   concat<L...>::type                  L1, L2, ... joined, in order
//   list_has_tag<Tag, L>::value         L holds a signal with Tag
//   signal_with_tag<Tag, L>::type       that signal (void when there is none)
//   subtract_unique<In, Out>::type      the signals of In whose tag is not in Out, each tag
//                                       once (first occurrence kept)
// Over a pack Sigs... of signals:
//   index_of_tag<Tag, Sigs...>()        index of the first signal with Tag, or -1
//   nth<I, Sigs...>::type               the I-th signal
//   tags_unique<Sigs...>()              no tag appears twice
// Over a pack Bs... of blocks:
//   producer_of<Tag, Bs...>()           index of the first block whose outputs carry Tag, or -1
//   count_type<T, Bs...>()              how many of Bs are T
//   index_of_type<T, Bs...>()           index of the first T in Bs, or -1
#pragma once

#include <type_traits>

#include <monopod/signal.hpp>

namespace monopod::detail {

// ---- signals<...> ------------------------------------------------------------------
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

// ---- packs of signals --------------------------------------------------------------
template <class Tag, class... Sigs>
constexpr int index_of_tag() {
  constexpr bool hits[] = {std::is_same_v<typename Sigs::tag, Tag>..., false};
  for (int i = 0; i < static_cast<int>(sizeof...(Sigs)); ++i)
    if (hits[i]) return i;
  return -1;
}

template <int I, class... Sigs>
struct nth;
template <class First, class... Rest>
struct nth<0, First, Rest...> {
  using type = First;
};
template <int I, class First, class... Rest>
struct nth<I, First, Rest...> : nth<I - 1, Rest...> {};

template <class... Sigs>
constexpr bool tags_unique() {
  constexpr int n = sizeof...(Sigs);
  constexpr int idx[] = {index_of_tag<typename Sigs::tag, Sigs...>()..., 0};
  for (int i = 0; i < n; ++i)
    if (idx[i] != i) return false;
  return true;
}

// ---- packs of blocks ---------------------------------------------------------------
template <class Tag, class... Bs>
constexpr int producer_of() {
  constexpr bool hits[] = {list_has_tag<Tag, typename Bs::outputs>::value..., false};
  for (int i = 0; i < static_cast<int>(sizeof...(Bs)); ++i)
    if (hits[i]) return i;
  return -1;
}

template <class T, class... Bs>
constexpr int count_type() {
  return (static_cast<int>(std::is_same_v<T, Bs>) + ... + 0);
}
template <class T, class... Bs>
constexpr int index_of_type() {
  constexpr bool hits[] = {std::is_same_v<T, Bs>..., false};
  for (int i = 0; i < static_cast<int>(sizeof...(Bs)); ++i)
    if (hits[i]) return i;
  return -1;
}

}  // namespace monopod::detail
