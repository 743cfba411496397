// ContactPhasePlant<Inner>: any contact plant (ContactPlant, PassiveFailurePlant, ...) with
// the stance/flight phase of its contact point 0 as a plant mode, so that a controller can
// switch laws exactly at the located lift-off and touchdown (hybrid.hpp).
//
// The inner plant's touchdown and lift-off guards are witnesses (the compliant contact is
// continuous, nothing jumps). Here they are replaced by two guards of the same names that
// cut (a reset that changes only the mode): "liftoff" (foot height rising through 0, watched
// in stance) sets the phase to flight, "touchdown" (falling through 0, watched in flight) sets
// it to stance. A step never straddles a phase change, so a law switched on the phase is
// never evaluated on both sides of it within one integrator step. The inner plant's other
// guards (e.g. "spring_failure") are forwarded with the inner mode.
//
// Mode: inner mode + flight_bit * (1 in flight); the run starts in stance (mode = inner
// mode). State, derivative and outputs are the inner plant's, plus
//   out  sig::airborne   1 in flight (after a located lift-off, before the next touchdown), else 0
// No allocation; all member functions const.
#pragma once

#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

#include <monopod/hybrid.hpp>
#include <monopod/scalar.hpp>
#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(airborne, "-", "1 between a located lift-off and the next touchdown of contact point 0, else 0");
}  // namespace tag
namespace sig {
using airborne = signal<tag::airborne, 1>;
}  // namespace sig
}  // namespace monopod

namespace monopod::robots {

namespace contact_phase_detail {
template <class List, class X>
struct append;
template <class... A, class X>
struct append<signals<A...>, X> {
  using type = signals<A..., X>;
};
template <class G>
constexpr bool is_foot_contact_guard() {
  const std::string_view n = G::name;
  return n == "touchdown" || n == "liftoff";
}
}  // namespace contact_phase_detail

template <class Inner>
class ContactPhasePlant {
 public:
  using inner_type = Inner;
  using model_type = typename Inner::model_type;
  using scalar = typename Inner::scalar;
  static constexpr int state_size = Inner::state_size;
  using inputs = typename Inner::inputs;
  using outputs = typename contact_phase_detail::append<typename Inner::outputs, sig::airborne>::type;
  using vector = typename Inner::vector;
  static constexpr int flight_bit = 1 << 8;  // the inner plant's modes are below it

  explicit ContactPhasePlant(Inner inner) : inner_(std::move(inner)) {}

  const Inner& inner() const noexcept { return inner_; }
  const model_type& model() const noexcept { return inner_.model(); }
  static bool in_flight(int mode) noexcept { return (mode & flight_bit) != 0; }
  static int inner_mode(int mode) noexcept { return mode & (flight_bit - 1); }

  template <class In>
  void derivative(double t, const vector& x, int mode, const In& u, vector& dx) const {
    if constexpr (requires { inner_.derivative(t, x, inner_mode(mode), u, dx); }) {
      inner_.derivative(t, x, inner_mode(mode), u, dx);
    } else {
      inner_.derivative(t, x, u, dx);
    }
  }
  template <class Out>
  void output(double t, const vector& x, int mode, Out& y) const {
    if constexpr (requires { inner_.output(t, x, inner_mode(mode), y); }) {
      inner_.output(t, x, inner_mode(mode), y);
    } else {
      inner_.output(t, x, y);
    }
    get<sig::airborne>(y) = in_flight(mode) ? 1.0 : 0.0;
  }

  // The foot's phase guards (cutting; the reset changes the mode only).
  template <bool Touchdown>
  struct PhaseGuard {
    static constexpr const char* name = Touchdown ? "touchdown" : "liftoff";
    static constexpr integrators::Direction direction =
        Touchdown ? integrators::Direction::falling : integrators::Direction::rising;
    model_type model;  // by value: a copied loop's guards refer to nothing outside it
    double value(double /*t*/, const vector& x, int /*mode*/) const {
      const auto q = x.template head<model_type::nq>().eval();
      return monopod::value_of(model.contact_position(q, 0)(1));
    }
    bool active(int mode) const { return Touchdown == in_flight(mode); }
    void reset(double /*t*/, vector& /*x*/, int& mode) const {
      mode = Touchdown ? inner_mode(mode) : (inner_mode(mode) | flight_bit);
    }
  };

  // An inner guard seen with the inner mode.
  template <class G>
  struct Forwarded {
    static constexpr const char* name = G::name;
    static constexpr integrators::Direction direction = G::direction;
    G g;
    double value(double t, const vector& x, int mode) const { return sim::detail::guard_value(g, t, x, inner_mode(mode)); }
    bool active(int mode) const { return sim::detail::guard_active(g, inner_mode(mode)); }
    void reset(double t, vector& x, int& mode) const {
      int m = inner_mode(mode);
      sim::detail::guard_reset(g, t, x, m);
      mode = m | (mode & flight_bit);
    }
  };

  auto guards() const {
    const auto inner = sim::detail::guards_of(inner_);
    return std::tuple_cat(std::make_tuple(PhaseGuard<true>{inner_.model()}, PhaseGuard<false>{inner_.model()}),
                          forward(inner, std::make_index_sequence<std::tuple_size_v<decltype(inner)>>{}));
  }

 private:
  template <class Tuple, std::size_t... I>
  static auto forward(const Tuple& t, std::index_sequence<I...>) {
    return std::tuple_cat(forward_one(std::get<I>(t))...);
  }
  template <class G>
  static auto forward_one(const G& g) {
    if constexpr (contact_phase_detail::is_foot_contact_guard<G>()) {
      return std::tuple<>{};
    } else {
      return std::make_tuple(Forwarded<G>{g});
    }
  }

  Inner inner_;
};

}  // namespace monopod::robots
