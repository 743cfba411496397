// The plant interface: a continuous-time system x' = f(t, x, u), y = h(t, x). The concept
// and its one-line check (check_plant<P>()) are in <monopod/concepts.hpp>.
//
// A plant declares
//     using scalar = S;  static constexpr int state_size = NX;
//     using inputs  = monopod::signals<...>;   // e.g. the robot's actuation signal
//     using outputs = monopod::signals<...>;   // e.g. sig::q<5>, sig::dq<5>
//     template <class In>
//     void derivative(S t, const Vec<S, NX>& x, const In& u, Vec<S, NX>& dxdt) const;
//     template <class Out>
//     void output(S t, const Vec<S, NX>& x, Out& y) const;   // no direct feedthrough
// `u` and `y` are port views, as for blocks. Contact states, if any, are part of x.
#pragma once

#include <monopod/bus.hpp>
#include <monopod/concepts.hpp>
#include <monopod/types.hpp>

namespace monopod {

template <class P>
using plant_vector = Vec<typename P::scalar, P::state_size>;

}  // namespace monopod
