// The frank-step-length scenario's parameters, summary and registry entry (the simulation is
// scenarios/frank_step_length/simulation.hpp): light to include, for the registry and the CLI.
#pragma once

#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include <monopod/laws/frank/params.hpp>
#include <monopod/laws/frank/step_planner/params.hpp>
#include <monopod/params.hpp>
#include <monopod/robots/frank/params.hpp>
#include <scenarios/scenario.hpp>

namespace monopod::scenarios {

// Eq. (19) as printed: u~ constant per hop (the planner's), no body feedback inside it.
inline laws::HipPflParams step_length_hip_defaults() {
  laws::HipPflParams p;
  p.u_tilde = 0.0;
  p.k_phi = 0.0;
  p.k_dphi = 0.0;
  p.k_iphi = 0.0;
  return p;
}
// A stiffer leg-angle servo than frank-hopping's: the planner assumes the touchdown angle is
// reached, at rest, by touchdown.
inline laws::FlightLawParams step_length_flight_defaults() {
  laws::FlightLawParams p;
  p.k_theta = 60.0;
  p.d_theta = 3.0;
  return p;
}

// How the reference step lengths are chosen: `feasible` (Section V: "chosen from a set of
// feasible step lengths"), at each period's first take-off a fraction of the planner's
// feasible range there; `fixed`, the list reference_steps chosen before the run.
MONOPOD_CHOICES(StepReferenceRule, feasible, fixed)

// FRANK dropped from drop_height hops `hops` hops under the step-length planner (Section V):
// the reference step length changes every hops_per_reference hops, by reference_rule; the
// first warmup_hops hops (speeding up from rest) are left out of the error figures. Then the same robot, from the same drop, under Raibert's touchdown law alone
// (frank-hopping's controller: its leg reference and hip PFL with body feedback), for the
// same hops, its step lengths compared with the same references.
struct FrankStepLengthParams {
  MONOPOD_PARAMS(FrankStepLengthParams,
    (int, hops, 36, "-", in(2, 1000), "hops under the planner (touchdown to touchdown), warm-up included"),
    (int, warmup_hops, 3, "-", in(0, 100), "first hops left out of the error figures (speeding up from rest)"),
    (int, hops_per_reference, 3, "-", in(1, 100), "hops each reference step length is held"),
    (StepReferenceRule, reference_rule, StepReferenceRule::feasible, "", any,
     "feasible: S_r = S_min + f (S_max - S_min) over the planner's feasible range at each period's first take-off; "
     "fixed: reference_steps"),
    (params::NumberList, reference_fractions, (params::NumberList{0.25, 0.75, 0.5}), "-", in(0.0, 1.0),
     "the fractions f of the feasible range, cycled (reference_rule = feasible)"),
    (params::NumberList, reference_steps, (params::NumberList{0.20, 0.24, 0.17, 0.22}), "m", in(0.01, 1.0),
     "the reference step lengths, cycled (reference_rule = fixed)"),
    (bool, paper_planner_variant, true, "", any,
     "also run the planner on the paper's stance approximations (planner.paper_stance = true) over the same hops"),
    (bool, raibert_variant, true, "", any, "also run Raibert's touchdown law alone over the same hops"),
    (double, drop_height, 0.1, "m", positive, "foot height of the initial drop (at rest, leg vertical)"),
    (double, tick, 1e-3, "s", positive, "controller period (continuous law, Dormand-Prince 5(4))"),
    (double, rtol, 1e-8, "-", positive, "integrator relative tolerance"),
    (double, atol, 1e-10, "-", positive, "integrator absolute tolerance"),
    (robots::FrankParams, robot, {}, "", any, "FRANK (Table I)"),
    (laws::StepPlannerParams, planner, {}, "", any, "step-length planner (Section V) and eq. (22)"),
    (laws::SlipProfileParams, profile, {}, "", any, "SLIP stance leg profile (Section III.B)"),
    (laws::HopflParams, hopfl, {}, "", any, "HOPFL (eqs. 5-11)"),
    (laws::HipPflParams, hip, step_length_hip_defaults(), "", any, "hip PFL (eq. 19; u~ from the planner)"),
    (laws::FlightLawParams, flight, step_length_flight_defaults(), "", any, "flight law (leg-angle servo, SEA hold)"))
};

// One planned hop: touchdown k to touchdown k+1 (its plan made at the take-off before it).
struct StepHopRecord {
  MONOPOD_PARAMS(StepHopRecord,
    (double, touchdown_s, NAN, "s", any, "touchdown that starts the hop"),
    (double, step_ref_m, NAN, "m", any, "reference step length S_r"),
    (double, step_m, NAN, "m", any, "achieved step length (foot travel to the next touchdown)"),
    (double, step_predicted_m, NAN, "m", any, "the planner's predicted step length (null: no plan)"),
    (double, step_range_min_m, NAN, "m", any, "smallest step of the plans passing the body filter at the take-off before (null: none)"),
    (double, step_range_max_m, NAN, "m", any, "largest such step"),
    (bool, reference_feasible, false, "", any, "S_r inside [step_range_min_m, step_range_max_m]"),
    (int, plan_step, 0, "-", any,
     "what chose the plan: 1 grid point on S = S_r (iv), 2 refined onto it (iv + v), 3 closest grid point refined, 4 "
     "grid + Nelder-Mead (search = grid), 5 fallback (no point passed the filter), 0 none"),
    (double, planner_time_cpu_us, NAN, "us", any,
     "CPU time of the planner call (measured; also in planner_times.csv; null in sweeps)"),
    (double, phi_target_deg, NAN, "deg", any, "the body angle the plan aimed at (the bias correction's target)"),
    (double, error_pct, NAN, "%", any, "100 |step - S_r| / S_r"),
    (double, La0_m, NAN, "m", any, "planned La0"),
    (double, ts_s, NAN, "s", any, "planned t_s"),
    (double, u_tilde, NAN, "rad/s^2", any, "planned u~"),
    (double, phi_td_deg, NAN, "deg", any, "body angle at the touchdown ending the hop"),
    (double, phi_td_predicted_deg, NAN, "deg", any, "its prediction"),
    (double, speed_mps, NAN, "m/s", any, "step length / hop period"))
};

struct StepRunSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(StepRunSummary,
    (int, hops, 0, "-", any, "complete hops"),
    (int, measured_hops, 0, "-", any, "hops in the error figures (after the warm-up)"),
    (bool, fell, false, "", any, "the run stopped: body past 60 deg or hip below 0.25 m"),
    (opt, step_length_error_mean_pct, {}, "%", any, "mean 100 |S - S_r| / S_r over the measured hops"),
    (opt, step_length_error_max_pct, {}, "%", any, "largest 100 |S - S_r| / S_r"),
    (opt, step_length_error_feasible_mean_pct, {}, "%", any, "mean error over the measured hops whose S_r was feasible"),
    (opt, step_length_error_feasible_max_pct, {}, "%", any, "largest error over those hops"),
    (opt, reference_feasible_fraction, {}, "-", any, "measured hops whose S_r was inside the feasible range"),
    (opt, prediction_error_max_pct, {}, "%", any, "largest 100 |S - S_predicted| / S_r over the measured hops"),
    (opt, body_angle_prediction_error_mean_deg, {}, "deg", any,
     "mean of phi_TD achieved - predicted over the measured hops (the bias)"),
    (opt, body_angle_prediction_error_max_deg, {}, "deg", any, "largest |phi_TD achieved - predicted|"),
    (opt, grid_step_iv_fraction, {}, "-", any, "measured hops whose plan came from step iv (plan_step 1 or 2)"),
    (opt, fallback_fraction, {}, "-", any, "measured hops whose plan came from the fallback (no point passed the filter)"),
    (opt, body_angle_max_deg, {}, "deg", any, "largest |phi| over the measured hops"),
    (opt, current_saturated_fraction, {}, "-", any, "fraction of ticks with a current clipped to umax"),
    (opt, speed_mean_mps, {}, "m/s", any, "mean step length / hop period"),
    (std::vector<StepHopRecord>, hop_list, {}, "", any, "every hop"))
};

