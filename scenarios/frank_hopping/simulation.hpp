// The frank-hopping scenario: FRANK (robots/frank/plant.hpp) hops under HOPFL (leg length,
// laws/frank/hopfl.hpp) and the hip PFL (body angle, laws/frank/hip_pfl.hpp) in stance, Raibert's
// touchdown law (laws/frank/raibert_touchdown.hpp) and the flight law in flight, the currents
// limited to umax (laws/frank/currents.hpp). Runs: in place, then forward from its end, then
// from the forward gait's end the constant touchdown angle (K = 0) until it runs away.
// Parameters and summary: scenarios/frank_hopping/params.hpp; docs/modeling.md "FRANK".
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include <monopod/closed_loop.hpp>
#include <monopod/logger.hpp>
#include <monopod/switch.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/laws/frank/currents.hpp>
#include <monopod/laws/frank/flight_law.hpp>
#include <monopod/laws/frank/hip_pfl.hpp>
#include <monopod/laws/frank/hopfl.hpp>
#include <monopod/laws/frank/leg_length_reference.hpp>
#include <monopod/laws/frank/raibert_touchdown.hpp>
#include <monopod/robots/frank/plant.hpp>
#include <scenarios/frank_hopping/params.hpp>

namespace monopod::scenarios {

namespace frank_hopping_detail {
using Plant = robots::FrankPlant<double>;
using X = Plant::vector;
using F = robots::Frank<double>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// The stance laws' outputs in flight: no hip current, no HOPFL current, no fault, nothing
// computed. FrankCurrents reads the flight law's currents in flight, so these values are
// never used; they stand in so that the hip PFL and HOPFL (whose model jets are most
// of a controller evaluation) run in stance only (stance_laws below).
//   in   nothing;  out sig::hip_input 4, sig::hip_status, sig::hopfl_current 1 [A],
//        sig::leg_state 4, sig::v_leg 1 [m/s^4], sig::hopfl_status: all zero.
//   direct feedthrough: no. No state.
struct StanceLawsIdle {
  using scalar = double;
  using inputs = signals<>;
  using outputs = signals<sig::hip_input, sig::hip_status, sig::hopfl_current, sig::leg_state, sig::v_leg,
                          sig::hopfl_status>;
  static constexpr bool direct_feedthrough = false;
  static constexpr std::string_view name = "stance_laws_idle";
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In&, Out& out, double) const {
    get<sig::hip_input>(out).setZero();
    get<sig::hip_status>(out) = Fault::none;
    get<sig::hopfl_current>(out) = 0.0;
    get<sig::leg_state>(out).setZero();
    get<sig::v_leg>(out) = 0.0;
    get<sig::hopfl_status>(out) = Fault::none;
  }
};

// The hip PFL with u~0 from a signal (laws::PlannedHip, eq. 19) and HOPFL (laws::Hopfl, eq. 9)
// as one block: the outputs of the chain PlannedHip | Hopfl, the same numbers, with the stance
// jets both laws read (q'' with its response and q''' at u_leg = 0 along the hip input,
// laws::FrankStanceJetValues) evaluated once for both when their models agree (the same
// Coulomb smoothing width mu; the robot is the same by construction), else by each law.
//   in   sig::q<6>, sig::dq<6>, sig::u_tilde [rad/s^2], sig::leg_ref 5
//   out  sig::hip_input 4, sig::hip_status (PlannedHip's); sig::hopfl_current 1 [A],
//        sig::leg_state 4, sig::v_leg 1 [m/s^4], sig::hopfl_status (Hopfl's)
//   direct feedthrough: yes. No state. No allocation.
class StanceLaws {
 public:
  using scalar = double;
  using inputs = signals<sig::frank_q, sig::frank_dq, sig::u_tilde, sig::leg_ref>;
  using outputs = signals<sig::hip_input, sig::hip_status, sig::hopfl_current, sig::leg_state, sig::v_leg,
                          sig::hopfl_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr std::string_view name = "stance_laws";
  struct state {};

  StanceLaws(const robots::FrankParams& robot, const laws::HipPflParams& hip, const laws::HopflParams& hopfl)
      : hip_{robot, hip}, hopfl_{robot, hopfl}, shared_{hip.mu == hopfl.mu} {}
  state initial_state() const { return {}; }
  bool shares_jets() const noexcept { return shared_; }

