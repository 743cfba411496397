// Hopfl: high-order partial feedback linearisation of FRANK's leg length in stance
// (Terry, Piovan & Byl, eqs. 5-11), with the lost dots and the reference's feedforward
// jounce of eq. (10) restored (docs/modeling.md, "Eq. (10) erratum").
//
// The SEA current reaches L only through the SEA mass and the main spring, so it appears in
// L'''' (relative degree 4). With the Coulomb terms smoothed, s(v) = (2/pi) atan(v / mu)
// (eq. 5; the printed "mu^i" is pi), the jounce of the model is affine in u_leg and in u_hip'':
//     L'''' = gamma_L u_leg + alpha_L u_hip'' + (beta_L u_hip + eta_L u_hip' + eps_L)   (7)
// where the bracket also holds the terms in u_hip that are not linear (d^2/dt^2 of
// M^-1 B u_hip carries q'' and so u_hip again), so "coefficients" of u_hip are not unique; we
// compute the whole jounce on the model (laws/frank/stance_jets.hpp: one evaluation each of
// a0 = q'' in doubles, a1 = q''' and a2 = q'''' in truncated Taylor series) at u_leg = 0 and
// u_hip'' = delta1, J00 = L''''(0, delta1), and read the two slopes exactly from a0's
// first-order response (Frank::stance_acceleration's response overload):
//     alpha_L = d a_L / d u_hip                    (u_hip'' enters a2 as (d a / d u_hip) u_hip'')
//     gamma_L = (d a_L / d La) (d a_La / d u_leg)  (u_leg moves only La'' = a0_La, which enters
//                                                   a2 through q(t)'s t^2/2 term of La; a_L does
//                                                   not depend on La')
// (the SEA's row is decoupled: d a_f / d u_leg = 0 on the free rows; before, three jounce
// evaluations at u_leg = 0, 1 and u_hip'' = delta1 + 1 gave the same numbers to round-off).
// The hip law's second derivative is u_hip'' = delta1 + delta2 u_leg (eq. 8; from HipPfl),
// hence gamma~ = gamma_L + alpha_L delta2 and
//     u_leg = (v_L - J00) / gamma~                                                  (9)
// which is eq. (9) with J00 = eps_L + beta_L u_hip + eta_L u_hip' + alpha_L delta1.
// The linear error dynamics (eq. 10 restored; e = L_ref - L):
//     v_L = L_ref'''' + K_ddd (L_ref''' - L''') + K_dd (L_ref'' - L'') + K_d (L_ref' - L') + K_p (L_ref - L)
// so e'''' + K_ddd e''' + K_dd e'' + K_d e' + K_p e = 0, with the gains of eq. (11) from a
// dominant pair (wn, zeta) and two real poles at -p3, -p4:
//     (s^2 + 2 zeta wn s + wn^2)(s + p3)(s + p4) = s^4 + K_ddd s^3 + K_dd s^2 + K_d s + K_p.
// (The printed eq. 10 reads K_dd (L_ref - L) and K_ddd (L_ref'' - L''): dots lost.)
// L'' and L''' are the model's (from q, q' and the hip input), as the paper says.
//
// Faults: a non-finite input or one beyond monopod::sensor_limit, or |gamma~| below 1e-9 of
// |gamma_L| (the SEA lost its grip on L), gives u_leg = 0 and Fault::nonfinite_input /
// implausible_input / singular_configuration on hopfl_status, nothing computed with the
// value.
//
// Ports
//   inputs   sig::q<6>, sig::dq<6>  FRANK's state (stance: foot pinned)
//            sig::leg_ref  5  [m, m/s, m/s^2, m/s^3, m/s^4]  L_ref and its four derivatives
//            sig::hip_input 4 [A, A/s, A/s^2, A/s^2 per A]   (u_hip, u_hip', delta1, delta2), HipPfl
//   outputs  sig::hopfl_current 1 [A]   u_leg of eq. (9), before the current limit
//            sig::leg_state 4 [m, m/s, m/s^2, m/s^3]  (L, L', L'', L''') of the model
//            sig::v_leg 1 [m/s^4]         v_L of eq. (10)
//            sig::hopfl_status            fault bits
//   direct feedthrough: yes.  No state.  No allocation.
#pragma once

#include <array>
#include <cmath>
#include <string_view>

#include <Eigen/Core>

#include <monopod/laws/frank/stance_jets.hpp>
#include <monopod/laws/frank/params.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod::laws {

// Eq. (11): (K_p, K_d, K_dd, K_ddd).
struct HopflGains {
  double Kp, Kd, Kdd, Kddd;
};
inline HopflGains hopfl_gains(const HopflParams& p) {
  const double w = p.wn, z = p.zeta;
  return {p.p3 * p.p4 * w * w, (p.p3 + p.p4) * w * w + 2.0 * p.p3 * p.p4 * z * w,
          w * w + 2.0 * z * (p.p3 + p.p4) * w + p.p3 * p.p4, p.p3 + p.p4 + 2.0 * z * w};
}

class Hopfl {
 public:
  using scalar = double;
  using inputs = signals<sig::frank_q, sig::frank_dq, sig::leg_ref, sig::hip_input>;
  using outputs = signals<sig::hopfl_current, sig::leg_state, sig::v_leg, sig::hopfl_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "hopfl";
  struct state {};
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using F = robots::Frank<double>;

