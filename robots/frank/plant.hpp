// FrankPlant: FRANK (robots/frank/frank.hpp) as a hybrid plant of the closed-loop runner, with
// rigid ground contact and impact maps instead of the compliant contact.
//
// State x = (q, v, tau, Ltd), 14 entries, q = (x, y, theta, phi, L, La); tau [s] is the time
// since the last mode change (tau' = 1, zeroed by both resets) and Ltd [m/s] the leg's rate L'
// just after the last touchdown (zero derivative, set by the touchdown reset): what a stance
// reference timed from touchdown needs (hybrid.hpp: "parameters that jump are components of x
// with zero derivative"). The mode says which coordinates are locked (their rates are zero
// and stay zero):
//   mode 0 flight: L = l0 (the leg on its hard stop), L' = 0; 5 free coordinates;
//   mode 1 stance: the foot pinned at (x, y) (y = 0), x' = y' = 0; the paper's state X of
//                  eq. (3) is (theta, phi, L, La) and their rates.
// derivative: q' = v, v' = Frank::flight_acceleration / stance_acceleration, the inputs
// clipped to +-umax (the drive's current limit).
//
// Guards (hybrid.hpp), both with reset maps:
//   "touchdown"  flight, the foot height y falls through 0: Frank::touchdown_velocity (plastic,
//                no slip; the angular momentum about the foot is conserved), y set to 0,
//                mode -> stance;
//   "takeoff"    stance, L - l0 rises through 0: the leg hits its stop, Frank::takeoff_velocity
//                (internal plastic impact; linear and angular momentum conserved), L set to
//                l0, mode -> flight.
// Assumed (docs/modeling.md "FRANK"): no slip in stance and the ground force stays
// compressive until the stop is reached; the stop holds the leg in flight (its force, from
// Frank::constraint_forces, stays <= 0). The scenario checks both along its runs.
//
// Ports (no direct feedthrough):
//   in   sig::u_leg  1  A        SEA current;   sig::u_hip 1 A  hip current
//   out  sig::q<6>   m, rad      q;  sig::dq<6> v;  sig::stance 1 (1 in stance, 0 in flight)
//        sig::mode_clock 2 s, m/s  (tau, Ltd)
#pragma once

#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include <monopod/bus.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/frank/signals.hpp>
#include <monopod/types.hpp>

namespace monopod::robots {

enum FrankMode : int { frank_flight = 0, frank_stance = 1 };

template <class S = double>
class FrankPlant {
 public:
  using scalar = S;
  static constexpr int state_size = 14;
  static constexpr int iclock = 12, iLtd = 13;
  using inputs = signals<sig::u_leg, sig::u_hip>;
  using outputs = signals<sig::frank_q, sig::frank_dq, sig::stance, sig::mode_clock>;
  using model_type = Frank<S>;
  using vector = Eigen::Matrix<S, 14, 1>;
  using Vec6 = typename Frank<S>::Vec6;
  static constexpr int ix = model_type::ix, iy = model_type::iy, iL = model_type::iL;

  explicit FrankPlant(const Frank<S>& model) : model_{model} {}

  const Frank<S>& model() const noexcept { return model_; }

  // The state's columns for logs (events.csv): q and v as the model names them, then the
  // mode clock tau [s] and the leg rate just after the last touchdown Ltd [m/s].
  static std::vector<column> state_columns() {
    auto c = coordinate_columns<model_type>();
    c.push_back({"tau", "s"});
    c.push_back({"Ltd", "m/s"});
    return c;
  }

  static vector pack(const Vec6& q, const Vec6& v) {
    vector x;
    x << q, v, S(0), S(0);
    return x;
  }

  // The currents as the drive delivers them: clipped to +-umax.
  typename Frank<S>::Input currents(const S& u_leg, const S& u_hip) const {
    const double umax = model_.params().umax;
    const auto clip = [umax](const S& u) {
      if (value_of(u) > umax) return S(umax);
      if (value_of(u) < -umax) return S(-umax);
      return u;
    };
    return {clip(u_leg), clip(u_hip)};
  }

  // Generalised accelerations in a mode.
  Vec6 acceleration(const vector& x, int mode, const typename Frank<S>::Input& u) const {
    const Vec6 q = x.template head<6>(), v = x.template segment<6>(6);
    return mode == frank_stance ? model_.stance_acceleration(q, v, u) : model_.flight_acceleration(q, v, u);
  }

  template <class In>
  void derivative(double /*t*/, const vector& x, int mode, const In& u, vector& dx) const {
    dx.template head<6>() = x.template segment<6>(6);
    dx.template segment<6>(6) = acceleration(x, mode, currents(get<sig::u_leg>(u), get<sig::u_hip>(u)));
    dx(iclock) = S(1);
    dx(iLtd) = S(0);
  }
  template <class In>
  void derivative(double t, const vector& x, const In& u, vector& dx) const {
    derivative(t, x, frank_flight, u, dx);
  }

  template <class Out>
  void output(double /*t*/, const vector& x, int mode, Out& y) const {
    get<sig::q<6>>(y) = x.template head<6>();
    get<sig::dq<6>>(y) = x.template segment<6>(6);
    get<sig::stance>(y) = S(mode == frank_stance ? 1.0 : 0.0);
    get<sig::mode_clock>(y) = Eigen::Matrix<S, 2, 1>{x(iclock), x(iLtd)};
  }
  template <class Out>
  void output(double t, const vector& x, Out& y) const {
    output(t, x, frank_flight, y);
  }

  struct Touchdown {
    static constexpr const char* name = "touchdown";
    static constexpr integrators::Direction direction = integrators::Direction::falling;
    Frank<S> model;  // a copy: a copied loop's guards stay valid
    S value(double /*t*/, const vector& x, int /*mode*/) const { return x(iy); }
    bool active(int mode) const { return mode == frank_flight; }
    void reset(double /*t*/, vector& x, int& mode) const {
      const Vec6 q = x.template head<6>(), v = x.template segment<6>(6);
      x.template segment<6>(6) = model.touchdown_velocity(q, v);
      x(iy) = S(0);
      x(iclock) = S(0);
      x(iLtd) = x(6 + iL);
      mode = frank_stance;
    }
  };
  struct Takeoff {
    static constexpr const char* name = "takeoff";
    static constexpr integrators::Direction direction = integrators::Direction::rising;
    Frank<S> model;  // a copy: a copied loop's guards stay valid
    S value(double /*t*/, const vector& x, int /*mode*/) const { return x(iL) - S(model.params().l0); }
    bool active(int mode) const { return mode == frank_stance; }
    void reset(double /*t*/, vector& x, int& mode) const {
      const Vec6 q = x.template head<6>(), v = x.template segment<6>(6);
      x.template segment<6>(6) = model.takeoff_velocity(q, v);
      x(iL) = S(model.params().l0);
      x(iclock) = S(0);
      mode = frank_flight;
    }
  };
  auto guards() const { return std::tuple<Touchdown, Takeoff>{Touchdown{model_}, Takeoff{model_}}; }

 private:
  Frank<S> model_;
};

}  // namespace monopod::robots
