// FrankFlightLaw: FRANK's flight controller (our choice; the paper's flight reference is
// "a smooth curve terminating at the touch-down angle"): the hip servoes the leg angle to the
// commanded touchdown angle, and the SEA is held at La = 0 against the main spring.
//     u_hip = -(k_theta (theta_td - theta) - d_theta theta') / (N Kt)   (the hip torque acts
//              on the leg as -N Kt u_hip, robots/frank/frank.hpp)
//     u_leg = (K delta + k_La (0 - La) - d_La La') / nu                 (delta: main spring)
//
// Ports
//   inputs   sig::q<6>, sig::dq<6>;  sig::theta_td 1 [rad]
//   outputs  sig::flight_current 2 [A]  (u_leg, u_hip) before the current limit
//            sig::flight_status   nonfinite_input / implausible_input / nonfinite_output:
//                                 the safe output (0, 0), both drives off
//   direct feedthrough: yes.  No state.
#pragma once

#include <string_view>

#include <monopod/laws/frank/params.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(flight_current, "A", "flight law currents (u_leg, u_hip) before the limit");
}
namespace sig {
using flight_current = signal<tag::flight_current, 2>;
}
}  // namespace monopod

namespace monopod::laws {

class FrankFlightLaw {
 public:
  using scalar = double;
  using inputs = signals<sig::frank_q, sig::frank_dq, sig::theta_td>;
  using outputs = signals<sig::flight_current, sig::flight_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "flight_law";
  struct state {};
  using F = robots::Frank<double>;

  FrankFlightLaw(const robots::FrankParams& r, const FlightLawParams& p) : p_{p}, robot_{r} { params::validate(p_); }
  state initial_state() const { return {}; }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    const auto& q = get<sig::q<6>>(in);
    const auto& v = get<sig::dq<6>>(in);
    const auto& r = robot_.params();
    auto& u = get<sig::flight_current>(out);
    Fault& status = get<sig::flight_status>(out);
    status = input_faults(q, v, get<sig::theta_td>(in));
    if (any(status)) {
      u.setZero();
      return;
    }
    const double torque = p_.k_theta * (get<sig::theta_td>(in) - q(F::itheta)) - p_.d_theta * v(F::itheta);
    const double force = r.K * robot_.main_compression(q) - p_.k_La * q(F::iLa) - p_.d_La * v(F::iLa);
    u << force / r.nu, -torque / (r.N * r.Kt);
    if (!u.allFinite()) {
      u.setZero();
      status = Fault::nonfinite_output;
    }
  }

 private:
  FlightLawParams p_;
  robots::Frank<double> robot_;
};

}  // namespace monopod::laws
