// BM_FrankStepPlanner: FRANK's step-length planner (laws/frank_step_planner.hpp, Section V)
// on every take-off of the frank-step-length scenario's default run: the scenario is run
// once (untimed) to record each planning state and its reference step; each iteration then
// plans from every one of those states in turn and times each call (steady_clock). Counters:
// median_us and max_us over all timed calls of all iterations, calls, evaluations_max.
// BM_FrankStepPrediction is one prediction (stance + impacts + flight) from the first state,
// the unit a planner call is made of (a call is about grid + Nelder-Mead predictions).
// Both run twice: full_model:1 with the stance rows from the model's 6x6 H and C (the
// baseline), full_model:0 with the closed-form rows the planner uses.
#include <algorithm>
#include <chrono>
#include <vector>

#include <benchmark/benchmark.h>

#include <monopod/scenarios/frank_step_length.hpp>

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

// state.range(0) = 1: the stance rows from the model's 6x6 H and C (the reference path,
// FrankStepPredictor::with_full_model_stance), 0: the closed-form rows the planner uses.
laws::FrankStepPredictor bench_predictor(const scenarios::FrankStepLengthParams& o, bool full_model) {
  const auto pred = scenarios::frank_step_detail::predictor(o);
  return full_model ? pred.with_full_model_stance() : pred;
}

static void BM_FrankStepPlanner(benchmark::State& state) {
  const auto& rec = recorded();
  const laws::FrankStepPlanner planner{bench_predictor(rec.o, state.range(0) != 0)};
  std::vector<double> us;
  us.reserve(rec.plans.size() * 64);
  int ev = 0;
  for (auto _ : state) {
    for (const auto& p : rec.plans) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto res = planner.plan(p.q, p.v, p.S_ref);
      const auto t1 = std::chrono::steady_clock::now();
      benchmark::DoNotOptimize(res);
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
      ev = std::max(ev, res.evaluations);
    }
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["median_us"] = us[us.size() / 2];
    state.counters["max_us"] = us.back();
  }
  state.counters["calls"] = static_cast<double>(us.size());
  state.counters["evaluations_max"] = ev;
}
BENCHMARK(BM_FrankStepPlanner)->ArgName("full_model")->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(5);

static void BM_FrankStepPrediction(benchmark::State& state) {
  const auto& rec = recorded();
  const auto pred = bench_predictor(rec.o, state.range(0) != 0);
  const auto& p = rec.plans.front();
  const auto td = pred.flight(p.q, p.v, pred.touchdown_angle(p.q, p.v));
  const laws::SlipPlan plan = p.result.plan;
  for (auto _ : state) benchmark::DoNotOptimize(pred.predict(td, plan));
}
BENCHMARK(BM_FrankStepPrediction)->ArgName("full_model")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace monopod::bench
