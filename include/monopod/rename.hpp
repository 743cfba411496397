// Port renaming: rename<From, ToTag>(block) is `block` with every port that carries From's
// tag carrying ToTag instead (same size), in its inputs or its outputs.
//
// It is how a block is inserted on a signal without editing either neighbour. A torque
// limit between the torque map and the plant:
//     ... | rename<sig::tau3, tag::tau3_raw>(laws::TorqueMap<double>{robot})
//         | Saturation<signal<tag::tau3_raw, 1>, sig::tau3>{-5.0, 5.0}   // laws/primitives
// The torque map now writes tau3_raw, the saturation reads it and writes tau3, the plant
// reads tau3 as before. The wrapped block is unchanged: its get<sig::tau3>(out) lands on
// the renamed slot of the bus through a mapping view, at no run-time cost.
//
// Misuse is one line at the call: renaming a signal the block has no port for ("monopod:
// rename: the block has no port with the signal to rename"), or to a tag the block already
// uses ("monopod: rename: the new tag is already one of the block's ports").
#pragma once

#include <type_traits>
#include <utility>

#include <monopod/block.hpp>
#include <monopod/compose.hpp>

namespace monopod {

namespace check {
template <class Block, class From>
struct block_has_port_to_rename {
  static constexpr bool value = false;
};
template <class Block, class ToTag>
struct renamed_tag_is_new {
  static constexpr bool value = false;
};
}  // namespace check

namespace detail {
template <class Sig, class FromTag, class ToTag>
struct rename_one {
  using type = Sig;
};
template <int N, class FromTag, class ToTag>
struct rename_one<signal<FromTag, N>, FromTag, ToTag> {
  using type = signal<ToTag, N>;
};
template <int N, class Parts, class FromTag, class ToTag>
struct rename_one<parts_signal<FromTag, N, Parts>, FromTag, ToTag> {
  using type = parts_signal<ToTag, N, Parts>;
};
template <class FromTag, class ToTag>
struct rename_one<fault_signal<FromTag>, FromTag, ToTag> {
  using type = fault_signal<ToTag>;
};
template <template <class> class V, class FromTag, class ToTag>
struct rename_one<struct_signal<FromTag, V>, FromTag, ToTag> {
  using type = struct_signal<ToTag, V>;
};
template <class List, class FromTag, class ToTag>
struct rename_list;
template <class... Sigs, class FromTag, class ToTag>
struct rename_list<signals<Sigs...>, FromTag, ToTag> {
  using type = signals<typename rename_one<Sigs, FromTag, ToTag>::type...>;
};

// A port view seen through the renaming: get<Sig> for Sig with FromTag reaches the
// signal with ToTag in the underlying view.
template <class View, class FromTag, class ToTag>
class renamed_view {
 public:
  using scalar = typename View::scalar;
  constexpr explicit renamed_view(const View& v) noexcept : view_{v} {}
  template <class Sig>
  constexpr decltype(auto) get() const noexcept {
    return view_.template get<typename rename_one<Sig, FromTag, ToTag>::type>();
  }
  template <class Sig>
  static constexpr bool provides = provides_v<typename rename_one<Sig, FromTag, ToTag>::type, View>;

 private:
  const View& view_;
};
}  // namespace detail

template <class Sig, class View, class F, class T>
constexpr decltype(auto) get(const detail::renamed_view<View, F, T>& v) noexcept {
  return v.template get<Sig>();
}

template <class B, class FromTag, class ToTag>
struct Renamed {
  using inner_type = B;
  using scalar = typename detail::scalar_or_double<B>::type;
  using inputs = typename detail::rename_list<typename B::inputs, FromTag, ToTag>::type;
  using outputs = typename detail::rename_list<typename B::outputs, FromTag, ToTag>::type;
  using optional_inputs = typename detail::rename_list<typename optional_inputs_of<B>::type, FromTag, ToTag>::type;
  static constexpr bool direct_feedthrough = detail::feedthrough_of<B>();
  static constexpr int continuous_size = continuous_size_of<B>();
  using state = typename detail::state_or_empty<B>::type;

  B inner;

  state initial_state() const { return inner.initial_state(); }
  auto initial_continuous() const
    requires(continuous_size > 0)
  {
    return inner.initial_continuous();
  }
  int preroll_ticks() const { return preroll_ticks_of(inner); }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double t) const {
    const detail::renamed_view<In, FromTag, ToTag> i{in};
    const detail::renamed_view<Out, FromTag, ToTag> o{out};
    inner.output(s, i, o, t);
  }
  template <class Z, class In, class Out>
  void output(const state& s, const Z& z, const In& in, Out& out, double t) const
    requires(continuous_size > 0)
  {
    const detail::renamed_view<In, FromTag, ToTag> i{in};
    const detail::renamed_view<Out, FromTag, ToTag> o{out};
    inner.output(s, z, i, o, t);
  }
  template <class Z, class In, class DZ>
  void derivative(const state& s, const Z& z, const In& in, DZ& dz, double t) const
    requires(continuous_size > 0)
  {
    const detail::renamed_view<In, FromTag, ToTag> i{in};
    inner.derivative(s, z, i, dz, t);
  }
  template <class In>
    requires HasUpdate<B, detail::renamed_view<In, FromTag, ToTag>>
  void update(state& s, const In& in, double t, double dt) const {
    const detail::renamed_view<In, FromTag, ToTag> i{in};
    inner.update(s, i, t, dt);
  }
};

// From: the signal (or its tag) to rename; ToTag: the tag it carries instead.
template <class From, class ToTag, HasPorts B>
constexpr auto rename(B block) {
  using FromTag = std::conditional_t<requires { typename From::tag; }, typename From::tag, From>;
  constexpr bool has = detail::list_has_tag<FromTag, typename B::inputs>::value || detail::list_has_tag<FromTag, typename B::outputs>::value;
  static_assert(has || check::block_has_port_to_rename<B, From>::value,
                "monopod: rename: the block has no port with the signal to rename");
  constexpr bool fresh =
      !detail::list_has_tag<ToTag, typename B::inputs>::value && !detail::list_has_tag<ToTag, typename B::outputs>::value;
  static_assert(!has || fresh || check::renamed_tag_is_new<B, ToTag>::value,
                "monopod: rename: the new tag is already one of the block's ports");
  return Renamed<B, FromTag, ToTag>{std::move(block)};
}

}  // namespace monopod
