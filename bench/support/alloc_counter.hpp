// Heap allocations made inside a benchmark's timed loop, reported per iteration as the
// counter allocs_per_iter. The counting operator new is installed by bench_main.cpp (the
// one TU that includes <monopod/testing/counting_allocator.hpp>); setup outside the loop
// is not counted, so the figure is that of the measured path alone.
#pragma once

#include <benchmark/benchmark.h>

#include <monopod/testing/alloc_guard.hpp>

namespace monopod::bench {

class LoopAllocations {
 public:
  void report(benchmark::State& state) const {
    const auto n = guard_.allocations() + guard_.deallocations();
    state.counters["allocs_per_iter"] =
        benchmark::Counter(static_cast<double>(n) / static_cast<double>(state.iterations()));
  }

 private:
  testing::AllocationGuard guard_;
};

}  // namespace monopod::bench