  // Both laws at (q, v) with u~0 = u_tilde0 and the leg reference ref: the hip input h and
  // its status (HipPfl::hip_input), then HOPFL's result on h (Hopfl::solve).
  laws::Hopfl::Result evaluate(const Vec6& q, const Vec6& v, double u_tilde0, const Eigen::Matrix<double, 5, 1>& ref,
                               Eigen::Vector4d& h, Fault& hip_status) const {
    laws::FrankStanceJetValues jets;
    hip_status = hip_.hip_input(q, v, u_tilde0, h, shared_ ? &jets : nullptr);
    const bool reuse = shared_ && hip_status == Fault::none;
    return hopfl_.solve(q, v, ref, h, reuse ? &jets : nullptr);
  }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    laws::Hopfl::write(evaluate(get<sig::q<6>>(in), get<sig::dq<6>>(in), get<sig::u_tilde>(in), get<sig::leg_ref>(in),
                                get<sig::hip_input>(out), get<sig::hip_status>(out)),
                       out);
  }

 private:
  laws::HipPfl hip_;
  laws::Hopfl hopfl_;
  bool shared_;
};

// The hip PFL (eq. 19) and HOPFL (eq. 9) while the foot is down (sig::stance), idle in flight.
// The stance signal changes only at the located touchdown and take-off, so no integrator
// step straddles the switch (switch.hpp).
inline auto stance_laws(const robots::FrankParams& robot, const laws::HipPflParams& hip, const laws::HopflParams& hopfl) {
  return switch_on<sig::stance>(StanceLawsIdle{}, StanceLaws{robot, hip, hopfl});
}

// Integrator options of FRANK's runs. h_max is left well above the tick: a step never
// crosses a tick's end anyway (the runner integrates tick by tick), and with h_max equal to
// the tick a full-tick step can land one rounding error short of the tick's end, leaving a
// sliver step of ~1e-16 s after which the step size regrows from h_min by the controller's
// factor of 10 per step (about 10 extra steps every other flight tick; docs/modeling.md
// "FRANK: simulation cost").
inline integrators::AdaptiveOptions integrator_options(double rtol, double atol, double tick) {
  integrators::AdaptiveOptions io;
  io.rtol = rtol;
  io.atol = atol;
  io.h_max = 10.0 * tick;
  return io;
}

// The hopping controller; FrankCurrents picks by mode.
inline auto controller(const FrankHoppingParams& o, const laws::RaibertParams& raibert) {
  return laws::LegLengthReference{o.robot, o.reference} | laws::BodyTrim{o.hip} | stance_laws(o.robot, o.hip, o.hopfl) |
         laws::RaibertTouchdown{o.robot, raibert} | laws::FrankFlightLaw{o.robot, o.flight} |
         laws::FrankCurrents{o.robot.umax};
}

// One logged tick.
struct Row {
  int run = 0, mode = 0;
  double t = 0;
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  double L_ref = 0, u_leg = 0, u_hip = 0, theta_td = 0, power = 0;
  bool saturated = false;
  double fx = 0, fy = 0, stop_force = 0;  // ground force in stance, stop force in flight
};
struct EventRow {
  int run = 0;
  double t = 0;
  bool touchdown = true;
  X x_before = X::Zero(), x_after = X::Zero();
  bool seed = false;  // the previous run's last touchdown, copied to start this run's first hop
};

// events.csv of FRANK's scenarios: the run's name (a column only when the runs are named), t,
// touchdown or takeoff, then the plant's state before and after the impact map
// (NAME_before [UNIT], NAME_after [UNIT], robots::FrankPlant::state_columns()). Event is any row
// with t, touchdown, x_before and x_after (and optionally seed: rows copied from a previous run).
template <class Event>
struct NamedEvents {
  std::string_view run;  // empty: no run column
  const std::vector<Event>* events;
};
template <class Event>
void write_events_csv(const std::filesystem::path& file, const std::vector<NamedEvents<Event>>& runs) {
  const auto cols = robots::FrankPlant<double>::state_columns();
  const bool named = !runs.empty() && !runs.front().run.empty();
  sim::write_whole_file(file, [&](std::ostream& f) {
    f << (named ? "run [-]," : "") << "t [s],name [-]";
    for (const char* when : {"_before", "_after"})
      for (const auto& c : cols) f << ',' << c.name << when << " [" << c.unit << ']';
    f << '\n';
    f.precision(12);
    for (const auto& r : runs)
      for (const auto& e : *r.events) {
        if constexpr (requires { e.seed; })
          if (e.seed) continue;  // a copy of the previous run's last touchdown
        if (named) f << r.run << ',';
        f << e.t << ',' << (e.touchdown ? "touchdown" : "takeoff");
        for (int i = 0; i < X::SizeAtCompileTime; ++i) f << ',' << e.x_before(i);
        for (int i = 0; i < X::SizeAtCompileTime; ++i) f << ',' << e.x_after(i);
        f << '\n';
      }
  });
}

