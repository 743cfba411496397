// The frank-step-length scenario (Terry, Piovan & Byl, Section V, Fig. 5): FRANK
// (robots/frank/plant.hpp) hops a sequence of reference step lengths under the step-length
// planner (laws/frank/step_planner/planner.hpp: at each take-off, the grid over (La0, t_s, u~), the
// body filter, the closest apex to y_r and Nelder-Mead), HOPFL enforcing the planned SLIP leg
// profile in stance (laws/frank/hopfl.hpp), the hip PFL with the planned u~ (eq. 19), the touchdown
// angle of eq. (22) frozen at take-off and held by the flight law. Then the same hops under
// Raibert's touchdown law alone (scenarios/frank_hopping/simulation.hpp's controller).
// Parameters and summary: scenarios/frank_step_length/params.hpp; docs/modeling.md
// "FRANK: step-length control".
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

#include <monopod/closed_loop.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/laws/frank/currents.hpp>
#include <monopod/laws/frank/flight_law.hpp>
#include <monopod/laws/frank/step_planner/planner.hpp>
#include <monopod/laws/frank/hopfl.hpp>
#include <monopod/robots/slip/active_slip.hpp>
#include <monopod/robots/frank/plant.hpp>
#include <scenarios/frank_hopping/simulation.hpp>
#include <scenarios/frank_step_length/params.hpp>

