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
// Optionally (a spring coordinate `rebound_dof` >= 0 given at construction) each landing
// stance is split at the spring's largest compression: "rebound" (the rate of q_dof rising
// through 0, watched from a touchdown or the start until it happens once) sets the rebound
// phase, which ends at the lift-off or at "recompression" (the rate falling through 0 again:
// no lift-off came, the rest of the stance is balancing, no second rebound before the next
// touchdown). A take-off law switched on the rebound phase acts from the largest compression
// to the lift-off. Without rebound_dof both guards are never active: the modes, events and
// results are those of the plant without them.
//
// Mode: inner mode + flight_bit * (1 in flight) + rebound_bit * (1 in the rebound) +
// settled_bit * (1 after a recompression); the run starts in stance (mode = inner mode).
// State, derivative and outputs are the inner plant's, plus
//   out  sig::airborne   1 in flight (after a located lift-off, before the next touchdown), else 0
//        sig::rebound    1 in the rebound phase (between the largest compression of a landing
//                        and its lift-off or recompression), else 0
// No allocation; all member functions const.
#pragma once

#include <string_view>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <monopod/hybrid.hpp>
#include <monopod/scalar.hpp>
#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(airborne, "-", "1 between a located lift-off and the next touchdown of contact point 0, else 0");
MONOPOD_SIGNAL_TAG(rebound, "-", "1 from the spring's largest compression in a landing to its lift-off or recompression, else 0");
}  // namespace tag
namespace sig {
using airborne = signal<tag::airborne, 1>;
using rebound = signal<tag::rebound, 1>;
}  // namespace sig
}  // namespace monopod

namespace monopod::robots {

namespace contact_phase_detail {
template <class List, class... X>
struct append;
template <class... A, class... X>
struct append<signals<A...>, X...> {
  using type = signals<A..., X...>;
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
  using outputs = typename contact_phase_detail::append<typename Inner::outputs, sig::airborne, sig::rebound>::type;
  using vector = typename Inner::vector;
  static constexpr int flight_bit = 1 << 8;  // the inner plant's modes are below it
  static constexpr int rebound_bit = 1 << 9;
  static constexpr int settled_bit = 1 << 10;

  // rebound_dof: the spring coordinate whose rate splits a landing stance (-1: no rebound phase).
  explicit ContactPhasePlant(Inner inner, int rebound_dof = -1) : inner_(std::move(inner)), rebound_dof_(rebound_dof) {
    if (rebound_dof_ < -1 || rebound_dof_ >= model_type::nv)
      throw std::invalid_argument("ContactPhasePlant: rebound_dof = " + std::to_string(rebound_dof_) +
                                  ", should be -1 (no rebound phase) or a velocity index in [0, " +
                                  std::to_string(model_type::nv) + ")");
  }

  const Inner& inner() const noexcept { return inner_; }
  const model_type& model() const noexcept { return inner_.model(); }
  int rebound_dof() const noexcept { return rebound_dof_; }
  static bool in_flight(int mode) noexcept { return (mode & flight_bit) != 0; }
  static bool in_rebound(int mode) noexcept { return (mode & rebound_bit) != 0; }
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
    get<sig::rebound>(y) = in_rebound(mode) ? 1.0 : 0.0;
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

  // The rebound phase's guards on the rate of the spring coordinate (cutting; mode only).
  template <bool Rebound>
  struct RateGuard {
    static constexpr const char* name = Rebound ? "rebound" : "recompression";
    static constexpr integrators::Direction direction =
        Rebound ? integrators::Direction::rising : integrators::Direction::falling;
    int dof = -1;
    double value(double /*t*/, const vector& x, int /*mode*/) const {
      return dof < 0 ? 1.0 : monopod::value_of(x(model_type::nq + dof));
    }
    bool active(int mode) const {
      if (dof < 0 || in_flight(mode)) return false;
      return Rebound ? (mode & (rebound_bit | settled_bit)) == 0 : in_rebound(mode);
    }
    void reset(double /*t*/, vector& /*x*/, int& mode) const {
      mode = Rebound ? (mode | rebound_bit) : ((mode & ~rebound_bit) | settled_bit);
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
      mode = m | (mode & ~(flight_bit - 1));
    }
  };

  auto guards() const {
    const auto inner = sim::detail::guards_of(inner_);
    return std::tuple_cat(std::make_tuple(PhaseGuard<true>{inner_.model()}, PhaseGuard<false>{inner_.model()},
                                          RateGuard<true>{rebound_dof_}, RateGuard<false>{rebound_dof_}),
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
  int rebound_dof_ = -1;
};

}  // namespace monopod::robots
