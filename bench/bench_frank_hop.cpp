// One hop of FRANK in closed loop, touchdown to touchdown, as frank-hopping simulates it
// (scenarios/frank_hopping/simulation.hpp): robots::FrankPlant (pinned foot in stance, the leg on
// its stop in flight, impact maps at the located touchdown and take-off), the forward gait's
// controller (leg-length reference, body trim, hip PFL and HOPFL in stance, Raibert's touchdown
// law and the flight law, the current limit), ControllerEvaluation::continuous at a 1 ms tick,
// Dormand-Prince 5(4) at the scenario's rtol 1e-8, atol 1e-10.
//
// BM_FrankHop: the hop on monopod's closed-form H and C (robots/frank/frank.hpp).
// BM_MuJoCoFrankHop: the same hop with MuJoCo 2.2.2 computing the rigid-body terms of the same
//   robot (support/monopod_support/frank_mjcf.hpp: mj_fwdPosition for qM, mj_fwdVelocity for
//   qfrc_bias, mapped by H = T^T H_mj T, C = T^T C_mj); springs, friction, actuation, the locks'
//   solve, the impact maps, the controller and the integrator are the same code. MuJoCo cannot
//   run this hybrid plant on its own (a pinned foot and a hard stop with plastic impacts, under a
//   controller re-evaluated at each integrator stage), so the comparison is of what a user would
//   swap: the model's dynamics. Before timing, both hops are run once from the same state and
//   must end within 1e-6 of each other (else the benchmark reports an error).
// Both start every iteration from the same touchdown of the settled forward gait (the 8th after
// the drop) and stop at the tick in which the next touchdown is located. Counters: simulated_s
// (per hop), real_time_factor (simulated s per CPU s), accepted, rejected, rhs_evals (per hop),
// allocs_per_iter (must be 0: the loop allocates nothing).
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include <cmath>
#include <string>
#include <string_view>

#include "support/alloc_counter.hpp"
#include <monopod_support/frank_mjcf.hpp>
#include <monopod_support/springy_dip_mjcf.hpp>
#include <scenarios/frank_hopping/simulation.hpp>

namespace monopod::bench {

namespace {
using HopPlant = scenarios::frank_hopping_detail::Plant;
using scenarios::frank_hopping_detail::Vec6;
using scenarios::frank_hopping_detail::X;
using F = robots::Frank<double>;

// FrankPlant with H and C from MuJoCo (see the header). Not copyable across threads: it
// writes the mjData it points to.
class MujocoFrankPlant {
 public:
  using scalar = double;
  static constexpr int state_size = HopPlant::state_size;
  using inputs = HopPlant::inputs;
  using outputs = HopPlant::outputs;
  using model_type = HopPlant::model_type;
  using vector = HopPlant::vector;

  MujocoFrankPlant(const HopPlant& inner, const mjModel* m, mjData* d)
      : inner_{inner}, m_{m}, d_{d}, T_{testing::frank_mj_map()} {}

  template <class In>
  void derivative(double /*t*/, const vector& x, int mode, const In& u, vector& dx) const {
    const Vec6 q = x.head<6>(), v = x.segment<6>(6);
    const Vec6 qm = T_ * q, vm = T_ * v;
    for (int i = 0; i < 6; ++i) {
      d_->qpos[i] = qm(i);
      d_->qvel[i] = vm(i);
    }
    mj_fwdPosition(m_, d_);
    mj_fwdVelocity(m_, d_);
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> Hmj;
    mj_fullM(m_, Hmj.data(), d_->qM);
    const Eigen::Matrix<double, 6, 6> H = T_.transpose() * Hmj * T_;
    const Vec6 C = T_.transpose() * Eigen::Map<const Vec6>(d_->qfrc_bias);
    const auto& robot = inner_.model();
    const F::Input uc = inner_.currents(get<sig::u_leg>(u), get<sig::u_hip>(u));
    const Vec6 r = robot.applied_forces(q, v, uc, robot.params().v_friction) - C;
    dx.head<6>() = v;
    dx.segment<6>(6) = robots::locked_solve<double, 6>(H, r, mode == robots::frank_stance ? F::stance_locks : F::flight_locks);
    dx(HopPlant::iclock) = 1.0;
    dx(HopPlant::iLtd) = 0.0;
  }
  template <class Out>
  void output(double t, const vector& x, int mode, Out& y) const {
    inner_.output(t, x, mode, y);
  }
  auto guards() const { return inner_.guards(); }

