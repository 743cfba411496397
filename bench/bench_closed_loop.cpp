// BM_ClosedLoopStepRK4: one tick of sim::ClosedLoop = one RK4 step of dt = 1e-4 s of
// ContactPlant<SpringyDip> on compliant ground under the full balance controller in
// ControllerEvaluation::continuous (the controller evaluated at each RK4 stage, its preview window
// advanced once per tick), standing near the balanced pose. BM_MuJoCoStepRK4: the same
// loop on MuJoCo's RK4 (support/mujoco_loop.hpp). Both restart from the same state every
// kCycle ticks, so they simulate the same 0.4 s of balancing over and over.
// The *PlantOnly pair repeats both with the controller replaced by a constant hip torque
// (the balanced one), to separate the plant + contact + integrator cost, which is where
// monopod and MuJoCo differ, from the controller cost, which both pay identically.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

#include "support/alloc_counter.hpp"
#include <monopod_support/balance_setup.hpp>
#include <monopod_support/mujoco_loop.hpp>

namespace monopod::bench {

namespace {
constexpr double kDt = 1e-4;   // s: RK4 step = controller tick
constexpr int kWindow = 2048;  // preview samples of kDt
constexpr long kCycle = 4096;  // ticks between restarts

using Chain = BalanceChain<kWindow>;
using Loop = sim::ClosedLoop<Plant, Chain, integrators::Rk4<NX>>;

using HoldChain = decltype(as_chain(ConstantTorque{}));
using HoldLoop = sim::ClosedLoop<Plant, HoldChain, integrators::Rk4<NX>>;
constexpr long kHoldCycle = 1024;  // 0.1 s: the unbalanced robot has barely started to tip

Loop make_loop() {
  Loop loop{plant(), make_controller<kWindow>(kDt), integrators::Rk4<NX>{}, {kDt, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, standing_state());
  loop.state().controller = primed_controller_state(loop.controller(), 0.0, kDt);
  return loop;
}
}  // namespace

// Both loops must simulate the same thing: after 0.1 s from the same start their states
// agree (to what two RK4 implementations of the same equations share: round-off).
void check_mujoco_loop_matches() {
  Loop a = make_loop();
  MujocoLoop<Chain> b(a.controller(), kDt);
  b.install();
  b.reset(0.0, standing_state(), primed_controller_state(a.controller(), 0.0, kDt));
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) {
    a.step();
    b.step();
  }
  const Plant::vector xa = a.state().x, xb = b.state();
  const double diff = (xa - xb).cwiseAbs().maxCoeff();
  std::fprintf(stderr,
               "check: monopod vs MuJoCo RK4 closed loop after %d steps: max |x diff| = %.3g "
               "(foot y %.6g m, u %.3g m, q1 %.6f rad); controller evaluations per MuJoCo step = %.2f\n",
               steps, diff, xa(1), xa(10), xa(2), static_cast<double>(b.evaluations()) / steps);
  if (!(diff <= 1e-6) || !(std::abs(xa(1)) < 1e-2)) fail("the MuJoCo closed loop does not reproduce monopod's: the comparison would be meaningless");
  MujocoLoop<Chain>::uninstall();
}

static void BM_ClosedLoopStepRK4(benchmark::State& state) {
  Loop loop = make_loop();
  const auto start = loop.state();
  long k = 0;
  Fault faults = Fault::none;
  const LoopAllocations allocs;
  for (auto _ : state) {
    if (k++ == kCycle) {
      loop.state() = start;
      k = 1;
    }
    faults |= loop.step();
  }
  allocs.report(state);
  benchmark::DoNotOptimize(loop.state().x);
  if (any(faults)) state.SkipWithError("the closed loop raised a fault");
}
BENCHMARK(BM_ClosedLoopStepRK4);

static void BM_MuJoCoStepRK4(benchmark::State& state) {
  const Chain chain = make_controller<kWindow>(kDt);
  const auto primed = primed_controller_state(chain, 0.0, kDt);
  MujocoLoop<Chain> loop(chain, kDt);
  loop.install();
  loop.reset(0.0, standing_state(), primed);
  long k = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    if (k++ == kCycle) {
      loop.reset(0.0, standing_state(), primed);
      k = 1;
    }
    loop.step();
  }
  allocs.report(state);
  state.counters["controller_evals_per_step"] =
      benchmark::Counter(static_cast<double>(loop.evaluations()) / static_cast<double>(k));
  MujocoLoop<Chain>::uninstall();
}
BENCHMARK(BM_MuJoCoStepRK4);

static void BM_ClosedLoopStepRK4PlantOnly(benchmark::State& state) {
  HoldLoop loop{plant(), as_chain(balanced_torque()), integrators::Rk4<NX>{}, {kDt, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, standing_state());
  const auto start = loop.state();
  long k = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    if (k++ == kHoldCycle) {
      loop.state() = start;
      k = 1;
    }
    loop.step();
  }
  allocs.report(state);
  benchmark::DoNotOptimize(loop.state().x);
}
BENCHMARK(BM_ClosedLoopStepRK4PlantOnly);

static void BM_MuJoCoStepRK4PlantOnly(benchmark::State& state) {
  const HoldChain chain = as_chain(balanced_torque());
  MujocoLoop<HoldChain> loop(chain, kDt);
  loop.install();
  loop.reset(0.0, standing_state(), chain.initial_state());
  long k = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    if (k++ == kHoldCycle) {
      loop.reset(0.0, standing_state(), chain.initial_state());
      k = 1;
    }
    loop.step();
  }
  allocs.report(state);
  MujocoLoop<HoldChain>::uninstall();
}
BENCHMARK(BM_MuJoCoStepRK4PlantOnly);

}  // namespace monopod::bench
