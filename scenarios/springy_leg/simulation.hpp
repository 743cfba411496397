// The springy-leg scenario of Gamba & Featherstone, "Balancing on a Springy Leg" (ICRA 2021),
// Section VI: landing, bounce and settling, then tracking of fast commands, springy leg
// against rigid leg, on the floating-base robot with compliant ground contact throughout.
//
// Phases (times as in the paper):
//   landing   t in [2.374, 3.374) s: the controller is switched on at the first touchdown,
//             poles (-20, -7, -7, -1/Tc), command qc = 0;
//   tracking  t in [3.374, end] s: poles (-20, -20, -20, -1/Tc), zeros at (-20, -20),
//             command laws::icra2021_tracking(); the same on the rigid-leg robot started
//             from the springy robot's state at 3.374 s (joint 2 removed).
// The controller runs in continuous mode (re-evaluated at every integrator stage, as the
// paper's Simulink subsystem) with its preview window advanced every `tick` (or sampled:
// `controller`, docs/modeling.md "A sampled controller at 1 kHz"); the plant is
// integrated by the implicit trapezoidal rule at rtol 1e-6 (the paper: ode23t at rtol
// 1e-6), or by Dormand-Prince 5(4); the two agree (tests/scenario).
//
// The touchdown state is reconstructed (the paper leaves the flight before landing out of
// scope; see docs/modeling.md, "Springy-leg scenario"): the robot in the pose that puts
// its CoM over the foot with the spring at rest length and the torso at right angles to
// the leg, translating straight down at `touchdown_speed`, so its angular momentum about
// the foot is zero.
#pragma once

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Cholesky>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/esdirk.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/laws/hosm.hpp>
#include <monopod/decimate.hpp>
#include <monopod/monopod.hpp>
#include <monopod/rename.hpp>
#include <monopod/params.hpp>
#include <scenarios/scenario.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>
#include <scenarios/springy_leg/params.hpp>

