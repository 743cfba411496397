// The HOSM-observer scenario of Gamba, Leite & Featherstone, "Robust balancing control of a
// spring-legged robot based on a high-order sliding mode observer", Section VI: the thin-rod
// robot (presets::hosm(), K = 2000 N/m, D = 16 N s/m) lands vertically at 5 m/s; one of its
// two parallel springs breaks the first time the compression reaches 70 mm (K, D -> 50 %), a
// located guard with a reset of robots::PassiveFailurePlant; the balance controller (qa =
// q1 + q3, poles -20, -20, -20, -1/Tc, zeros -20, -20) and the HOSM observer run from
// touchdown; the robot hops, lands again, settles, and then (track_start: from rest, or at
// t_track) tracks the paper's command sequence. The torque map's spring force comes from one of three sources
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
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>

#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/laws/hosm/observer.hpp>
#include <monopod/laws/balance/flight_foot_placement.hpp>
#include <monopod/laws/balance/takeoff_spin_null.hpp>
#include <monopod/laws/balance/first_flight_latch.hpp>
#include <monopod/laws/balance/spring_mode_balance.hpp>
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
  double t_track = 0.0;        // s: the command's start in this run (track_start)
  double t_end = 0.0;          // s: the run's planned end
  bool track_settled = false;  // the command started because the robot had settled
  // track_start = settled: the first run's (settling) integrator statistics and simulated
  // time (zero with track_start = fixed), and whether that run is this one (no second run).
  integrators::StepStats settle_steps{};
  double settle_simulated_s = 0.0;
  bool reused_settling_run = false;
};

