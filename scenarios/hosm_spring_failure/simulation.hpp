// The HOSM-observer scenario of Gamba, Leite & Featherstone, "Robust balancing control of a
// spring-legged robot based on a high-order sliding mode observer", Section VI: the thin-rod
// robot (presets::hosm(), K = 2000 N/m, D = 16 N s/m) lands vertically at 5 m/s; one of its
// two parallel springs breaks the first time the compression reaches 70 mm (K, D -> 50 %), a
// located guard with a reset of robots::PassiveFailurePlant; the balance controller (qa =
// q1 + q3, poles -20, -20, -20, -1/Tc, zeros -20, -20) and the HOSM observer run from
// touchdown; the robot hops, lands again, settles, and from t_track tracks the paper's
// command sequence. The torque map's spring force comes from one of three sources
// (variants): the observer's estimate (hosm, the paper), the intact spring (unbroken: the
// paper's motivation), or the true failed spring (measured). The rigid-leg robot (joint 2
// locked at the failed spring's static balance) tracks the same command from the hosm run's
// state at t_track, and carries the linear theory q_t.
//
// The controller runs in continuous mode (re-evaluated at every integrator stage), its
// preview window and the observer advanced every `tick`; the plant is integrated by the
// implicit trapezoidal rule (the paper: ode23t at rtol 1e-6). A run stops when the robot has
// fallen (CoM below 0.15 m or |qa| > 1.3 rad).
//
// The touchdown is reconstructed (docs/modeling.md, "HOSM scenario"): the pose with qa = 0
// and the CoM `touchdown_cx` from the foot's vertical, the spring at `touchdown_q2`, joint
// rates zero, the whole robot translating straight down at `touchdown_speed`, the foot at
// the ground.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>

#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/laws/hosm/observer.hpp>
#include <monopod/laws/balance/flight_foot_placement.hpp>
#include <monopod/laws/balance/takeoff_spin_null.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/laws/hosm.hpp>
#include <monopod/laws/hosm/measured_spring.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/contact/contact_phase_plant.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/locked_coordinates.hpp>
#include <monopod/robots/dip/passive_failure.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>
#include <scenarios/hosm_spring_failure/params.hpp>
#include <monopod/switch.hpp>

