// BM_BalanceTick: one tick of the composed balance controller on a bus (Command,
// PreviewFilter output + update, ZeroInsertion, BalanceLaw with Y1/Y2/gains, TorqueMap),
// and BM_BalanceTickDynamicBaseline: the same arithmetic without the DSL
// (support/dynamic_baseline.hpp). Both cycle through the same pre-generated near-balance
// joint states and the same 1 kHz tick times, restarting from the same primed window
// every kCycle ticks so that the command sequence repeats.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "support/alloc_counter.hpp"
#include <monopod_support/balance_setup.hpp>
#include "support/dynamic_baseline.hpp"

namespace monopod::bench {

namespace {
constexpr int kWindow = 2048;    // 2.048 s of preview at 1 kHz: ~8 Tc
constexpr int kSmallWindow = 64; // exposes the per-tick cost outside the preview sweep
constexpr double kTick = 1e-3;   // s
constexpr int kStates = 1024;
constexpr long kCycle = 8192;    // ticks before the command sequence restarts (8.2 s)

const std::vector<JointState>& states() {
  static const auto s = near_balance_states(kStates, 7);
  return s;
}

template <int W>
struct DslTick {
  using Chain = BalanceChain<W>;
  using TickBus =
      bus_of<double, typename monopod::detail::concat<signals<sig::q<3>, sig::dq<3>>, typename Chain::outputs>::type>;
  Chain chain = make_controller<W>(kTick);
  typename Chain::state primed = primed_controller_state(chain, 0.0, kTick);
  typename Chain::state s = primed;
  TickBus bus{};
  long k = 0;

  double tick() {
    if (k == kCycle) restart();
    return tick_within_cycle();
  }
  void restart() {
    s = primed;
    k = 0;
  }
  double tick_within_cycle() {
    const auto& js = states()[static_cast<std::size_t>(k % kStates)];
    const double t = static_cast<double>(k) * kTick;
    get<sig::q<3>>(bus) = js.q;
    get<sig::dq<3>>(bus) = js.dq;
    chain.evaluate(s, bus, t);
    chain.update(s, bus, t, kTick);
    ++k;
    return get<sig::tau3>(bus);
  }
};

template <int W>
struct BaselineTick {
  baseline::DynamicBalanceController c;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(3), dq = Eigen::VectorXd::Zero(3);
  long k = 0;

  static baseline::DynamicBalanceController make() {
    const auto bp = robots::balance_point(icra_robot(), 0.0, Angle::relative);
    baseline::DynamicBalanceController c(icra_robot().params(), tc_table(),
                                         laws::Command<>(tracking_schedule(), kTick * W), W, kTick,
                                         poles().lambda1, poles().lambda2, poles().lambda3);
    c.set_held(bp.Y1, bp.Y2, bp.Tc);
    c.prime(0.0);
    return c;
  }
  BaselineTick() : c(make()) {}

  double tick() {
    if (k == kCycle) {
      c.prime(0.0);  // restores the same window as DslTick's primed state
      k = 0;
    }
    const auto& js = states()[static_cast<std::size_t>(k % kStates)];
    const double t = static_cast<double>(k) * kTick;
    q = js.q;
    dq = js.dq;
    ++k;
    return c.tick(t, q, dq);
  }
};
}  // namespace

// Held Y1/Y2 are restored on DslTick's restart but not on the baseline's; they only matter
// in a singular configuration, which these near-balance states never reach (checked below).
template <int W>
void check_baseline_matches_for() {
  DslTick<W> a;
  BaselineTick<W> b;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const double ta = a.tick(), tb = b.tick();
    const double diff = std::abs(ta - tb);
    worst = std::max(worst, diff);
    if (!(diff <= 1e-9) || any(get<sig::law_status>(a.bus)) || any(get<sig::torque_status>(a.bus)) ||
        any(get<sig::preview_status>(a.bus))) {
      std::fprintf(stderr, "tick %d: DSL tau3 = %.17g, baseline tau3 = %.17g, law/torque/preview status %u/%u/%u\n",
                   i, ta, tb, static_cast<unsigned>(get<sig::law_status>(a.bus)),
                   static_cast<unsigned>(get<sig::torque_status>(a.bus)),
                   static_cast<unsigned>(get<sig::preview_status>(a.bus)));
      fail("the dynamic baseline does not reproduce the DSL controller's tau3 to 1e-9: the comparison would be "
           "meaningless");
    }
  }
  std::fprintf(stderr, "check: window %d: baseline tau3 == DSL tau3 over 3000 ticks, worst |diff| = %.3g N m\n", W,
               worst);
}
void check_baseline_matches() {
  check_baseline_matches_for<kWindow>();
  check_baseline_matches_for<kSmallWindow>();
}

