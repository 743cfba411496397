// monopod_bench entry point: refuses non-release builds, installs the counting allocator
// (this is the one TU that includes it), runs the startup equivalence checks, and defaults
// to the measurement method of bench/README.md.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <monopod/testing/counting_allocator.hpp>

namespace monopod::bench {
void check_baseline_matches();    // bench_balance_tick.cpp
void check_mujoco_loop_matches(); // bench_closed_loop.cpp
}  // namespace monopod::bench

int main(int argc, char** argv) {
#ifndef NDEBUG
  std::fprintf(stderr,
               "monopod_bench: built without NDEBUG (a Debug build): Eigen's assertions and an\n"
               "unoptimised build would make every figure meaningless. Configure with\n"
               "-DCMAKE_BUILD_TYPE=Release (bench/run_benchmarks.sh does) and rebuild.\n");
  (void)argc;
  (void)argv;
  return 1;
#else
  // Defaults first, so that any flag the user passes overrides them.
  std::vector<char*> args{argv[0]};
  std::string reps = "--benchmark_repetitions=10", interleave = "--benchmark_enable_random_interleaving=true",
              aggregates = "--benchmark_report_aggregates_only=true";
  args.push_back(reps.data());
  args.push_back(interleave.data());
  args.push_back(aggregates.data());
  bool skip_checks = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--skip_checks") == 0) {
      skip_checks = true;
      continue;
    }
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  if (!skip_checks) {
    monopod::bench::check_baseline_matches();
    monopod::bench::check_mujoco_loop_matches();
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
#endif
}
