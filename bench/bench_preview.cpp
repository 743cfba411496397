// BM_PreviewFilterTick<N>: one tick of laws::PreviewFilter alone (output at the tick start,
// then update: one new sample pushed into the O(1) sliding composition), for windows of N
// samples of 1 ms, with the ICRA 2021 command and the Tc(qc) table of the balanced robot.
// Shows the documented cost per tick: a constant, whatever N.
#include <benchmark/benchmark.h>

#include "support/alloc_counter.hpp"
#include <monopod_support/balance_setup.hpp>

namespace monopod::bench {
namespace {
template <int N>
void preview_tick(benchmark::State& state) {
  constexpr double tick = 1e-3;
  const laws::PreviewFilter<N> filter{tick, laws::balanced_tc_table(icra_robot(), robots::Angle::relative, -1.3, 1.3)};
  const laws::Command<double, 16> command{tracking_schedule(), filter.preview_horizon()};
  const auto chain = command | filter;
  auto s = chain.initial_state();
  bus_of<double, typename decltype(chain)::outputs> b;
  chain.prime(s, b, 0.0, tick);  // a full window at t = 0
  const auto start = s;
  double t = 0.0;
  long k = 0;
  const LoopAllocations allocs;
  for (auto _ : state) {
    if (++k == 8192) {  // restart before the command ends
      s = start;
      t = 0.0;
      k = 0;
    }
    chain.evaluate(s, b, t);
    chain.update(s, b, t, tick);
    t += tick;
    benchmark::DoNotOptimize(get<sig::af>(b));
  }
  allocs.report(state);
  state.counters["window"] = N;
}
}  // namespace

static void BM_PreviewFilterTick256(benchmark::State& s) { preview_tick<256>(s); }
static void BM_PreviewFilterTick1024(benchmark::State& s) { preview_tick<1024>(s); }
static void BM_PreviewFilterTick2048(benchmark::State& s) { preview_tick<2048>(s); }
static void BM_PreviewFilterTick4096(benchmark::State& s) { preview_tick<4096>(s); }
static void BM_PreviewFilterTick8192(benchmark::State& s) { preview_tick<8192>(s); }
BENCHMARK(BM_PreviewFilterTick256);
BENCHMARK(BM_PreviewFilterTick1024);
BENCHMARK(BM_PreviewFilterTick2048);
BENCHMARK(BM_PreviewFilterTick4096);
BENCHMARK(BM_PreviewFilterTick8192);
}  // namespace monopod::bench
