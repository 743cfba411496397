// BM_ScenarioHosmSpringFailure: the hosm-spring-failure scenario,
// monopod::scenarios::simulate_hosm_spring_failure() of scenarios/hosm_spring_failure/simulation.hpp,
// timed whole: the three spring-force variants (each until the end or until it falls) and
// the rigid-leg tracking run, setup, Tc tables and row buffers included; the logs are not
// written. Counters per run: real_time_factor (simulated s of all runs per wall s),
// simulated_s, accepted and rejected steps, rhs_evals, events. Compare with
// BM_ScenarioSpringyLeg of the same run (bench_scenario.cpp) for the machine's load.
#include <benchmark/benchmark.h>

#include <vector>

#include <scenarios/hosm_spring_failure/simulation.hpp>

#include "support/alloc_counter.hpp"

namespace monopod::bench {

static void BM_ScenarioHosmSpringFailure(benchmark::State& state) {
  const scenarios::HosmSpringFailureParams options{};
  double simulated = 0.0;
  long accepted = 0, rejected = 0, rhs = 0, events = 0;
  bool failed = false;
  const LoopAllocations allocs;  // nonzero: the row buffers are reserved inside the call
  for (auto _ : state) {
    const auto r = scenarios::simulate_hosm_spring_failure(options);
    simulated = r.hosm.simulated_s + r.unbroken.simulated_s + r.measured.simulated_s + r.rigid_simulated_s;
    accepted = rejected = rhs = events = 0;
    for (const auto* v : {&r.hosm, &r.unbroken, &r.measured}) {
      accepted += v->steps.accepted;
      rejected += v->steps.rejected;
      rhs += v->steps.rhs_evals;
      events += static_cast<long>(v->events.size());
      failed |= (static_cast<unsigned>(v->faults) & static_cast<unsigned>(Fault::integrator_failure)) != 0u;
    }
    accepted += r.rigid_steps.accepted;
    rejected += r.rigid_steps.rejected;
    rhs += r.rigid_steps.rhs_evals;
    benchmark::DoNotOptimize(r.hosm.rows.data());
  }
  allocs.report(state);
  const auto it = static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(simulated * it, benchmark::Counter::kIsRate);
  state.counters["simulated_s"] = simulated;
  state.counters["accepted"] = static_cast<double>(accepted);
  state.counters["rejected"] = static_cast<double>(rejected);
  state.counters["rhs_evals"] = static_cast<double>(rhs);
  state.counters["events"] = static_cast<double>(events);
  if (failed) state.SkipWithError("an integrator failed in the scenario");
}
BENCHMARK(BM_ScenarioHosmSpringFailure)->Unit(benchmark::kMillisecond)->Iterations(3);


// BM_HosmLandingMapCells/<path>: cells of hosm-landing-map (scenarios/hosm_landing_map),
// each as the map runs it (hosm_map_cell(): both laws, the paper's and the map's default
// landing_law, three variants each, until the horizon): the offsets cx_min, the middle and
// cx_max at each of the seven speeds of the default grid (21 cells). Counter cells_per_cpu_s
// (the map's throughput); per cell: ticks of the runs the map reads (simulated_s / tick),
// accepted and rejected steps, rhs_evals and events, and the same of the settling runs of
// track_start = settled (settle_*), which the map does not read; reused: variants per cell
// whose settling run is the run the map reads; rhs_evals_run: right-hand sides evaluated per
// cell (settling runs, and second runs where run). path 0: every second run
// of track_start = settled is run (HosmRunOptions::reuse_unsettled = false, the old path);
// path 1: a second run that repeats the first is not run (the default); path 2: as 1, and the
// spring-damping law's gain table built once for all cells (HosmRunOptions::spring_mode_gains,
// as hosm-landing-map runs them; its build is outside the timed loop, once per map).
static void BM_HosmLandingMapCells(benchmark::State& state) {
  const scenarios::HosmLandingMapParams p{};
  scenarios::HosmRunOptions ro;
  ro.reuse_unsettled = state.range(0) != 0;
  const laws::SpringModeGainTable gains = scenarios::hosm_spring_mode_gains(p.base);
  if (state.range(0) == 2) ro.spring_mode_gains = &gains;
  std::vector<scenarios::HosmSpringFailureParams> cells;
  for (int j = 0; j < p.speed_steps; ++j)
    for (int i : {0, p.cx_steps / 2, p.cx_steps - 1})
      for (auto law : {scenarios::HosmLandingLaw::paper, p.landing_law})
        cells.push_back(scenarios::hosm_map_cell(p, i, j, law));
  double ticks = 0, accepted = 0, rejected = 0, rhs = 0, events = 0, reused = 0;
  double s_ticks = 0, s_accepted = 0, s_rejected = 0, s_rhs = 0, rhs_run = 0;
  long up = 0;
  for (auto _ : state) {
    ticks = accepted = rejected = rhs = events = reused = s_ticks = s_accepted = s_rejected = s_rhs = rhs_run = 0;
    up = 0;
    for (const auto& o : cells) {
      const auto r = scenarios::simulate_hosm_spring_failure(o, ro);
      for (const auto* v : {&r.hosm, &r.unbroken, &r.measured}) {
        ticks += v->simulated_s / o.tick;
        accepted += static_cast<double>(v->steps.accepted);
        rejected += static_cast<double>(v->steps.rejected);
        rhs += static_cast<double>(v->steps.rhs_evals);
        events += static_cast<double>(v->events.size());
        s_ticks += v->settle_simulated_s / o.tick;
        s_accepted += static_cast<double>(v->settle_steps.accepted);
        s_rejected += static_cast<double>(v->settle_steps.rejected);
        s_rhs += static_cast<double>(v->settle_steps.rhs_evals);
        reused += v->reused_settling_run ? 1 : 0;
        rhs_run += static_cast<double>(v->settle_steps.rhs_evals + (v->reused_settling_run ? 0 : v->steps.rhs_evals));
        up += scenarios::hosm_map_up(*v, p.horizon) ? 1 : 0;
      }
    }
    benchmark::DoNotOptimize(up);
  }
  const double n = static_cast<double>(cells.size()) / 2.0;  // a cell: both laws
  const auto it = static_cast<double>(state.iterations());
  state.counters["cells_per_cpu_s"] = benchmark::Counter(n * it, benchmark::Counter::kIsRate);
  state.counters["variants_up"] = static_cast<double>(up);
  state.counters["ticks"] = ticks / n;
  state.counters["accepted"] = accepted / n;
  state.counters["rejected"] = rejected / n;
  state.counters["rhs_evals"] = rhs / n;
  state.counters["events"] = events / n;
  state.counters["settle_ticks"] = s_ticks / n;
  state.counters["settle_accepted"] = s_accepted / n;
  state.counters["settle_rejected"] = s_rejected / n;
  state.counters["settle_rhs_evals"] = s_rhs / n;
  state.counters["reused"] = reused / n;
  state.counters["rhs_evals_run"] = rhs_run / n;
}
BENCHMARK(BM_HosmLandingMapCells)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace monopod::bench
