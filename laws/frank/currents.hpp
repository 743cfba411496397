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
//            sig::currents_status  nonfinite_input / implausible_input of a selected current:
//                                  that current is 0 (its drive off); of the mode flag: both 0
//   direct feedthrough: yes.  No state.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>

#include <monopod/input_faults.hpp>
#include <monopod/laws/frank/flight_law.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod::laws {

class FrankCurrents {
 public:
  using scalar = double;
  using inputs = signals<sig::stance, sig::hopfl_current, sig::hip_input, sig::flight_current>;
  using outputs = signals<sig::u_leg, sig::u_hip, sig::saturated, sig::currents_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "currents";
  struct state {};
  double umax = 20.0;  // A

  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    Fault& status = get<sig::currents_status>(out);
    status = input_fault(get<sig::stance>(in));
    const bool stance = get<sig::stance>(in) != 0.0;
    double leg = stance ? get<sig::hopfl_current>(in) : get<sig::flight_current>(in)(0);
    double hip = stance ? get<sig::hip_input>(in)(0) : get<sig::flight_current>(in)(1);
    const Fault bad_leg = input_fault(leg), bad_hip = input_fault(hip);
    if (any(bad_leg) || any(status)) leg = 0.0;  // a bad mode flag: neither law is known right
    if (any(bad_hip) || any(status)) hip = 0.0;
    status |= bad_leg | bad_hip;
    auto& sat = get<sig::saturated>(out);
    sat << (std::abs(leg) > umax ? 1.0 : 0.0), (std::abs(hip) > umax ? 1.0 : 0.0);
    get<sig::u_leg>(out) = std::clamp(leg, -umax, umax);
    get<sig::u_hip>(out) = std::clamp(hip, -umax, umax);
  }
};

}  // namespace monopod::laws