namespace monopod::scenarios {

namespace frank_step_detail {
using frank_hopping_detail::F;
using frank_hopping_detail::Plant;
using frank_hopping_detail::Vec6;
using frank_hopping_detail::X;

inline laws::StepSequence sequence(const FrankStepLengthParams& o) {
  laws::StepSequence s;
  s.steps = o.reference_steps;
  s.fractions = o.reference_fractions;
  s.feasible_rule = o.reference_rule == StepReferenceRule::feasible;
  s.hops_per_reference = o.hops_per_reference;
  return s;
}
inline laws::FrankStepPredictor predictor(const FrankStepLengthParams& o) {
  return laws::FrankStepPredictor{o.robot, o.profile, o.planner, o.hip};
}
inline auto controller(const FrankStepLengthParams& o) {
  return laws::StepPlannerBlock{predictor(o), sequence(o)} | frank_hopping_detail::stance_laws(o.robot, o.hip, o.hopfl) |
         laws::FrankFlightLaw{o.robot, o.flight} | laws::FrankCurrents{o.robot.umax};
}

struct Row {
  double t = 0;
  int mode = 0;
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  double L_ref = 0, u_leg = 0, u_hip = 0;
  bool saturated = false;
};
struct EventRow {
  double t = 0;
  bool touchdown = true;
  X x_before = X::Zero(), x_after = X::Zero();
};
struct PlanRow {
  double t = 0;               // the tick the planner ran at
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();  // the planning state
  double S_ref = NAN;
  laws::FrankStepPlanner::Result result;
  std::int64_t ns = 0;        // CPU time (measured)
};
struct RunResult {
  std::vector<Row> rows;
  std::vector<EventRow> events;
  std::vector<PlanRow> plans;
  bool fell = false;
  Fault faults = Fault::none;
  double t_end = 0;                // the run starts at t = 0
  integrators::StepStats steps{};  // the integrator's counts over the run
};

inline X drop_state(const FrankStepLengthParams& o) {
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  q(F::iy) = o.drop_height;
  q(F::iL) = o.robot.l0;
  return Plant::pack(q, v);
}

// The planner run: from the drop until hops + 1 touchdowns (the drop's landing starts hop 1).
// Defined in simulation.cpp (compiled once, in the scenario's library).
RunResult run_planned(const FrankStepLengthParams& o);

// Step-length figures of a run: hop k from touchdown k to k+1 (touchdown 0 the drop's
// landing); the plan for hop k (k >= 1) was made at the take-off of hop k-1, against the
// reference seq.at(k - 1).
inline StepRunSummary summarize_steps(const std::vector<EventRow>& events, const std::vector<Row>& rows,
                                      const std::vector<PlanRow>* plans, bool fell, const FrankStepLengthParams& o) {
  StepRunSummary s;
  s.fell = fell;
  const auto seq = sequence(o);
  std::vector<const EventRow*> td;
  for (const auto& e : events)
    if (e.touchdown) td.push_back(&e);
  for (std::size_t k = 1; k + 1 < td.size(); ++k) {
    StepHopRecord h;
    h.touchdown_s = td[k]->t;
    h.step_ref_m = seq.at(static_cast<int>(k) - 1);
    if (plans && k - 1 < plans->size() && std::isfinite((*plans)[k - 1].S_ref)) h.step_ref_m = (*plans)[k - 1].S_ref;
    h.step_m = td[k + 1]->x_after(F::ix) - td[k]->x_after(F::ix);
    h.error_pct = 100.0 * std::abs(h.step_m - h.step_ref_m) / std::abs(h.step_ref_m);
    h.speed_mps = h.step_m / (td[k + 1]->t - td[k]->t);
    h.phi_td_deg = td[k + 1]->x_after(F::iphi) * 180.0 / std::numbers::pi;
    if (plans && k - 1 < plans->size()) {
      const auto& p = (*plans)[k - 1];
      h.planner_time_cpu_us = static_cast<double>(p.ns) * 1e-3;
      h.plan_step = static_cast<int>(p.result.step);
      h.phi_target_deg = p.result.phi_target * 180.0 / std::numbers::pi;
      if (p.result.feasible > 0) {
        h.step_range_min_m = p.result.S_min;
        h.step_range_max_m = p.result.S_max;
        h.reference_feasible = h.step_ref_m >= p.result.S_min && h.step_ref_m <= p.result.S_max;
      }
      if (p.result.ok) {
        h.step_predicted_m = p.result.prediction.S;
        h.phi_td_predicted_deg = p.result.prediction.phi_td * 180.0 / std::numbers::pi;
        h.La0_m = p.result.plan.La0;
        h.ts_s = p.result.plan.ts;
        h.u_tilde = p.result.plan.u_tilde;
      }
    }
    s.hop_list.push_back(h);
  }
  s.hops = static_cast<int>(s.hop_list.size());
  double sum = 0, mx = 0, sv = 0;
  int m = 0;
  for (int k = o.warmup_hops; k < s.hops; ++k, ++m) {
    const auto& h = s.hop_list[static_cast<std::size_t>(k)];
    sum += h.error_pct;
    mx = std::max(mx, h.error_pct);
    sv += h.speed_mps;
  }
  s.measured_hops = m;
  if (m > 0) {
    s.step_length_error_mean_pct = sum / m;
    s.step_length_error_max_pct = mx;
    s.speed_mean_mps = sv / m;
    if (plans) {
      double fsum = 0, fmax = 0, pe = -1, bsum = 0, bmax = 0;
      int nf = 0, nb = 0, niv = 0, nfb = 0;
      for (int k = o.warmup_hops; k < s.hops; ++k) {
        const auto& h = s.hop_list[static_cast<std::size_t>(k)];
        if (h.reference_feasible) {
          ++nf;
          fsum += h.error_pct;
          fmax = std::max(fmax, h.error_pct);
        }
        if (std::isfinite(h.step_predicted_m)) pe = std::max(pe, 100.0 * std::abs(h.step_m - h.step_predicted_m) / std::abs(h.step_ref_m));
        if (std::isfinite(h.phi_td_predicted_deg)) {
          const double e = h.phi_td_deg - h.phi_td_predicted_deg;
          ++nb;
          bsum += e;
          bmax = std::max(bmax, std::abs(e));
        }
        if (h.plan_step == 1 || h.plan_step == 2) ++niv;
        if (h.plan_step == 5) ++nfb;
      }
      s.reference_feasible_fraction = static_cast<double>(nf) / m;
      if (nf > 0) {
        s.step_length_error_feasible_mean_pct = fsum / nf;
        s.step_length_error_feasible_max_pct = fmax;
      }
      if (pe >= 0) s.prediction_error_max_pct = pe;
      if (nb > 0) {
        s.body_angle_prediction_error_mean_deg = bsum / nb;
        s.body_angle_prediction_error_max_deg = bmax;
      }
      s.grid_step_iv_fraction = static_cast<double>(niv) / m;
      s.fallback_fraction = static_cast<double>(nfb) / m;
    }
    const double t_from = s.hop_list[static_cast<std::size_t>(o.warmup_hops)].touchdown_s;
    double phimax = 0;
    long n = 0, n_sat = 0;
    for (const auto& w : rows) {
      if (w.t < t_from) continue;
      ++n;
      if (w.saturated) ++n_sat;
      phimax = std::max(phimax, std::abs(w.q(F::iphi)));
    }
    s.body_angle_max_deg = phimax * 180.0 / std::numbers::pi;
    if (n > 0) s.current_saturated_fraction = static_cast<double>(n_sat) / n;
  }
  return s;
}

// Raibert's touchdown law alone: frank-hopping's controller (its leg reference and the hip
// PFL with body feedback) with eq. (22)'s theta0, K, x_r' from the drop, as many hops.
// Defined in simulation.cpp (compiled once, in the scenario's library).
frank_hopping_detail::RunResult run_raibert(const FrankStepLengthParams& o);

inline StepRunSummary summarize_raibert(const frank_hopping_detail::RunResult& r, const FrankStepLengthParams& o) {
  std::vector<EventRow> ev;
  for (const auto& e : r.events) ev.push_back(EventRow{e.t, e.touchdown, e.x_before, e.x_after});
  std::vector<Row> rows;
  rows.reserve(r.rows.size());
  for (const auto& w : r.rows) {
    Row x;
    x.t = w.t;
    x.mode = w.mode;
    x.q = w.q;
    x.v = w.v;
    x.saturated = w.saturated;
    rows.push_back(x);
  }
  return summarize_steps(ev, rows, nullptr, r.fell, o);
}

// The active SLIP (robots/slip/active_slip.hpp, eqs. 1-2) of the planner's profile: the point
// mass FRANK's mB, k = mB omega^2 (the profile's leg frequency), rest length l0.
inline robots::ActiveSlip<double> slip_model(const FrankStepLengthParams& o) {
  return robots::ActiveSlip<double>{
      robots::ActiveSlipParams{o.robot.mB, o.robot.mB * o.profile.omega * o.profile.omega, o.robot.l0, o.robot.g}};
}
// The model's stance from a touchdown (theta0, theta0', L = l0, L' = Ltd) under eq. (13)'s
// input with the profile's L_lin (so that L follows the profile): RK4 with n steps to T;
// visit(i, t, q, v) before each step and after the last (i = 0..n).
template <class Visit>
void slip_model_stance(const robots::ActiveSlip<double>& model, const laws::SlipLegProfile& prof, double th0,
                       double dth0, double Ltd, double T, int n, Visit&& visit) {
  Eigen::Vector2d q{th0, model.params().l0}, v{dth0, Ltd};
  const auto La = [&](double t, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return model.slip_input(a, b, prof.linear_part(t));
  };
  model.integrate_stance(0.0, T, n, q, v, La, visit);
}

// Fig. 3: the SLIP series against the active SLIP model's numerical stance over a grid of
// touchdown states (leg angle, angle rate, leg rate), the planner's order and profile (plan =
// mid-grid). The error is the leg angle's at take-off; the worst and the grid size; and the
// largest gap between the model's leg length and the profile's (eq. 13 makes it round-off).
struct SlipGridError {
  double max_error_rad = 0;
  double max_leg_gap_m = 0;
  int points = 0;
};
// Defined in simulation.cpp (compiled once, in the scenario's library).
SlipGridError slip_series_grid_error(const FrankStepLengthParams& o);

struct FrankStepLengthResult {
  RunResult planned;
  RunResult paper_planned;  // planner.paper_stance = true
  bool paper_ran = false;
  frank_hopping_detail::RunResult raibert;
  bool raibert_ran = false;
};

// The same run with the planner on the paper's stance approximations.
inline FrankStepLengthParams paper_planner_params(FrankStepLengthParams o) {
  o.planner.paper_stance = true;
  return o;
}

// Defined in simulation.cpp (compiled once, in the scenario's library).
FrankStepLengthResult simulate_frank_step_length(const FrankStepLengthParams& o);

// The approximations against the simulation, hop by hop, in rad: eq. (21) (phi) and eqs.
// (12) + (20) (theta) at the take-off from the actual touchdown state with the hop's plan;
// eq. (16) (phi) at the touchdown, from the planning state to the angle the robot touched down
// at; and the planner's own stance model (theta and phi at the take-off).
struct ApproxErrors {
  double eq21 = 0, eq16 = 0, theta_series = 0, planner_stance = 0;
};
inline ApproxErrors body_errors(const RunResult& r, const FrankStepLengthParams& o) {
  ApproxErrors out;
  std::vector<const EventRow*> td, to;
  for (const auto& e : r.events) (e.touchdown ? td : to).push_back(&e);
  const auto pred = predictor(o);
  for (std::size_t k = static_cast<std::size_t>(o.warmup_hops); k < r.plans.size(); ++k) {
    const auto& p = r.plans[k];
    if (!p.result.ok) continue;
    // the touchdown after the planning state and the take-off after that
    const EventRow* a = nullptr;
    for (const auto* e : td)
      if (e->t > p.t) {
        a = e;
        break;
      }
    if (!a) continue;
    const EventRow* b = nullptr;
    for (const auto* e : to)
      if (e->t > a->t) {
        b = e;
        break;
      }
    // flight: eq. (16) (integrated) from the planning state to the touchdown at the angle the
    // robot actually touched down at
    const auto fl = pred.flight(p.q, p.v, a->x_before(F::itheta));
    if (fl.ok) out.eq16 = std::max(out.eq16, std::abs(fl.phi - a->x_before(F::iphi)));
    if (!b) continue;
    // stance from the actual touchdown state with the plan: the planner's model, eq. (21)
    // (the StanceBodyApprox grid), and the series' theta at the profile's take-off
    laws::FrankStepPredictor::Touchdown s;
    s.ok = true;
    s.q = a->x_after.head<6>();
    s.v = a->x_after.segment<6>(6);
    laws::StanceBodyApprox<16> body;
    const auto pr = pred.predict(s, p.result.plan, &body);
    if (!pr.ok) continue;
    const double th_sim = b->x_before(F::itheta), ph_sim = b->x_before(F::iphi);
    out.planner_stance = std::max({out.planner_stance, std::abs(pr.phi_to - ph_sim), std::abs(pr.theta_to - th_sim)});
    out.eq21 = std::max(out.eq21, std::abs(body.phi.back() - ph_sim));
    out.theta_series = std::max(out.theta_series, std::abs(body.theta.back() - th_sim));
  }
  return out;
}

}  // namespace frank_step_detail

using frank_step_detail::simulate_frank_step_length;

inline FrankStepLengthSummary summarize(const frank_step_detail::FrankStepLengthResult& r, const FrankStepLengthParams& o) {
  using namespace frank_step_detail;
  FrankStepLengthSummary s;
  s.planned = summarize_steps(r.planned.events, r.planned.rows, &r.planned.plans, r.planned.fell, o);
  if (r.paper_ran)
    s.paper_planned =
        summarize_steps(r.paper_planned.events, r.paper_planned.rows, &r.paper_planned.plans, r.paper_planned.fell, o);
  if (r.raibert_ran) s.raibert = summarize_raibert(r.raibert, o);
  s.hops = s.planned.measured_hops;
  s.step_length_error_mean_pct = s.planned.step_length_error_mean_pct;
  s.step_length_error_max_pct = s.planned.step_length_error_max_pct;
  s.step_length_error_feasible_mean_pct = s.planned.step_length_error_feasible_mean_pct;
  s.step_length_error_feasible_max_pct = s.planned.step_length_error_feasible_max_pct;
  s.reference_feasible_fraction = s.planned.reference_feasible_fraction;
  s.body_angle_prediction_error_mean_deg = s.planned.body_angle_prediction_error_mean_deg;
  s.body_angle_prediction_error_max_deg = s.planned.body_angle_prediction_error_max_deg;
  s.grid_step_iv_fraction = s.planned.grid_step_iv_fraction;
  s.body_angle_max_deg = s.planned.body_angle_max_deg;
  s.current_saturated_fraction = s.planned.current_saturated_fraction;
  s.prediction_error_max_pct = s.planned.prediction_error_max_pct;
  const auto g = slip_series_grid_error(o);
  if (g.points > 0) {
    s.slip_approx_max_error = g.max_error_rad * 180.0 / std::numbers::pi;
    s.slip_approx_grid_points = g.points;
  }
  const auto e = body_errors(r.planned, o);
  if (s.planned.measured_hops > 0) {
    constexpr double deg = 180.0 / std::numbers::pi;
    s.body_approx_stance_max_error = e.eq21 * deg;
    s.body_approx_flight_max_error = e.eq16 * deg;
    s.body_approx_max_error = std::max(e.eq21, e.eq16) * deg;
    s.stance_theta_approx_max_error = e.theta_series * deg;
    s.planner_stance_max_error = e.planner_stance * deg;
  }
  if (!r.planned.plans.empty()) {
    s.planner_calls = static_cast<double>(r.planned.plans.size());
    int ev = 0;
    for (const auto& p : r.planned.plans) ev = std::max(ev, p.result.evaluations);
    s.planner_evaluations_max = ev;
  }
  s.faults = static_cast<unsigned>(r.planned.faults) | static_cast<unsigned>(r.raibert.faults);
  return s;
}

// Measured planner wall times [us] of a run: (median, max).
inline std::pair<double, double> planner_times_us(const frank_step_detail::RunResult& r) {
  std::vector<double> t;
  for (const auto& p : r.plans) t.push_back(static_cast<double>(p.ns) * 1e-3);
  if (t.empty()) return {NAN, NAN};
  std::sort(t.begin(), t.end());
  const double med = t.size() % 2 ? t[t.size() / 2] : 0.5 * (t[t.size() / 2 - 1] + t[t.size() / 2]);
  return {med, t.back()};
}

}  // namespace monopod::scenarios
