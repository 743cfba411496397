// Catalogs from type lists: each family's umbrella header declares its blocks, plants and
// robot models once, as a type_list of catalog::entry, and everything that lists them
// (`monopod blocks`, the robots `inspect` knows, the README's tables) reads those lists.
//
//     struct balance_family {
//       static constexpr std::string_view name = "balance";
//       using blocks = type_list<
//           catalog::entry<Command<double>, "laws/balance/command.hpp", "the command schedule qc">, ...>;
//     };
//
// An entry names a type (a template is listed by a representative instantiation: the ports
// shown are that instantiation's), the header that declares it (below include/monopod/) and
// a one-line description. A type that declares `static constexpr ... description` gives its
// own: its entry leaves the description out, and giving both does not compile. What the
// type declares itself (ports, sizes, units, direct feedthrough, nq, nv, nu) is read from it.
// tests/cli/catalog_headers.cmake fails when a header of a family folder defines a block,
// plant or model that no list names, or names it with another header.
#pragma once

#include <cstddef>
#include <string_view>
#include <type_traits>

namespace monopod {

template <class... Ts>
struct type_list {
  static constexpr std::size_t size = sizeof...(Ts);
};

// The lists one after the other.
template <class... Ls>
struct concat_lists;
template <>
struct concat_lists<> {
  using type = type_list<>;
};
template <class... A>
struct concat_lists<type_list<A...>> {
  using type = type_list<A...>;
};
template <class... A, class... B, class... Rest>
struct concat_lists<type_list<A...>, type_list<B...>, Rest...> {
  using type = typename concat_lists<type_list<A..., B...>, Rest...>::type;
};

// f(std::type_identity<T>{}) for each T of the list, in order.
template <class... Ts, class F>
constexpr void for_each_type(type_list<Ts...>, F&& f) {
  (f(std::type_identity<Ts>{}), ...);
}

namespace catalog {

// A string literal as a template argument.
template <std::size_t N>
struct text {
  char value[N]{};
  constexpr text(const char (&s)[N]) {  // NOLINT: implicit, so that entry<T, "..."> reads as written
    for (std::size_t i = 0; i < N; ++i) value[i] = s[i];
  }
  [[nodiscard]] constexpr std::string_view view() const { return {value, N - 1}; }
};

template <class T>
concept describes_itself = requires {
  { std::string_view{T::description} };
};

template <class T, text Header, text What = "">
struct entry {
  using type = T;
  static constexpr std::string_view header = Header.view();
  static_assert(!header.empty(), "monopod: catalog entry: give the header the type is declared in");
  static_assert(What.view().empty() != !describes_itself<T>,
                "monopod: catalog entry: give the description either in the entry or as T::description, once");
  static constexpr std::string_view what = [] {
    if constexpr (describes_itself<T>)
      return std::string_view{T::description};
    else
      return What.view();
  }();
};

// A family's lists; a family without one has none of that kind.
template <class F>
struct blocks_of {
  using type = type_list<>;
};
template <class F>
  requires requires { typename F::blocks; }
struct blocks_of<F> {
  using type = typename F::blocks;
};
template <class F>
struct plants_of {
  using type = type_list<>;
};
template <class F>
  requires requires { typename F::plants; }
struct plants_of<F> {
  using type = typename F::plants;
};
template <class F>
struct models_of {
  using type = type_list<>;
};
template <class F>
  requires requires { typename F::models; }
struct models_of<F> {
  using type = typename F::models;
};

// Every model entry of a list of families, in order.
template <class Families>
struct all_models;
template <class... F>
struct all_models<type_list<F...>> {
  using type = typename concat_lists<typename models_of<F>::type...>::type;
};

}  // namespace catalog
}  // namespace monopod