// How simulate_hosm_spring_failure() runs (not what it simulates: the result is the same).
// reuse_unsettled: with track_start = settled, a second run that would repeat the first over
// its whole span (the robot not settled by the cap, so the command stays beyond the
// preview's reach until the second run's end) is not run: the first run's record at that
// end is taken instead. false: the second run is run (the same figures, for comparison).
// spring_mode_gains: the gain table of the spring-damping law (takeoff_spring_damping) built
// once (hosm_spring_mode_gains() of the same parameters), or null: each law builds its own.
struct HosmRunOptions {
  bool reuse_unsettled = true;
  const laws::SpringModeGainTable* spring_mode_gains = nullptr;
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
  double t_end = 0.0;  // the hosm run's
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

// track_start = settled: the first time at which every logged row of the last settle_window
// had |q1'|, |q3'| < settle_rate, |q2'| < settle_spring_rate and the foot loaded (fy > 0).
inline std::optional<double> settled_time(const std::vector<HosmRow>& rows, const HosmSpringFailureParams& o,
                                          std::size_t from = 0) {
  double quiet_since = NAN;
  for (std::size_t i = from; i < rows.size(); ++i) {
    const HosmRow& r = rows[i];
    const bool quiet = std::abs(r.dq1) < o.settle_rate && std::abs(r.dq3) < o.settle_rate &&
                       std::abs(r.dq2) < o.settle_spring_rate && r.fy > 0.0;
    if (!quiet) {
      quiet_since = NAN;
      continue;
    }
    if (std::isnan(quiet_since)) quiet_since = r.t;
    if (r.t - quiet_since >= o.settle_window - 1e-9) return r.t;
  }
  return std::nullopt;
}

inline bool fallen(const Robot& robot, const X& x) {
  const Eigen::Matrix<double, 5, 1> q = x.head<5>();
  return robot.com(q)(1) < fall_com_height || std::abs(q(2) + q(4)) > fall_qa;
}

// The first run of track_start = settled (active): it stops once the robot is at rest; with
// record_at > 0 it also notes the run as it stands at the tick at which a run with
// t_end = record_at would have ended (HosmRunOptions::reuse_unsettled).
struct SettlingRun {
  bool active = false;
  double record_at = 0.0;
};
// The run as it stood at SettlingRun::record_at (taken: it got there).
struct RunRecord {
  bool taken = false;
  std::size_t rows = 0, events = 0;
  integrators::StepStats steps{};
  Fault faults = Fault::none;
  std::optional<double> fell_time_s;
  double simulated_s = 0.0;
};

template <SpringVariant V, class P, class Chain>
HosmVariantRun run_variant(const HosmSpringFailureParams& o, const P& plant, const Chain& chain, double t_end,
                           const SettlingRun& settling = {}, RunRecord* record = nullptr) {
  const bool stop_when_settled = settling.active;
  const double record_at = record != nullptr ? settling.record_at : 0.0;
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
    double t_next = std::min(t_end, loop.state().t + chunk);
    // a chunk ends at record_at too (run_until stops on whole ticks: the same ticks as a run
    // to record_at; a chunk's end only decides where a fall or the settling is looked at)
    const bool recording = record_at > 0.0 && !record->taken;
    if (recording && loop.state().t < record_at - 0.5 * o.tick) t_next = std::min(t_next, record_at);
    if (!run.reached_track && t_next >= o.t_track - 0.5 * o.tick) {
      faults |= loop.run_until(o.t_track, observer);
      run.x_at_track = loop.state().x;
      run.reached_track = !observer.fell && !any(faults);
      continue;
    }
    faults |= loop.run_until(t_next, observer);
    if (recording && loop.state().t >= record_at - 0.5 * o.tick) {
      record->taken = true;
      record->rows = run.rows.size();
      record->events = run.events.size();
      record->steps = loop.integrator().stats();
      record->faults = faults;
      if (observer.fell) record->fell_time_s = observer.fell_t;
      record->simulated_s = loop.state().t;
    }
    if (stop_when_settled) {  // the first run of track_start = settled: stop once at rest
      const double t0 = loop.state().t - o.settle_window - 2 * chunk;
      std::size_t from = run.rows.size();
      while (from > 0 && run.rows[from - 1].t > t0) --from;
      if (settled_time(run.rows, o, from)) break;
    }
  }
  if (observer.fell) run.fell_time_s = observer.fell_t;
  run.t_track = o.t_track;
  run.t_end = t_end;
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
                 o.landing_law == HosmLandingLaw::takeoff_stance_effort ||
                 o.landing_law == HosmLandingLaw::takeoff_spring_damping)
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
// landing_law = takeoff_spring_damping (after damping_balance, which holds FirstFlightLatch):
// until the command starts (t_track: a time event of the loop) a Switch on sig::airborne between the stance branch and
// the flight law, from then on the paper's TorqueMap; the stance branch is a Switch on
// sig::after_first_flight between the first landing's (TorqueMap, TakeoffSpinNull in its
// rebound) and SpringModeBalance (every later stance, the gains scheduled on the stiffness
// the variant assumes: Ks).
inline laws::SpringModeBalanceParams spring_mode_params(const HosmSpringFailureParams& o) {
  laws::SpringModeBalanceParams dp;
  dp.pole = o.pole;
  dp.spring_zeta = o.spring_zeta;
  return dp;
}
template <laws::SpringSource Src, laws::StiffnessSource Ks>
auto damping_stage(const HosmSpringFailureParams& o, const Robot& robot,
                   const laws::SpringModeGainTable* gains = nullptr) {
  laws::TakeoffSpinNullParams tp;
  tp.rate = o.takeoff_rate;
  tp.mu = o.ground.mu;
  const laws::SpringModeBalanceParams dp = spring_mode_params(o);
  using Law = laws::SpringModeBalance<Src, Ks>;
  const Law spring_mode = gains != nullptr ? Law{robot, dp, *gains} : Law{robot, dp};
  const auto first = switch_on<sig::rebound>(laws::TorqueMap<double, Robot, Src>{robot}, laws::TakeoffSpinNull{robot, tp});
  const auto landing = switch_on<sig::airborne>(
      switch_on<sig::after_first_flight>(first, spring_mode), flight_law<Src>(o, robot));
  // the command is the paper's: from its start (the time event track_start) the paper's torque map
  return switch_at(o.t_track, landing, laws::TorqueMap<double, Robot, Src>{robot});
}
// The balance law of landing_law = takeoff_spring_damping (before SpringForceEstimate and
// damping_stage): FirstFlightLatch, then a Switch on sig::after_first_flight between the
// paper's law with the three poles at first_landing_pole (the first landing, up to its
// rebound: what the TorqueMap branch of the first stance realises) and the paper's law with
// `pole` (every later use: after the command's start).
inline auto damping_balance(const HosmSpringFailureParams& o, const Robot& robot) {
  using Law = laws::BalanceLaw<double, robots::Angle::absolute, Robot>;
  const laws::BalancePoles<double> first{o.first_landing_pole, o.first_landing_pole, o.first_landing_pole};
  return laws::FirstFlightLatch{} | switch_on<sig::after_first_flight>(Law{robot, first}, Law{robot, law_options(o).poles});
}
// The plant with its contact phase; the rebound phase (spring q2) only for the take-off laws.
inline PhasePlant phase_plant(const HosmSpringFailureParams& o, const Plant& plant) {
  const bool rebound = o.landing_law == HosmLandingLaw::takeoff_stance_effort ||
                       o.landing_law == HosmLandingLaw::takeoff_spring_damping;
  return PhasePlant{plant, rebound ? Robot::i2 : -1};
}