namespace monopod::scenarios {

// Settled: from some time on until tracking starts, every joint rate stays below these.
struct SettleCriterion {
  double revolute_rate = 0.05;  // rad/s, |q1'| and |q3'|
  double spring_rate = 0.005;   // m/s, |q2'|
};

namespace springy_leg_detail {
inline constexpr int window = 2048;  // preview samples: 2.048 s at 1 ms, > 7 Tc_max
// Room for the preview window's lookahead (ticks_per_step - 1 ticks; none when 1).
inline constexpr int lookahead_capacity = SpringyLegParams::max_ticks_per_step - 1;
using Preview = laws::PreviewFilter<window, double, 129, lookahead_capacity>;
using Robot = robots::SpringyDip<double>;
using Rigid = robots::RigidDip<double>;

// The logged signals (one row per tick); the rigid run also logs the linear theory q_t.
template <int n, class... Extra>
using Log = sim::Logger<sig::t, sig::qc, sig::dip_q<n>, sig::dip_dq<n>, sig::foot, sig::foot_force, sig::L, sig::qa, sig::tc,
                        sig::u, sig::Lddd, sig::tau3, Extra...>;
}  // namespace springy_leg_detail

struct PhaseStats {
  integrators::StepStats steps{};
  Fault faults = Fault::none;
  integrators::StepStatus status = integrators::StepStatus::ok;  // the integrator's last outcome
  double simulated_s = 0.0;
  double t_reached = 0.0;  // s, where the phase ended (its end, or where it failed)
  bool ran = false;        // false: skipped, an earlier phase failed
  [[nodiscard]] bool completed() const { return ran && !any(faults); }
};

struct SpringyLegResult {
  springy_leg_detail::Log<3> springy;  // landing and tracking, springy leg
  springy_leg_detail::Log<2, sig::q_t> rigid;  // tracking, rigid leg, and the theory q_t
  // Every event of the springy run: touchdown, liftoff (the contact plant's witnesses) and
  // the pole switch (a time event at t_track), located inside the integrator's steps.
  sim::EventLog<Eigen::Matrix<double, 11, 1>> events{256};
  PhaseStats landing, tracking_springy, tracking_rigid;
  double q2_locked = NAN;  // m, the rigid robot's joint 2 (static balance at qa = 0)
  double t_end = 0.0;
  explicit SpringyLegResult(std::size_t rows) : springy{rows}, rigid{rows} {}
};

// Touchdown state x = (q, dq, u) of the floating plant.
inline Eigen::Matrix<double, 11, 1> reconstructed_touchdown(const robots::SpringyDip<double>& robot, double speed) {
  // Pose: spring at rest (q2 = 0, unloaded in flight), q3 = 0, q1 such that cx = 0.
  double q1 = 0.5;
  for (int it = 0; it < 50; ++it) {
    Eigen::Matrix<double, 5, 1> q;
    q << 0, 0, q1, 0, 0;
    const double cx = robot.com(q)(0);
    q(2) += 1e-7;
    const double dcx = (robot.com(q)(0) - cx) / 1e-7;
    q1 -= cx / dcx;
    if (std::abs(cx) < 1e-15) break;
  }
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0, 0, q1, 0, 0;
  dq << 0, -speed, 0, 0, 0;
  return robots::ContactPlant<robots::SpringyDip<double>>::pack(q, dq, 0.0);
}

namespace springy_leg_detail {
// The command's corners (segment starts and its end), where qc' and so the preview filter's
// y'' jump: a step that spans ticks ends there (sim::ClosedLoop::add_breakpoint).
template <class Loop, class Schedule>
void add_command_breakpoints(Loop& loop, const Schedule& schedule) {
  for (int i = 0; i < schedule.size(); ++i) loop.add_breakpoint(schedule.segments()[static_cast<std::size_t>(i)].t_start);
  loop.add_breakpoint(schedule.t_end());
}

template <template <int, class> class Integrator>
SpringyLegResult simulate(const SpringyLegParams& o) {
  const Robot robot{o.robot};
  const contact::Compliant ground{o.ground};
  const robots::ContactPlant plant{robot, ground};

  const auto tracking_schedule = laws::icra2021_tracking<double>(o.t_track, o.gap);
  const double t_end = tracking_schedule.t_end();
  const auto rows = static_cast<std::size_t>((t_end - o.t_touchdown) / o.tick) + 4;
  SpringyLegResult result{rows};
  result.t_end = t_end;

  integrators::AdaptiveOptions iopt;
  iopt.rtol = o.rtol;
  iopt.atol = o.atol;
  // Controller timing: continuous (re-evaluated at every stage, the paper's), or sampled
  // and held per loop tick. The sampled mode runs the law and the torque map `inner_rate`
  // times per preview tick (the preview window stays at `tick`: laws::PreviewFilter inside
  // monopod::Decimated) and predicts the torque of unloaded ticks (laws::SampledTorque);
  // see docs/modeling.md, "A sampled controller at 1 kHz".
  const bool sampled_mode = o.controller == SpringyLegController::sampled;
  const int inner = sampled_mode ? o.inner_rate : 1;
  const double loop_tick = o.tick / inner;
  sim::LoopOptions lopt{loop_tick,
                        o.controller == SpringyLegController::continuous ? sim::ControllerEvaluation::continuous
                                                                         : sim::ControllerEvaluation::zero_order_hold,
                        1};
  // Steps across ticks (continuous only): each tick's update a time event on the step's
  // dense output, the preview window read ahead to the stage's tick (sim::LoopOptions).
  lopt.ticks_per_step = o.ticks_per_step;

  // ---- springy leg, one hybrid run: landing with poles (-20, -7, -7), then from the pole
  // switch at t_track (a time event: no integrator step straddles it) the tracking poles
  // (-20, -20, -20) and zeros; touchdowns and lift-offs are located events of the plant.
  laws::IcraBalanceOptions landing_law, tracking_law;
  landing_law.poles = {o.landing_pole1, o.landing_pole23, o.landing_pole23};
  landing_law.zero2 = landing_law.zero3 = o.landing_zeros_track ? o.zero : o.landing_pole23;
  tracking_law.poles = {o.tracking_pole, o.tracking_pole, o.tracking_pole};
  tracking_law.zero2 = tracking_law.zero3 = o.zero;
  // The chain of laws::icra_balance_switched, with the preview filter decimated to `tick`
  // and the torque map's output renamed onto laws::SampledTorque's input (a pass-through
  // outside the sampled mode).
  using laws::BalanceLaw, laws::ZeroInsertion;
  constexpr auto rel = robots::Angle::relative;
  const laws::SampledTorque<double> hold{sampled_mode, o.unloaded_rate, loop_tick};
  const auto command_and_preview = [&](const auto& rob, const laws::IcraBalanceOptions& opt) {
    const Preview filter{o.tick, laws::balanced_tc_table(rob, rel, opt.qa_min, opt.qa_max), o.ticks_per_step - 1};
    return laws::Command{tracking_schedule, filter.preview_horizon()} | Decimated<Preview>{filter, inner};
  };
  const auto controller =
      command_and_preview(robot, landing_law) | laws::FixedModelEvaluation<double, Robot>{robot} |
      switch_at(o.t_track,
                ZeroInsertion<double>{landing_law.zero2, landing_law.zero3} |
                    BalanceLaw<double, rel, Robot>{robot, landing_law.poles},
                ZeroInsertion<double>{tracking_law.zero2, tracking_law.zero3} |
                    BalanceLaw<double, rel, Robot>{robot, tracking_law.poles}) |
      rename<sig::tau3, tag::tau3_demand>(laws::TorqueMap<double, Robot>{robot}) | hold;
  sim::ClosedLoop loop{plant, controller, Integrator<11, double>{iopt}, lopt};
  loop.add_time_event("pole_switch", o.t_track);
  add_command_breakpoints(loop, tracking_schedule);
  loop.reset(o.t_touchdown, reconstructed_touchdown(robot, o.touchdown_speed));
  struct Observer {
    SpringyLegResult* r;
    int every;
    long ticks = 0;  // one log row per `tick`: the inner ticks are not logged
    void on_tick(const decltype(loop)& l) {
      if (ticks++ % every == 0) r->springy.record(l.bus());
      progress().at(l.state().t);
    }
    void on_event(const decltype(loop)&, const typename decltype(loop)::event_type& e) { r->events.record(e); }
  } observer{&result, inner};
  // A phase that fails ends the run there: the logs keep every tick up to the failure and
  // the phases after it do not run (their figures stay empty).
  const auto finish = [&](PhaseStats& p, Fault f, const auto& l, double t_from) {
    p.ran = true;
    p.faults = f;
    p.status = l.last_status();
    p.t_reached = l.state().t;
    p.simulated_s = l.state().t - t_from;
    return p.completed();
  };
  progress().phase("landing", o.t_touchdown, o.t_track);
  const bool landed = finish(result.landing, loop.run_until(o.t_track, observer), loop, o.t_touchdown);
  result.landing.steps = loop.integrator().stats();
  if (!landed) return result;
  const double t0 = loop.state().t;
  const Eigen::Matrix<double, 11, 1> xs = loop.state().x;  // the springy state at t_track
  progress().phase("tracking springy", t0, t_end);
  const bool tracked = finish(result.tracking_springy, loop.run_until(t_end, observer), loop, t0);
  if (tracked) result.springy.record(loop.bus());
  const auto& all = loop.integrator().stats();
  result.tracking_springy.steps = integrators::StepStats{all.accepted - result.landing.steps.accepted,
                                                         all.rejected - result.landing.steps.rejected,
                                                         all.rhs_evals - result.landing.steps.rhs_evals,
                                                         all.jacobian_evals - result.landing.steps.jacobian_evals,
                                                         all.newton_iterations - result.landing.steps.newton_iterations,
                                                         all.lu_factorizations - result.landing.steps.lu_factorizations};
  if (!tracked) return result;

  // ---- tracking, rigid leg: joint 2 locked at the static balance of the springy robot
  // (qa = 0), started from the springy state at t0: the same foot position, q1 and q3,
  // and the velocities of an instantaneous lock of joint 2 (robots::lock_joint2), which
  // keep the linear momentum and the angular momentum about the foot.
  result.q2_locked = robots::balance_point(robot, 0.0, robots::Angle::relative).q(1);
  const Rigid rigid{robot, result.q2_locked};
  const robots::ContactPlant rigid_plant{rigid, ground};
  const Eigen::Matrix<double, 9, 1> xr = robots::lock_joint2(robot, xs);
  // The linear theory q_t' = l1 (q_t - qc) from the springy qa at t0 (= the rigid qa:
  // same q3) rides along as a block with continuous state, integrated with the plant.
  const auto rigid_ctrl =
      command_and_preview(rigid, tracking_law) |
      ZeroInsertion<double>{tracking_law.zero2, tracking_law.zero3} | laws::FixedModelEvaluation<double, Rigid>{rigid} |
      BalanceLaw<double, rel, Rigid>{rigid, tracking_law.poles} |
      rename<sig::tau3, tag::tau3_demand>(laws::TorqueMap<double, Rigid>{rigid}) | hold |
      laws::LagReference{o.tracking_pole, xs(4)};
  sim::ClosedLoop rigid_loop{rigid_plant, rigid_ctrl, Integrator<10, double>{iopt}, lopt};
  add_command_breakpoints(rigid_loop, tracking_schedule);
  rigid_loop.reset(t0, xr);  // primes the command and the preview window for t0
  progress().phase("tracking rigid", t0, t_end);
  long rigid_ticks = 0;
  const Fault rigid_faults = rigid_loop.run_until(t_end, [&](const auto& l) {
    if (rigid_ticks++ % inner == 0) result.rigid.record(l.bus());
    progress().at(l.state().t);
  });
  if (finish(result.tracking_rigid, rigid_faults, rigid_loop, t0)) result.rigid.record(rigid_loop.bus());
  result.tracking_rigid.steps = rigid_loop.integrator().stats();

  return result;
}
}  // namespace springy_leg_detail

// Defined in simulation.cpp (compiled once, in the scenario's library).
SpringyLegResult simulate_springy_leg(const SpringyLegParams& o);

// ---- analysis -----------------------------------------------------------------------

// The first phase that failed, if any: what, when and where.
inline std::optional<Failure> springy_leg_failure(const SpringyLegResult& r) {
  const std::pair<const PhaseStats*, const char*> phases[] = {
      {&r.landing, "landing"}, {&r.tracking_springy, "tracking springy"}, {&r.tracking_rigid, "tracking rigid"}};
  for (const auto& [p, name] : phases)
    if (p->ran && any(p->faults)) return failure_of(p->faults, p->status, p->t_reached, name);
  return std::nullopt;
}


inline SpringyLegSummary summarize(const SpringyLegResult& res, const SpringyLegParams& o,
                                   const SettleCriterion& settle = {}) {
  using namespace springy_leg_detail;
  SpringyLegSummary s;
  const auto& L = res.springy;
  const std::size_t n = L.rows();
  auto t = [&](std::size_t r) { return L.value<sig::t>(r); };
  auto y = [&](std::size_t r) { return L.value<sig::foot>(r, 1); };
  // Flights, from the located lift-off and touchdown events (in order); the bounce is the
  // first flight, when it starts before tracking.
  for (const auto& e : res.events.entries()) {
    const std::string_view name = e.name;
    if (add_flight_event(s.flights, name, e.t)) continue;
    if (name == "pole_switch") {
      s.pole_switch_s = e.t;
    }
  }
  s.events = static_cast<long>(res.events.size());
  for (auto& f : s.flights) {
    double h = 0.0;
    for (std::size_t r = 0; r < n; ++r)
      if (t(r) >= f.liftoff_s && (!f.touchdown_s || t(r) <= *f.touchdown_s)) h = std::max(h, y(r));
    f.max_foot_height_m = h;
  }
  double t_rest_from = o.t_touchdown;
  double t_first_liftoff = o.t_track;
  if (!s.flights.empty() && s.flights.front().liftoff_s < o.t_track) {
    const auto& b = s.flights.front();
    t_first_liftoff = b.liftoff_s;
    s.bounce_liftoff_s = b.liftoff_s;
    s.bounce_max_foot_height_m = b.max_foot_height_m;
    if (b.touchdown_s) {
      s.bounce_touchdown_s = b.touchdown_s;
      t_rest_from = *b.touchdown_s;
    }
  }
  // The figures of a phase that did not complete did not happen: they stay empty (null).
  const bool landed = res.landing.completed();
  const bool tracked = landed && res.tracking_springy.completed() && res.tracking_rigid.completed();
  // Peak compression of the first landing: down to the lift-off (or to tracking).
  double q2min = 0.0, q3min = INFINITY, q3max = -INFINITY;
  for (std::size_t r = 0; landed && r < n && t(r) < o.t_track; ++r) {
    if (t(r) <= t_first_liftoff) q2min = std::min(q2min, L.value<sig::q<3>>(r, 1));
    q3min = std::min(q3min, L.value<sig::q<3>>(r, 2));
    q3max = std::max(q3max, L.value<sig::q<3>>(r, 2));
  }
  if (landed) {
    s.landing_peak_compression_m = -q2min;
    s.q3_min_landing_rad = q3min;
    s.q3_max_landing_rad = q3max;
  }
  // Settling: the last row before tracking at which a rate still exceeds the criterion.
  double last_moving = t_rest_from;
  for (std::size_t r = 0; r < n && t(r) < o.t_track; ++r) {
    if (t(r) < t_rest_from) continue;
    const bool moving = std::abs(L.value<sig::dq<3>>(r, 0)) > settle.revolute_rate ||
                        std::abs(L.value<sig::dq<3>>(r, 2)) > settle.revolute_rate ||
                        std::abs(L.value<sig::dq<3>>(r, 1)) > settle.spring_rate;
    if (moving) last_moving = t(r);
  }
  if (landed && last_moving < o.t_track - 0.05) s.settle_time_s = last_moving - t_rest_from;
  // Tracking: rows of the springy log from t_track on line up with the rigid log.
  std::size_t r0 = 0;
  while (r0 < n && t(r0) < o.t_track - 0.5 * o.tick) ++r0;
  const std::size_t m = tracked ? std::min(n - r0, res.rigid.rows()) : 0;
  double e_st = 0, e_rt = 0, e_sr = 0, max_sr = 0, max_st = 0, q2lo = 1e9, q2hi = -1e9;
  double tcmin = 1e9, tcmax = -1e9, qamin = 1e9, qamax = -1e9, taumax = 0;
  for (std::size_t k = 0; k < m; ++k) {
    const double qs = L.value<sig::qa>(r0 + k), qr = res.rigid.value<sig::qa>(k),
                 qt = res.rigid.value<sig::q_t>(k);
    e_st += (qs - qt) * (qs - qt);
    e_rt += (qr - qt) * (qr - qt);
    e_sr += (qs - qr) * (qs - qr);
    max_sr = std::max(max_sr, std::abs(qs - qr));
    max_st = std::max(max_st, std::abs(qs - qt));
    const double q2 = L.value<sig::q<3>>(r0 + k, 1);
    q2lo = std::min(q2lo, q2);
    q2hi = std::max(q2hi, q2);
    const double tc = L.value<sig::tc>(r0 + k);
    if (tc < tcmin) { tcmin = tc; s.qa_at_Tc_min_rad = qs; }
    if (tc > tcmax) { tcmax = tc; s.qa_at_Tc_max_rad = qs; }
    qamin = std::min(qamin, qs);
    qamax = std::max(qamax, qs);
    taumax = std::max(taumax, std::abs(L.value<sig::tau3>(r0 + k)));
  }
  if (m > 0) {
    s.tracking_rms_springy_vs_theory_rad = std::sqrt(e_st / m);
    s.tracking_rms_rigid_vs_theory_rad = std::sqrt(e_rt / m);
    s.tracking_rms_springy_vs_rigid_rad = std::sqrt(e_sr / m);
    s.tracking_max_springy_vs_rigid_rad = max_sr;
    s.tracking_max_springy_vs_theory_rad = max_st;
    s.tracking_spring_range_m = q2hi - q2lo;
    s.Tc_min_s = tcmin;
    s.Tc_max_s = tcmax;
    s.qa_min_rad = qamin;
    s.qa_max_rad = qamax;
    s.tau3_max_abs_Nm = taumax;
  }
  // Did the foot slip? Horizontal foot travel over the whole run.
  double xmin = 1e9, xmax = -1e9;
  for (std::size_t r = 0; r < n; ++r) {
    xmin = std::min(xmin, L.value<sig::foot>(r, 0));
    xmax = std::max(xmax, L.value<sig::foot>(r, 0));
  }
  s.foot_drift_m = xmax - xmin;
  s.foot_slipped = s.foot_drift_m > 1e-3;
  s.rigid_q2_locked_m = res.q2_locked;
  s.t_end_s = res.t_end;
  const auto phase = [](const PhaseStats& p) {
    return PhaseSummary{p.steps.accepted, p.steps.rejected, p.steps.rhs_evals, p.simulated_s,
                        static_cast<unsigned>(p.faults), p.status};
  };
  s.steps_landing = phase(res.landing);
  s.steps_tracking_springy = phase(res.tracking_springy);
  s.steps_tracking_rigid = phase(res.tracking_rigid);
  s.faults = static_cast<unsigned>(res.landing.faults | res.tracking_springy.faults | res.tracking_rigid.faults);
  return s;
}

}  // namespace monopod::scenarios