struct RunResult {
  std::vector<Row> rows;
  std::vector<EventRow> events;
  X x_end = X::Zero();
  int mode_end = 0;
  double t_end = 0, simulated_s = 0;
  bool fell = false;
  Fault faults = Fault::none;
  integrators::StepStats steps{};  // the integrator's counts over the run
};

struct FrankHoppingResult {
  RunResult in_place, forward, constant_angle;
};

// Runs one controller from (t0, x0, mode0) until `touchdowns_wanted` touchdowns (counting
// `seed`, the previous run's last touchdown that this run starts just after, if any), a
// fall, or a time limit; stop_early(result) stops it too (the runaway).
template <class Stop>
RunResult run(const FrankHoppingParams& o, const laws::RaibertParams& raibert, int run_id, double t0, const X& x0,
              int mode0, int touchdowns_wanted, Stop&& stop_early, const EventRow* seed = nullptr) {
  const F robot{o.robot};
  const Plant plant{robot};
  const integrators::AdaptiveOptions io = integrator_options(o.rtol, o.atol, o.tick);
  sim::ClosedLoop loop{plant, controller(o, raibert), integrators::DormandPrince54<Plant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(t0, x0, mode0);
  RunResult r;
  const double t_max = t0 + 1.5 * touchdowns_wanted + 2.0;
  r.rows.reserve(static_cast<std::size_t>((t_max - t0) / o.tick) + 16);
  r.events.reserve(static_cast<std::size_t>(4 * touchdowns_wanted + 16));
  int touchdowns = 0;
  if (seed) {
    r.events.push_back(*seed);
    r.events.back().run = run_id;
    r.events.back().seed = true;
    ++touchdowns;
  }
  struct Observer {
    RunResult& r;
    int run_id;
    int& touchdowns;
    const F& robot;
    void on_tick(const decltype(loop)& l) {
      const auto& b = l.bus();
      Row w;
      w.run = run_id;
      w.mode = l.state().mode;
      w.t = l.state().t;
      w.q = get<sig::q<6>>(b);
      w.v = get<sig::dq<6>>(b);
      w.L_ref = get<sig::leg_ref>(b)(0);
      w.u_leg = get<sig::u_leg>(b);
      w.u_hip = get<sig::u_hip>(b);
      w.theta_td = get<sig::theta_td>(b);
      w.saturated = get<sig::saturated>(b).maxCoeff() > 0.0;
      const auto& p = robot.params();
      w.power = p.nu * w.u_leg * w.v(F::iLa) + p.N * p.Kt * w.u_hip * (w.v(F::iphi) - w.v(F::itheta));
      const Eigen::Vector2d u{w.u_leg, w.u_hip};
      if (w.mode == robots::frank_stance) {
        const Vec6 a = robot.stance_acceleration(w.q, w.v, u);
        const Vec6 f = robot.constraint_forces(w.q, w.v, u, a);
        w.fx = f(F::ix);
        w.fy = f(F::iy);
      } else {
        const Vec6 a = robot.flight_acceleration(w.q, w.v, u);
        w.stop_force = robot.constraint_forces(w.q, w.v, u, a)(F::iL);
      }
      r.rows.push_back(w);
    }
    void on_event(const decltype(loop)&, const typename decltype(loop)::event_type& e) {
      const bool td = std::string_view(e.name) == "touchdown";
      r.events.push_back(EventRow{run_id, e.t, td, e.x_before, e.x_after});
      if (td) ++touchdowns;
    }
  } obs{r, run_id, touchdowns, robot};
  while (touchdowns < touchdowns_wanted && loop.state().t < t_max) {
    const Fault f = loop.run_until(loop.state().t + o.tick, obs);
    r.faults |= f;
    constexpr auto stop = static_cast<unsigned>(Fault::integrator_failure) | static_cast<unsigned>(Fault::event_overflow);
    if ((static_cast<unsigned>(f) & stop) != 0u) break;
    const X& x = loop.state().x;
    const double hip_y = robot.hip(x.head<6>())(1);
    if (std::abs(x(F::iphi)) > std::numbers::pi / 3 || hip_y < 0.25) {
      r.fell = true;
      break;
    }
    if (stop_early(r)) break;
  }
  r.steps = loop.integrator().stats();
  r.x_end = loop.state().x;
  r.mode_end = loop.state().mode;
  r.t_end = loop.state().t;
  r.simulated_s = r.t_end - t0;
  return r;
}

// Mean hop speed (touchdown to touchdown) over the last n hops of a run.
inline double summarize_run_speeds(const RunResult& r, int n) {
  std::vector<const EventRow*> td;
  for (const auto& e : r.events)
    if (e.touchdown) td.push_back(&e);
  double sum = 0;
  int m = 0;
  for (std::size_t k = td.size() > static_cast<std::size_t>(n) ? td.size() - 1 - static_cast<std::size_t>(n) : 0;
       k + 1 < td.size(); ++k, ++m)
    sum += (td[k + 1]->x_after(F::ix) - td[k]->x_after(F::ix)) / (td[k + 1]->t - td[k]->t);
  return m > 0 ? sum / m : 0.0;
}

inline laws::RaibertParams in_place_command() {
  laws::RaibertParams p;
  p.K = 0.0;  // set by the caller
  p.theta0 = 0.0;
  p.xr_dot = 0.0;
  return p;
}
}  // namespace frank_hopping_detail

