// FRANK's step-length planner (Terry, Piovan & Byl, Section V) and the blocks that put it in
// the loop.
//
// FrankStepPredictor: from a flight state (any time after a take-off TO_i), the step length
// S of the hop that the next stance starts, for a plan (La0, t_s, u~):
//   1. flight to TD_(i+1): the CoM is ballistic; the touchdown angle theta_TD is eq. (22)
//      evaluated at the planning state (step i; the flight law then holds it); the body angle
//      at touchdown from eq. (16) integrated once (laws/frank/step_planner/body.hpp); the
//      touchdown time where the CoM meets the height the configuration puts it at;
//   2. the touchdown impact map of the model (Frank::touchdown_velocity), exact;
//   3. stance: L(t) the SLIP profile of the plan (laws/frank/step_planner/leg_profile.hpp), which HOPFL
//      enforces; theta(t) and phi(t) either the leg and body rows of the model integrated along
//      L(t) (default) or, with paper_stance, the SLIP series (eq. 12) with u~ (eq. 20) and
//      eq. (21), linearised about the stance trajectory (body.hpp); take-off where L returns
//      to l0;
//   4. the take-off impact map (Frank::takeoff_velocity), exact; eq. (22) for theta_TD of
//      TD_(i+2) from the hip velocity after it; flight as in 1.
//   S = x_foot(TD_(i+2)) - x_foot(TD_(i+1)); also phi at TD_(i+2) and the CoM's apex height.
// FrankStepPlanner: steps ii-v: the coarse grid over (La0, t_s, u~), the body filter
// |phi_TD| < phi_thresh, among the points within step_band of S_r the one whose apex is
// closest to y_r, then a bounded Nelder-Mead on J = |S - S_r| (eq. 23) with the filter as a
// penalty and the bounds by projection. Fixed grid, at most nm_iterations iterations (each
// at most 4 predictions besides the shrink's 3): bounded, no allocation, no exceptions.
//
// Blocks (ports):
//   StepPlannerBlock  in  sig::q<6>, sig::dq<6>, sig::stance, sig::mode_clock (FrankPlant)
//                     out sig::leg_ref 5 [m, m/s, m/s^2, m/s^3, m/s^4] (the planned SLIP
//                         profile from the actual touchdown rate; l0 in flight),
//                         sig::u_tilde 1 [rad/s^2], sig::theta_td 1 [rad],
//                         sig::planner_status: nonfinite_input / implausible_input of q, q'
//                         (a take-off then keeps the last plan and touchdown angle), of the
//                         clock or the mode flag (the rest-length reference l0)
//                     state: the plan, the frozen touchdown angle, the hop's reference step,
//                         the last prediction and the planner's wall time (measured,
//                         steady_clock; nothing depends on it). direct feedthrough: yes.
//                     update (discrete): at the first tick of a flight (the tick-start bus in
//                         flight, the previous in stance) it plans the next stance.
//   PlannedHip        in  sig::q<6>, sig::dq<6>, sig::u_tilde;  out sig::hip_input 4
//                     (eq. 19 with the planner's u~, and its derivatives for HOPFL, eq. 8),
//                     sig::hip_status (as laws::HipPfl's: HipPfl::hip_input).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <string_view>

#include <Eigen/Core>

#include <monopod/input_faults.hpp>
#include <monopod/laws/frank/step_planner/body.hpp>
#include <monopod/laws/frank/step_planner/params.hpp>
#include <monopod/laws/frank/hip_pfl.hpp>
#include <monopod/laws/frank/step_planner/leg_profile.hpp>
#include <monopod/robots/frank/frank.hpp>
#include <monopod/robots/frank/signals.hpp>

namespace monopod {
namespace tag {
MONOPOD_SIGNAL_TAG(planner_status, "-", "step planner fault bits");
}
namespace sig {
using planner_status = fault_signal<tag::planner_status>;
}
}  // namespace monopod

namespace monopod::laws {

class FrankStepPredictor {
 public:
  using F = robots::Frank<double>;
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  static constexpr int series_order = 1;
  using Series = SlipSeries<series_order>;

  FrankStepPredictor(const robots::FrankParams& r, const SlipProfileParams& prof, const StepPlannerParams& p,
                     const HipPflParams& hip)
      : robot_{r}, prof_{prof}, p_{p}, hip_{r, hip}, body_{r} {
    params::validate(prof_);
    params::validate(p_);
  }
  const F& robot() const noexcept { return robot_; }
  const StepPlannerParams& params() const noexcept { return p_; }
  const SlipProfileParams& profile_params() const noexcept { return prof_; }
  const HipPfl& hip() const noexcept { return hip_; }
  const FlightBodyConstants& flight_constants() const noexcept { return body_; }
  // The same predictor on the reference paths: the stance rows from the model's 6x6 H and C
  // (reduced_stance_full_model) and the take-off time by bisection
  // (SlipLegProfile::takeoff_time_bisection), the computation before the closed-form rows and
  // the Newton refinement; what those are tested and benchmarked against. Not used in the loop.
  FrankStepPredictor with_reference_paths() const {
    FrankStepPredictor p = *this;
    p.reference_paths_ = true;
    return p;
  }
  // The plan's take-off time (the first return of L to l0).
  double takeoff_time(const SlipLegProfile& prof) const {
    return reference_paths_ ? prof.takeoff_time_bisection() : prof.takeoff_time();
  }

  // What paper_stance's eqs. (20)-(21) keep (the planner parameters body_*).
  StanceApproxOptions stance_options() const {
    StanceApproxOptions o;
    o.leg_acceleration = p_.body_leg_acceleration;
    o.leg_mass_terms = p_.body_leg_mass_terms;
    o.evaluations = p_.body_evaluations;
    return o;
  }

  // Eq. (22) from the hip's forward velocity.
  double touchdown_angle(const Vec6& q, const Vec6& v) const {
    return p_.theta0 + p_.K * (p_.xr_dot - robot_.hip_velocity(q, v)(0));
  }

