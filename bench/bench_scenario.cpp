// Whole-run benchmarks, counters per run: real_time_factor (simulated s per CPU s),
// accepted and rejected steps, rhs_evals (each one a plant + controller evaluation); the
// scenario also newton_iterations, jacobian_evals and lu_factorizations.
//
// BM_ScenarioSpringyLeg: the springy-leg scenario, monopod::scenarios::
//   simulate_springy_leg() of scenarios/springy_leg/simulation.hpp, timed whole (landing,
//   springy tracking, rigid tracking; its setup, Tc tables and logger allocation included).
//   Compiled only when that header exists. ...AcrossTicks: the same with ticks_per_step = 16
//   (steps across controller ticks, sim::LoopOptions); ...DP54: with Dormand-Prince 5(4);
//   ...Esdirk32: with the L-stable ESDIRK3(2)4L[2]SA (integrators/esdirk.hpp).
// BM_ClosedLoopLanding2s: the stand-in the bench brief specifies for when the scenario is
//   missing, kept because it is the closed loop alone: 2 simulated seconds,
//   DormandPrince54 at rtol 1e-6, tick 1 ms, ControllerEvaluation::continuous, landing from a vertical
//   touchdown at -1.35 m/s with the joints at the balance point and the foot just touching.
//   Command qc = 0 and the paper's landing poles (-20, -7, -7) with zeros (-7, -7): with
//   the tracking poles (-20, -20, -20) this landing bounces the robot over within 0.6 s.
// BM_ClosedLoopLanding2sZeroOrderHold: the same in ControllerEvaluation::zero_order_hold.
#include <benchmark/benchmark.h>

#if __has_include(<scenarios/springy_leg/simulation.hpp>)
#include <scenarios/springy_leg/simulation.hpp>
#define MONOPOD_BENCH_HAVE_SPRINGY_LEG 1
#endif

#include "support/alloc_counter.hpp"
#include <monopod_support/balance_setup.hpp>

