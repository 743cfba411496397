// The scenario's simulation entry points, compiled once (the scenario's library) for its
// run and its tests; declared in frank_hopping/simulation.hpp.
#include <scenarios/frank_hopping/simulation.hpp>

namespace monopod::scenarios {

frank_hopping_detail::FrankHoppingResult simulate_frank_hopping(const FrankHoppingParams& o) {
  using namespace frank_hopping_detail;
  FrankHoppingResult res;
  const F robot{o.robot};
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  q(F::iy) = o.drop_height;
  q(F::iL) = o.robot.l0;
  X x0 = Plant::pack(q, v);
  auto never = [](const RunResult&) { return false; };
  // In place: the drop's landing, then hops_in_place hops (touchdown to touchdown).
  laws::RaibertParams still = in_place_command();
  still.K = o.K_raibert;
  res.in_place = run(o, still, 0, 0.0, x0, robots::frank_flight, o.hops_in_place + 1, never);
  if (res.in_place.fell || any(res.in_place.faults)) return res;
  laws::RaibertParams fwd;
  fwd.K = o.K_raibert;
  fwd.theta0 = o.theta0_forward;
  fwd.xr_dot = o.xr_dot;
  // Each later run starts just after the previous run's last touchdown, which begins its first hop.
  const auto last_touchdown = [](const RunResult& r) {
    const EventRow* e = nullptr;
    for (const auto& x : r.events)
      if (x.touchdown) e = &x;
    return e;
  };
  res.forward = run(o, fwd, 1, res.in_place.t_end, res.in_place.x_end, res.in_place.mode_end, o.hops_forward + 1, never,
                    last_touchdown(res.in_place));
  // The constant touchdown angle from the forward gait's last state (K = 0, same theta0):
  // stop once a hop's speed is off the forward gait's mean by more than runaway_margin.
  laws::RaibertParams fixed = fwd;
  fixed.K = 0.0;
  double v_gait = 0;
  {
    const auto fs = summarize_run_speeds(res.forward, o.measured_hops);
    v_gait = fs;
  }
  const double margin = o.runaway_margin;
  // Run away: a completed hop (touchdown to touchdown) off the gait's speed by > margin.
  auto runaway = [v_gait, margin](const RunResult& r) {
    const EventRow *a = nullptr, *b = nullptr;
    for (const auto& e : r.events)
      if (e.touchdown) {
        a = b;
        b = &e;
      }
    return a && b && std::abs((b->x_after(F::ix) - a->x_after(F::ix)) / (b->t - a->t) - v_gait) > margin;
  };
  if (res.forward.fell || any(res.forward.faults)) return res;
  res.constant_angle = run(o, fixed, 2, res.forward.t_end, res.forward.x_end, res.forward.mode_end,
                           o.max_runaway_hops + 1, runaway, last_touchdown(res.forward));
  return res;
}

}  // namespace monopod::scenarios