template <int W>
static void balance_tick(benchmark::State& state) {
  DslTick<W> t;
  const LoopAllocations allocs;
  for (auto _ : state) benchmark::DoNotOptimize(t.tick());
  allocs.report(state);
}
template <int W>
static void baseline_tick(benchmark::State& state) {
  BaselineTick<W> t;
  const LoopAllocations allocs;
  for (auto _ : state) benchmark::DoNotOptimize(t.tick());
  allocs.report(state);
}
// Each tick timed alone (steady_clock around evaluate + update; the restart every kCycle
// ticks, a copy of the primed state, is outside the timed interval), 1e6 ticks per
// iteration. Counters: the median, the 99.99th percentile and the worst of the 1e6 ticks,
// worst_over_median, and worst_position_ns: for each position in the kCycle-tick cycle (the
// command and the window's block phase repeat with it) the fastest of its ~122 repetitions,
// then the slowest position. A cost that some tick always pays (an O(N) flip at a block
// boundary, say) shows in worst_position_ns; an interrupt or a preemption of this shared
// machine, which lands on a random tick, shows only in the raw worst.
template <int W>
static void balance_tick_worst(benchmark::State& state) {
  constexpr long kTicks = 1'000'000;
  DslTick<W> t;
  std::vector<double> ns(static_cast<std::size_t>(kTicks)), sorted(ns.size()),
      best(static_cast<std::size_t>(kCycle));
  const LoopAllocations allocs;
  using clock = std::chrono::steady_clock;
  for (auto _ : state) {
    t.restart();
    for (long i = 0; i < kTicks; ++i) {
      if (t.k == kCycle) t.restart();
      const auto a = clock::now();
      benchmark::DoNotOptimize(t.tick_within_cycle());
      const auto b = clock::now();
      ns[static_cast<std::size_t>(i)] = std::chrono::duration<double, std::nano>(b - a).count();
    }
  }
  allocs.report(state);
  std::copy(ns.begin(), ns.end(), sorted.begin());
  std::sort(sorted.begin(), sorted.end());
  std::fill(best.begin(), best.end(), 1e300);
  for (long i = 0; i < kTicks; ++i) {
    auto& b = best[static_cast<std::size_t>(i % kCycle)];
    b = std::min(b, ns[static_cast<std::size_t>(i)]);
  }
  const double median = sorted[sorted.size() / 2], worst = sorted.back();
  state.counters["tick_median_ns"] = median;
  state.counters["tick_p9999_ns"] = sorted[static_cast<std::size_t>(0.9999 * static_cast<double>(sorted.size()))];
  state.counters["tick_worst_ns"] = worst;
  state.counters["worst_over_median"] = worst / median;
  state.counters["worst_position_ns"] = *std::max_element(best.begin(), best.end());
  state.counters["worst_position_over_median"] = *std::max_element(best.begin(), best.end()) / median;
  state.counters["window"] = W;
}

static void BM_BalanceTick(benchmark::State& state) { balance_tick<kWindow>(state); }
static void BM_BalanceTickDynamicBaseline(benchmark::State& state) { baseline_tick<kWindow>(state); }
static void BM_BalanceTickWindow64(benchmark::State& state) { balance_tick<kSmallWindow>(state); }
static void BM_BalanceTickDynamicBaselineWindow64(benchmark::State& state) { baseline_tick<kSmallWindow>(state); }
BENCHMARK(BM_BalanceTick);
BENCHMARK(BM_BalanceTickDynamicBaseline);
BENCHMARK(BM_BalanceTickWindow64);
BENCHMARK(BM_BalanceTickDynamicBaselineWindow64);
// The preview's cost against its window: O(1) means these agree (BM_BalanceTick is 2048).
static void BM_BalanceTickWindow256(benchmark::State& state) { balance_tick<256>(state); }
static void BM_BalanceTickWindow1024(benchmark::State& state) { balance_tick<1024>(state); }
static void BM_BalanceTickWindow4096(benchmark::State& state) { balance_tick<4096>(state); }
static void BM_BalanceTickWindow8192(benchmark::State& state) { balance_tick<8192>(state); }
BENCHMARK(BM_BalanceTickWindow256);
BENCHMARK(BM_BalanceTickWindow1024);
BENCHMARK(BM_BalanceTickWindow4096);
BENCHMARK(BM_BalanceTickWindow8192);
static void BM_BalanceTickWorstOf1e6(benchmark::State& state) { balance_tick_worst<kWindow>(state); }
static void BM_BalanceTickWorstOf1e6Window8192(benchmark::State& state) { balance_tick_worst<8192>(state); }
BENCHMARK(BM_BalanceTickWorstOf1e6)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BalanceTickWorstOf1e6Window8192)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace monopod::bench