// Defined in simulation.cpp (compiled once, in the scenario's library).
frank_hopping_detail::FrankHoppingResult simulate_frank_hopping(const FrankHoppingParams& o);

// ---- analysis -----------------------------------------------------------------------
inline HopRunSummary summarize_run(const frank_hopping_detail::RunResult& r, const FrankHoppingParams& o) {
  using namespace frank_hopping_detail;
  const F robot{o.robot};
  HopRunSummary s;
  s.fell = r.fell;
  std::vector<const EventRow*> td, to;
  for (const auto& e : r.events) (e.touchdown ? td : to).push_back(&e);
  // Hops: touchdown k to touchdown k+1; the take-off between them and the flight's apex.
  for (std::size_t k = 0; k + 1 < td.size(); ++k) {
    HopRecord h;
    h.touchdown_s = td[k]->t;
    const double T = td[k + 1]->t - td[k]->t;
    h.step_length_m = td[k + 1]->x_after(F::ix) - td[k]->x_after(F::ix);
    h.speed_mps = h.step_length_m / T;
    h.touchdown_angle_deg = td[k]->x_before(F::itheta) * 180.0 / std::numbers::pi;
    double apex = -1e9;
    for (const auto& w : r.rows)
      if (w.t > td[k]->t && w.t < td[k + 1]->t && w.mode == robots::frank_flight)
        apex = std::max(apex, robot.hip(w.q)(1));
    h.apex_height_m = apex;
    s.hop_list.push_back(h);
  }
  s.hops = static_cast<int>(s.hop_list.size());
  const int m = std::min(o.measured_hops, s.hops);
  s.measured_hops = m;
  if (m == 0) return s;
  const std::size_t k0 = static_cast<std::size_t>(s.hops - m);
  const double t_from = s.hop_list[k0].touchdown_s, t_to = td[k0 + static_cast<std::size_t>(m)]->t;
  double sa = 0, sa2 = 0, sv = 0, sl = 0, sang = 0;
  for (std::size_t k = k0; k < s.hop_list.size(); ++k) {
    const auto& h = s.hop_list[k];
    sa += h.apex_height_m;
    sa2 += h.apex_height_m * h.apex_height_m;
    sv += h.speed_mps;
    sl += h.step_length_m;
    sang += h.touchdown_angle_deg;
  }
  s.apex_height_mean_m = sa / m;
  s.apex_height_std_m = std::sqrt(std::max(0.0, sa2 / m - (sa / m) * (sa / m)));
  s.forward_speed_mean_mps = sv / m;
  s.step_length_mean_m = sl / m;
  s.touchdown_angle_mean_deg = sang / m;
  double st = 0, ft = 0;
  int ns = 0, nf = 0;
  for (std::size_t k = k0; k < k0 + static_cast<std::size_t>(m); ++k) {
    // the take-off after touchdown k
    for (const auto* e : to)
      if (e->t > td[k]->t && e->t < td[k + 1]->t) {
        st += e->t - td[k]->t;
        ft += td[k + 1]->t - e->t;
        ++ns;
        ++nf;
        break;
      }
  }
  if (ns > 0) s.stance_time_mean_s = st / ns;
  if (nf > 0) s.flight_time_mean_s = ft / nf;
  double e2 = 0, phimax = 0, phisum = 0, work = 0, fmin = 1e300, ratio = 0, stop = -1e300;
  long n_stance = 0, n = 0, n_sat = 0;
  for (const auto& w : r.rows) {
    if (w.t < t_from || w.t >= t_to) continue;
    ++n;
    if (w.saturated) ++n_sat;
    phimax = std::max(phimax, std::abs(w.q(F::iphi)));
    phisum += w.q(F::iphi);
    work += w.power * o.tick;
    if (w.mode == robots::frank_stance) {
      const double e = w.L_ref - w.q(F::iL);
      e2 += e * e;
      ++n_stance;
      fmin = std::min(fmin, w.fy);
      if (w.fy > 0) ratio = std::max(ratio, std::abs(w.fx / w.fy));
    } else {
      stop = std::max(stop, w.stop_force);
    }
  }
  if (n_stance > 0) {
    s.leg_length_tracking_rms_m = std::sqrt(e2 / n_stance);
    s.min_ground_force_N = fmin;
    s.max_friction_ratio = ratio;
  }
  if (stop > -1e300) s.max_stop_force_N = stop;
  s.body_angle_max_deg = phimax * 180.0 / std::numbers::pi;
  if (n > 0) s.body_angle_mean_deg = phisum / n * 180.0 / std::numbers::pi;
  s.current_saturated_fraction = n > 0 ? static_cast<double>(n_sat) / n : 0.0;
  s.energy_per_hop_J = work / m;
  double loss = 0;
  for (const auto& e : r.events) {
    if (e.t < t_from || e.t >= t_to) continue;
    const Vec6 qb = e.x_before.head<6>();
    loss += robot.kinetic_energy(qb, e.x_before.segment<6>(6)) - robot.kinetic_energy(e.x_after.head<6>(), e.x_after.segment<6>(6));
  }
  s.impact_loss_per_hop_J = loss / m;
  return s;
}