  struct Touchdown {
    bool ok = false;
    double T = 0;                      // s, flight time from the planning state
    double theta = 0, phi = 0, dphi = 0;
    Vec6 q = Vec6::Zero(), v_minus = Vec6::Zero(), v = Vec6::Zero();  // v: after the impact
  };
  // From a flight state (q, v) to the touchdown at leg angle theta_td.
  Touchdown flight(const Vec6& q, const Vec6& v, double theta_td) const {
    const auto& r = robot_.params();
    const double m = r.ml + r.mB;
    Touchdown td;
    const Eigen::Vector2d c = robot_.com(q), dc = robot_.linear_momentum(q, v) / m;
    const double th0 = q(F::itheta), dth0 = v(F::itheta), ph0 = q(F::iphi), dph0 = v(F::iphi);
    double T = 0.3, phi = ph0;
    for (int it = 0; it < 4; ++it) {
      const double hc = (r.ml * r.d_leg * std::cos(theta_td) + r.mB * (r.l0 * std::cos(theta_td) + r.l1 * std::cos(phi))) / m;
      const double disc = dc(1) * dc(1) + 2.0 * r.g * (c(1) - hc);
      if (!(disc >= 0)) return td;
      T = (dc(1) + std::sqrt(disc)) / r.g;
      phi = body_.phi_at(T, theta_td, th0, dth0, ph0, dph0);
    }
    td.T = T;
    td.theta = theta_td;
    td.phi = phi;
    td.dphi = body_.dphi_at(0.0, dth0, dph0);
    const double xc = c(0) + dc(0) * T;
    const double ox = (r.ml * r.d_leg * std::sin(theta_td) + r.mB * (r.l0 * std::sin(theta_td) + r.l1 * std::sin(phi))) / m;
    td.q << xc - ox, 0.0, theta_td, phi, r.l0, 0.0;
    // foot velocity so that the CoM moves at the ballistic rate with theta' = L' = La' = 0
    const Eigen::Vector2d dcT{dc(0), dc(1) - r.g * T};
    const Eigen::Vector2d nphi{std::cos(phi), -std::sin(phi)};
    const Eigen::Vector2d df = dcT - r.mB / m * r.l1 * td.dphi * nphi;
    td.v_minus << df(0), df(1), 0.0, td.dphi, 0.0, 0.0;
    td.v = robot_.touchdown_velocity(td.q, td.v_minus);
    td.ok = std::isfinite(T) && td.v.allFinite();
    return td;
  }

  struct Prediction {
    bool ok = false;
    double S = NAN, phi_td = NAN, apex = NAN;  // m, rad, m
    double t_stance = NAN, theta_to = NAN, phi_to = NAN;
    Touchdown next;  // TD_(i+2)
  };

  // The stance from a touchdown (after its impact) under a plan, then the flight to the next
  // touchdown. `stance_body` (optional) receives eq. (21)'s phi(t).
  Prediction predict(const Touchdown& td, const SlipPlan& plan, StanceBodyApprox<16>* stance_body = nullptr) const {
    if (!td.ok) return {};
    const SlipLegProfile prof{robot_.params().l0, prof_, td.v(F::iL), plan};
    return predict(td, plan, prof, takeoff_time(prof), stance_body);
  }
  // The same with the plan's profile and take-off time already computed (they do not depend
  // on u~: the grid computes them once per (La0, t_s)).
  Prediction predict(const Touchdown& td, const SlipPlan& plan, const SlipLegProfile& prof, double T,
                     StanceBodyApprox<16>* stance_body = nullptr) const {
    const auto& r = robot_.params();
    Prediction out;
    if (!td.ok || !std::isfinite(T)) return out;
    double th, dth, ph, dph;
    if (p_.paper_stance || stance_body) {
      std::array<Series, SlipLegProfile::max_pieces> series;
      prof.angle_series(td.q(F::itheta), td.v(F::itheta), plan.u_tilde, r.g, prof.piece_at(T), series);
      StanceBodyApprox<16> local;
      StanceBodyApprox<16>& body = stance_body ? *stance_body : local;
      body.solve(
          hip_, T, td.q(F::iphi), td.v(F::iphi), plan.u_tilde,
          [&](double tau, double& a, double& da) { prof.angle(series, tau, a, da); },
          [&](double tau) { return prof.at(tau); }, stance_options());
      th = body.theta.back();
      dth = body.dtheta.back();
      ph = body.phi.back();
      dph = body.dphi.back();
    }
    if (!p_.paper_stance) {
      if (reference_paths_)
        reduced_stance_full_model(td, prof, plan.u_tilde, T, th, dth, ph, dph);
      else
        reduced_stance(td, prof, plan.u_tilde, T, th, dth, ph, dph);
    }
    const auto Lto = prof.at(T);
    Vec6 q, vm;
    q << td.q(F::ix), 0.0, th, ph, r.l0, 0.0;
    vm << 0.0, 0.0, dth, dph, Lto(1), 0.0;
    const Vec6 v = robot_.takeoff_velocity(q, vm);
    out.t_stance = T;
    out.theta_to = th;
    out.phi_to = q(F::iphi);
    const double m = r.ml + r.mB;
    const Eigen::Vector2d dc = robot_.linear_momentum(q, v) / m;
    out.apex = robot_.com(q)(1) + std::max(0.0, dc(1)) * dc(1) / (2.0 * r.g);
    out.next = flight(q, v, touchdown_angle(q, v));
    if (!out.next.ok) return out;
    out.S = out.next.q(F::ix) - td.q(F::ix);
    out.phi_td = out.next.phi;
    out.ok = std::isfinite(out.S) && std::isfinite(out.phi_td);
    return out;
  }