namespace monopod::bench {

namespace {
constexpr double kTick = 1e-3;
constexpr int kWindow = 2048;
constexpr double kDuration = 2.0;  // simulated s
using Integrator = integrators::DormandPrince54<NX>;

auto landing_controller() {
  return make_controller<kWindow>(kTick, laws::Schedule<double, 16>(0.0, 0.0),
                                  laws::BalancePoles<double>{-20.0, -7.0, -7.0});
}
using Loop = sim::ClosedLoop<Plant, decltype(landing_controller()), Integrator>;

Plant::vector touchdown_state() {
  const Eigen::Vector3d qj = balanced_joints();
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, 0.0, qj(0), qj(1), 0.0;
  dq << 0.0, -1.35, 0.0, 0.0, 0.0;
  return Plant::pack(q, dq);
}

void set_counters(benchmark::State& state, double simulated_per_iter, const integrators::StepStats& last) {
  const auto it = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(simulated_per_iter * it, benchmark::Counter::kIsRate);
  state.counters["accepted"] = static_cast<double>(last.accepted);
  state.counters["rejected"] = static_cast<double>(last.rejected);
  state.counters["rhs_evals"] = static_cast<double>(last.rhs_evals);
}
}  // namespace

static void landing(benchmark::State& state, sim::ControllerEvaluation evaluation) {
  integrators::AdaptiveOptions opts;
  opts.rtol = 1e-6;
  Loop loop{plant(), landing_controller(), Integrator{opts}, {kTick, evaluation, 1}};
  const auto primed = primed_controller_state(loop.controller(), 0.0, kTick);
  integrators::StepStats last{};
  Fault faults = Fault::none;
  const LoopAllocations allocs;
  for (auto _ : state) {
    loop.reset(0.0, touchdown_state());
    loop.state().controller = primed;
    loop.integrator().reset_stats();
    faults |= loop.run_until(kDuration);
    last = loop.integrator().stats();
    benchmark::DoNotOptimize(loop.state().x);
  }
  allocs.report(state);
  set_counters(state, kDuration, last);
  state.counters["final_q3_rad"] = loop.state().x(4);
  if ((static_cast<unsigned>(faults) & static_cast<unsigned>(Fault::integrator_failure)) != 0u)
    state.SkipWithError("the integrator failed");
}
static void BM_ClosedLoopLanding2s(benchmark::State& state) { landing(state, sim::ControllerEvaluation::continuous); }
BENCHMARK(BM_ClosedLoopLanding2s)->Unit(benchmark::kMillisecond);
// The same with the controller sampled once per tick and held (firmware-style): how much
// of the run is the controller's re-evaluation at every integrator stage.
static void BM_ClosedLoopLanding2sZeroOrderHold(benchmark::State& state) { landing(state, sim::ControllerEvaluation::zero_order_hold); }
BENCHMARK(BM_ClosedLoopLanding2sZeroOrderHold)->Unit(benchmark::kMillisecond);

#ifdef MONOPOD_BENCH_HAVE_SPRINGY_LEG
static void springy_leg(benchmark::State& state, scenarios::SpringyLegIntegrator integrator, int ticks_per_step) {
  scenarios::SpringyLegParams options{};
  options.integrator = integrator;
  options.ticks_per_step = ticks_per_step;
  double simulated = 0.0;
  integrators::StepStats total{};
  bool failed = false;
  const LoopAllocations allocs;  // nonzero: the scenario's loggers are allocated inside the call
  for (auto _ : state) {
    const auto r = scenarios::simulate_springy_leg(options);
    simulated = r.landing.simulated_s + r.tracking_springy.simulated_s + r.tracking_rigid.simulated_s;
    total = {};
    for (const auto* p : {&r.landing, &r.tracking_springy, &r.tracking_rigid}) {
      total.accepted += p->steps.accepted;
      total.rejected += p->steps.rejected;
      total.rhs_evals += p->steps.rhs_evals;
      total.newton_iterations += p->steps.newton_iterations;
      total.jacobian_evals += p->steps.jacobian_evals;
      total.lu_factorizations += p->steps.lu_factorizations;
      failed |= (static_cast<unsigned>(p->faults) & static_cast<unsigned>(Fault::integrator_failure)) != 0u;
    }
    benchmark::DoNotOptimize(r.springy.rows());
  }
  allocs.report(state);
  set_counters(state, simulated, total);
  state.counters["simulated_s"] = simulated;
  state.counters["newton_iterations"] = static_cast<double>(total.newton_iterations);
  state.counters["jacobian_evals"] = static_cast<double>(total.jacobian_evals);
  state.counters["lu_factorizations"] = static_cast<double>(total.lu_factorizations);
  if (failed) state.SkipWithError("an integrator failed in the scenario");
}
// The scenario as configured by default (trapezoidal, a step per tick at most).
static void BM_ScenarioSpringyLeg(benchmark::State& state) {
  springy_leg(state, scenarios::SpringyLegIntegrator::trapezoidal, 1);
}
BENCHMARK(BM_ScenarioSpringyLeg)->Unit(benchmark::kMillisecond)->Iterations(1);
// Steps across up to 16 ticks (ticks_per_step = 16), and both with Dormand-Prince 5(4).
static void BM_ScenarioSpringyLegAcrossTicks(benchmark::State& state) {
  springy_leg(state, scenarios::SpringyLegIntegrator::trapezoidal, 16);
}
BENCHMARK(BM_ScenarioSpringyLegAcrossTicks)->Unit(benchmark::kMillisecond)->Iterations(1);
static void BM_ScenarioSpringyLegDP54(benchmark::State& state) {
  springy_leg(state, scenarios::SpringyLegIntegrator::dormand_prince54, 1);
}
BENCHMARK(BM_ScenarioSpringyLegDP54)->Unit(benchmark::kMillisecond)->Iterations(1);
static void BM_ScenarioSpringyLegDP54AcrossTicks(benchmark::State& state) {
  springy_leg(state, scenarios::SpringyLegIntegrator::dormand_prince54, 16);
}
BENCHMARK(BM_ScenarioSpringyLegDP54AcrossTicks)->Unit(benchmark::kMillisecond)->Iterations(1);
static void BM_ScenarioSpringyLegEsdirk32(benchmark::State& state) {
  springy_leg(state, scenarios::SpringyLegIntegrator::esdirk32, 1);
}
BENCHMARK(BM_ScenarioSpringyLegEsdirk32)->Unit(benchmark::kMillisecond)->Iterations(1);
static void BM_ScenarioSpringyLegEsdirk32AcrossTicks(benchmark::State& state) {
  springy_leg(state, scenarios::SpringyLegIntegrator::esdirk32, 16);
}
BENCHMARK(BM_ScenarioSpringyLegEsdirk32AcrossTicks)->Unit(benchmark::kMillisecond)->Iterations(1);
#endif

}  // namespace monopod::bench
