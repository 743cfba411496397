// HipPfl: FRANK's stance hip law, eq. (19) of Terry, Piovan & Byl, with its first two time
// derivatives for HOPFL's fold (eq. 8).
//
//     u_hip = (1 / Omega_theta(L)) (-xi(L) (phi - theta) + u~)                        (19)
//     u~    = u~0 + k_phi phi + k_dphi phi'     (u~0 the paper's constant; the PD part is ours)
// Omega_theta and xi come from our small-angle reduction of the stance dynamics (eqs. 17-18):
// with the stance mass matrix's (theta, phi) block at theta = phi (cos -> 1, sin -> 0),
//     J_th = ml d^2 + Jl + mB L^2,  J_ph = mB l1^2 + JB,  c = mB L l1,  det = J_th J_ph - c^2,
//     theta'' ~ ... + Omega_theta u_hip + xi (phi - theta),  phi'' ~ Omega_phi u_hip + kappa (phi - theta)
//     Omega_theta = -N Kt (J_ph + c) / det,  xi = -g mB l1 c / det,
//     Omega_phi   =  N Kt (J_th + c) / det,  kappa = g mB l1 J_th / det
// (kappa -> -(L/l1) xi as the leg's mass and inertia vanish, the paper's eq. 18). The law
// cancels the body's pull on the leg at rest (theta'' ~ theta''_SLIP + u~); in stance, where
// L'' adds to g, it leaves (Xi - xi)(phi - theta) (HipPfl::linearisation; the step planner's
// approximations carry it, laws/frank/step_planner/body.hpp). With u~ constant the body angle
// is unstable in stance (phi - theta grows at about 3.4 rad/s on FRANK at rest, faster with
// g + L''); the paper picks u~ per hop with its planner. Here u~ may also feed back the body angle: the law gives
// phi'' ~ (Omega_phi/Omega_theta) u~ + (kappa - xi Omega_phi/Omega_theta)(phi - theta), and
// Omega_phi/Omega_theta = -r < 0, so u~ = k_phi phi + k_dphi phi' holds the body when
// r k_phi exceeds the destabilising term (docs/modeling.md "FRANK").
//
// Derivatives: u' and u'' = d/dt along the stance motion, from the same law evaluated on the
// state's Taylor jets (laws/frank/stance_jets.hpp). u'' involves q'' and q''', and u_leg
// enters those only through the SEA's decoupled row (La'', La'''), so in u'' = delta1 +
// delta2 u_leg (eq. 8) delta2 = 0 for this law, which reads neither La nor La' (laws_frank
// checks it against the jets evaluated at u_leg = 0 and 1). The fold in HOPFL stays general.
//
// Ports
//   inputs   sig::q<6>   [m, m, rad, rad, m, m]        FRANK's q (stance: foot pinned)
//            sig::dq<6>  [m/s, m/s, rad/s, rad/s, m/s, m/s]
//   outputs  sig::hip_input [A, A/s, A/s^2, A/s^2 per A]  (u_hip, u_hip', delta1, delta2)
//            sig::hip_status  nonfinite_input / implausible_input (an input beyond
//                             monopod::sensor_limit), singular_configuration (Omega_theta = 0:
//                             the hip cannot act on the leg, only at a leg length L < 0),
//                             nonfinite_output; each gives the safe output 0 (no hip current)
//   direct feedthrough: yes.  No state.  No allocation.
#pragma once

#include <algorithm>
#include <cmath>
#include <string_view>
#include <type_traits>

#include <Eigen/Core>

#include <monopod/laws/frank/stance_jets.hpp>
#include <monopod/laws/frank/params.hpp>
#include <monopod/input_faults.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod::laws {

class HipPfl {
 public:
  using scalar = double;
  using inputs = signals<sig::frank_q, sig::frank_dq>;
  using outputs = signals<sig::hip_input, sig::hip_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "hip_pfl";
  struct state {};
  using Vec6 = Eigen::Matrix<double, 6, 1>;