  // The leg and body rows of the stance dynamics (robots/frank/frank.hpp, foot pinned) with L(t)
  // prescribed by the profile (HOPFL enforces it) and u_hip the hip law (eq. 19) with u~:
  //   [H_tt H_tp; H_pt H_pp] (theta'', phi'') = (tau - C)_(theta, phi) - H_(theta/phi, L) L''
  // no small-angle step; RK4 with stance_steps steps from the touchdown to T. The rows are
  // evaluated in closed form (StanceRows, four sines and cosines per evaluation) instead of
  // the model's 6x6 H and C (reduced_stance_full_model: the same integration, the reference
  // the closed form is tested against, laws_frank_step_planner).
  void reduced_stance(const Touchdown& td, const SlipLegProfile& prof, double u_tilde, double T, double& th, double& dth,
                      double& ph, double& dph) const {
    // The profile and the hip law's L-dependent coefficients depend on time only: evaluated
    // once per RK4 node (t_k, t_k + h/2; the step's end is the next step's start), 2n + 1
    // times instead of 4n, at the same instants as the full-model path.
    const auto node = [&](double tau) {
      LegNode o;
      const auto L = prof.at(tau);
      o.L = L(0);
      o.dL = L(1);
      o.ddL = L(2);
      double omp, ka;
      hip_.coefficients(o.L, o.om, o.xi, omp, ka);
      return o;
    };
    Eigen::Vector4d y{td.q(F::itheta), td.q(F::iphi), td.v(F::itheta), td.v(F::iphi)};
    const int n = p_.stance_steps;
    const double h = T / n;
    double t = 0;
    LegNode a = node(t);
    for (int i = 0; i < n; ++i, t += h) {
      const LegNode m = node(t + 0.5 * h), b = node(t + h);
      const Eigen::Vector4d k1 = stance_acceleration(y, a, u_tilde);
      const Eigen::Vector4d k2 = stance_acceleration(y + 0.5 * h * k1, m, u_tilde);
      const Eigen::Vector4d k3 = stance_acceleration(y + 0.5 * h * k2, m, u_tilde);
      const Eigen::Vector4d k4 = stance_acceleration(y + h * k3, b, u_tilde);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      a = b;
    }
    th = y(0);
    ph = y(1);
    dth = y(2);
    dph = y(3);
  }
  void reduced_stance_full_model(const Touchdown& td, const SlipLegProfile& prof, double u_tilde, double T, double& th,
                                 double& dth, double& ph, double& dph) const {
    const double nkt = robot_.params().N * robot_.params().Kt;
    const auto acc = [&](double tau, const Eigen::Vector4d& y) {
      const auto L = prof.at(tau);
      Vec6 q, v;
      q << 0.0, 0.0, y(0), y(1), L(0), 0.0;
      v << 0.0, 0.0, y(2), y(3), L(1), 0.0;
      const auto H = robot_.mass_matrix(q);
      const auto C = robot_.bias(q, v);
      const double u = hip_.current(q, v, u_tilde);
      const double b0 = -nkt * u - C(F::itheta) - H(F::itheta, F::iL) * L(2);
      const double b1 = nkt * u - C(F::iphi) - H(F::iphi, F::iL) * L(2);
      const double a = H(F::itheta, F::itheta), b = H(F::itheta, F::iphi), d = H(F::iphi, F::iphi);
      const double det = a * d - b * b;
      return Eigen::Vector4d{y(2), y(3), (d * b0 - b * b1) / det, (a * b1 - b * b0) / det};
    };
    integrate_stance(td, T, acc, th, dth, ph, dph);
  }

  // The entries of the stance model that the (theta, phi) rows need, foot pinned (x' = y' = 0;
  // La and La' enter neither row): with s = sin(theta - phi), c = cos(theta - phi),
  //   H_tt = ml d^2 + Jl + mB L^2,  H_tp = mB L l1 c,  H_pp = mB l1^2 + JB,
  //   H_tL = 0,  H_pL = mB l1 s,
  //   C_t = 2 mB L L' theta' + mB L l1 phi'^2 s - g (ml d + mB L) sin(theta),
  //   C_p = mB l1 (2 L' theta' c - L theta'^2 s) - g mB l1 sin(phi),
  // robots/frank/frank.hpp's H and C restricted to these rows and columns (tested to 1e-12).
  struct StanceRows {
    double Htt = 0, Htp = 0, Hpp = 0, HtL = 0, HpL = 0, Ct = 0, Cp = 0;
  };
  // (Each product in the order robots/frank/frank.hpp forms it, so that the two agree to the bit.)
  StanceRows stance_rows(double th, double ph, double L, double dth, double dph, double dL) const {
    const auto& r = robot_.params();
    const double s = std::sin(th - ph), c = std::cos(th - ph);
    const double dth2 = dth * dth, dph2 = dph * dph;
    StanceRows o;
    o.Htt = r.ml * r.d_leg * r.d_leg + r.Jl + r.mB * L * L;
    o.Htp = r.mB * L * r.l1 * c;
    o.Hpp = r.mB * r.l1 * r.l1 + r.JB;
    o.HpL = r.mB * r.l1 * s;
    o.Ct = 2.0 * r.mB * L * dL * dth + r.mB * L * r.l1 * dph2 * s - r.g * (r.ml * r.d_leg + r.mB * L) * std::sin(th);
    o.Cp = r.mB * r.l1 * (2.0 * dL * dth * c - L * dth2 * s) - r.g * r.mB * r.l1 * std::sin(ph);
    return o;
  }
  // (theta', phi', theta'', phi'') of the stance with L, L', L'' prescribed and the hip law
  // (eq. 19, HipPfl::current with u~) in the loop.
  Eigen::Vector4d stance_acceleration(double th, double ph, double L, double dth, double dph, double dL, double ddL,
                                      double u_tilde) const {
    LegNode n;
    n.L = L;
    n.dL = dL;
    n.ddL = ddL;
    double omp, ka;
    hip_.coefficients(L, n.om, n.xi, omp, ka);
    return stance_acceleration(Eigen::Vector4d{th, ph, dth, dph}, n, u_tilde);
  }