// The HOSM variant's controller: Command | PreviewFilter | ZeroInsertion |
// FixedModelEvaluation | BalanceLaw (qa = q1 + q3) | SpringForceEstimate | TorqueMap (spring
// force from the estimate) | HosmObserver;
// `stage` replaces the TorqueMap (torque_stage).
template <laws::HosmStep St, laws::RegressorModel Rm, class Balance, class Stage>
auto hosm_controller(const HosmSpringFailureParams& o, const Robot& robot, const laws::Schedule<double, 24>& plan,
                     const Balance& balance, const Stage& stage) {
  const auto lo = law_options(o);
  laws::HosmGains gains;
  gains.k1 = o.k1;
  gains.k2 = o.k2;
  gains.k3 = o.k3;
  return laws::detail::command_and_preview<window, robots::Angle::absolute>(robot, plan, o.tick, lo) |
         laws::ZeroInsertion<double>{lo.zero2, lo.zero3} | laws::FixedModelEvaluation<double, Robot>{robot} | balance |
         laws::SpringForceEstimate{} | stage | laws::HosmObserver<St, Rm>{robot, gains};
}
template <laws::HosmStep St, laws::RegressorModel Rm, class Stage>
auto hosm_controller(const HosmSpringFailureParams& o, const Robot& robot, const laws::Schedule<double, 24>& plan,
                     const Stage& stage) {
  return hosm_controller<St, Rm>(o, robot, plan,
                                 laws::BalanceLaw<double, robots::Angle::absolute, Robot>{robot, law_options(o).poles},
                                 stage);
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
                        double t_end, const SettlingRun& settling, RunRecord* record,
                        const laws::SpringModeGainTable* gains) {
  if (o.landing_law == HosmLandingLaw::paper)
    return run_variant<SpringVariant::hosm>(o, plant, hosm_controller<St, Rm>(o, plant.model(), plan), t_end,
                                            settling, record);
  if (o.landing_law == HosmLandingLaw::takeoff_spring_damping) {
    const auto stage = damping_stage<laws::SpringSource::signal, laws::StiffnessSource::estimate>(o, plant.model(), gains);
    return run_variant<SpringVariant::hosm>(
        o, phase_plant(o, plant), hosm_controller<St, Rm>(o, plant.model(), plan, damping_balance(o, plant.model()), stage),
        t_end, settling, record);
  }
  if (o.landing_law == HosmLandingLaw::takeoff_stance_effort) {
    const auto stage = torque_stage<laws::SpringSource::signal, true>(o, plant.model());
    return run_variant<SpringVariant::hosm>(o, phase_plant(o, plant), hosm_controller<St, Rm>(o, plant.model(), plan, stage),
                                            t_end, settling, record);
  }
  const auto stage = torque_stage<laws::SpringSource::signal>(o, plant.model());
  return run_variant<SpringVariant::hosm>(o, PhasePlant{plant}, hosm_controller<St, Rm>(o, plant.model(), plan, stage),
                                          t_end, settling, record);
}