  HipPfl(const robots::FrankParams& robot, const HipPflParams& p = {}) : p_{p}, jets_{robot, p.mu} {
    params::validate(p_);
  }
  state initial_state() const { return {}; }
  const HipPflParams& params() const noexcept { return p_; }
  const FrankStanceJets& jets() const noexcept { return jets_; }

  // The small-angle coefficients at leg length L (see the header).
  template <class T>
  void coefficients(const T& L, T& omega_theta, T& xi, T& omega_phi, T& kappa) const {
    T Jth, det;
    law_coefficients(L, omega_theta, xi, Jth, det);
    const auto& r = jets_.model().params();
    const T mB(r.mB), l1(r.l1), nkt(r.N * r.Kt), g(r.g);
    const T c = mB * L * l1;
    omega_phi = nkt * (Jth + c) / det;
    kappa = g * mB * l1 * Jth / det;
  }
  // Omega_theta and xi alone (what eq. 19 divides by and multiplies with), and J_th, det.
  // (Parameters enter as doubles for a Taylor series: the same numbers, fewer operations.)
  template <class T>
  void law_coefficients(const T& L, T& omega_theta, T& xi, T& Jth, T& det) const {
    using C = std::conditional_t<robots::is_taylor<T>, double, T>;
    const auto& r = jets_.model().params();
    const C mB(r.mB), l1(r.l1);
    Jth = C(r.ml * r.d_leg * r.d_leg + r.Jl) + mB * L * L;
    const C Jph(r.mB * r.l1 * r.l1 + r.JB);
    const T c = mB * L * l1;
    det = Jth * Jph - c * c;
    const C nkt(r.N * r.Kt), g(r.g);
    omega_theta = -nkt * (Jph + c) / det;
    xi = -g * mB * l1 * c / det;
  }

  // The stance's (theta, phi) rows linearised about a stance trajectory: small theta, phi,
  // theta', phi' with L, L', L'' of the trajectory (the leg's, prescribed by HOPFL) held at
  // their values. The rows of robots/frank/frank.hpp with the foot pinned,
  //   J_th theta'' + c_tp c phi'' + C_theta = -N Kt u,  c_tp c theta'' + J_ph phi'' + mB l1 s_tp L'' + C_phi = N Kt u,
  // give, to first order (s_tp = theta - phi, c_tp = 1; L'' and L' are zeroth order, so
  // mB l1 s_tp L'' and the 2 L' theta' products are first-order terms, not higher-order ones),
  //   theta'' = A_th theta + B_th theta' + Omega_theta u + Xi (phi - theta)
  //   phi''   = A_ph theta + B_ph theta' + Omega_phi u + Kp (phi - theta)
  // with a = ml d + mB L, G = g + L'' (the hip's acceleration along the leg adds to gravity):
  //   A_th = g (a J_ph - c mB l1)/det,  B_th = -2 mB L' (L J_ph - c l1)/det,  Xi = -G mB l1 c/det,
  //   A_ph = g (J_th mB l1 - c a)/det,  B_ph = -2 mB L' (J_th l1 - c L)/det,  Kp = G mB l1 J_th/det.
  // Without leg mass (ml = Jl = 0) A_th = g/L and B_th = -2 L'/L (the SLIP's, eq. 2) and
  // A_ph = B_ph = 0. With L'' = 0, Xi and Kp are `coefficients`' xi and kappa: the reduction
  // at rest, which eq. (19) uses. Checked against a finite-difference linearisation of the
  // model (laws_frank_step_planner).
  struct StanceLinearisation {
    double A_th = 0, B_th = 0, Xi = 0, Om_th = 0, A_ph = 0, B_ph = 0, Kp = 0, Om_ph = 0;
  };
  StanceLinearisation linearisation(double L, double dL, double ddL) const {
    const auto& r = jets_.model().params();
    const double Jth = r.ml * r.d_leg * r.d_leg + r.Jl + r.mB * L * L;
    const double Jph = r.mB * r.l1 * r.l1 + r.JB;
    const double c = r.mB * L * r.l1, a = r.ml * r.d_leg + r.mB * L;
    const double det = Jth * Jph - c * c, nkt = r.N * r.Kt, G = r.g + ddL;
    StanceLinearisation o;
    o.A_th = r.g * (a * Jph - c * r.mB * r.l1) / det;
    o.B_th = -2.0 * r.mB * dL * (L * Jph - c * r.l1) / det;
    o.Xi = -G * r.mB * r.l1 * c / det;
    o.Om_th = -nkt * (Jph + c) / det;
    o.A_ph = r.g * (Jth * r.mB * r.l1 - c * a) / det;
    o.B_ph = -2.0 * r.mB * dL * (Jth * r.l1 - c * L) / det;
    o.Kp = G * r.mB * r.l1 * Jth / det;
    o.Om_ph = nkt * (Jth + c) / det;
    return o;
  }