  Hopfl(const robots::FrankParams& robot, const HopflParams& p = {})
      : p_{p}, gains_{hopfl_gains(p)}, jets_{robot, p.mu} {
    params::validate(p_);
  }
  state initial_state() const { return {}; }
  const HopflParams& params() const noexcept { return p_; }
  const HopflGains& gains() const noexcept { return gains_; }
  const FrankStanceJets& jets() const noexcept { return jets_; }

  // L'''' of the model for SEA current u_leg and hip input jet (u, u', u'').
  double jounce(const Vec6& q, const Vec6& v, double u_leg, double u, double du, double ddu) const {
    const Vec6 a0 = jets_.accel(q, v, u_leg, u);
    const Vec6 a1 = jets_.jerk(q, v, a0, u_leg, u, du);
    return jets_.jounce(q, v, a0, a1, u_leg, u, du, ddu)(F::iL);
  }
  // (L, L', L'', L''') at the state with the hip input (u, u').
  Eigen::Vector4d leg_state(const Vec6& q, const Vec6& v, double u, double du) const {
    const Vec6 a0 = jets_.accel(q, v, 0.0, u);  // L'' does not depend on u_leg
    const Vec6 a1 = jets_.jerk(q, v, a0, 0.0, u, du);
    return {q(F::iL), v(F::iL), a0(F::iL), a1(F::iL)};
  }
  double command(const Eigen::Vector4d& leg, const Eigen::Matrix<double, 5, 1>& ref) const {
    return ref(4) + gains_.Kddd * (ref(3) - leg(3)) + gains_.Kdd * (ref(2) - leg(2)) +
           gains_.Kd * (ref(1) - leg(1)) + gains_.Kp * (ref(0) - leg(0));
  }

  struct Result {
    double u_leg = 0, v_L = 0, J00 = 0, gamma = 0, alpha = 0, gamma_tilde = 0;
    Eigen::Vector4d leg = Eigen::Vector4d::Zero();
    Fault fault = Fault::none;
  };
  // With `jets`: the stance jets at u_leg = 0 along the hip input (u, u'), as the hip law
  // computed them (HipPfl::hip_input on a model of the same robot and width mu), used instead
  // of evaluating them again: the same numbers.
  Result solve(const Vec6& q, const Vec6& v, const Eigen::Matrix<double, 5, 1>& ref, const Eigen::Vector4d& hip,
               const FrankStanceJetValues* jets = nullptr) const {
    Result r;
    if (const Fault bad = input_faults(q, v, ref, hip); any(bad)) {
      r.fault = bad;
      return r;
    }
    if (jets) {
      solve_on(q, v, ref, hip, jets->a0, jets->a1, jets->response, r);
    } else {
      FrankStanceJets::Response response;
      const Vec6 a0 = jets_.accel(q, v, 0.0, hip(0), response);
      const Vec6 a1 = jets_.jerk(q, v, a0, 0.0, hip(0), hip(1));
      solve_on(q, v, ref, hip, a0, a1, response, r);
    }
    return r;
  }

  // The output ports' values from a Result.
  template <class Out>
  static void write(const Result& r, Out& out) {
    get<sig::hopfl_current>(out) = r.u_leg;
    get<sig::leg_state>(out) = r.leg.allFinite() ? r.leg : Eigen::Vector4d::Zero();
    get<sig::v_leg>(out) = std::isfinite(r.v_L) ? r.v_L : 0.0;
    get<sig::hopfl_status>(out) = r.fault;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    write(solve(get<sig::q<6>>(in), get<sig::dq<6>>(in), get<sig::leg_ref>(in), get<sig::hip_input>(in)), out);
  }

 private:
  // Eq. (9)-(10) on the jets a0 (with its response) and a1 at u_leg = 0 along the hip input.
  void solve_on(const Vec6& q, const Vec6& v, const Eigen::Matrix<double, 5, 1>& ref, const Eigen::Vector4d& hip,
                const Vec6& a0, const Vec6& a1, const FrankStanceJets::Response& response, Result& r) const {
    const double u = hip(0), du = hip(1), d1 = hip(2), d2 = hip(3);
    r.leg = {q(F::iL), v(F::iL), a0(F::iL), a1(F::iL)};
    r.v_L = command(r.leg, ref);
    r.J00 = jets_.jounce(q, v, a0, a1, 0.0, u, du, d1)(F::iL);
    r.gamma = response(F::iL, 2) * response(F::iLa, 0);
    r.alpha = response(F::iL, 1);
    r.gamma_tilde = r.gamma + r.alpha * d2;
    if (!(std::abs(r.gamma_tilde) > 1e-9 * std::abs(r.gamma)) || !std::isfinite(r.gamma_tilde)) {
      r.fault = Fault::singular_configuration;
      return;
    }
    r.u_leg = (r.v_L - r.J00) / r.gamma_tilde;
    if (!std::isfinite(r.u_leg)) {
      r.u_leg = 0.0;
      r.fault = Fault::nonfinite_output;
    }
  }

  HopflParams p_;
  HopflGains gains_;
  FrankStanceJets jets_;
};

}  // namespace monopod::laws