inline FrankHoppingSummary summarize(const frank_hopping_detail::FrankHoppingResult& res, const FrankHoppingParams& o) {
  FrankHoppingSummary s;
  s.in_place = summarize_run(res.in_place, o);
  s.forward = summarize_run(res.forward, o);
  s.constant_angle = summarize_run(res.constant_angle, o);
  s.raibert_gain = o.K_raibert;
  s.hops = s.in_place.hops + s.forward.hops;
  s.forward_speed_mean_mps = s.forward.forward_speed_mean_mps;
  s.forward_body_angle_mean_deg = s.forward.body_angle_mean_deg;
  s.forward_touchdown_angle_mean_deg = s.forward.touchdown_angle_mean_deg;
  if (s.forward.forward_speed_mean_mps && s.constant_angle.hops > 0) {
    const double v0 = frank_hopping_detail::summarize_run_speeds(res.forward, o.measured_hops);
    s.constant_angle_start_speed_mps = v0;
    const auto& hl = s.constant_angle.hop_list;
    for (std::size_t k = 0; k < hl.size(); ++k)
      if (std::abs(hl[k].speed_mps - v0) > o.runaway_margin || (s.constant_angle.fell && k + 1 == hl.size())) {
        s.constant_angle_runaway_hop = static_cast<double>(k + 1);
        break;
      }
  }
  const frank_hopping_detail::RunResult* runs[3] = {&res.in_place, &res.forward, &res.constant_angle};
  const FrankRun ids[3] = {FrankRun::in_place, FrankRun::forward, FrankRun::constant_angle};
  for (int i = 0; i < 3; ++i) {
    for (const auto& e : runs[i]->events)
      if (!e.seed)
        s.events.push_back(FrankEventRecord{ids[i], e.t, e.touchdown ? FrankEventName::touchdown : FrankEventName::takeoff});
    s.faults |= static_cast<unsigned>(runs[i]->faults);
  }
  return s;
}

}  // namespace monopod::scenarios