 private:
  HopPlant inner_;
  const mjModel* m_;
  mjData* d_;
  Eigen::Matrix<double, 6, 6> T_;
};

scenarios::FrankHoppingParams options() { return scenarios::FrankHoppingParams{}; }
laws::RaibertParams forward_command(const scenarios::FrankHoppingParams& o) {
  laws::RaibertParams r;
  r.K = o.K_raibert;
  r.theta0 = o.theta0_forward;
  r.xr_dot = o.xr_dot;
  return r;
}
integrators::DormandPrince54<HopPlant::state_size> integrator(const scenarios::FrankHoppingParams& o) {
  return integrators::DormandPrince54<HopPlant::state_size>{scenarios::frank_hopping_detail::integrator_options(o.rtol, o.atol, o.tick)};
}
template <class P>
auto make_loop(P plant) {
  const auto o = options();
  return sim::ClosedLoop{std::move(plant), scenarios::frank_hopping_detail::controller(o, forward_command(o)), integrator(o),
                         {o.tick, sim::ControllerEvaluation::continuous, 1}};
}
using Loop = decltype(make_loop(std::declval<HopPlant>()));
using MjLoop = decltype(make_loop(std::declval<MujocoFrankPlant>()));

// Sees touchdowns.
struct TouchdownSeen {
  bool seen = false;
  template <class L>
  void on_tick(const L&) {}
  template <class L, class E>
  void on_event(const L&, const E& e) {
    if (std::string_view(e.name) == "touchdown") seen = true;
  }
};

// Ticks until the tick in which a touchdown is located (at most 3 s). Returns the faults.
template <class L>
Fault run_to_touchdown(L& loop) {
  TouchdownSeen obs;
  Fault f = Fault::none;
  const double t_end = loop.state().t + 3.0;
  while (!obs.seen && loop.state().t < t_end) {
    f |= loop.run_until(loop.state().t + loop.options().tick, obs);
    if (any(f)) break;
  }
  return f;
}

// The hop's start: the state at the end of the tick of the forward gait's 8th touchdown.
struct HopStart {
  double t = 0;
  X x = X::Zero();
  int mode = 0;
  Loop::chain_type::state controller{};
};
const HopStart& hop_start() {
  static const HopStart s = [] {
    const auto o = options();
    Loop loop = make_loop(HopPlant{F{o.robot}});
    Vec6 q = Vec6::Zero(), v = Vec6::Zero();
    q(F::iy) = o.drop_height;
    q(F::iL) = o.robot.l0;
    loop.reset(0.0, HopPlant::pack(q, v), robots::frank_flight);
    for (int k = 0; k < 8; ++k)
      if (any(run_to_touchdown(loop))) break;
    return HopStart{loop.state().t, loop.state().x, loop.state().mode, loop.state().controller};
  }();
  return s;
}

template <class L>
void start_hop(L& loop, const HopStart& s) {
  loop.integrator() = integrator(options());
  loop.reset(s.t, s.x, s.mode);
  loop.state().controller = s.controller;
}

template <class L>
void time_hops(benchmark::State& state, L& loop) {
  const HopStart& s = hop_start();
  double simulated = 0.0;
  integrators::StepStats stats{};
  Fault faults = Fault::none;
  const LoopAllocations allocs;
  for (auto _ : state) {
    start_hop(loop, s);
    faults |= run_to_touchdown(loop);
    simulated = loop.state().t - s.t;
    stats = loop.integrator().stats();
    benchmark::DoNotOptimize(loop.state().x);
  }
  allocs.report(state);
  const auto it = static_cast<double>(state.iterations());
  state.counters["simulated_s"] = simulated;
  state.counters["real_time_factor"] = benchmark::Counter(simulated * it, benchmark::Counter::kIsRate);
  state.counters["accepted"] = static_cast<double>(stats.accepted);
  state.counters["rejected"] = static_cast<double>(stats.rejected);
  state.counters["rhs_evals"] = static_cast<double>(stats.rhs_evals);
  if (any(faults)) state.SkipWithError("the hop raised a fault");
}

struct Mujoco {
  std::string error;  // before model: filled while model is built
  testing::MjModelPtr model;
  testing::MjDataPtr data;
  Mujoco() : model{testing::load_mjcf(testing::frank_mjcf(options().robot), error)} {
    if (model) data.reset(mj_makeData(model.get()));
  }
};
}  // namespace

static void BM_FrankHop(benchmark::State& state) {
  Loop loop = make_loop(HopPlant{F{options().robot}});
  time_hops(state, loop);
}
BENCHMARK(BM_FrankHop)->Unit(benchmark::kMillisecond);

static void BM_MuJoCoFrankHop(benchmark::State& state) {
  const Mujoco mj;
  if (!mj.model) {
    state.SkipWithError(("MuJoCo refused the FRANK model: " + mj.error).c_str());
    return;
  }
  const HopPlant plant{F{options().robot}};
  MjLoop loop = make_loop(MujocoFrankPlant{plant, mj.model.get(), mj.data.get()});
  // The same hop on both: the comparison is meaningless otherwise.
  Loop ref = make_loop(plant);
  start_hop(ref, hop_start());
  start_hop(loop, hop_start());
  const Fault fa = run_to_touchdown(ref), fb = run_to_touchdown(loop);
  const double diff = (ref.state().x - loop.state().x).cwiseAbs().maxCoeff();
  state.counters["hop_end_state_diff"] = diff;
  if (any(fa) || any(fb) || ref.state().t != loop.state().t || !(diff <= 1e-6)) {
    state.SkipWithError("the MuJoCo hop does not reproduce monopod's: the comparison would be meaningless");
    return;
  }
  time_hops(state, loop);
}
BENCHMARK(BM_MuJoCoFrankHop)->Unit(benchmark::kMillisecond);

}  // namespace monopod::bench
