// FrankCurrents: picks FRANK's motor currents by mode and applies the drives' limit.
//     stance: u_leg = HOPFL's current (eq. 9), u_hip = the hip PFL's (eq. 19)
//     flight: the flight law's (u_leg, u_hip)
// then clips each to +-umax (Table I, 20 A) and reports which were clipped. (The plant clips
// too, as the drive would; this block makes the saturation visible to the loop.)
//
// Ports
//   inputs   sig::stance 1;  sig::hopfl_current 1 [A];  sig::hip_input 4 (u_hip first);
//            sig::flight_current 2 [A]
//   outputs  sig::u_leg 1 [A], sig::u_hip 1 [A]  (|.| <= umax);  sig::saturated 2 (1 = clipped)
//   direct feedthrough: yes.  No state.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include <monopod/laws/frank_flight_law.hpp>
#include <monopod/robots/frank_signals.hpp>

namespace monopod::laws {

class FrankCurrents {
 public:
  using scalar = double;
  using inputs = signals<sig::stance, sig::hopfl_current, sig::hip_input, sig::flight_current>;
  using outputs = signals<sig::u_leg, sig::u_hip, sig::saturated>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "currents";
  struct state {};
  double umax = 20.0;  // A

  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const bool stance = get<sig::stance>(in) != 0.0;
    double leg = stance ? get<sig::hopfl_current>(in) : get<sig::flight_current>(in)(0);
    double hip = stance ? get<sig::hip_input>(in)(0) : get<sig::flight_current>(in)(1);
    if (!std::isfinite(leg)) leg = 0.0;
    if (!std::isfinite(hip)) hip = 0.0;
    auto& sat = get<sig::saturated>(out);
    sat << (std::abs(leg) > umax ? 1.0 : 0.0), (std::abs(hip) > umax ? 1.0 : 0.0);
    get<sig::u_leg>(out) = std::clamp(leg, -umax, umax);
    get<sig::u_hip>(out) = std::clamp(hip, -umax, umax);
  }
};

}  // namespace monopod::laws