  // Eq. (19), scalar-generic so that it can be evaluated on the state's jets (Taylor series or duals). u_tilde0
  // replaces the parameter u~0 (a planner's per-hop value; laws/frank/step_planner/planner.hpp).
  template <class T>
  T current(const Eigen::Matrix<T, 6, 1>& q, const Eigen::Matrix<T, 6, 1>& v) const {
    return current(q, v, p_.u_tilde);
  }
  template <class T>
  T current(const Eigen::Matrix<T, 6, 1>& q, const Eigen::Matrix<T, 6, 1>& v, double u_tilde0) const {
    using F = robots::Frank<double>;
    T om, xi, Jth, det;
    law_coefficients(q(F::iL), om, xi, Jth, det);
    using C = std::conditional_t<robots::is_taylor<T>, double, T>;
    const T ut = C(u_tilde0) + C(p_.k_phi) * q(F::iphi) + C(p_.k_dphi) * v(F::iphi);
    return (-xi * (q(F::iphi) - q(F::itheta)) + ut) / om;
  }

  struct Derivatives {
    double u = 0, du = 0, delta1 = 0, delta2 = 0;
  };
  Derivatives derivatives(const Vec6& q, const Vec6& v) const { return derivatives(q, v, p_.u_tilde); }
  Derivatives derivatives(const Vec6& q, const Vec6& v, double u_tilde0) const {
    Derivatives d;
    d.u = current(q, v, u_tilde0);
    const Vec6 a0 = jets_.accel(q, v, 0.0, d.u);
    jet_derivatives(q, v, a0, u_tilde0, d);
    return d;
  }
  // u', delta1 and delta2 given d.u and a0 = q'' at u_leg = 0 and u_hip = d.u (the stance
  // jets' first evaluation, which a caller may share); q''' at u_leg = 0 along (u, u') into
  // *a1_out if given. delta2 = 0: see the header.
  void jet_derivatives(const Vec6& q, const Vec6& v, const Vec6& a0, double u_tilde0, Derivatives& d,
                       Vec6* a1_out = nullptr) const {
    Eigen::Matrix<FrankStanceJets::Jet1, 6, 1> q1, v1;
    FrankStanceJets::state_jet1(q, v, a0, q1, v1);
    d.du = detail::d1(current(q1, v1, u_tilde0));
    const Vec6 a1 = jets_.jerk(q, v, a0, 0.0, d.u, d.du);
    Eigen::Matrix<FrankStanceJets::Jet2, 6, 1> q2, v2;
    FrankStanceJets::state_jet2(q, v, a0, a1, q2, v2);
    d.delta1 = detail::d2(current(q2, v2, u_tilde0));
    d.delta2 = 0.0;
    if (a1_out) *a1_out = a1;
  }