// The unbroken and measured variants, with the paper's torque map or the flight law.
template <SpringVariant V>
HosmVariantRun run_other(const HosmSpringFailureParams& o, const Plant& plant, const laws::Schedule<double, 24>& plan,
                         double t_end, const SettlingRun& settling, RunRecord* record,
                         const laws::SpringModeGainTable* gains) {
  static_assert(V != SpringVariant::hosm);
  const Robot& robot = plant.model();
  const laws::IcraBalanceOptions lo = law_options(o);
  const auto base = laws::detail::command_and_preview<window, robots::Angle::absolute>(robot, plan, o.tick, lo) |
                    laws::ZeroInsertion<double>{lo.zero2, lo.zero3} | laws::FixedModelEvaluation<double, Robot>{robot} |
                    laws::BalanceLaw<double, robots::Angle::absolute, Robot>{robot, lo.poles};
  using laws::SpringSource;
  const auto go = [&](const auto& p, const auto& chain) {
    return run_variant<V>(o, p, chain, t_end, settling, record);
  };
  if (o.landing_law == HosmLandingLaw::paper) {
    if constexpr (V == SpringVariant::unbroken) return go(plant, base | torque_stage<SpringSource::model>(robot));
    else return go(plant, base | laws::MeasuredSpringForce{robot} | torque_stage<SpringSource::signal>(robot));
  } else if (o.landing_law == HosmLandingLaw::takeoff_spring_damping) {
    using laws::StiffnessSource;
    const PhasePlant pp = phase_plant(o, plant);
    const auto front = laws::detail::command_and_preview<window, robots::Angle::absolute>(robot, plan, o.tick, lo) |
                       laws::ZeroInsertion<double>{lo.zero2, lo.zero3} |
                       laws::FixedModelEvaluation<double, Robot>{robot} | damping_balance(o, robot);
    if constexpr (V == SpringVariant::unbroken)
      return go(pp, front | damping_stage<SpringSource::model, StiffnessSource::model>(o, robot, gains));
    else
      return go(pp, front | laws::MeasuredSpringForce{robot} | damping_stage<SpringSource::signal, StiffnessSource::scaled>(o, robot, gains));
  } else if (o.landing_law == HosmLandingLaw::takeoff_stance_effort) {
    const PhasePlant pp = phase_plant(o, plant);
    if constexpr (V == SpringVariant::unbroken) return go(pp, base | torque_stage<SpringSource::model, true>(o, robot));
    else return go(pp, base | laws::MeasuredSpringForce{robot} | torque_stage<SpringSource::signal, true>(o, robot));
  } else {
    const PhasePlant pp{plant};
    if constexpr (V == SpringVariant::unbroken) return go(pp, base | torque_stage<SpringSource::model>(o, robot));
    else return go(pp, base | laws::MeasuredSpringForce{robot} | torque_stage<SpringSource::signal>(o, robot));
  }
}