struct FrankStepLengthSummary {
  using opt = std::optional<double>;
  MONOPOD_PARAMS(FrankStepLengthSummary,
    (int, hops, 0, "-", any, "measured hops of the planner run"),
    (opt, step_length_error_mean_pct, {}, "%", any, "planner run: mean step-length error (achieved vs reference)"),
    (opt, step_length_error_max_pct, {}, "%", any, "planner run: largest step-length error"),
    (opt, step_length_error_feasible_mean_pct, {}, "%", any, "planner run: mean error over hops whose S_r was feasible"),
    (opt, step_length_error_feasible_max_pct, {}, "%", any, "planner run: largest error over those hops"),
    (opt, reference_feasible_fraction, {}, "-", any, "planner run: measured hops whose S_r was feasible"),
    (opt, body_angle_prediction_error_mean_deg, {}, "deg", any, "planner run: mean phi_TD achieved - predicted"),
    (opt, body_angle_prediction_error_max_deg, {}, "deg", any, "planner run: largest |phi_TD achieved - predicted|"),
    (opt, grid_step_iv_fraction, {}, "-", any, "planner run: measured hops planned by step iv"),
    (opt, body_angle_max_deg, {}, "deg", any, "planner run: largest |phi|"),
    (opt, current_saturated_fraction, {}, "-", any, "planner run: ticks with a clipped current"),
    (opt, prediction_error_max_pct, {}, "%", any, "largest 100 |S - S_predicted| / S_r: the approximations' share"),
    (opt, slip_approx_max_error, {}, "deg", any,
     "SLIP series (order 1) vs the active SLIP model's numerical stance: largest leg-angle error at take-off over the touchdown grid"),
    (opt, slip_approx_grid_points, {}, "-", any, "touchdown states in that grid"),
    (opt, body_approx_max_error, {}, "deg", any,
     "largest |phi approximated - phi simulated| at take-off (eq. 21) and at touchdown (eq. 16) over the measured hops"),
    (opt, body_approx_stance_max_error, {}, "deg", any, "eq. (21) alone: phi at take-off"),
    (opt, body_approx_flight_max_error, {}, "deg", any, "eq. (16) alone: phi at touchdown"),
    (opt, stance_theta_approx_max_error, {}, "deg", any, "eqs. (12) + (20): theta at take-off against the simulation"),
    (opt, planner_stance_max_error, {}, "deg", any,
     "the planner's stance model (model rows along L(t)): largest theta or phi error at take-off"),
    (opt, planner_calls, {}, "-", any, "planner calls (one per take-off)"),
    (opt, planner_evaluations_max, {}, "-", any, "most predictions in one call (grid + Nelder-Mead)"),
    (opt, planner_time_max_us, {}, "us", any, "worst planner CPU time over the take-offs (measured)"),
    (opt, planner_time_median_us, {}, "us", any, "median planner CPU time (measured)"),
    (StepRunSummary, planned, {}, "", any, "under the step-length planner"),
    (StepRunSummary, paper_planned, {}, "", any,
     "under the same planner on the paper's stance approximations (eqs. 12, 20, 21; paper_planner_variant)"),
    (StepRunSummary, raibert, {}, "", any, "under Raibert's touchdown law alone"),
    (unsigned, faults, 0u, "-", any, "monopod::Fault bits raised"),
    (opt, wall_time_s, {}, "s", any, "wall time of the runs"),
    (opt, real_time_factor, {}, "-", any, "simulated time of the runs / their wall time"))
};

struct FrankStepLength {
  static constexpr std::string_view name = "frank-step-length";
  static constexpr std::string_view description =
      "FRANK: step-length control by the SLIP-based planner (Section V), beside Raibert's touchdown law alone";
  using params = FrankStepLengthParams;
  using summary = FrankStepLengthSummary;
  static Outcome<summary> run(const params& p, const std::filesystem::path& out);
  // The planner runs' limit is hops + 4 s, Raibert's 1.5 s per touchdown + 2 s; their logs are kept together.
  static RunLength run_length(const params& p) {
    const double planner = p.hops + 4.0, raibert = 1.5 * (p.hops + 2.0) + 2.0;
    return {planner * (p.paper_planner_variant ? 2.0 : 1.0) + (p.raibert_variant ? raibert : 0.0), p.tick,
            {{"hops", double(p.hops), ""}}};
  }
};

}  // namespace monopod::scenarios