  // The hip_input port's value (u, u', delta1, delta2) with u~0 = u_tilde0, into h, and its
  // fault bits (see the header's ports): the inputs checked before use, the safe output 0.
  // With `jets`, the stance jets the derivatives were computed on (u_leg = 0 along (u, u'):
  // a0 with its response, a1) are written there for HOPFL (valid when Fault::none is returned).
  Fault hip_input(const Vec6& q, const Vec6& v, double u_tilde0, Eigen::Vector4d& h,
                  FrankStanceJetValues* jets = nullptr) const {
    h.setZero();
    if (const Fault bad = input_faults(q, v, u_tilde0); any(bad)) return bad;
    double om, xi, omp, ka;
    coefficients(q(robots::Frank<double>::iL), om, xi, omp, ka);
    if (!(std::abs(om) > 1e-9)) return Fault::singular_configuration;  // before eq. (19) divides
    Derivatives d;
    d.u = current(q, v, u_tilde0);
    if (jets) {
      jets->a0 = jets_.accel(q, v, 0.0, d.u, jets->response);
      jet_derivatives(q, v, jets->a0, u_tilde0, d, &jets->a1);
    } else {
      jet_derivatives(q, v, jets_.accel(q, v, 0.0, d.u), u_tilde0, d);
    }
    h << d.u, d.du, d.delta1, d.delta2;
    if (h.allFinite()) return Fault::none;
    h.setZero();
    return Fault::nonfinite_output;
  }

  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::hip_status>(out) = hip_input(get<sig::q<6>>(in), get<sig::dq<6>>(in), p_.u_tilde, get<sig::hip_input>(out));
  }

 private:
  HipPflParams p_;
  FrankStanceJets jets_;
};

// Eq. (19) with u~0 from a signal (a planner's per-hop value, or BodyTrim's integral).
//   in  sig::q<6>, sig::dq<6>, sig::u_tilde [rad/s^2];  out sig::hip_input, sig::hip_status
//   (as HipPfl's). direct feedthrough: yes. No state.
class PlannedHip {
 public:
  using scalar = double;
  using inputs = signals<sig::q<6>, sig::dq<6>, sig::u_tilde>;
  using outputs = signals<sig::hip_input, sig::hip_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "planned_hip";
  struct state {};
  using Vec6 = Eigen::Matrix<double, 6, 1>;

  PlannedHip(const robots::FrankParams& robot, const HipPflParams& p) : hip_{robot, p} {}
  state initial_state() const { return {}; }
  const HipPfl& law() const noexcept { return hip_; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::hip_status>(out) =
        hip_.hip_input(get<sig::q<6>>(in), get<sig::dq<6>>(in), get<sig::u_tilde>(in), get<sig::hip_input>(out));
  }

 private:
  HipPfl hip_;
};

// BodyTrim: integral action on the body angle, the part of u~0 that takes out a steady lean:
//     u~0(t_k+1) = clamp(u~0(t_k) + k_iphi phi(t_k) dt, +-u_trim_max),   u~ = u~0 + k_phi phi + k_dphi phi'
// (phi from the vertical, clockwise positive: a positive lean raises u~, which with the hip
// law's Omega_phi/Omega_theta < 0 pushes the body back, as k_phi does). Integrated every tick,
// in flight as in stance, so that the mean of phi over the hop goes to zero; it acts in stance
// only (u~ enters the stance hip law). Not in the paper (docs/modeling.md "frank-hopping").
//   in  sig::q<6> [m, m, rad, rad, m, m];  out sig::u_tilde [rad/s^2], sig::trim_status
//   (nonfinite_input / implausible_input of q: the integral is held and u~0 output).
//   state: u~0 [rad/s^2]. direct feedthrough: no (u~0 is state). No allocation.
class BodyTrim {
 public:
  using scalar = double;
  using inputs = signals<sig::q<6>>;
  using outputs = signals<sig::u_tilde, sig::trim_status>;
  static constexpr bool direct_feedthrough = false;
  static constexpr std::string_view name = "body_trim";
  struct state {
    double u0 = 0;  // rad/s^2
  };
  BodyTrim(const HipPflParams& p) : p_{p} { params::validate(p_); }
  state initial_state() const { return {p_.u_tilde}; }
  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double) const {
    get<sig::trim_status>(out) = input_faults(get<sig::q<6>>(in));
    get<sig::u_tilde>(out) = s.u0;
  }
  template <class In>
  void update(state& s, const In& in, double, double dt) const {
    const auto& q = get<sig::q<6>>(in);
    if (any(input_faults(q))) return;
    s.u0 = std::clamp(s.u0 + p_.k_iphi * q(robots::Frank<double>::iphi) * dt, -p_.u_trim_max, p_.u_trim_max);
  }

 private:
  HipPflParams p_;
};

}  // namespace monopod::laws