// One variant with the command's start of track_start: `fixed` at t_track; `settled` after a
// first run without a command (its start beyond the cap and the preview's reach) that stops
// when the robot has settled: the command then starts at that time (or at t_track_max), in a
// second run from touchdown (the preview anticipates the command, so the first run's motion
// before the start is not the second's). A first run that ended (fell) before the preview
// could see the command at the cap, and before the second run's end, is the second run already.
template <class RunOne>
HosmVariantRun with_track_start(const HosmSpringFailureParams& o, const HosmRunOptions& ro, RunOne&& run_one) {
  const auto end_of = [&](const HosmSpringFailureParams& p, const laws::Schedule<double, 24>& plan) {
    return p.stop_at > 0.0 ? std::min(p.stop_at, plan.t_end()) : plan.t_end();
  };
  if (o.track_start == HosmTrackStart::fixed) {
    const auto plan = hosm_tracking(o);
    return run_one(o, plan, end_of(o, plan), SettlingRun{}, nullptr);
  }
  const double reach = window * o.tick;  // the preview sees the command this far ahead
  auto first = o;
  first.t_track = o.t_track_max + reach + 1.0;
  const auto plan1 = hosm_tracking(first);
  const double t_cap = o.stop_at > 0.0 ? std::min(o.stop_at + reach, o.t_track_max) : o.t_track_max;
  // The second run when the robot does not settle: the command at t_track_max; it repeats
  // the first run up to its end if the preview does not reach the command before then.
  auto unsettled = o;
  unsettled.t_track = o.t_track_max;
  const double t_end_unsettled = end_of(unsettled, hosm_tracking(unsettled));
  SettlingRun settling{true, 0.0};
  if (ro.reuse_unsettled && t_end_unsettled + reach < unsettled.t_track && t_end_unsettled < t_cap)
    settling.record_at = t_end_unsettled;
  RunRecord record;
  HosmVariantRun r1 = run_one(first, plan1, t_cap, settling, &record);
  const auto t_settled = settled_time(r1.rows, o);
  auto second = o;
  second.t_track = t_settled ? *t_settled : o.t_track_max;
  const auto plan = hosm_tracking(second);
  const double t_end = end_of(second, plan);
  const integrators::StepStats settle_steps = r1.steps;
  const double settle_simulated_s = r1.simulated_s;
  // reused only when it ended (fell, or a fault) within the second run's span: a first run
  // that fell after stop_at would report a fall the second run does not reach
  // the settling run standing in for the second run: its span and counts as the second's
  const auto reuse = [&](HosmVariantRun& r) {
    r.t_track = second.t_track;
    r.t_end = t_end;
    r.settle_steps = settle_steps;
    r.settle_simulated_s = settle_simulated_s;
    r.reused_settling_run = true;
  };
  if (!t_settled && r1.simulated_s < second.t_track - reach && r1.simulated_s <= t_end + 1e-9 &&
      (r1.fell_time_s || any(r1.faults))) {
    reuse(r1);
    return r1;
  }
  // not settled, and the first run got to the second's end: the second run would be the
  // first up to there (the same ticks, the command beyond the preview's reach throughout)
  if (!t_settled && record.taken && t_end == t_end_unsettled) {
    r1.rows.resize(record.rows);
    r1.events.resize(record.events);
    r1.steps = record.steps;
    r1.faults = record.faults;
    r1.fell_time_s = record.fell_time_s;
    r1.simulated_s = record.simulated_s;
    reuse(r1);
    return r1;
  }
  HosmVariantRun r = run_one(second, plan, t_end, SettlingRun{}, nullptr);
  r.track_settled = t_settled.has_value();
  r.settle_steps = settle_steps;
  r.settle_simulated_s = settle_simulated_s;
  return r;
}

}  // namespace hosm_detail

// Defined in simulation.cpp (compiled once, in the scenario's library).
HosmSpringFailureResult simulate_hosm_spring_failure(const HosmSpringFailureParams& o, const HosmRunOptions& ro = {});