 private:
  // The leg's prescribed (L, L', L'') at one instant and the hip law's Omega_theta(L), xi(L).
  struct LegNode {
    double L = 0, dL = 0, ddL = 0, om = 0, xi = 0;
  };
  // y = (theta, phi, theta', phi').
  Eigen::Vector4d stance_acceleration(const Eigen::Vector4d& y, const LegNode& n, double u_tilde) const {
    const double th = y(0), ph = y(1), dth = y(2), dph = y(3);
    const StanceRows m = stance_rows(th, ph, n.L, dth, dph, n.dL);
    const auto& r = robot_.params();
    const double ut = u_tilde + hip_.params().k_phi * ph + hip_.params().k_dphi * dph;
    const double tau = r.N * r.Kt * ((-n.xi * (ph - th) + ut) / n.om);  // N Kt u_hip, eq. (19)
    const double b0 = -tau - m.Ct - m.HtL * n.ddL;
    const double b1 = tau - m.Cp - m.HpL * n.ddL;
    const double det = m.Htt * m.Hpp - m.Htp * m.Htp;
    return {dth, dph, (m.Hpp * b0 - m.Htp * b1) / det, (m.Htt * b1 - m.Htp * b0) / det};
  }

  template <class Acc>
  void integrate_stance(const Touchdown& td, double T, const Acc& acc, double& th, double& dth, double& ph,
                        double& dph) const {
    Eigen::Vector4d y{td.q(F::itheta), td.q(F::iphi), td.v(F::itheta), td.v(F::iphi)};
    const int n = p_.stance_steps;
    const double h = T / n;
    double t = 0;
    for (int i = 0; i < n; ++i, t += h) {
      const Eigen::Vector4d k1 = acc(t, y);
      const Eigen::Vector4d k2 = acc(t + 0.5 * h, y + 0.5 * h * k1);
      const Eigen::Vector4d k3 = acc(t + 0.5 * h, y + 0.5 * h * k2);
      const Eigen::Vector4d k4 = acc(t + h, y + h * k3);
      y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    th = y(0);
    ph = y(1);
    dth = y(2);
    dph = y(3);
  }

  F robot_;
  bool reference_paths_ = false;
  SlipProfileParams prof_;
  StepPlannerParams p_;
  HipPfl hip_;
  FlightBodyConstants body_;
};

class FrankStepPlanner {
 public:
  using Vec6 = FrankStepPredictor::Vec6;
  using Touchdown = FrankStepPredictor::Touchdown;
  static constexpr int max_pairs = 12 * 12;  // grid_La0 x grid_ts at their bounds
  explicit FrankStepPlanner(const FrankStepPredictor& pred) : pred_{pred} {}
  const FrankStepPredictor& predictor() const noexcept { return pred_; }

  // Which step of the algorithm chose the plan.
  enum class PlanStep : int {
    none = 0,               // no plan (nothing could be predicted)
    grid_curve = 1,         // iv: the grid point on S = S_r (within step_band) closest to y_r, as it is
    grid_refined = 2,       // iv, then v: refined along S's gradient onto S = S_r, body kept at phi_target
    grid_closest = 3,       // iv found no point within step_band: the filter-passing point closest to S_r, refined
    grid_nelder_mead = 4,   // search = grid: the grid's pick refined by Nelder-Mead (penalised filter)
    fallback = 5,           // no grid point passed the body filter: Nelder-Mead from the smallest excess
  };

  // One grid node (La0, t_s) of search = root: the u~ that puts phi_TD at the target, and what
  // the prediction says there.
  struct Node {
    bool ok = false;          // predicted, and |phi_TD| < phi_thresh
    bool converged = false;   // |phi_TD - target| < root_tolerance
    double u = 0, S = NAN, apex = NAN, phi = NAN;
  };

  // Step ii without a reference (search = root): the flight to TD_(i+1), then, over the
  // (La0, t_s) grid, u~ solved for phi_TD = phi_target. The feasible range [S_min, S_max] is
  // over the nodes that pass the body filter.
  struct Survey {
    Touchdown td;
    double theta_td = 0, phi_target = 0;
    std::array<Node, max_pairs> nodes{};
    int feasible = 0, evaluations = 0;
    double S_min = NAN, S_max = NAN;
    bool ok = false;          // the flight was predicted
  };

  struct Result {
    SlipPlan plan;
    double theta_td = 0;
    FrankStepPredictor::Prediction prediction;
    SlipPlan grid_plan;            // step iv's pick
    double grid_S = NAN;
    double S_min = NAN, S_max = NAN;  // the feasible range at this take-off (search = root; NaN: none)
    int feasible = 0;              // grid nodes in it
    double phi_target = 0;         // rad, the body angle step ii solved u~ for
    PlanStep step = PlanStep::none;
    int evaluations = 0, iterations = 0;
    bool filtered_empty = false;   // no grid point passed the body filter
    bool ok = false;
  };

  // Steps i-v from a flight state (q, v) for the reference step length S_r. `u_start` warm-
  // starts the first secant (the last plan's u~); `phi_target` is step ii's body target.
  Result plan(const Vec6& q, const Vec6& v, double S_r, double u_start = 0.0, double phi_target = 0.0) const {
    if (pred_.params().search == PlannerSearch::grid) {
      Result res;
      res.theta_td = pred_.touchdown_angle(q, v);
      const auto td = pred_.flight(q, v, res.theta_td);
      if (td.ok) plan_grid(td, S_r, res);
      return res;
    }
    Survey sv;
    survey(q, v, u_start, phi_target, sv);
    return choose(sv, S_r);
  }

  // Step i and ii of search = root (see Survey). Bounded: grid_La0 grid_ts root_iterations
  // predictions at most.
  void survey(const Vec6& q, const Vec6& v, double u_start, double phi_target, Survey& sv) const {
    const auto& p = pred_.params();
    sv = Survey{};
    sv.phi_target = phi_target;
    sv.theta_td = pred_.touchdown_angle(q, v);
    sv.td = pred_.flight(q, v, sv.theta_td);
    if (!sv.td.ok) return;
    sv.ok = true;
    double u_row = std::clamp(u_start, -p.u_tilde_max, p.u_tilde_max);
    for (int i = 0; i < p.grid_La0; ++i) {
      double u_warm = u_row;
      for (int j = 0; j < p.grid_ts; ++j) {
        Node& n = sv.nodes[static_cast<std::size_t>(i * p.grid_ts + j)];
        n = solve_u(sv.td, lerp(p.La0_min, p.La0_max, i, p.grid_La0), lerp(p.ts_min, p.ts_max, j, p.grid_ts), u_warm,
                    phi_target, sv.evaluations);
        if (!std::isfinite(n.S)) continue;
        u_warm = n.u;  // the neighbour's root starts the next solve
        if (j == 0) u_row = n.u;
        if (!n.ok) continue;
        ++sv.feasible;
        sv.S_min = sv.feasible == 1 ? n.S : std::min(sv.S_min, n.S);
        sv.S_max = sv.feasible == 1 ? n.S : std::max(sv.S_max, n.S);
      }
    }
  }

