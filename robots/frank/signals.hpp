// Signal tags of FRANK (robots/frank/frank.hpp) and its hopping controller (laws/frank/hopfl.hpp,
// laws/frank/hip_pfl.hpp, laws/frank/raibert_touchdown.hpp): quantities of that robot and those laws.
//
//   sig::u_leg       1  A      SEA motor current (after the umax limit)
//   sig::u_hip       1  A      hip motor current (after the umax limit)
//   sig::stance      1  -      1 in stance (foot pinned), 0 in flight (leg on its stop)
//   sig::hip_input   4  A, A/s, A/s^2, A/s^2 per A   the hip law's current u_hip, its rate,
//                          and its second derivative as delta1 + delta2 u_leg (eq. 8)
//   sig::hopfl_current 1 A     HOPFL's u_leg (eq. 9) before the current limit
//   sig::mode_clock  2  s, m/s time since the last mode change; L' just after the last touchdown
//   sig::saturated   2  -      1 where (u_leg, u_hip) was clipped to +-umax this evaluation
//   sig::leg_ref     5  m, m/s, m/s^2, m/s^3, m/s^4   leg-length reference and derivatives
//   sig::leg_state   4  m, m/s, m/s^2, m/s^3          L, L', L'', L''' of the model
//   sig::v_leg       1  m/s^4  commanded leg-length jounce v_L (eq. 10)
//   sig::theta_td    1  rad    commanded touchdown leg angle (eq. 22)
//   sig::hopfl_status, leg_ref_status, hip_status, touchdown_status, flight_status,
//   currents_status     fault bits of each law of the hopping controller
#pragma once

#include <monopod/signal.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(u_leg, "A", "SEA motor current u_leg");
MONOPOD_SIGNAL_TAG(u_hip, "A", "hip motor current u_hip");
MONOPOD_SIGNAL_TAG(stance, "-", "1 in stance (foot pinned), 0 in flight");
MONOPOD_SIGNAL_PARTS(hip_input, "A, A/s, A/s^2, A/s^2/A", "hip law current u, u', and u'' = delta1 + delta2 u_leg",
                     {"u_hip", "A"}, {"u_hip'", "A/s"}, {"delta1", "A/s^2"}, {"delta2", "A/s^2/A"});
MONOPOD_SIGNAL_TAG(hopfl_current, "A", "HOPFL SEA current before the current limit");
MONOPOD_SIGNAL_PARTS(mode_clock, "s, m/s", "time since the last mode change; L' just after the last touchdown",
                     {"mode_time", "s"}, {"dL_touchdown", "m/s"});
MONOPOD_SIGNAL_PARTS(saturated, "-", "1 where (u_leg, u_hip) was clipped to +-umax", {"u_leg_clipped", "-"},
                     {"u_hip_clipped", "-"});
MONOPOD_SIGNAL_PARTS(leg_ref, "m, m/s, m/s^2, m/s^3, m/s^4", "leg-length reference and its four derivatives",
                     {"L_ref", "m"}, {"L_ref'", "m/s"}, {"L_ref''", "m/s^2"}, {"L_ref'''", "m/s^3"},
                     {"L_ref''''", "m/s^4"});
MONOPOD_SIGNAL_PARTS(leg_state, "m, m/s, m/s^2, m/s^3", "leg length and its first three derivatives", {"L", "m"},
                     {"L'", "m/s"}, {"L''", "m/s^2"}, {"L'''", "m/s^3"});
MONOPOD_SIGNAL_TAG(v_leg, "m/s^4", "commanded leg-length jounce v_L");
MONOPOD_SIGNAL_TAG(theta_td, "rad", "commanded touchdown leg angle");
MONOPOD_SIGNAL_TAG(u_tilde, "rad/s^2", "the hip law's input u~ (eq. 19): a planner's per-hop value, or a body trim");
MONOPOD_SIGNAL_TAG(trim_status, "-", "body trim fault bits");
MONOPOD_SIGNAL_TAG(hopfl_status, "-", "HOPFL fault bits");
MONOPOD_SIGNAL_TAG(leg_ref_status, "-", "leg-length reference fault bits");
MONOPOD_SIGNAL_TAG(hip_status, "-", "hip PFL fault bits");
MONOPOD_SIGNAL_TAG(touchdown_status, "-", "touchdown-angle law fault bits");
MONOPOD_SIGNAL_TAG(flight_status, "-", "flight law fault bits");
MONOPOD_SIGNAL_TAG(currents_status, "-", "current selection and limit fault bits");
}  // namespace tag

// FRANK's coordinates q = (x, y, theta, phi, L, La) (robots/frank/frank.hpp) and their rates.
namespace frank_parts {
struct q {
  static constexpr std::array parts = std::to_array<part>(
      {{"x", "m"}, {"y", "m"}, {"theta", "rad"}, {"phi", "rad"}, {"L", "m"}, {"La", "m"}});
};
struct dq {
  static constexpr std::array parts = std::to_array<part>(
      {{"dx", "m/s"}, {"dy", "m/s"}, {"dtheta", "rad/s"}, {"dphi", "rad/s"}, {"dL", "m/s"}, {"dLa", "m/s"}});
};
}  // namespace frank_parts

namespace sig {
using u_leg = signal<tag::u_leg, 1>;
using u_hip = signal<tag::u_hip, 1>;
using stance = signal<tag::stance, 1>;
using hip_input = signal<tag::hip_input, 4>;
using hopfl_current = signal<tag::hopfl_current, 1>;
using mode_clock = signal<tag::mode_clock, 2>;
using saturated = signal<tag::saturated, 2>;
using leg_ref = signal<tag::leg_ref, 5>;
using leg_state = signal<tag::leg_state, 4>;
using v_leg = signal<tag::v_leg, 1>;
using theta_td = signal<tag::theta_td, 1>;
using u_tilde = signal<tag::u_tilde, 1>;
using trim_status = fault_signal<tag::trim_status>;
using hopfl_status = fault_signal<tag::hopfl_status>;
using leg_ref_status = fault_signal<tag::leg_ref_status>;
using hip_status = fault_signal<tag::hip_status>;
using touchdown_status = fault_signal<tag::touchdown_status>;
using flight_status = fault_signal<tag::flight_status>;
using currents_status = fault_signal<tag::currents_status>;
using frank_q = parts_signal<tag::q, 6, frank_parts::q>;
using frank_dq = parts_signal<tag::dq, 6, frank_parts::dq>;
}  // namespace sig
}  // namespace monopod
