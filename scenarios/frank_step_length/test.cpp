// The frank-step-length scenario, shortened for CI (10 hops, 2 of warm-up; Raibert's law
// alone over the same hops). What must hold, and why these bounds:
//   - no fall, no fault, every hop completed;
//   - the planner's predictions: each measured hop's achieved step within 5 % of S_r of the
//     step the planner predicted (measured below 2 % on the default run: the prediction uses
//     the exact impact maps and the model's leg and body rows along the planned L(t); the
//     rest is HOPFL's tracking and the flight servo);
//   - the approximations: eq. (16) at touchdown within 0.1 deg (measured 0.004 deg); the
//     planner's stance model at take-off within 1 deg (measured 0.19 deg); eq. (21) and the
//     series' theta (eqs. 17-21 linearised about the stance trajectory) within 0.5 deg
//     (measured 0.19 and 0.09 deg on the full default run, docs/modeling.md);
//   - the planner's bounds: every call within its prediction bound;
//   - the reference rule (feasible): every measured reference inside the feasible range at
//     its period's first take-off, step iv planning every measured hop, the step error below
//     5 % mean (measured 1.8 % on the full default run, 36 hops), and the summary's figures
//     present;
//   - the SLIP series against the active SLIP model's numerical stance (robots/slip/active_slip.hpp
//     under eq. 13's input) over the touchdown grid within 2 deg of leg angle at take-off
//     (measured 0.74 deg, order 1: the small-angle step at -14 deg), the model's leg length on
//     the profile's to 1e-9 m (eq. 13 cancels the nonlinear leg terms; RK4's error);
//   - Raibert's law alone runs the same hops; its step-length error is reported.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include <scenarios/frank_step_length/simulation.hpp>

using namespace monopod;

TEST_CASE("frank-step-length: the planner in the loop, shortened") {
  scenarios::FrankStepLengthParams o;
  o.hops = 10;
  o.warmup_hops = 3;
  o.paper_planner_variant = false;
  const auto r = scenarios::simulate_frank_step_length(o);
  const auto s = scenarios::summarize(r, o);
  MESSAGE("step error mean " << s.step_length_error_mean_pct.value_or(NAN) << " %, max "
                             << s.step_length_error_max_pct.value_or(NAN) << " %, prediction max "
                             << s.prediction_error_max_pct.value_or(NAN) << " %; body approx stance "
                             << s.body_approx_stance_max_error.value_or(NAN) << " deg, flight "
                             << s.body_approx_flight_max_error.value_or(NAN) << " deg; Raibert mean "
                             << s.raibert.step_length_error_mean_pct.value_or(NAN) << " %");
  CHECK(s.faults == 0u);
  CHECK_FALSE(s.planned.fell);
  REQUIRE(s.planned.hops == o.hops);
  REQUIRE(s.prediction_error_max_pct);
  CHECK(*s.prediction_error_max_pct < 5.0);
  REQUIRE(s.body_approx_flight_max_error);
  CHECK(*s.body_approx_flight_max_error < 0.1);
  REQUIRE(s.planner_stance_max_error);
  CHECK(*s.planner_stance_max_error < 1.0);
  MESSAGE("eq. (21) " << s.body_approx_stance_max_error.value_or(NAN) << " deg, eqs. (12)+(20) theta "
                      << s.stance_theta_approx_max_error.value_or(NAN) << " deg");
  // eqs. (17)-(21) linearised about the stance trajectory (docs/modeling.md): both take-off
  // angles within 0.5 deg of the simulation (full default run: 0.19 and 0.09 deg)
  REQUIRE(s.body_approx_stance_max_error);
  REQUIRE(s.stance_theta_approx_max_error);
  CHECK(*s.body_approx_stance_max_error < 0.5);
  CHECK(*s.stance_theta_approx_max_error < 0.5);
  REQUIRE(s.slip_approx_max_error);
  CHECK(*s.slip_approx_max_error < 2.0);
  const int bound = laws::FrankStepPlanner{scenarios::frank_step_detail::predictor(o)}.evaluation_bound();
  for (const auto& pl : r.planned.plans) CHECK(pl.result.evaluations <= bound);
  REQUIRE(s.step_length_error_mean_pct);
  CHECK(*s.step_length_error_mean_pct < 5.0);
  REQUIRE(s.grid_step_iv_fraction);
  CHECK(*s.grid_step_iv_fraction == 1.0);
  REQUIRE(s.reference_feasible_fraction);
  CHECK(*s.reference_feasible_fraction > 0.5);
  CHECK(s.body_angle_prediction_error_mean_deg);
  CHECK(s.body_angle_prediction_error_max_deg);
  // the reference of each period: a fraction of the range at its first take-off
  const auto& hl = s.planned.hop_list;
  for (std::size_t k = static_cast<std::size_t>(o.warmup_hops); k < hl.size(); ++k) {
    const auto& h = hl[k];
    // hop_list[k] is planned by the k-th plan (the take-off before its stance)
    if (k % static_cast<std::size_t>(o.hops_per_reference) != 0) continue;
    REQUIRE(std::isfinite(h.step_range_min_m));
    const int f = static_cast<int>(k / static_cast<std::size_t>(o.hops_per_reference)) % o.reference_fractions.count;
    CHECK(h.step_ref_m == doctest::Approx(h.step_range_min_m + o.reference_fractions[f] * (h.step_range_max_m - h.step_range_min_m)));
    CHECK(h.reference_feasible);
  }
  CHECK(r.raibert_ran);
  CHECK(s.raibert.hops == o.hops);
  CHECK(s.raibert.step_length_error_mean_pct);
}

// The planner on the paper's approximations (eqs. 12, 20, 21 linearised about the stance
// trajectory): completes the shortened run (with the reduction at rest it fell at its first
// planned hop), step error mean below 5 % (full default run: 1.50 %).
TEST_CASE("frank-step-length: the planner on the paper's approximations, shortened") {
  scenarios::FrankStepLengthParams o;
  o.hops = 10;
  o.warmup_hops = 3;
  o.raibert_variant = false;
  o.paper_planner_variant = true;
  const auto r = scenarios::simulate_frank_step_length(o);
  REQUIRE(r.paper_ran);
  const auto s = scenarios::summarize(r, o);
  MESSAGE("paper's approximations: " << s.paper_planned.hops << " hops, step error mean "
                                     << s.paper_planned.step_length_error_mean_pct.value_or(NAN) << " %, max "
                                     << s.paper_planned.step_length_error_max_pct.value_or(NAN) << " %");
  CHECK_FALSE(s.paper_planned.fell);
  CHECK(s.paper_planned.hops == o.hops);
  REQUIRE(s.paper_planned.step_length_error_mean_pct);
  CHECK(*s.paper_planned.step_length_error_mean_pct < 5.0);
}

TEST_CASE("frank-step-length: the SLIP series against the active SLIP model (Fig. 3's grid)") {
  const scenarios::FrankStepLengthParams o;
  const auto g = scenarios::frank_step_detail::slip_series_grid_error(o);
  MESSAGE("series vs model: " << g.max_error_rad * 180.0 / std::numbers::pi << " deg over " << g.points
                              << " touchdown states; model leg vs profile " << g.max_leg_gap_m << " m");
  CHECK(g.points > 40);
  CHECK(g.max_leg_gap_m < 1e-9);
  CHECK(g.max_error_rad * 180.0 / std::numbers::pi < 2.0);
  CHECK(g.max_error_rad > 0.0);  // the small-angle step is not exact
}