  // Steps iii-v of search = root for the reference S_r from a survey: iii every node passes the
  // filter by construction (those whose secant could not reach it are out); iv among the nodes
  // within step_band of S_r the one whose apex is closest to y_r, none: the node closest to S_r;
  // v secant steps from it along the grid's S gradient (normalised coordinates) onto S = S_r, u~
  // re-solved at each step so that the body target holds; no node: the Nelder-Mead fallback.
  Result choose(const Survey& sv, double S_r) const {
    const auto& p = pred_.params();
    Result res;
    res.theta_td = sv.theta_td;
    res.evaluations = sv.evaluations;
    res.S_min = sv.S_min;
    res.S_max = sv.S_max;
    res.feasible = sv.feasible;
    res.phi_target = sv.phi_target;
    if (!sv.ok) return res;
    res.filtered_empty = sv.feasible == 0;
    if (sv.feasible == 0) {
      plan_grid(sv.td, S_r, res);
      res.step = res.ok ? PlanStep::fallback : PlanStep::none;
      return res;
    }
    const auto at = [&](int i, int j) -> const Node& { return sv.nodes[static_cast<std::size_t>(i * p.grid_ts + j)]; };
    int bi = -1, bj = -1, ci = -1, cj = -1;
    double best_curve = INFINITY, best_any = INFINITY;
    for (int i = 0; i < p.grid_La0; ++i)
      for (int j = 0; j < p.grid_ts; ++j) {
        const Node& n = at(i, j);
        if (!n.ok) continue;
        const double dS = std::abs(n.S - S_r);
        if (dS <= p.step_band && std::abs(n.apex - p.y_r) < best_curve) {
          best_curve = std::abs(n.apex - p.y_r);
          bi = i;
          bj = j;
        }
        if (dS < best_any) {
          best_any = dS;
          ci = i;
          cj = j;
        }
      }
    const bool on_curve = bi >= 0;
    if (!on_curve) {
      bi = ci;
      bj = cj;
    }
    const Node& n0 = at(bi, bj);
    res.grid_plan = SlipPlan{lerp(p.La0_min, p.La0_max, bi, p.grid_La0), lerp(p.ts_min, p.ts_max, bj, p.grid_ts), n0.u};
    res.grid_S = n0.S;
    res.plan = res.grid_plan;
    res.step = on_curve ? PlanStep::grid_curve : PlanStep::grid_closest;
    // v: the gradient of S over the grid at the pick, in box-normalised coordinates
    // (a = (La0 - La0_min)/(La0_max - La0_min), b likewise for t_s), from the feasible
    // neighbours (central where both are, one-sided otherwise).
    const auto slope = [&](int di, int dj, int steps) {
      const int i0 = bi - di, i1 = bi + di, j0 = bj - dj, j1 = bj + dj;
      const bool lo = i0 >= 0 && j0 >= 0 && at(i0, j0).ok, hi = i1 < p.grid_La0 && j1 < p.grid_ts && at(i1, j1).ok;
      const double h = 1.0 / (steps - 1);
      if (lo && hi) return (at(i1, j1).S - at(i0, j0).S) / (2 * h);
      if (hi) return (at(i1, j1).S - n0.S) / h;
      if (lo) return (n0.S - at(i0, j0).S) / h;
      return 0.0;
    };
    const double ga = slope(1, 0, p.grid_La0), gb = slope(0, 1, p.grid_ts);
    const double gn = std::hypot(ga, gb);
    double a = (res.plan.La0 - p.La0_min) / (p.La0_max - p.La0_min), b = (res.plan.ts - p.ts_min) / (p.ts_max - p.ts_min);
    double S = n0.S, u = n0.u;
    // A secant in t along (a, b) + t (da, db) inside the box, started by the slope's Newton
    // step; the best point kept. Returns whether it stopped at the box's edge.
    int budget = p.refine_iterations;
    const auto line = [&](double da, double db, double slope_t) {
      double t_lo = -INFINITY, t_hi = INFINITY;
      const auto limit = [&](double x, double d) {
        if (d > 0) {
          t_lo = std::max(t_lo, -x / d);
          t_hi = std::min(t_hi, (1 - x) / d);
        } else if (d < 0) {
          t_lo = std::max(t_lo, (1 - x) / d);
          t_hi = std::min(t_hi, -x / d);
        }
      };
      const double a0 = a, b0 = b;
      limit(a0, da);
      limit(b0, db);
      double t0 = 0, S0 = S;
      bool edge = false;
      while (budget > 0 && std::abs(S - S_r) > p.step_tolerance && std::abs(slope_t) > 1e-9) {
        --budget;
        ++res.iterations;
        const double t_want = t0 + (S_r - S0) / slope_t;
        const double t1 = std::clamp(t_want, t_lo, t_hi);
        edge = t1 != t_want;
        if (t1 == t0) break;
        const double a1 = a0 + t1 * da, b1 = b0 + t1 * db;
        const Node n1 = solve_u(sv.td, p.La0_min + a1 * (p.La0_max - p.La0_min), p.ts_min + b1 * (p.ts_max - p.ts_min), u,
                                sv.phi_target, res.evaluations);
        if (!n1.ok) return false;  // left the filter's reach: keep the last good point
        if (std::abs(n1.S - S_r) < std::abs(S - S_r)) {
          a = a1;
          b = b1;
          S = n1.S;
          u = n1.u;
          res.step = on_curve ? PlanStep::grid_refined : PlanStep::grid_closest;
        }
        if (n1.S != S0) slope_t = (n1.S - S0) / (t1 - t0);
        t0 = t1;
        S0 = n1.S;
      }
      return edge;
    };
    if (gn > 0 && std::abs(S - S_r) > p.step_tolerance) {
      // along the gradient; stopped at the box's edge, along the coordinate still free
      if (line(ga / gn, gb / gn, gn) && std::abs(S - S_r) > p.step_tolerance) {
        const bool a_free = a > 1e-12 && a < 1 - 1e-12, b_free = b > 1e-12 && b < 1 - 1e-12;
        if (a_free && !b_free && std::abs(ga) > 0) line(1.0, 0.0, ga);
        else if (b_free && !a_free && std::abs(gb) > 0) line(0.0, 1.0, gb);
      }
    }
    res.plan = SlipPlan{p.La0_min + a * (p.La0_max - p.La0_min), p.ts_min + b * (p.ts_max - p.ts_min), u};
    res.prediction = pred_.predict(sv.td, res.plan);
    ++res.evaluations;
    res.ok = res.prediction.ok;
    if (!res.ok) res.step = PlanStep::none;
    return res;
  }

