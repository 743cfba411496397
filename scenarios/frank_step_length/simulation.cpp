// The scenario's simulation entry points, compiled once (the scenario's library) for its
// run and its tests; declared in frank_step_length/simulation.hpp.
#include <scenarios/frank_step_length/simulation.hpp>

namespace monopod::scenarios {

namespace frank_step_detail {
RunResult run_planned(const FrankStepLengthParams& o) {
  const F robot{o.robot};
  const Plant plant{robot};
  const integrators::AdaptiveOptions io = frank_hopping_detail::integrator_options(o.rtol, o.atol, o.tick);
  sim::ClosedLoop loop{plant, controller(o), integrators::DormandPrince54<Plant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  using Loop = decltype(loop);
  loop.reset(0.0, drop_state(o), robots::frank_flight);
  RunResult r;
  const int wanted = o.hops + 2;  // the drop's landing, then hops + 1 touchdowns
  const double t_max = 1.0 * wanted + 2.0;
  r.rows.reserve(static_cast<std::size_t>(t_max / o.tick) + 16);
  r.events.reserve(static_cast<std::size_t>(2 * wanted + 8));
  r.plans.reserve(static_cast<std::size_t>(wanted + 8));
  int touchdowns = 0, plans_seen = 0;
  struct Observer {
    RunResult& r;
    int& touchdowns;
    int& plans_seen;
    void on_tick(const Loop& l) {
      const auto& b = l.bus();
      Row w;
      w.t = l.state().t;
      w.mode = l.state().mode;
      w.q = get<sig::q<6>>(b);
      w.v = get<sig::dq<6>>(b);
      w.L_ref = get<sig::leg_ref>(b)(0);
      w.u_leg = get<sig::u_leg>(b);
      w.u_hip = get<sig::u_hip>(b);
      w.saturated = get<sig::saturated>(b).maxCoeff() > 0.0;
      r.rows.push_back(w);
      const auto& ps = Loop::chain_type::template state_of<laws::StepPlannerBlock>(l.state().controller);
      if (ps.plans > plans_seen) {
        plans_seen = ps.plans;
        // the planner ran on this tick's start state, which the previous row holds
        PlanRow p;
        const Row& prev = r.rows.size() >= 2 ? r.rows[r.rows.size() - 2] : w;
        p.t = prev.t;
        p.q = prev.q;
        p.v = prev.v;
        p.S_ref = ps.S_ref;
        p.result = ps.last;
        p.ns = ps.last_ns;
        r.plans.push_back(p);
      }
    }
    void on_event(const Loop&, const typename Loop::event_type& e) {
      const bool td = std::string_view(e.name) == "touchdown";
      r.events.push_back(EventRow{e.t, td, e.x_before, e.x_after});
      if (td) ++touchdowns;
    }
  } obs{r, touchdowns, plans_seen};
  progress().phase("step-length planner", 0.0, t_max);
  while (touchdowns < wanted && loop.state().t < t_max) {
    const Fault f = loop.run_until(loop.state().t + o.tick, obs);
    r.faults |= f;
    constexpr auto stop = static_cast<unsigned>(Fault::integrator_failure) | static_cast<unsigned>(Fault::event_overflow);
    if ((static_cast<unsigned>(f) & stop) != 0u) break;
    const X& x = loop.state().x;
    if (std::abs(x(F::iphi)) > std::numbers::pi / 3 || robot.hip(x.head<6>())(1) < 0.25) {
      r.fell = true;
      break;
    }
    progress().at(loop.state().t);
  }
  r.t_end = loop.state().t;
  r.steps = loop.integrator().stats();
  return r;
}

frank_hopping_detail::RunResult run_raibert(const FrankStepLengthParams& o) {
  FrankHoppingParams h;
  h.tick = o.tick;
  h.rtol = o.rtol;
  h.atol = o.atol;
  h.robot = o.robot;
  h.hopfl = o.hopfl;
  laws::RaibertParams rp;
  rp.K = o.planner.K;
  rp.theta0 = o.planner.theta0;
  rp.xr_dot = o.planner.xr_dot;
  auto never = [](const frank_hopping_detail::RunResult&) { return false; };
  return frank_hopping_detail::run(h, rp, 1, 0.0, drop_state(o), robots::frank_flight, o.hops + 2, never);
}

SlipGridError slip_series_grid_error(const FrankStepLengthParams& o) {
  SlipGridError out;
  const auto model = slip_model(o);
  const laws::SlipPlan plan{0.5 * (o.planner.La0_min + o.planner.La0_max), 0.5 * (o.planner.ts_min + o.planner.ts_max), 0.0};
  for (double th0 : {-0.25, -0.15, -0.05, 0.05})
    for (double dth0 : {0.5, 1.0, 1.5, 2.0})
      for (double Ltd : {-0.6, -1.0, -1.4}) {
        const laws::SlipLegProfile prof{o.robot.l0, o.profile, Ltd, plan};
        const double T = prof.takeoff_time();
        if (!std::isfinite(T)) continue;
        std::array<laws::FrankStepPredictor::Series, laws::SlipLegProfile::max_pieces> series;
        prof.angle_series(th0, dth0, 0.0, o.robot.g, prof.piece_at(T), series);
        double th, dth;
        prof.angle(series, T, th, dth);
        // the model's stance along the same L(t), 1e-5 s steps
        double th_model = th0;
        slip_model_stance(model, prof, th0, dth0, Ltd, T, static_cast<int>(std::ceil(T / 1e-5)),
                          [&](int, double t, const Eigen::Vector2d& q, const Eigen::Vector2d&) {
                            th_model = q(0);
                            out.max_leg_gap_m = std::max(out.max_leg_gap_m, std::abs(q(1) - prof.length(t)));
                          });
        out.max_error_rad = std::max(out.max_error_rad, std::abs(th - th_model));
        ++out.points;
      }
  return out;
}

FrankStepLengthResult simulate_frank_step_length(const FrankStepLengthParams& o) {
  FrankStepLengthResult r;
  r.planned = run_planned(o);
  if (o.paper_planner_variant && !o.planner.paper_stance) {
    r.paper_planned = run_planned(paper_planner_params(o));
    r.paper_ran = true;
  }
  if (o.raibert_variant) {
    r.raibert = run_raibert(o);
    r.raibert_ran = true;
  }
  return r;
}
}  // namespace frank_step_detail

}  // namespace monopod::scenarios
