// The scenario's simulation entry points, compiled once (the scenario's library) for its
// run and its tests; declared in hosm_spring_failure/simulation.hpp.
#include <scenarios/hosm_spring_failure/simulation.hpp>

namespace monopod::scenarios {

HosmSpringFailureResult simulate_hosm_spring_failure(const HosmSpringFailureParams& o, const HosmRunOptions& ro) {
  using namespace hosm_detail;
  const Robot robot{o.robot};
  const contact::Compliant ground{o.ground};
  const Plant plant = hosm_plant(o);
  auto failed_params = o.robot;
  failed_params.K *= o.failure_fraction;
  failed_params.D *= o.failure_fraction;
  HosmSpringFailureResult res;
  res.touchdown = hosm_touchdown(robot, o);

  const laws::IcraBalanceOptions lo = law_options(o);
  using laws::HosmStep;
  using laws::RegressorModel;
  const bool imp = o.observer_step == HosmObserverStep::implicit;
  const bool flo = o.regressor == HosmRegressor::floating;
  res.hosm = with_track_start(o, ro, [&](const HosmSpringFailureParams& p, const auto& plan, double t_end, const SettlingRun& stop,
                                    RunRecord* rec) {
    return imp ? (flo ? run_hosm<HosmStep::implicit, RegressorModel::floating>(p, plant, plan, t_end, stop, rec, ro.spring_mode_gains)
                      : run_hosm<HosmStep::implicit, RegressorModel::pinned>(p, plant, plan, t_end, stop, rec, ro.spring_mode_gains))
               : (flo ? run_hosm<HosmStep::explicit_euler, RegressorModel::floating>(p, plant, plan, t_end, stop, rec, ro.spring_mode_gains)
                      : run_hosm<HosmStep::explicit_euler, RegressorModel::pinned>(p, plant, plan, t_end, stop, rec, ro.spring_mode_gains));
  });
  res.unbroken = with_track_start(o, ro, [&](const HosmSpringFailureParams& p, const auto& plan, double t_end, const SettlingRun& stop,
                                    RunRecord* rec) {
    return run_other<SpringVariant::unbroken>(p, plant, plan, t_end, stop, rec, ro.spring_mode_gains);
  });
  res.measured = with_track_start(o, ro, [&](const HosmSpringFailureParams& p, const auto& plan, double t_end, const SettlingRun& stop,
                                    RunRecord* rec) {
    return run_other<SpringVariant::measured>(p, plant, plan, t_end, stop, rec, ro.spring_mode_gains);
  });
  res.t_end = res.hosm.t_end;
  // the rigid run tracks the hosm run's command, from its start
  auto oh = o;
  oh.t_track = res.hosm.t_track;
  const auto plan = hosm_tracking(oh);

  // ---- rigid leg from the hosm run's state at t_track: joint 2 locked at the static balance
  // of the failed spring (qa = 0), the velocities of an instantaneous lock (the momenta
  // conjugate to x, y, q1, q3 kept), as in the springy-leg scenario.
  if (o.rigid && res.hosm.reached_track && o.failure_fraction > 0.0 && res.t_end > oh.t_track) {
    res.q2_locked = o.failure_fraction > 0.0
                        ? robots::balance_point(Robot{failed_params}, 0.0, robots::Angle::absolute).q(1)
                        : std::optional<double>{};
    const Rigid rigid{robot, *res.q2_locked};
    const robots::ContactPlant rigid_plant{rigid, ground};
    const X& xs = res.hosm.x_at_track;
    Eigen::Matrix<double, 9, 1> xr = robots::lock_joint2(robot, xs);
    if (o.rigid_start == HosmRigidStart::foot_held) {
      // A plastic lock of x, y and q2 on the springy robot: the momenta conjugate to q1 and q3
      // (the angular momentum about the foot among them) kept, the foot at rest.
      const Eigen::Matrix<double, 5, 5> H = robot.mass_matrix(xs.head<5>());
      const Eigen::Matrix<double, 5, 1> v = robots::locked_impact<double, 5>(
          H, Eigen::Matrix<double, 5, 1>(xs.segment<5>(5)), robots::LockSet<5>{true, true, false, true, false});
      xr.segment<4>(4) << 0.0, 0.0, v(2), v(4);
    }
    res.rigid_start_foot_vy = xr(5);
    const auto rigid_ctrl = laws::icra_balance<window, robots::Angle::absolute>(rigid, plan, o.tick, lo) |
                            laws::LagReference{o.pole, xs(2) + xs(4)};
    integrators::AdaptiveOptions io;
    io.rtol = o.rtol;
    io.atol = o.atol;
    sim::ClosedLoop rl{rigid_plant, rigid_ctrl, integrators::ImplicitTrapezoidal<10>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
    rl.reset(oh.t_track, xr);
    res.rigid.reserve(static_cast<std::size_t>((res.t_end - oh.t_track) / o.tick) + 8);
    const auto rec = [&](const auto& l) {
      const auto& b = l.bus();
      const bool fresh = res.rigid.empty() || l.state().t > res.rigid.back().t;
      if (fresh && res.rigid.size() < res.rigid.capacity())
        res.rigid.push_back(RigidRow{l.state().t, get<sig::qa>(b), get<sig::q_t>(b), get<sig::q<2>>(b)(0),
                                     get<sig::q<2>>(b)(1), get<sig::tc>(b)});
    };
    struct RigidObserver {
      decltype(rec)* tick;
      HosmSpringFailureResult* r;
      void on_tick(const decltype(rl)& l) { (*tick)(l); }
      void on_event(const decltype(rl)&, const typename decltype(rl)::event_type& e) {
        const std::string_view n = e.name;
        if (n == "liftoff" || n == "touchdown") r->rigid_contact_events.emplace_back(e.t, n == "liftoff");
      }
    } robs{&rec, &res};
    res.rigid_contact_events.reserve(256);
    rec(rl);
    res.rigid_faults = rl.run_until(res.t_end, robs);
    res.rigid_steps = rl.integrator().stats();
    res.rigid_simulated_s = rl.state().t - oh.t_track;
  }
  return res;
}

}  // namespace monopod::scenarios