namespace monopod::scenarios {

enum class SpringVariant { hosm, unbroken, measured };

namespace hosm_detail {
inline constexpr int window = 2048;  // preview samples: 2.048 s at 1 ms, > 8 Tc_max
using Robot = robots::SpringyDip<double>;
using Rigid = robots::RigidDip<double>;
using Plant = robots::PassiveFailurePlant<Robot>;
using PhasePlant = robots::ContactPhasePlant<Plant>;  // with landing_law != paper
using X = Plant::vector;
inline constexpr double fall_com_height = 0.15;  // m
inline constexpr double fall_qa = 1.3;           // rad: the edge of the Tc table
}  // namespace hosm_detail

// One logged tick of a springy run.
struct HosmRow {
  double t, qc, q1, q2, q3, dq1, dq2, dq3, foot_x, foot_y, fx, fy, L, Ld, Ldd, qa, tc, tau3;
  double tau_s_used;  // N, the spring force the torque map assumed
  double tau_s_true;  // N, the spring's actual force
  double Ks_hat, Ds_hat, e;  // observer (NaN without one)
  double scale;              // 1 intact, the fraction after the failure
};
struct RigidRow {
  double t, qa, q_t, q1, q3, tc;
};

struct HosmEvent {
  double t;
  const char* name;  // the guard's static name
  Eigen::Matrix<double, 12, 1> x_before, x_after;
};

struct HosmVariantRun {
  SpringVariant variant{};
  std::vector<HosmRow> rows;
  std::vector<HosmEvent> events;
  integrators::StepStats steps{};
  Fault faults = Fault::none;
  double simulated_s = 0.0;
  std::optional<double> fell_time_s;
  hosm_detail::X x_at_track = hosm_detail::X::Zero();
  bool reached_track = false;
};

struct HosmSpringFailureResult {
  HosmVariantRun hosm, unbroken, measured;
  std::vector<RigidRow> rigid;
  std::vector<std::pair<double, bool>> rigid_contact_events;  // (t, true: lift-off)
  std::optional<double> rigid_start_foot_vy;
  integrators::StepStats rigid_steps{};
  Fault rigid_faults = Fault::none;
  double rigid_simulated_s = 0.0;
  std::optional<double> q2_locked;
  double t_end = 0.0;
  hosm_detail::X touchdown = hosm_detail::X::Zero();
};

// The command: qc = 0 until t_track, then three ramps 0 -> 0.8 -> 0 -> 0.8 rad at 3 rad/s,
// a long ramp 0.8 -> -0.6 rad, ramps -0.6 -> 0.8 -> -0.6 -> 0 at 2.5, 2.5 and 1 rad/s, three
// cycles of a 1 Hz sine about 0; a hold of `gap` after each segment (docs/modeling.md says
// what is read into the printed sequence).
inline laws::Schedule<double, 24> hosm_tracking(const HosmSpringFailureParams& o) {
  laws::Schedule<double, 24> s{o.t_track, 0.0};
  s.ramp(3.0, 0.8).hold(o.gap).ramp(3.0, 0.0).hold(o.gap).ramp(3.0, 0.8).hold(o.gap);
  s.ramp(o.long_ramp_rate, -0.6).hold(o.gap);
  s.ramp(2.5, 0.8).hold(o.gap).ramp(2.5, -0.6).hold(o.gap).ramp(1.0, 0.0).hold(o.gap);
  s.sine(o.sine_amplitude, 1.0, 3).hold(o.gap);
  return s;
}

// Touchdown state (see the header comment).
inline hosm_detail::X hosm_touchdown(const hosm_detail::Robot& robot, const HosmSpringFailureParams& o) {
  double q1 = 0.44;
  Eigen::Matrix<double, 5, 1> q;
  for (int it = 0; it < 60; ++it) {
    q << 0, 0, q1, o.touchdown_q2, -q1;
    const double cx = robot.com(q)(0) - o.touchdown_cx;
    q(2) += 1e-7;
    q(4) -= 1e-7;
    const double dcx = (robot.com(q)(0) - o.touchdown_cx - cx) / 1e-7;
    q1 -= cx / dcx;
    if (std::abs(cx) < 1e-14) break;
  }
  q << 0, 0, q1, o.touchdown_q2, -q1;
  Eigen::Matrix<double, 5, 1> dq;
  dq << 0, -o.touchdown_speed, 0, 0, 0;
  return hosm_detail::Plant::pack(q, dq);
}

namespace hosm_detail {

template <SpringVariant V, class Loop>
HosmRow make_row(const Loop& l, const Robot& robot) {
  const auto& b = l.bus();
  const Eigen::Vector3d q = get<sig::q<3>>(b), dq = get<sig::dq<3>>(b);
  const auto& L = get<sig::L>(b);
  const double s = get<sig::passive_scale>(b);
  HosmRow r{};
  r.t = l.state().t;
  r.qc = get<sig::qc>(b);
  r.q1 = q(0), r.q2 = q(1), r.q3 = q(2), r.dq1 = dq(0), r.dq2 = dq(1), r.dq3 = dq(2);
  r.foot_x = get<sig::foot>(b)(0), r.foot_y = get<sig::foot>(b)(1);
  r.fx = get<sig::foot_force>(b)(0), r.fy = get<sig::foot_force>(b)(1);
  r.L = L(0), r.Ld = L(1), r.Ldd = L(2);
  r.qa = get<sig::qa>(b);
  r.tc = get<sig::tc>(b);
  r.tau3 = get<sig::tau3>(b);
  r.tau_s_true = s * robot.spring_force(q(1), dq(1));
  r.scale = s;
  r.Ks_hat = r.Ds_hat = r.e = NAN;
  if constexpr (V == SpringVariant::unbroken) {
    r.tau_s_used = robot.spring_force(q(1), dq(1));
  } else {
    r.tau_s_used = get<sig::tau_s>(b);
  }
  if constexpr (V == SpringVariant::hosm) {
    r.Ks_hat = get<sig::spring_hat>(b)(0);
    r.Ds_hat = get<sig::spring_hat>(b)(1);
    r.e = get<sig::hosm_error>(b);
  }
  return r;
}

inline bool fallen(const Robot& robot, const X& x) {
  const Eigen::Matrix<double, 5, 1> q = x.head<5>();
  return robot.com(q)(1) < fall_com_height || std::abs(q(2) + q(4)) > fall_qa;
}

template <SpringVariant V, class P, class Chain>
HosmVariantRun run_variant(const HosmSpringFailureParams& o, const P& plant, const Chain& chain, double t_end) {
  using Integrator = integrators::ImplicitTrapezoidal<sim::state_size<P, Chain>>;
  static_assert(sim::state_size<P, Chain> == Plant::state_size, "the springy chains hold no continuous state");
  integrators::AdaptiveOptions io;
  io.rtol = o.rtol;
  io.atol = o.atol;
  sim::ClosedLoop loop{plant, chain, Integrator{io}, {o.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.add_time_event("track_start", o.t_track);
  const X x0 = hosm_touchdown(plant.model(), o);
  loop.reset(0.0, x0);

  HosmVariantRun run;
  run.variant = V;
  run.rows.reserve(static_cast<std::size_t>(t_end / o.tick) + 8);
  run.events.reserve(1024);  // lift-offs, touchdowns (and rebounds) of every bounce
  const Robot& robot = plant.model();
  struct Observer {
    HosmVariantRun* r;
    const Robot* robot;
    bool fell = false;
    double fell_t = 0.0;  // the first tick at which the fall criterion held
    void on_tick(const decltype(loop)& l) {
      // run_until reports its start state too: one row per time
      const bool fresh = r->rows.empty() || l.state().t > r->rows.back().t;
      if (fresh && r->rows.size() < r->rows.capacity()) r->rows.push_back(make_row<V>(l, *robot));
      if (!fell && fallen(*robot, l.state().x)) {
        fell = true;
        fell_t = l.state().t;
      }
    }
    void on_event(const decltype(loop)&, const typename decltype(loop)::event_type& e) {
      if (r->events.size() < r->events.capacity()) r->events.push_back(HosmEvent{e.t, e.name, e.x_before, e.x_after});
    }
  } observer{&run, &robot};
  observer.on_tick(loop);  // the touchdown row
  constexpr double chunk = 0.05;  // s: how often a fall stops the run
  Fault faults = Fault::none;
  while (loop.state().t < t_end - 0.5 * o.tick && !observer.fell && !any(faults)) {
    const double t_next = std::min(t_end, loop.state().t + chunk);
    if (!run.reached_track && t_next >= o.t_track - 0.5 * o.tick) {
      faults |= loop.run_until(o.t_track, observer);
      run.x_at_track = loop.state().x;
      run.reached_track = !observer.fell && !any(faults);
      continue;
    }
    faults |= loop.run_until(t_next, observer);
  }
  if (observer.fell) run.fell_time_s = observer.fell_t;
  run.faults = faults;
  run.steps = loop.integrator().stats();
  run.simulated_s = loop.state().t;
  return run;
}

inline laws::IcraBalanceOptions law_options(const HosmSpringFailureParams& o) {
  laws::IcraBalanceOptions lo;
  lo.poles = {o.pole, o.pole, o.pole};
  lo.zero2 = lo.zero3 = o.zero;
  return lo;
}

// The flight law of landing_law (not paper), spring force from the model or a signal.
template <laws::SpringSource Src>
laws::FlightFootPlacement<Src> flight_law(const HosmSpringFailureParams& o, const Robot& robot) {
  using Target = laws::FlightFootPlacementParams::Target;
  laws::FlightFootPlacementParams fp;
  fp.target = o.landing_law == HosmLandingLaw::flight_com_over_foot ? Target::com_over_foot
              : (o.landing_law == HosmLandingLaw::flight_stance_effort ||
                 o.landing_law == HosmLandingLaw::takeoff_stance_effort)
                  ? Target::stance_effort
                  : Target::zero_momentum;
  fp.wn = o.landing_wn;
  fp.zeta = o.landing_zeta;
  if (fp.target == Target::stance_effort) {
    // the stance law's linear plant and gains at its balance point qa = 0 (poles, -1/Tc)
    const auto bp = robots::balance_point(robot, 0.0, robots::Angle::absolute);
    const auto k = laws::balance_gains(laws::characteristic_coefficients(o.pole, o.pole, o.pole, -1.0 / bp.Tc), bp.Y1,
                                       bp.Y2);
    fp.Y1 = bp.Y1;
    fp.Y2 = bp.Y2;
    fp.kdd = k.kdd;
    fp.kd = k.kd;
    fp.kL = k.kL;
    fp.kq = k.kq;
  }
  return laws::FlightFootPlacement<Src>{robot, fp};
}

// The torque stage: the paper's TorqueMap throughout, or (with the flight law) a Switch on
// sig::airborne between TorqueMap (stance) and FlightFootPlacement (flight); with Takeoff
// (landing_law = takeoff_stance_effort) the stance branch is itself a Switch on sig::rebound
// between TorqueMap and TakeoffSpinNull (the plant then tracks the rebound: PhasePlant with
// rebound_dof = q2, phase_plant()).
template <laws::SpringSource Src>
auto torque_stage(const Robot& robot) {
  return laws::TorqueMap<double, Robot, Src>{robot};
}
template <laws::SpringSource Src, bool Takeoff = false>
auto torque_stage(const HosmSpringFailureParams& o, const Robot& robot) {
  if constexpr (Takeoff) {
    laws::TakeoffSpinNullParams tp;
    tp.rate = o.takeoff_rate;
    tp.mu = o.ground.mu;
    return switch_on<sig::airborne>(
        switch_on<sig::rebound>(laws::TorqueMap<double, Robot, Src>{robot}, laws::TakeoffSpinNull{robot, tp}),
        flight_law<Src>(o, robot));
  } else {
    return switch_on<sig::airborne>(laws::TorqueMap<double, Robot, Src>{robot}, flight_law<Src>(o, robot));
  }
}
// The plant with its contact phase; the rebound phase (spring q2) only for the take-off law.
inline PhasePlant phase_plant(const HosmSpringFailureParams& o, const Plant& plant) {
  return PhasePlant{plant, o.landing_law == HosmLandingLaw::takeoff_stance_effort ? Robot::i2 : -1};
}

// The HOSM variant's controller: Command | PreviewFilter | ZeroInsertion |
// FixedModelEvaluation | BalanceLaw (qa = q1 + q3) | SpringForceEstimate | TorqueMap (spring
// force from the estimate) | HosmObserver;
// `stage` replaces the TorqueMap (torque_stage).
template <laws::HosmStep St, laws::RegressorModel Rm, class Stage>
auto hosm_controller(const HosmSpringFailureParams& o, const Robot& robot, const laws::Schedule<double, 24>& plan,
                     const Stage& stage) {
  const auto lo = law_options(o);
  laws::HosmGains gains;
  gains.k1 = o.k1;
  gains.k2 = o.k2;
  gains.k3 = o.k3;
  return laws::detail::command_and_preview<window, robots::Angle::absolute>(robot, plan, o.tick, lo) |
         laws::ZeroInsertion<double>{lo.zero2, lo.zero3} | laws::FixedModelEvaluation<double, Robot>{robot} |
         laws::BalanceLaw<double, robots::Angle::absolute, Robot>{robot, lo.poles} | laws::SpringForceEstimate{} |
         stage | laws::HosmObserver<St, Rm>{robot, gains};
}
template <laws::HosmStep St, laws::RegressorModel Rm>
auto hosm_controller(const HosmSpringFailureParams& o, const Robot& robot, const laws::Schedule<double, 24>& plan) {
  return hosm_controller<St, Rm>(o, robot, plan, torque_stage<laws::SpringSource::signal>(robot));
}

// The plant: the robot on compliant ground, its spring failing at failure_compression.
inline Plant hosm_plant(const HosmSpringFailureParams& o) {
  const Robot robot{o.robot};
  const contact::Compliant ground{o.ground};
  robots::PassiveFailure failure;
  failure.dof = Robot::i2;
  failure.limit = -o.failure_compression;
  failure.direction = integrators::Direction::falling;
  failure.fraction = o.failure_fraction;
  // The failed robot as its own model gives the fast forward dynamics after the failure (a
  // fraction of 0 leaves no spring to model: the generic path then).
  auto failed = o.robot;
  failed.K *= o.failure_fraction;
  failed.D *= o.failure_fraction;
  return o.failure_fraction > 0.0 ? Plant{robot, Robot{failed}, ground, failure} : Plant{robot, ground, failure};
}

template <laws::HosmStep St, laws::RegressorModel Rm>
HosmVariantRun run_hosm(const HosmSpringFailureParams& o, const Plant& plant, const laws::Schedule<double, 24>& plan,
                        double t_end) {
  if (o.landing_law == HosmLandingLaw::paper)
    return run_variant<SpringVariant::hosm>(o, plant, hosm_controller<St, Rm>(o, plant.model(), plan), t_end);
  if (o.landing_law == HosmLandingLaw::takeoff_stance_effort) {
    const auto stage = torque_stage<laws::SpringSource::signal, true>(o, plant.model());
    return run_variant<SpringVariant::hosm>(o, phase_plant(o, plant), hosm_controller<St, Rm>(o, plant.model(), plan, stage),
                                            t_end);
  }
  const auto stage = torque_stage<laws::SpringSource::signal>(o, plant.model());
  return run_variant<SpringVariant::hosm>(o, PhasePlant{plant}, hosm_controller<St, Rm>(o, plant.model(), plan, stage),
                                          t_end);
}


}  // namespace hosm_detail

// Defined in simulation.cpp (compiled once, in the scenario's library).
HosmSpringFailureResult simulate_hosm_spring_failure(const HosmSpringFailureParams& o);

// ---- analysis -----------------------------------------------------------------------

inline HosmVariantSummary summarize_variant(const HosmVariantRun& run, const HosmSpringFailureParams& o,
                                            const std::vector<RigidRow>* rigid) {
  HosmVariantSummary s;
  s.fell = run.fell_time_s.has_value();
  s.fell_time_s = run.fell_time_s;
  for (const auto& e : run.events) {
    const std::string_view name = e.name;
    if (add_flight_event(s.flights, name, e.t)) continue;
    if (name == "spring_failure" && !s.spring_failure_time_s) {
      s.spring_failure_time_s = e.t;
    }
  }
  s.events = static_cast<long>(run.events.size());
  // The state at the touchdown that ends the hop (the first flight), where a landing law
  // hands over to the stance law.
  if (!s.flights.empty() && s.flights.front().touchdown_s) {
    for (const auto& e : run.events) {
      if (std::string_view(e.name) != "touchdown" || e.t != *s.flights.front().touchdown_s) continue;
      const hosm_detail::Robot robot{o.robot};
      const Eigen::Matrix<double, 5, 1> q = e.x_before.head<5>(), dq = e.x_before.segment<5>(5);
      s.second_touchdown_qa_rad = q(2) + q(4);
      s.second_touchdown_cx_m = robot.com(q)(0) - q(0);
      s.second_touchdown_L_Nms = robot.angular_momentum_about_foot(q, dq);
    }
  }
  const auto& R = run.rows;
  for (auto& f : s.flights) {
    double h = 0.0;
    for (const auto& r : R)
      if (r.t >= f.liftoff_s && (!f.touchdown_s || r.t <= *f.touchdown_s)) h = std::max(h, r.foot_y);
    f.max_foot_height_m = h;
  }
  for (const auto& r : R)
    for (const auto& f : s.flights)
      if (r.t > f.liftoff_s && (!f.touchdown_s || r.t < *f.touchdown_s))
        s.flight_tau3_max_Nm = std::max(s.flight_tau3_max_Nm.value_or(0.0), std::abs(r.tau3));
  const double t_first_lift = s.flights.empty() ? o.t_track : s.flights.front().liftoff_s;
  std::optional<double> t_second;
  if (!s.flights.empty() && s.flights.front().liftoff_s < o.t_track) {
    s.hop_liftoff_s = s.flights.front().liftoff_s;
    s.hop_touchdown_s = s.flights.front().touchdown_s;
    s.hop_max_foot_height_m = s.flights.front().max_foot_height_m;
    t_second = s.flights.front().touchdown_s;
    for (const auto& e : run.events) {
      if (std::string_view(e.name) != "liftoff" || e.t != s.flights.front().liftoff_s) continue;
      const hosm_detail::Robot robot{o.robot};
      const Eigen::Matrix<double, 5, 1> q = e.x_before.head<5>(), dq = e.x_before.segment<5>(5);
      const Eigen::Vector2d c = robot.com(q) - q.head<2>(), vc = robot.com_velocity(q, dq);
      s.hop_liftoff_Hc_Nms =
          robot.angular_momentum_about_foot(q, dq) - robot.total_mass() * (c(0) * vc(1) - c(1) * vc(0));
    }
  }
  double q2min = 0.0, qamin = 0.0, qamax = 0.0;
  std::optional<double> q2min2;
  for (const auto& r : R) {
    if (r.t >= o.t_track) break;
    if (r.t <= t_first_lift) q2min = std::min(q2min, r.q2);
    if (t_second && r.t >= *t_second) q2min2 = std::min(q2min2.value_or(0.0), r.q2);
    qamin = std::min(qamin, r.qa);
    qamax = std::max(qamax, r.qa);
  }
  s.landing_max_compression_m = -q2min;
  if (q2min2) s.second_landing_max_compression_m = -*q2min2;
  s.qa_min_landing_rad = qamin;
  s.qa_max_landing_rad = qamax;
  // Settling after the second landing: the last row before t_track with a rate above the
  // springy-leg criterion; null if it is still moving 50 ms before tracking, or fell.
  if (t_second && run.reached_track) {
    double last_moving = *t_second;
    for (const auto& r : R) {
      if (r.t < *t_second || r.t >= o.t_track) continue;
      if (std::abs(r.dq1) > 0.05 || std::abs(r.dq3) > 0.05 || std::abs(r.dq2) > 0.005) last_moving = r.t;
    }
    if (last_moving < o.t_track - 0.05) s.settle_time_s = last_moving - *t_second;
  }
  if (!R.empty() && !std::isnan(R.back().Ks_hat)) {
    s.Ks_hat_final = R.back().Ks_hat;
    s.Ds_hat_final = R.back().Ds_hat;
  }
  // Tracking, when the run got through it.
  if (run.reached_track && !s.fell) {
    double tcmin = 1e9, tcmax = -1e9;
    for (const auto& r : R)
      if (r.t >= o.t_track) tcmin = std::min(tcmin, r.tc), tcmax = std::max(tcmax, r.tc);
    s.Tc_min_s = tcmin;
    s.Tc_max_s = tcmax;
    if (rigid != nullptr && !rigid->empty()) {
      double et = 0, er = 0;
      std::size_t m = 0;
      const double t0 = R.front().t;
      for (const auto& g : *rigid) {
        const auto k = static_cast<std::size_t>(std::llround((g.t - t0) / o.tick));
        if (k >= R.size() || std::abs(R[k].t - g.t) > 1e-9) continue;
        et += (R[k].qa - g.q_t) * (R[k].qa - g.q_t);
        er += (R[k].qa - g.qa) * (R[k].qa - g.qa);
        ++m;
      }
      if (m > 0) {
        s.tracking_rms_vs_theory_rad = std::sqrt(et / m);
        s.tracking_rms_vs_rigid_rad = std::sqrt(er / m);
      }
    }
  }
  s.steps = PhaseSummary{run.steps.accepted, run.steps.rejected, run.steps.rhs_evals, run.simulated_s,
                         static_cast<unsigned>(run.faults)};
  s.faults = static_cast<unsigned>(run.faults);
  return s;
}

inline HosmSpringFailureSummary summarize(const HosmSpringFailureResult& res, const HosmSpringFailureParams& o) {
  HosmSpringFailureSummary s;
  const std::vector<RigidRow>* rigid = res.rigid.empty() ? nullptr : &res.rigid;
  s.variants.hosm = summarize_variant(res.hosm, o, rigid);
  s.variants.unbroken = summarize_variant(res.unbroken, o, rigid);
  s.variants.measured = summarize_variant(res.measured, o, rigid);
  const auto& h = s.variants.hosm;
  s.touchdown_q2_m = res.touchdown(3);
  s.spring_failure_time_s = h.spring_failure_time_s;
  s.landing_max_compression_m = h.landing_max_compression_m;
  s.hop_liftoff_s = h.hop_liftoff_s;
  s.hop_touchdown_s = h.hop_touchdown_s;
  s.hop_max_foot_height_m = h.hop_max_foot_height_m;
  s.second_landing_max_compression_m = h.second_landing_max_compression_m;
  s.Ks_hat_final = h.Ks_hat_final;
  s.Ds_hat_final = h.Ds_hat_final;
  s.Ks_true = o.robot.K * o.failure_fraction;
  s.Ds_true = o.robot.D * o.failure_fraction;
  s.fell = h.fell;
  s.fell_time_s = h.fell_time_s;
  s.settle_time_s = h.settle_time_s;
  s.flights = h.flights;
  s.tracking_rms_vs_theory_rad = h.tracking_rms_vs_theory_rad;
  s.tracking_rms_springy_vs_rigid_rad = h.tracking_rms_vs_rigid_rad;
  s.Tc_min_s = h.Tc_min_s;
  s.Tc_max_s = h.Tc_max_s;
  if (!res.rigid.empty()) {
    double e = 0;
    for (const auto& g : res.rigid) e += (g.qa - g.q_t) * (g.qa - g.q_t);
    s.tracking_rms_rigid_vs_theory_rad = std::sqrt(e / res.rigid.size());
    s.rigid_q2_locked_m = res.q2_locked;
    double qmax = -1e9;
    for (const auto& g : res.rigid) qmax = std::max(qmax, g.qa);
    s.rigid_qa_max_rad = qmax;
    s.rigid_start_foot_vy_mps = res.rigid_start_foot_vy;
    for (const auto& [t, lift] : res.rigid_contact_events) {
      if (lift) {
        FlightInterval f;
        f.liftoff_s = t;
        s.rigid_flights.push_back(f);
      } else if (!s.rigid_flights.empty() && !s.rigid_flights.back().touchdown_s) {
        s.rigid_flights.back().touchdown_s = t;
      }
    }
  }
  if (res.hosm.reached_track && !h.fell) {
    double lo = 1e9, hi = -1e9;
    for (const auto& r : res.hosm.rows)
      if (r.t >= o.t_track) lo = std::min(lo, r.q2), hi = std::max(hi, r.q2);
    s.tracking_spring_range_m = hi - lo;
  }
  s.steps_rigid = PhaseSummary{res.rigid_steps.accepted, res.rigid_steps.rejected, res.rigid_steps.rhs_evals,
                               res.rigid_simulated_s, static_cast<unsigned>(res.rigid_faults)};
  s.steps_total = res.hosm.steps.accepted + res.unbroken.steps.accepted + res.measured.steps.accepted +
                  res.rigid_steps.accepted;
  s.events_total = static_cast<long>(res.hosm.events.size() + res.unbroken.events.size() + res.measured.events.size());
  s.simulated_s = res.hosm.simulated_s + res.unbroken.simulated_s + res.measured.simulated_s + res.rigid_simulated_s;
  s.faults = static_cast<unsigned>(res.hosm.faults | res.unbroken.faults | res.measured.faults | res.rigid_faults);
  return s;
}

// CSV of one springy run / of the rigid run (after the simulation).
inline void write_hosm_csv(const HosmVariantRun& run, const std::string& path) {
  std::ofstream f(path);
  f << "t [s],qc [rad],q1 [rad],q2 [m],q3 [rad],dq1 [rad/s],dq2 [m/s],dq3 [rad/s],foot_x [m],foot_y [m],fx [N],"
       "fy [N],L [N m s],Ld [N m],Ldd [N m/s],qa [rad],tc [s],tau3 [N m],tau_s_used [N],tau_s_true [N],Ks_hat [N/m],"
       "Ds_hat [N s/m],e [rad/s],scale [-]\n";
  f.precision(10);
  for (const auto& r : run.rows)
    f << r.t << ',' << r.qc << ',' << r.q1 << ',' << r.q2 << ',' << r.q3 << ',' << r.dq1 << ',' << r.dq2 << ','
      << r.dq3 << ',' << r.foot_x << ',' << r.foot_y << ',' << r.fx << ',' << r.fy << ',' << r.L << ',' << r.Ld
      << ',' << r.Ldd << ',' << r.qa << ',' << r.tc << ',' << r.tau3 << ',' << r.tau_s_used << ',' << r.tau_s_true
      << ',' << r.Ks_hat << ',' << r.Ds_hat << ',' << r.e << ',' << r.scale << '\n';
}
inline void write_rigid_csv(const std::vector<RigidRow>& rows, const std::string& path) {
  std::ofstream f(path);
  f << "t [s],qa [rad],q_t [rad],q1 [rad],q3 [rad],tc [s]\n";
  f.precision(10);
  for (const auto& r : rows) f << r.t << ',' << r.qa << ',' << r.q_t << ',' << r.q1 << ',' << r.q3 << ',' << r.tc << '\n';
}
inline void write_events_csv(const HosmSpringFailureResult& res, const std::string& path) {
  std::ofstream f(path);
  f << "variant [-],t [s],name [-],q2_before [m],dq2_before [m/s],scale_before [-],scale_after [-]\n";
  f.precision(10);
  const auto one = [&](const char* v, const HosmVariantRun& r) {
    for (const auto& e : r.events)
      f << v << ',' << e.t << ',' << e.name << ',' << e.x_before(3) << ',' << e.x_before(8) << ',' << e.x_before(11)
        << ',' << e.x_after(11) << '\n';
  };
  one("hosm", res.hosm);
  one("unbroken", res.unbroken);
  one("measured", res.measured);
}

}  // namespace monopod::scenarios
