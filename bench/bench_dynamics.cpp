// BM_SpringyDipDynamics: H and C of the floating-base springy robot, through
// mass_matrix_and_bias(q, dq) (one trigonometry for both, as a caller needing both uses it);
// BM_MuJoCoForward: mj_forward on the same model (MuJoCo's contact disabled), which is
// where MuJoCo forms the same H (qM) and C (qfrc_bias). Both cycle through the same 1024
// random states. mj_forward does more than H and C (it also factorises qM and solves for
// qacc), so this ratio favours MuJoCo slightly less than a pure H, C comparison would
// favour monopod; MuJoCo has no public call that stops after qfrc_bias.
// BM_SpringyDipForwardDynamics: the same work as mj_forward (H, C, the solve for ddq).
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include "support/alloc_counter.hpp"
#include <monopod_support/balance_setup.hpp>
#include <monopod_support/springy_dip_mjcf.hpp>

namespace monopod::bench {

namespace {
constexpr int kStates = 1024;
const std::vector<FloatingState>& states() {
  static const auto s = random_floating_states(kStates, 11);
  return s;
}
}  // namespace

static void BM_SpringyDipDynamics(benchmark::State& state) {
  const Robot& robot = icra_robot();
  const auto& xs = states();
  std::size_t i = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    const auto& s = xs[i];
    i = (i + 1) & (kStates - 1);
    auto HC = robot.mass_matrix_and_bias(s.q, s.dq);
    benchmark::DoNotOptimize(HC.H);
    benchmark::DoNotOptimize(HC.C);
  }
  allocs.report(state);
}
BENCHMARK(BM_SpringyDipDynamics);

// The forward dynamics, as mj_forward computes it: H and C from one trigonometry, the
// spring, and the solve for ddq (mj_forward: qM, qfrc_bias, the factorisation of qM and
// qacc). Zero torque and ground force: the cost does not depend on them.
static void BM_SpringyDipForwardDynamics(benchmark::State& state) {
  const Robot& robot = icra_robot();
  const auto& xs = states();
  const Eigen::Vector2d no_force = Eigen::Vector2d::Zero();
  std::size_t i = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    const auto& s = xs[i];
    i = (i + 1) & (kStates - 1);
    auto ddq = robot.forward_dynamics(s.q, s.dq, 0.0, no_force);
    benchmark::DoNotOptimize(ddq);
  }
  allocs.report(state);
}
BENCHMARK(BM_SpringyDipForwardDynamics);

static void BM_MuJoCoForward(benchmark::State& state) {
  std::string err;
  const auto m = testing::load_mjcf(testing::springy_dip_mjcf(icra_robot().params()), err);
  if (!m) fail(("MuJoCo refused the model: " + err).c_str());
  const testing::MjDataPtr d(mj_makeData(m.get()));
  const auto& xs = states();
  std::size_t i = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    const auto& s = xs[i];
    i = (i + 1) & (kStates - 1);
    for (int j = 0; j < 5; ++j) {
      d->qpos[j] = s.q(j);
      d->qvel[j] = s.dq(j);
    }
    mj_forward(m.get(), d.get());
    benchmark::DoNotOptimize(d->qM[0]);
    benchmark::DoNotOptimize(d->qfrc_bias[0]);
    benchmark::ClobberMemory();
  }
  allocs.report(state);
}
BENCHMARK(BM_MuJoCoForward);

}  // namespace monopod::bench