  // The most predictions one plan() call can make (search = root), for the tests' bound.
  int evaluation_bound() const {
    const auto& p = pred_.params();
    const int grid_fallback = p.grid_La0 * p.grid_ts * p.grid_u + 4 + 5 * p.nm_iterations + 1;
    if (p.search == PlannerSearch::grid) return grid_fallback;
    // the survey, then either step v (and the final prediction) or the fallback
    return p.grid_La0 * p.grid_ts * p.root_iterations +
           std::max(p.refine_iterations * p.root_iterations + 1, grid_fallback);
  }

  // u~ for phi_TD = target at (La0, t_s): a secant from u_start and u_start + 1 rad/s^2,
  // clamped to the box, at most root_iterations predictions; the best point seen is returned.
  Node solve_u(const Touchdown& td, double La0, double ts, double u_start, double target, int& evaluations) const {
    const auto& p = pred_.params();
    Node best;
    SlipPlan s{La0, ts, 0.0};
    const SlipLegProfile prof{pred_.robot().params().l0, pred_.profile_params(), td.v(robots::Frank<double>::iL), s};
    const double T = pred_.takeoff_time(prof);
    if (!std::isfinite(T)) return best;
    double best_err = INFINITY;
    const auto eval = [&](double u, double& f) {
      s.u_tilde = u;
      const auto pr = pred_.predict(td, s, prof, T);
      ++evaluations;
      if (!pr.ok) return false;
      f = pr.phi_td - target;
      if (std::abs(f) < best_err) {
        best_err = std::abs(f);
        best.u = u;
        best.S = pr.S;
        best.apex = pr.apex;
        best.phi = pr.phi_td;
      }
      return true;
    };
    double u0 = std::clamp(u_start, -p.u_tilde_max, p.u_tilde_max);
    double u1 = u0 + 1.0 <= p.u_tilde_max ? u0 + 1.0 : u0 - 1.0;
    double f0 = 0, f1 = 0;
    if (eval(u0, f0) && std::abs(f0) >= p.root_tolerance && eval(u1, f1)) {
      for (int k = 2; k < p.root_iterations && std::abs(f1) >= p.root_tolerance; ++k) {
        if (f1 == f0) break;
        const double u2 = std::clamp(u1 - f1 * (u1 - u0) / (f1 - f0), -p.u_tilde_max, p.u_tilde_max);
        if (u2 == u1) break;  // the root is beyond the bound
        double f2 = 0;
        if (!eval(u2, f2)) break;
        u0 = u1;
        f0 = f1;
        u1 = u2;
        f1 = f2;
      }
    }
    best.converged = best_err < p.root_tolerance;
    best.ok = std::isfinite(best.S) && std::abs(best.phi) < p.phi_thresh;
    return best;
  }

