// RaibertTouchdown: the touchdown leg angle of eq. (22) (Terry, Piovan & Byl; Raibert 1986),
//     theta_TD = theta0 + K (x_r' - x_hip'),
// with x_hip' the hip's forward velocity from FRANK's kinematics. With FRANK's angles
// (clockwise from the vertical, robots/frank/frank.hpp) a negative theta puts the foot ahead of the
// hip, so a robot faster than x_r' reaches further forward and is braked (K > 0). The paper
// gives no K; K = 0 is the constant touchdown angle (not speed-stable on FRANK: docs/modeling.md, "FRANK").
// The command (theta0, x_r') may switch at a time: (theta0, x_r') before t_switch,
// (theta0_2, x_r2') from it (the scenario's in-place then forward run).
//
// Ports
//   inputs   sig::q<6>, sig::dq<6>   FRANK's state
//   outputs  sig::theta_td 1 [rad]   commanded touchdown leg angle
//            sig::touchdown_status   nonfinite_input / implausible_input: theta_TD = theta0 of
//                                    the command (no speed correction); nonfinite_output: the same
//   direct feedthrough: yes.  No state.
#pragma once

#include <string_view>

#include <monopod/laws/frank/params.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod::laws {

class RaibertTouchdown {
 public:
  using scalar = double;
  using inputs = signals<sig::frank_q, sig::frank_dq>;
  using outputs = signals<sig::theta_td, sig::touchdown_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "raibert_touchdown";
  struct state {};

  RaibertTouchdown(const robots::FrankParams& r, const RaibertParams& p) : p_{p}, robot_{r} { params::validate(p_); }
  state initial_state() const { return {}; }
  const RaibertParams& params() const noexcept { return p_; }

  double angle(const Eigen::Matrix<double, 6, 1>& q, const Eigen::Matrix<double, 6, 1>& v, double t) const {
    const bool late = t >= p_.t_switch;
    const double th0 = late ? p_.theta0_2 : p_.theta0, xr = late ? p_.xr_dot_2 : p_.xr_dot;
    return th0 + p_.K * (xr - robot_.hip_velocity(q, v)(0));
  }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double t) const {
    const auto& q = get<sig::q<6>>(in);
    const auto& v = get<sig::dq<6>>(in);
    const double safe = t >= p_.t_switch ? p_.theta0_2 : p_.theta0;
    Fault& status = get<sig::touchdown_status>(out);
    status = input_faults(q, v);
    if (any(status)) {
      get<sig::theta_td>(out) = safe;
      return;
    }
    const double a = angle(q, v, t);
    if (!std::isfinite(a)) status = Fault::nonfinite_output;
    get<sig::theta_td>(out) = std::isfinite(a) ? a : safe;
  }

 private:
  RaibertParams p_;
  robots::Frank<double> robot_;
};

}  // namespace monopod::laws
