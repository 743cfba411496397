// Hybrid plants: modes, guards and resets, as data the closed-loop runner reads.
//
// A plant (see plant.hpp) may add, all optional:
//     derivative(S t, const X& x, int mode, const In& u, X& dxdt) const;   // one per mode
//     output(S t, const X& x, int mode, Out& y) const;
//     auto guards() const;   // a std::tuple of guard objects
// A guard is a scalar witness function with a crossing direction and, optionally, the jump
// it triggers (Drake's witness functions; Simulink's zero crossings):
//     static constexpr const char* name;                 // "touchdown", "spring_failure", ...
//     static constexpr integrators::Direction direction;  // rising: g goes from < 0 to >= 0
//     S value(double t, const X& x [, int mode]) const;   // g
//     bool active(int mode) const;                        // optional: watched in these modes
//     void reset(double t, X& x, int& mode) const;        // optional: the jump map
//     static constexpr bool cuts = true;                  // optional: stop here though
//                                                         // nothing jumps
// The runner locates every crossing inside each integrator step on the step's Hermite
// interpolant (integrators/event.hpp). A guard with a reset (or `cuts`) stops the step
// there: x is cut back, the reset applied, the integrator restarted (first-same-as-last
// derivative dropped, implicit Jacobian refreshed) and the integration goes on. A guard
// without reset is a witness: it is located and reported, and the step stands as taken.
// Parameters that jump (a spring that loses half its stiffness) are components of x with
// zero derivative, changed by a reset. The mode is an int held beside x in the loop state.
//
// Time events (a pole switch at 3.374 s, a command change) are guards g = t - T too, added
// to a loop with ClosedLoop::add_time_event(name, T).
#pragma once

#include <cstdint>
#include <tuple>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/integrators/event.hpp>

namespace monopod::sim {

// One located event, as reported to the caller (ClosedLoop observers' on_event) and logged.
// guard: index of the plant guard in guards(), or -1 - k for the loop's k-th time event.
template <class Vector>
struct Event {
  double t = 0.0;          // s, located crossing time (post-event end of the bracket)
  int guard = 0;
  const char* name = "";
  int mode_before = 0, mode_after = 0;
  Vector x_before = Vector::Zero();  // plant state at t before the reset
  Vector x_after = Vector::Zero();   // and after it (equal for a witness)
};

struct TimeEvent {
  const char* name = "";
  double t = 0.0;  // s
};

namespace detail {
template <class P>
auto guards_of(const P& p) {
  if constexpr (requires { p.guards(); }) {
    return p.guards();
  } else {
    return std::tuple<>{};
  }
}

template <class G, class X>
double guard_value(const G& g, double t, const X& x, int mode) {
  if constexpr (requires { g.value(t, x, mode); }) {
    return static_cast<double>(g.value(t, x, mode));
  } else {
    return static_cast<double>(g.value(t, x));
  }
}

template <class G>
bool guard_active(const G& g, int mode) {
  if constexpr (requires { { g.active(mode) } -> std::convertible_to<bool>; }) {
    return g.active(mode);
  } else {
    return true;
  }
}

template <class G, class X>
void guard_reset(const G& g, double t, X& x, int& mode) {
  if constexpr (requires { g.reset(t, x, mode); }) g.reset(t, x, mode);
}

// Did g cross between g0 = g(t0) and g1 = g(t1) in direction d (integrators/event.hpp's rule)?
inline bool crossed(double g0, double g1, integrators::Direction d) {
  const bool rising = g0 < 0.0 && g1 >= 0.0;
  const bool falling = g0 > 0.0 && g1 <= 0.0;
  return d == integrators::Direction::rising    ? rising
         : d == integrators::Direction::falling ? falling
                                                : (rising || falling);
}
}  // namespace detail

}  // namespace monopod::sim
