// BM_ScenarioHosmSpringFailure: the hosm-spring-failure scenario,
// monopod::scenarios::simulate_hosm_spring_failure() of scenarios/hosm_spring_failure/simulation.hpp,
// timed whole: the three spring-force variants (each until the end or until it falls) and
// the rigid-leg tracking run, setup, Tc tables and row buffers included; the logs are not
// written. Counters per run: real_time_factor (simulated s of all runs per wall s),
// simulated_s, accepted and rejected steps, rhs_evals, events. Compare with
// BM_ScenarioSpringyLeg of the same run (bench_scenario.cpp) for the machine's load.
#include <benchmark/benchmark.h>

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

}  // namespace monopod::bench
