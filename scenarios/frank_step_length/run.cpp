// `monopod run frank-step-length`: FRANK's step-length control (scenarios/frank_step_length/simulation.hpp).
// Writes log.csv (every tick of the planner run), events.csv (its touchdowns and take-offs),
// hops.csv (each hop: reference, achieved, predicted, plan), raibert_hops.csv (Raibert's law
// alone), slip_series.csv (Fig. 3: the series against the active SLIP model's numerical stance
// for one touchdown state), approx.csv (Fig. 4: eq. 21 in stance and eq. 16 in flight beside
// the simulation, for the first measured hop) and the summary. Planner wall times go to
// summary.json's planner_time_* fields only (measured; not in the paper table, whose rows the
// determinism test compares).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <monopod/logger.hpp>

#include <scenarios/frank_step_length/simulation.hpp>

namespace monopod {

namespace {
using namespace scenarios::frank_step_detail;

void write_log(const RunResult& r, const std::filesystem::path& file) {
  sim::write_whole_file(file, [&](std::ostream& f) {
    f << "t [s],mode [-]";
    for (const auto& c : robots::coordinate_columns<F>()) f << ',' << c.name << " [" << c.unit << ']';
    f << ",L_ref [m],u_leg [A],u_hip [A],saturated [-]\n";
    f.precision(10);
    for (const auto& w : r.rows) {
      f << w.t << ',' << w.mode;
      for (int i = 0; i < 6; ++i) f << ',' << w.q(i);
      for (int i = 0; i < 6; ++i) f << ',' << w.v(i);
      f << ',' << w.L_ref << ',' << w.u_leg << ',' << w.u_hip << ',' << (w.saturated ? 1 : 0) << '\n';
    }
  });
}

// A CSV field: empty for a figure that does not apply (no plan, no range), never "nan".
std::string field(double x) {
  if (!std::isfinite(x)) return "";
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", x);
  return b;
}

// The planner's measured CPU time per call: its own file, since it differs run to run.
void write_planner_times(const scenarios::StepRunSummary& s, const std::filesystem::path& file) {
  sim::write_whole_file(file, [&](std::ostream& f) {
    f << "hop [-],planner_cpu [us]\n";
    int k = 0;
    for (const auto& h : s.hop_list) f << k++ << ',' << field(h.planner_time_cpu_us) << '\n';
  });
}

void write_hops(const scenarios::StepRunSummary& s, const std::filesystem::path& file) {
  sim::write_whole_file(file, [&](std::ostream& f) {
    f << "hop [-],touchdown [s],step_ref [m],step_range_min [m],step_range_max [m],reference_feasible [-],"
         "step_predicted [m],step [m],error [%],La0 [m],ts [s],u_tilde [rad/s^2],phi_td_target [deg],"
         "phi_td_predicted [deg],phi_td [deg],plan_step [-],speed [m/s]\n";
    int k = 0;
    for (const auto& h : s.hop_list)
      f << k++ << ',' << field(h.touchdown_s) << ',' << field(h.step_ref_m) << ',' << field(h.step_range_min_m) << ','
        << field(h.step_range_max_m) << ',' << (h.reference_feasible ? 1 : 0) << ',' << field(h.step_predicted_m) << ','
        << field(h.step_m) << ',' << field(h.error_pct) << ',' << field(h.La0_m) << ',' << field(h.ts_s) << ','
        << field(h.u_tilde) << ',' << field(h.phi_target_deg) << ',' << field(h.phi_td_predicted_deg) << ','
        << field(h.phi_td_deg) << ',' << h.plan_step << ',' << field(h.speed_mps)
        << '\n';
  });
}

// Fig. 3: one touchdown state (leg at -8 deg, 1.2 rad/s, leg rate -1.6 m/s), the mid-grid plan:
// the series of orders 0, 1 and 2 and the active SLIP model's numerical stance along the same L(t).
void write_slip_series(const scenarios::FrankStepLengthParams& o, const std::filesystem::path& file) {
  const laws::SlipPlan plan{0.5 * (o.planner.La0_min + o.planner.La0_max), 0.5 * (o.planner.ts_min + o.planner.ts_max), 0.0};
  const laws::SlipLegProfile prof{o.robot.l0, o.profile, -1.6, plan};
  const double T = prof.takeoff_time();
  if (!std::isfinite(T)) return;
  const double th0 = -8.0 * std::numbers::pi / 180.0, dth0 = 1.2;
  // one series per order, each piece restarted from its own order's state
  std::array<laws::SlipSeries<0>, laws::SlipLegProfile::max_pieces> s0;
  std::array<laws::SlipSeries<1>, laws::SlipLegProfile::max_pieces> s1;
  std::array<laws::SlipSeries<2>, laws::SlipLegProfile::max_pieces> s2;
  prof.angle_series(th0, dth0, 0.0, o.robot.g, prof.piece_at(T), s0);
  prof.angle_series(th0, dth0, 0.0, o.robot.g, prof.piece_at(T), s1);
  prof.angle_series(th0, dth0, 0.0, o.robot.g, prof.piece_at(T), s2);
  sim::write_whole_file(file, [&](std::ostream& f) {
    f << "t [s],L [m],theta_numerical [rad],theta_series0 [rad],theta_series1 [rad],theta_series2 [rad]\n";
    f.precision(10);
    // theta_numerical: the active SLIP model's stance (robots/slip/active_slip.hpp) under eq. (13)'s
    // input, its leg on the same L(t); RK4, 2000 steps
    scenarios::frank_step_detail::slip_model_stance(
        scenarios::frank_step_detail::slip_model(o), prof, th0, dth0, -1.6, T, 2000,
        [&](int i, double t, const Eigen::Vector2d& q, const Eigen::Vector2d&) {
          if (i % 20 != 0) return;
          double th[3], dth;
          prof.angle(s0, t, th[0], dth);
          prof.angle(s1, t, th[1], dth);
          prof.angle(s2, t, th[2], dth);
          f << t << ',' << prof.length(t) << ',' << q(0) << ',' << th[0] << ',' << th[1] << ',' << th[2] << '\n';
        });
  });
}

// Fig. 4: for the first measured hop, from its actual touchdown: the paper's stance prediction
// (theta: series + eq. 20, phi: eq. 21) on its grid, and in the flight after its take-off eq.
// (16) integrated once along the simulated theta(t); the simulated values are in log.csv.
void write_approx(const RunResult& r, const scenarios::FrankStepLengthParams& o, const std::filesystem::path& file) {
  std::vector<const EventRow*> td, to;
  for (const auto& e : r.events) (e.touchdown ? td : to).push_back(&e);
  const std::size_t k = static_cast<std::size_t>(o.warmup_hops);
  if (k >= r.plans.size()) return;
  const auto& p = r.plans[k];
  const EventRow *a = nullptr, *b = nullptr, *c = nullptr;
  for (const auto* e : td)
    if (!a && e->t > p.t) a = e;
  if (!a) return;
  for (const auto* e : to)
    if (!b && e->t > a->t) b = e;
  if (!b) return;
  for (const auto* e : td)
    if (!c && e->t > b->t) c = e;
  laws::StepPlannerParams pp = o.planner;
  pp.paper_stance = true;
  const laws::FrankStepPredictor pred{o.robot, o.profile, pp, o.hip};
  laws::FrankStepPredictor::Touchdown s;
  s.ok = true;
  s.q = a->x_after.head<6>();
  s.v = a->x_after.segment<6>(6);
  laws::StanceBodyApprox<16> body;
  pred.predict(s, p.result.plan, &body);
  const laws::FlightBodyConstants fb{o.robot};
  sim::write_whole_file(file, [&](std::ostream& f) {
    f << "t [s],phase [-],theta_approx [rad],phi_approx [rad]\n";
    f.precision(10);
    for (std::size_t i = 0; i < body.t.size(); ++i)
      f << a->t + body.t[i] << ",stance," << body.theta[i] << ',' << body.phi[i] << '\n';
    const double t_end = c ? c->t : b->t + 0.3;
    const Vec6 q0 = b->x_after.head<6>(), v0 = b->x_after.segment<6>(6);
    for (const auto& w : r.rows)
      if (w.t > b->t && w.t < t_end)
        f << w.t << ",flight," << w.q(F::itheta) << ','
          << fb.phi_at(w.t - b->t, w.q(F::itheta), q0(F::itheta), v0(F::itheta), q0(F::iphi), v0(F::iphi)) << '\n';
  });
}
// Simulated time of the runs that ran [s] (the planner run, its paper-approximation
// variant, Raibert's law alone).
double simulated_s(const scenarios::frank_step_detail::FrankStepLengthResult& r) {
  return r.planned.t_end + (r.paper_ran ? r.paper_planned.t_end : 0.0) + (r.raibert_ran ? r.raibert.simulated_s : 0.0);
}
}  // namespace

scenarios::Outcome<scenarios::FrankStepLengthSummary> scenarios::FrankStepLength::run(const FrankStepLengthParams& o,
                                                                                     const std::filesystem::path& out) {
  const bool files = !out.empty();
  if (files) {
    std::printf("frank-step-length: %d hops under the step-length planner%s...\n", o.hops,
                o.raibert_variant ? ", then under Raibert's law alone" : "");
    std::fflush(stdout);
  }
  const auto wall0 = std::chrono::steady_clock::now();
  const auto r = scenarios::simulate_frank_step_length(o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  auto s = scenarios::summarize(r, o);
  if (!files)  // measured, not computed: left out of sweeps' rows
    for (auto* run : {&s.planned, &s.paper_planned})
      for (auto& h : run->hop_list) h.planner_time_cpu_us = NAN;
  if (files) {
    // measured, not computed: left out of sweeps' rows and of the determinism comparison
    s.wall_time_s = wall;
    s.real_time_factor = simulated_s(r) / wall;
    const auto [med, mx] = scenarios::planner_times_us(r.planned);
    if (std::isfinite(mx)) {
      s.planner_time_median_us = med;
      s.planner_time_max_us = mx;
    }
    write_log(r.planned, out / "log.csv");
    frank_hopping_detail::write_events_csv<EventRow>(out / "events.csv", {{"", &r.planned.events}});
    write_hops(s.planned, out / "hops.csv");
    write_planner_times(s.planned, out / "planner_times.csv");
    if (r.paper_ran) write_hops(s.paper_planned, out / "paper_planner_hops.csv");
    if (r.raibert_ran) write_hops(s.raibert, out / "raibert_hops.csv");
    write_slip_series(o, out / "slip_series.csv");
    write_approx(r.planned, o, out / "approx.csv");
  }
  using opt = std::optional<double>;
  std::vector<FigureRow> rows = {
      {"planner: measured hops", "30 (Fig. 5)", opt(s.hops), "", "", false},
      {"planner: step-length error mean", "1.4 %", s.step_length_error_mean_pct, "%", "", true},
      {"planner: step-length error max", "3.5 %", s.step_length_error_max_pct, "%", "", true},
      {"planner: references inside the feasible range", "all (chosen from it)", s.reference_feasible_fraction, "", "",
       false},
      {"planner: step-length error mean, feasible references", "(not in the paper)",
       s.step_length_error_feasible_mean_pct, "%", "", false},
      {"planner: hops planned by step iv", "(not in the paper)", s.grid_step_iv_fraction, "", "", false},
      {"planner: prediction error max (approximations)", "(not reported)", s.prediction_error_max_pct, "%", "", true},
      {"planner: body angle at touchdown, achieved - predicted, mean", "(not reported)",
       s.body_angle_prediction_error_mean_deg, "deg", "", false},
      {"paper's approximations as the planner's model: step-length error mean", "1.4 %",
       s.paper_planned.step_length_error_mean_pct, "%",
       s.paper_planned.fell ? "fell after " + std::to_string(s.paper_planned.hops) + " hops" : std::string(), false},
      {"paper's approximations as the planner's model: step-length error max", "3.5 %",
       s.paper_planned.step_length_error_max_pct, "%", "", false},
      {"planner: body angle max", "small, well behaved (Fig. 5)", s.body_angle_max_deg, "deg", "", false},
      {"planner: current saturated fraction", "(not reported)", s.current_saturated_fraction, "", "", false},
      {"SLIP series vs numerical SLIP (theta at take-off)", "\"quite well\" (Fig. 3)", s.slip_approx_max_error, "deg", "", false},
      {"flight body approximation (phi at touchdown, eq. 16)", "\"quite accurate\" (Fig. 3)", s.body_approx_flight_max_error,
       "deg", "", false},
      {"stance body approximation (phi at take-off, eq. 21)", "\"quite accurate\" (Fig. 4)", s.body_approx_stance_max_error,
       "deg", "HipPfl's reduction drops the mB l1 sin(theta - phi) L'' coupling (docs/modeling.md)", false},
      {"stance leg angle (theta at take-off, eqs. 12 + 20)", "(figure only)", s.stance_theta_approx_max_error, "deg", "", false},
      {"planner's stance model (theta, phi at take-off)", "(not in the paper)", s.planner_stance_max_error, "deg", "", false},
      {"Raibert alone: step-length error mean", "(not reported)", s.raibert.step_length_error_mean_pct, "%", "", true},
      {"Raibert alone: step-length error max", "(not reported)", s.raibert.step_length_error_max_pct, "%", "", false},
  };
  std::optional<Failure> failure;
  if (any(static_cast<Fault>(s.faults)))
    failure = Failure{fault_reason(static_cast<Fault>(s.faults)), NAN, "hopping"};
  else if (s.planned.fell || s.planned.hops < o.hops)
    failure = Failure{"the robot fell or stopped after " + std::to_string(s.planned.hops) + " hops", r.planned.t_end,
                      "step-length planner"};
  if (files) {
    const double simulated = simulated_s(r);
    std::printf("  simulated %.3f s in %.3f s wall: %.2fx real time\n", simulated, wall, simulated / wall);
    long acc = 0, rej = 0, rhs = 0;
    for (const auto* st : {&r.planned.steps, &r.paper_planned.steps, &r.raibert.steps}) {
      acc += st->accepted;
      rej += st->rejected;
      rhs += st->rhs_evals;
    }
    std::printf("  integrator: %ld steps accepted, %ld rejected, %ld right-hand sides (%.0f per simulated s)\n", acc,
                rej, rhs, static_cast<double>(rhs) / simulated);
  }
  return outcome(s, std::move(failure), std::move(rows));
}

}  // namespace monopod
