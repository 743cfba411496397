// LegLengthReference: FRANK's stance leg-length reference, timed from touchdown, with its
// four time derivatives (for HOPFL's feedforward jounce), and an apex height as parameter.
//
// A SLIP-like bounce whose amplitude grows or shrinks over the stance (our choice; the paper's
// SLIP-based references come from its step-length planner, the next issue):
//     L_ref(tau) = l0 + a e^(sigma tau) sin(omega tau),  a = Ltd / omega,
// tau the time since touchdown and Ltd (< 0) the leg's rate just after it (FrankPlant's
// mode clock), so L_ref(0) = l0 and L_ref'(0) = Ltd match the state at touchdown. It returns to
// l0 at tau = pi/omega with L_ref' = -Ltd e^(sigma pi/omega) = v_to, the take-off rate that
// sends the hip to the apex height h (ballistic, upright, and the stop impact sharing the
// body's momentum with the leg):
//     v_to = (1 + ml/mB) sqrt(2 g (h - l0)),   sigma = (omega/pi) ln(v_to / |Ltd|).
// Derivatives are exact: L_ref^(n) = a Im((sigma + i omega)^n e^((sigma + i omega) tau)).
// In flight (and past the reference's return) the same formula goes on: L_ref > l0 after
// pi/omega, so a late leg is pushed onto its stop.
//
// Ports
//   inputs   sig::mode_clock 2 [s, m/s]  (tau, Ltd) from FrankPlant;  sig::stance 1
//   outputs  sig::leg_ref 5 [m, m/s, m/s^2, m/s^3, m/s^4]  (l0 and zeros in flight)
//            sig::leg_ref_status  nonfinite_input / implausible_input of the clock or the mode
//                                 flag, or a stance clock so long that e^(sigma tau) exceeds
//                                 e^40 (no bounce lasts that long: implausible_input); each
//                                 gives the rest-length reference (l0, 0, 0, 0, 0)
//   direct feedthrough: yes.  No state.
#pragma once

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>

#include <monopod/laws/frank/params.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/params.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod::laws {

class LegLengthReference {
 public:
  using scalar = double;
  using inputs = signals<sig::mode_clock, sig::stance>;
  using outputs = signals<sig::leg_ref, sig::leg_ref_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "leg_reference";
  struct state {};

  LegLengthReference(const robots::FrankParams& r, const LegReferenceParams& p) : p_{p}, l0_{r.l0} {
    params::validate(p_);
    if (!(p.apex_height > r.l0))
      throw std::invalid_argument("apex_height = " + params::format_number(p.apex_height) +
                                  " (m), should be > l0 = " + params::format_number(r.l0));
    v_to_ = (1.0 + r.ml / r.mB) * std::sqrt(2.0 * r.g * (p.apex_height - r.l0));
  }
  state initial_state() const { return {}; }
  double takeoff_rate() const noexcept { return v_to_; }

  // The growth rate sigma of the bounce after a touchdown at leg rate Ltd.
  double growth(double Ltd) const {
    const double vtd = std::min(Ltd, -1e-3);  // a touchdown always compresses; guard the log
    return p_.omega / std::numbers::pi * std::log(v_to_ / -vtd);
  }
  // (L_ref, L_ref', ..., L_ref'''') at time tau after a touchdown at leg rate Ltd.
  Eigen::Matrix<double, 5, 1> at(double tau, double Ltd) const { return at(tau, Ltd, growth(Ltd)); }
  // The same with sigma = growth(Ltd) already known.
  Eigen::Matrix<double, 5, 1> at(double tau, double Ltd, double sigma) const {
    const double vtd = std::min(Ltd, -1e-3);
    const double w = p_.omega;
    const std::complex<double> s{sigma, w};
    const double a = vtd / w;
    std::complex<double> z = std::exp(s * tau);
    Eigen::Matrix<double, 5, 1> r;
    r(0) = l0_ + a * z.imag();
    for (int n = 1; n < 5; ++n) {
      z *= s;
      r(n) = a * z.imag();
    }
    return r;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    auto& r = get<sig::leg_ref>(out);
    Fault& status = get<sig::leg_ref_status>(out);
    const auto clock = get<sig::mode_clock>(in);
    r << l0_, 0, 0, 0, 0;
    status = input_faults(clock, get<sig::stance>(in));
    if (any(status) || get<sig::stance>(in) == 0.0) return;
    const double sigma = growth(clock(1));
    if (sigma * clock(0) > 40.0) {
      status = Fault::implausible_input;
      return;
    }
    r = at(clock(0), clock(1), sigma);
  }

 private:
  LegReferenceParams p_;
  double l0_, v_to_ = 0;
};

}  // namespace monopod::laws