  // search = grid: steps ii-v with u~ sampled on grid_u points, then Nelder-Mead on eq. (23)
  // with the filter as a penalty (also the fallback of search = root when no point passes).
  void plan_grid(const FrankStepPredictor::Touchdown& td, double S_r, Result& res) const {
    const auto& p = pred_.params();
    // ii-iv: the grid.
    double best_curve = INFINITY, best_any = INFINITY;
    SlipPlan pick_curve, pick_any;
    bool have_curve = false, have_filtered = false;
    double best_fallback = INFINITY;
    SlipPlan pick_fallback;
    for (int i = 0; i < p.grid_La0; ++i)
      for (int j = 0; j < p.grid_ts; ++j) {
        SlipPlan s{lerp(p.La0_min, p.La0_max, i, p.grid_La0), lerp(p.ts_min, p.ts_max, j, p.grid_ts), 0.0};
        const SlipLegProfile prof{pred_.robot().params().l0, pred_.profile_params(), td.v(robots::Frank<double>::iL), s};
        const double T = pred_.takeoff_time(prof);
        for (int k = 0; k < p.grid_u; ++k) {
          s.u_tilde = lerp(-p.u_tilde_max, p.u_tilde_max, k, p.grid_u);
          const auto pr = pred_.predict(td, s, prof, T);
          ++res.evaluations;
          if (!pr.ok) continue;
          const double dS = std::abs(pr.S - S_r);
          const double excess = std::max(0.0, std::abs(pr.phi_td) - p.phi_thresh);
          if (excess + dS < best_fallback) {
            best_fallback = excess + dS;
            pick_fallback = s;
          }
          if (excess > 0) continue;  // iii
          have_filtered = true;
          if (dS <= p.step_band) {   // iv: on the curve S = S_r, closest apex to y_r
            const double dy = std::abs(pr.apex - p.y_r);
            if (dy < best_curve) {
              best_curve = dy;
              pick_curve = s;
              have_curve = true;
            }
          }
          if (dS < best_any) {
            best_any = dS;
            pick_any = s;
          }
        }
      }
    res.filtered_empty = !have_filtered;
    res.grid_plan = have_curve ? pick_curve : have_filtered ? pick_any : pick_fallback;
    if (!std::isfinite(best_fallback)) return;  // nothing predicted
    // v: Nelder-Mead on J in normalised coordinates.
    const double lo[3] = {p.La0_min, p.ts_min, -p.u_tilde_max}, hi[3] = {p.La0_max, p.ts_max, p.u_tilde_max};
    const double steps[3] = {0.5 / (p.grid_La0 - 1), 0.5 / (p.grid_ts - 1), 0.5 / (p.grid_u - 1)};
    using P3 = std::array<double, 3>;
    const auto to_plan = [&](const P3& x) {
      SlipPlan s;
      s.La0 = lo[0] + std::clamp(x[0], 0.0, 1.0) * (hi[0] - lo[0]);
      s.ts = lo[1] + std::clamp(x[1], 0.0, 1.0) * (hi[1] - lo[1]);
      s.u_tilde = lo[2] + std::clamp(x[2], 0.0, 1.0) * (hi[2] - lo[2]);
      return s;
    };
    const auto cost = [&](const P3& x) {
      ++res.evaluations;
      const auto pr = pred_.predict(td, to_plan(x));
      if (!pr.ok) return 1e3;
      double out = 0;
      for (int d = 0; d < 3; ++d) out += 10.0 * (std::max(0.0, -x[static_cast<std::size_t>(d)]) + std::max(0.0, x[static_cast<std::size_t>(d)] - 1.0));
      return out + std::abs(pr.S - S_r) + 10.0 * std::max(0.0, std::abs(pr.phi_td) - p.phi_thresh);
    };
    std::array<P3, 4> x;
    std::array<double, 4> f;
    x[0] = {(res.grid_plan.La0 - lo[0]) / (hi[0] - lo[0]), (res.grid_plan.ts - lo[1]) / (hi[1] - lo[1]),
            (res.grid_plan.u_tilde - lo[2]) / (hi[2] - lo[2])};
    for (int d = 0; d < 3; ++d) {
      x[static_cast<std::size_t>(d + 1)] = x[0];
      auto& c = x[static_cast<std::size_t>(d + 1)][static_cast<std::size_t>(d)];
      c += (c + steps[d] <= 1.0 ? steps[d] : -steps[d]);
    }
    for (std::size_t i = 0; i < 4; ++i) f[i] = cost(x[i]);
    for (int it = 0; it < p.nm_iterations; ++it) {
      ++res.iterations;
      // order
      std::array<int, 4> o{0, 1, 2, 3};
      std::sort(o.begin(), o.end(), [&](int a, int b) { return f[static_cast<std::size_t>(a)] < f[static_cast<std::size_t>(b)]; });
      std::array<P3, 4> xs;
      std::array<double, 4> fs;
      for (std::size_t i = 0; i < 4; ++i) {
        xs[i] = x[static_cast<std::size_t>(o[i])];
        fs[i] = f[static_cast<std::size_t>(o[i])];
      }
      x = xs;
      f = fs;
      if (f[3] - f[0] < 1e-5) break;  // 10 um spread in S: converged
      P3 cen{0, 0, 0};
      for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t d = 0; d < 3; ++d) cen[d] += x[i][d] / 3.0;
      const auto along = [&](double a) {
        P3 y;
        for (std::size_t d = 0; d < 3; ++d) y[d] = cen[d] + a * (x[3][d] - cen[d]);
        return y;
      };
      const P3 xr = along(-1.0);
      const double fr = cost(xr);
      if (fr < f[0]) {
        const P3 xe = along(-2.0);
        const double fe = cost(xe);
        if (fe < fr) {
          x[3] = xe;
          f[3] = fe;
        } else {
          x[3] = xr;
          f[3] = fr;
        }
      } else if (fr < f[2]) {
        x[3] = xr;
        f[3] = fr;
      } else {
        const P3 xc = fr < f[3] ? along(-0.5) : along(0.5);
        const double fc = cost(xc);
        if (fc < std::min(fr, f[3])) {
          x[3] = xc;
          f[3] = fc;
        } else {
          for (std::size_t i = 1; i < 4; ++i) {
            for (std::size_t d = 0; d < 3; ++d) x[i][d] = x[0][d] + 0.5 * (x[i][d] - x[0][d]);
            f[i] = cost(x[i]);
          }
        }
      }
    }
    std::size_t b = 0;
    for (std::size_t i = 1; i < 4; ++i)
      if (f[i] < f[b]) b = i;
    res.plan = to_plan(x[b]);
    res.prediction = pred_.predict(td, res.plan);
    ++res.evaluations;
    res.ok = res.prediction.ok;
    res.step = res.ok ? (have_curve || have_filtered ? PlanStep::grid_nelder_mead : PlanStep::fallback) : PlanStep::none;
  }

 private:
  static double lerp(double a, double b, int i, int n) { return a + (b - a) * i / (n - 1); }
  FrankStepPredictor pred_;
};

// The reference step lengths (Section V: "changed every 3 hops, and chosen from a set of
// feasible step lengths"), each held for hops_per_reference hops. rule = feasible: at each
// period's first take-off, S_r = S_min + f (S_max - S_min) over the planner's feasible range
// there (FrankStepPlanner::Survey), f cycling through `fractions`; the range empty at a
// period's start keeps the last reference (the fixed list's entry before the first). rule =
// fixed: the list `steps`, cycled.
struct StepSequence {
  params::NumberList steps{0.2};      // m (rule = fixed)
  params::NumberList fractions{0.5};  // of the feasible range (rule = feasible)
  int hops_per_reference = 3;
  bool feasible_rule = false;
  double at(int hop) const { return cycled(steps, hop); }
  double fraction(int hop) const { return cycled(fractions, hop); }
  bool period_start(int hop) const { return hop % std::max(1, hops_per_reference) == 0; }

