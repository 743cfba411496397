// BM_FrankStepPlanner: FRANK's step-length planner (laws/frank/step_planner/planner.hpp, Section V)
// on every take-off of the frank-step-length scenario's default run: the scenario is run
// once (untimed) to record each planning state and its reference step; each iteration then
// plans from every one of those states in turn and times each call. Counters: median_us and
// max_us over all timed calls of all iterations (wall, steady_clock), cpu_median_us and
// cpu_max_us (the calling thread's CPU time: the call's own work, without preemption),
// calls, evaluations_max.
// BM_FrankStepPrediction is one prediction (stance + impacts + flight) from the first state,
// the unit a planner call is made of (a call is about grid + Nelder-Mead predictions).
// Both run twice: reference:1 on the predictor's reference paths (the stance rows from the
// model's 6x6 H and C, the take-off time by bisection: the computation before the closed
// form; FrankStepPredictor::with_reference_paths), reference:0 on the paths the planner uses.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include <benchmark/benchmark.h>

#include <scenarios/frank_step_length/simulation.hpp>

namespace monopod::bench {

namespace {
struct Recorded {
  std::vector<scenarios::frank_step_detail::PlanRow> plans;
  scenarios::FrankStepLengthParams o;
};
const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded x;
    x.o.raibert_variant = false;
    x.plans = scenarios::frank_step_detail::run_planned(x.o).plans;
    return x;
  }();
  return r;
}
}  // namespace

// state.range(0) = 1: the reference paths, 0: the planner's.
static laws::FrankStepPredictor bench_predictor(const scenarios::FrankStepLengthParams& o, bool reference) {
  const auto pred = scenarios::frank_step_detail::predictor(o);
  return reference ? pred.with_reference_paths() : pred;
}

// This thread's CPU time [us] (laws::thread_cpu_ns, what the planner block reports): a call's
// own work, without the time other processes take the core for (the wall time includes it).
static double thread_cpu_us() { return 1e-3 * static_cast<double>(laws::thread_cpu_ns()); }

static void BM_FrankStepPlanner(benchmark::State& state) {
  const auto& rec = recorded();
  const laws::FrankStepPlanner planner{bench_predictor(rec.o, state.range(0) != 0)};
  std::vector<double> us, cpu;
  us.reserve(rec.plans.size() * 64);
  cpu.reserve(rec.plans.size() * 64);
  int ev = 0;
  for (auto _ : state) {
    for (const auto& p : rec.plans) {
      const double c0 = thread_cpu_us();
      const auto t0 = std::chrono::steady_clock::now();
      const auto res = planner.plan(p.q, p.v, p.S_ref);
      const auto t1 = std::chrono::steady_clock::now();
      const double c1 = thread_cpu_us();
      benchmark::DoNotOptimize(res);
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      cpu.push_back(c1 - c0);
      ev = std::max(ev, res.evaluations);
    }
  }
  std::sort(us.begin(), us.end());
  std::sort(cpu.begin(), cpu.end());
  if (!us.empty()) {
    state.counters["median_us"] = us[us.size() / 2];
    state.counters["max_us"] = us.back();
    state.counters["cpu_median_us"] = cpu[cpu.size() / 2];
    state.counters["cpu_max_us"] = cpu.back();
  }
  state.counters["calls"] = static_cast<double>(us.size());
  state.counters["evaluations_max"] = ev;
}
BENCHMARK(BM_FrankStepPlanner)->ArgName("reference")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(5);

static void BM_FrankStepPrediction(benchmark::State& state) {
  const auto& rec = recorded();
  const auto pred = bench_predictor(rec.o, state.range(0) != 0);
  const auto& p = rec.plans.front();
  const auto td = pred.flight(p.q, p.v, pred.touchdown_angle(p.q, p.v));
  const laws::SlipPlan plan = p.result.plan;
  for (auto _ : state) benchmark::DoNotOptimize(pred.predict(td, plan));
}
BENCHMARK(BM_FrankStepPrediction)->ArgName("reference")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace monopod::bench