// One cell of hosm-landing-map: the base parameters with the touchdown of grid point (i, j)
// (offset i of cx_steps from cx_min to cx_max, speed j of speed_steps), the springy runs
// ended at the horizon, no rigid run, the landing law `law`.
inline HosmSpringFailureParams hosm_map_cell(const HosmLandingMapParams& p, int i, int j, HosmLandingLaw law) {
  const auto at = [](double lo, double hi, int n, int k) { return n == 1 ? lo : lo + (hi - lo) * k / (n - 1); };
  HosmSpringFailureParams o = p.base;
  o.touchdown_cx = at(p.cx_min, p.cx_max, p.cx_steps, i);
  o.touchdown_speed = at(p.speed_min, p.speed_max, p.speed_steps, j);
  o.stop_at = p.horizon;
  o.rigid = false;
  o.landing_law = law;
  return o;
}
// The spring-damping law's gain table for the parameters o (HosmRunOptions::spring_mode_gains).
inline laws::SpringModeGainTable hosm_spring_mode_gains(const HosmSpringFailureParams& o) {
  return laws::SpringModeBalance<laws::SpringSource::model, laws::StiffnessSource::model>::gain_table(
      hosm_detail::Robot{o.robot}, hosm_detail::spring_mode_params(o));
}
// A variant of a map cell is up: it did not fall, had no fault and got to the horizon.
inline bool hosm_map_up(const HosmVariantRun& v, double horizon) {
  return !v.fell_time_s && !any(v.faults) && v.simulated_s >= horizon - 1e-9;
}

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
  const double t_first_lift = s.flights.empty() ? run.t_track : s.flights.front().liftoff_s;
  std::optional<double> t_second;
  if (!s.flights.empty() && s.flights.front().liftoff_s < run.t_track) {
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
    if (r.t >= run.t_track) break;
    if (r.t <= t_first_lift) q2min = std::min(q2min, r.q2);
    if (t_second && r.t >= *t_second) q2min2 = std::min(q2min2.value_or(0.0), r.q2);
    qamin = std::min(qamin, r.qa);
    qamax = std::max(qamax, r.qa);
  }
  s.landing_max_compression_m = -q2min;
  if (q2min2) s.second_landing_max_compression_m = -*q2min2;
  s.qa_min_landing_rad = qamin;
  s.qa_max_landing_rad = qamax;
  s.tracking_start_s = run.t_track;
  s.tracking_start_settled = run.track_settled;
  if (t_second && run.track_settled && run.t_track > *t_second) s.settled_after_second_landing_s = run.t_track - *t_second;
  if (t_second)
    for (const auto& f : s.flights)
      if (f.liftoff_s > *t_second && f.liftoff_s < run.t_track) ++s.flights_after_second_landing;
  // The hop's ground force reaching zero: the foot unloads inside the contact's deformation
  // zone (the normal force sqrt(d)(Kn d + Dn d') is clamped at 0 once the depth recovers faster
  // than it can push) before it leaves the surface (the located lift-off). Found on the logged
  // ticks: k is the first tick of the unloaded stretch that ends at the lift-off; the zero lies
  // in (t[k-1], t[k]]: the loaded side's slope over the two ticks before, extrapolated to zero
  // (the force is clamped, so the unloaded tick gives no slope), within that tick.
  if (s.hop_liftoff_s) {
    std::size_t k = 0;
    while (k < R.size() && R[k].t < *s.hop_liftoff_s) ++k;
    while (k > 0 && R[k - 1].fy <= 0.0) --k;
    if (k >= 2 && k < R.size()) {
      const HosmRow &a = R[k - 1], &a0 = R[k - 2], &b = R[k];
      const double slope = (a.fy - a0.fy) / (a.t - a0.t);
      s.hop_force_zero_s = slope < 0.0 ? std::min(b.t, a.t - a.fy / slope) : b.t;
    }
  }
  if (!R.empty() && !std::isnan(R.back().Ks_hat)) {
    s.Ks_hat_final = R.back().Ks_hat;
    s.Ds_hat_final = R.back().Ds_hat;
  }
  // Tracking, when the run got through it.
  if (run.reached_track && !s.fell) {
    double tcmin = 1e9, tcmax = -1e9;
    for (const auto& r : R)
      if (r.t >= run.t_track) tcmin = std::min(tcmin, r.tc), tcmax = std::max(tcmax, r.tc);
    s.Tc_min_s = tcmin;
    s.Tc_max_s = tcmax;
    double ec = 0;
    std::size_t mc = 0;
    for (const auto& r : R)
      if (r.t >= run.t_track) ec += (r.qa - r.qc) * (r.qa - r.qc), ++mc;
    if (mc > 0 && run.simulated_s >= run.t_end - 1e-9) s.tracking_rms_vs_command_rad = std::sqrt(ec / mc);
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
  s.liftoff_surface_s = h.hop_liftoff_s;
  s.liftoff_force_zero_s = h.hop_force_zero_s;
  s.hop_touchdown_s = h.hop_touchdown_s;
  s.hop_max_foot_height_m = h.hop_max_foot_height_m;
  s.second_landing_max_compression_m = h.second_landing_max_compression_m;
  s.Ks_hat_final = h.Ks_hat_final;
  s.Ds_hat_final = h.Ds_hat_final;
  s.Ks_true = o.robot.K * o.failure_fraction;
  s.Ds_true = o.robot.D * o.failure_fraction;
  s.fell = h.fell;
  s.fell_time_s = h.fell_time_s;
  s.tracking_start_s = h.tracking_start_s;
  s.tracking_start_settled = h.tracking_start_settled;
  s.settled_after_second_landing_s = h.settled_after_second_landing_s;
  s.tracking_rms_vs_command_rad = h.tracking_rms_vs_command_rad;
  s.flights = h.flights;
  s.tracking_rms_vs_theory_rad = h.tracking_rms_vs_theory_rad;
  s.tracking_rms_springy_vs_rigid_rad = h.tracking_rms_vs_rigid_rad;
  s.Tc_min_s = h.Tc_min_s;
  s.Tc_max_s = h.Tc_max_s;
  // Tc at the balanced pose of each hold of the command (the failed robot: the spring holding
  // the load at qa = qc), beside Tc as logged over the hold's second half.
  if (o.failure_fraction > 0.0) {
    auto oh = o;
    oh.t_track = res.hosm.t_track;
    const auto plan = hosm_tracking(oh);
    auto failed = o.robot;
    failed.K *= o.failure_fraction;
    failed.D *= o.failure_fraction;
    const hosm_detail::Robot robot_failed{failed};
    for (int i = 0; i < plan.size(); ++i) {
      const auto& g = plan.segments()[static_cast<std::size_t>(i)];
      if (g.kind != laws::SegmentKind::hold) continue;
      HosmHold hold;
      hold.t_start_s = g.t_start;
      hold.qc_rad = g.q_start;
      hold.Tc_balanced_s = robots::balance_point(robot_failed, g.q_start, robots::Angle::absolute).Tc;
      double tc = 0, qa = 0;
      std::size_t m = 0;
      for (const auto& r : res.hosm.rows)
        if (r.t >= g.t_start + 0.5 * g.duration && r.t <= g.t_start + g.duration) tc += r.tc, qa += r.qa, ++m;
      const bool covered = !res.hosm.rows.empty() && res.hosm.rows.back().t >= g.t_start + g.duration - o.tick;
      if (m > 0 && covered) {
        hold.Tc_logged_mean_s = tc / m;
        hold.qa_logged_mean_rad = qa / m;
      }
      s.Tc_balanced_min_s = std::min(s.Tc_balanced_min_s.value_or(hold.Tc_balanced_s), hold.Tc_balanced_s);
      s.Tc_balanced_max_s = std::max(s.Tc_balanced_max_s.value_or(hold.Tc_balanced_s), hold.Tc_balanced_s);
      s.holds.push_back(hold);
    }
  }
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
      if (r.t >= res.hosm.t_track) lo = std::min(lo, r.q2), hi = std::max(hi, r.q2);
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

// Survival over the neighbourhood of the paper's landing (HosmSurvivalParams): every point of
// the grid touchdown_cx x touchdown_q2 x tick runs the whole experiment without the rigid run,
// on `threads` threads (each point is independent and deterministic: the result does not
// depend on the thread count). Null fractions when survival.enabled is false.
inline HosmSurvival hosm_survival(const HosmSpringFailureParams& o) {
  HosmSurvival out;
  const auto& n = o.survival;
  if (!n.enabled) return out;
  const auto lin = [](double lo, double hi, int k, int i) { return k == 1 ? lo : lo + (hi - lo) * i / (k - 1); };
  const auto geo = [](double lo, double hi, int k, int i) {
    return k == 1 ? lo : lo * std::pow(hi / lo, static_cast<double>(i) / (k - 1));
  };
  for (int c = 0; c < n.cx_steps; ++c)
    for (int q = 0; q < n.q2_steps; ++q)
      for (int k = 0; k < n.tick_steps; ++k) {
        HosmSurvivalPoint p;
        p.touchdown_cx_m = n.cx_steps == 1 ? 0.0 : lin(-n.cx_half_width, n.cx_half_width, n.cx_steps, c);
        p.touchdown_q2_m = lin(n.q2_min, n.q2_max, n.q2_steps, q);
        p.tick_s = geo(n.tick_min, n.tick_max, n.tick_steps, k);
        out.points.push_back(p);
      }
  const auto run_point = [&](HosmSurvivalPoint& p) {
    auto op = o;
    op.touchdown_cx = p.touchdown_cx_m;
    op.touchdown_q2 = p.touchdown_q2_m;
    op.tick = p.tick_s;
    op.rigid = false;
    op.survival.enabled = false;
    const auto r = simulate_hosm_spring_failure(op);
    const auto up = [](const HosmVariantRun& v) {
      return !v.fell_time_s && !any(v.faults) && v.simulated_s >= v.t_end - 1e-9;
    };
    p.hosm_up = up(r.hosm);
    p.unbroken_up = up(r.unbroken);
    p.measured_up = up(r.measured);
    p.hosm_fell_s = r.hosm.fell_time_s;
    p.faults = static_cast<unsigned>(r.hosm.faults | r.unbroken.faults | r.measured.faults);
  };
  const auto wall0 = std::chrono::steady_clock::now();
  unsigned threads = n.threads > 0 ? static_cast<unsigned>(n.threads) : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(out.points.size()));
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> errors(threads);
  const auto worker = [&](unsigned w) {
    try {
      for (std::size_t i = next++; i < out.points.size(); i = next++) run_point(out.points[i]);
    } catch (...) {
      errors[w] = std::current_exception();
      next = out.points.size();  // the others stop at their next point
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  HosmSurvivalVariant* v[3] = {&out.hosm, &out.unbroken, &out.measured};
  for (const auto& p : out.points) {
    const bool up[3] = {p.hosm_up, p.unbroken_up, p.measured_up};
    for (int k = 0; k < 3; ++k) {
      ++v[k]->points;
      v[k]->survived += up[k] ? 1 : 0;
    }
  }
  for (auto* x : v)
    if (x->points > 0) x->fraction = static_cast<double>(x->survived) / static_cast<double>(x->points);
  return out;
}

// hosm-landing-map's figures at its base touchdown for one law (HosmMapTouchdownRun):
// hosm-spring-failure's whole experiment at the base parameters with the rigid comparison
// (rigid = true), summarised for the hosm variant. simulated_s: the simulated time, added.
inline HosmMapTouchdownRun hosm_map_touchdown_run(const HosmSpringFailureParams& base, HosmLandingLaw law,
                                                  const HosmRunOptions& ro = {}, double* simulated_s = nullptr) {
  HosmSpringFailureParams o = base;
  o.landing_law = law;
  o.rigid = true;
  const auto r = simulate_hosm_spring_failure(o, ro);
  const auto v = summarize_variant(r.hosm, o, r.rigid.empty() ? nullptr : &r.rigid);
  HosmMapTouchdownRun t;
  t.fell = v.fell;
  t.flights_after_second_landing = v.flights_after_second_landing;
  t.settled_after_second_landing_s = v.settled_after_second_landing_s;
  t.tracking_rms_vs_command_rad = v.tracking_rms_vs_command_rad;
  t.rigid_complete = !r.rigid.empty() && r.rigid_faults == Fault::none && r.rigid.back().t >= r.t_end - o.tick;
  if (simulated_s != nullptr)
    *simulated_s += r.hosm.simulated_s + r.unbroken.simulated_s + r.measured.simulated_s + r.rigid_simulated_s;
  return t;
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
      // the observer's columns are empty in the variants without one (sim::CsvField)
      << ',' << sim::CsvField{r.Ks_hat} << ',' << sim::CsvField{r.Ds_hat} << ',' << sim::CsvField{r.e} << ','
      << r.scale << '\n';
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