 private:
  double cycled(const params::NumberList& l, int hop) const {
    return l[(hop / std::max(1, hops_per_reference)) % std::max(1, l.count)];
  }
};

// The calling thread's CPU time [ns] (what the planner's 1 ms budget is stated in).
inline std::int64_t thread_cpu_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

class StepPlannerBlock {
 public:
  using scalar = double;
  using inputs = signals<sig::q<6>, sig::dq<6>, sig::stance, sig::mode_clock>;
  using outputs = signals<sig::leg_ref, sig::u_tilde, sig::theta_td, sig::planner_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "step_planner";
  using Vec6 = FrankStepPredictor::Vec6;
  static constexpr int bias_capacity = 20;  // StepPlannerParams::bias_hops' bound
  struct state {
    SlipPlan plan;
    double theta_td = 0;
    bool was_stance = false;
    int plans = 0;              // take-offs planned so far
    int touchdowns = 0;         // touchdowns seen (first stance tick)
    double S_ref = NAN;         // the reference of the last plan
    double phi_target = 0;      // rad, the body target of the last plan
    FrankStepPlanner::Result last;
    std::int64_t last_ns = 0;   // CPU time of the last planner call (measured; nothing depends on it)
    // the predicted phi at the touchdown ending each planned hop, by touchdown number % 4
    std::array<double, 4> pending_phi{NAN, NAN, NAN, NAN};
    std::array<double, bias_capacity> phi_errors{};  // achieved - predicted phi_TD [rad], ring
    int phi_error_count = 0;
  };

  StepPlannerBlock(const FrankStepPredictor& pred, const StepSequence& seq, bool enabled = true)
      : planner_{pred}, seq_{seq}, enabled_{enabled} {}
  const FrankStepPlanner& planner() const noexcept { return planner_; }
  const StepSequence& sequence() const noexcept { return seq_; }

  state initial_state() const {
    state s;
    const auto& p = planner_.predictor().params();
    s.plan = SlipPlan{p.La0_nominal, p.ts_nominal, 0.0};
    s.theta_td = 0.0;
    return s;
  }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double) const {
    const auto& r = planner_.predictor().robot().params();
    auto& ref = get<sig::leg_ref>(out);
    const auto clock = get<sig::mode_clock>(in);
    // The values update() plans from at a take-off, and the clock and flag read here.
    const Fault bad_mode = input_faults(clock, get<sig::stance>(in));
    get<sig::planner_status>(out) = bad_mode | input_faults(get<sig::q<6>>(in), get<sig::dq<6>>(in));
    if (get<sig::stance>(in) != 0.0 && !any(bad_mode)) {
      const SlipLegProfile prof{r.l0, planner_.predictor().profile_params(), clock(1), s.plan};
      ref = prof.at(clock(0));
      if (!ref.allFinite()) ref << r.l0, 0, 0, 0, 0;
    } else {
      ref << r.l0, 0, 0, 0, 0;
    }
    get<sig::u_tilde>(out) = s.plan.u_tilde;
    get<sig::theta_td>(out) = s.theta_td;
  }

  // The body target of the next plan: minus the mean of the last bias_hops prediction errors
  // of phi_TD (achieved - predicted), kept within half the filter's band; 0 without history.
  double phi_target(const state& s) const {
    const auto& p = planner_.predictor().params();
    const int n = std::min({s.phi_error_count, p.bias_hops, bias_capacity});
    if (n == 0) return 0.0;
    double sum = 0;
    for (int k = 0; k < n; ++k)
      sum += s.phi_errors[static_cast<std::size_t>((s.phi_error_count - 1 - k) % bias_capacity)];
    return std::clamp(-sum / n, -0.5 * p.phi_thresh, 0.5 * p.phi_thresh);
  }

  template <class In>
  void update(state& s, const In& in, double, double) const {
    if (any(input_fault(get<sig::stance>(in)))) return;  // a bad mode flag is no mode change
    const bool stance = get<sig::stance>(in) != 0.0;
    if (stance == s.was_stance) return;  // planning and the bias only at a mode change
    const Vec6 q = get<sig::q<6>>(in), v = get<sig::dq<6>>(in);
    const bool bad = any(input_faults(q, v));
    if (stance) {  // a touchdown: the body angle against its prediction
      ++s.touchdowns;
      double& pending = s.pending_phi[static_cast<std::size_t>(s.touchdowns % 4)];
      if (std::isfinite(pending) && !bad) {
        s.phi_errors[static_cast<std::size_t>(s.phi_error_count % bias_capacity)] =
            q(robots::Frank<double>::iphi) - pending;
        ++s.phi_error_count;
      }
      pending = NAN;
    }
    if (!stance) {
      if (!bad) {  // else: no new plan, the last one kept
        if (enabled_) {
          const auto t0 = thread_cpu_ns();
          plan(s, q, v);
          s.last_ns = thread_cpu_ns() - t0;
          if (s.last.ok) {
            s.plan = s.last.plan;
            s.pending_phi[static_cast<std::size_t>((s.touchdowns + 2) % 4)] = s.last.prediction.phi_td;
          }
          s.theta_td = s.last.theta_td;
        } else {
          s.S_ref = seq_.at(s.plans);
          s.theta_td = planner_.predictor().touchdown_angle(q, v);
        }
      } else if (!seq_.feasible_rule) {
        s.S_ref = seq_.at(s.plans);
      }
      ++s.plans;
    }
    s.was_stance = stance;
  }

 private:
  // One take-off: the reference by the sequence's rule, then the plan.
  void plan(state& s, const Vec6& q, const Vec6& v) const {
    s.phi_target = phi_target(s);
    const bool root = planner_.predictor().params().search == PlannerSearch::root;
    if (!seq_.feasible_rule || !root) {
      s.S_ref = seq_.at(s.plans);
      s.last = planner_.plan(q, v, s.S_ref, s.plan.u_tilde, s.phi_target);
      return;
    }
    FrankStepPlanner::Survey sv;
    planner_.survey(q, v, s.plan.u_tilde, s.phi_target, sv);
    if (seq_.period_start(s.plans) || !std::isfinite(s.S_ref)) {
      if (sv.feasible > 0) s.S_ref = sv.S_min + seq_.fraction(s.plans) * (sv.S_max - sv.S_min);
      else if (!std::isfinite(s.S_ref)) s.S_ref = seq_.at(0);
    }
    s.last = planner_.choose(sv, s.S_ref);
  }

  FrankStepPlanner planner_;
  StepSequence seq_;
  bool enabled_ = true;
};

}  // namespace monopod::laws
