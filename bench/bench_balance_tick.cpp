// BM_BalanceTick: one tick of the composed balance controller on a bus (Command,
// PreviewFilter output + update, ZeroInsertion, BalanceLaw with Y1/Y2/gains, TorqueMap),
// and BM_BalanceTickDynamicBaseline: the same arithmetic without the DSL
// (support/dynamic_baseline.hpp). Both cycle through the same pre-generated near-balance
// joint states and the same 1 kHz tick times, restarting from the same primed window
// every kCycle ticks so that the command sequence repeats.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>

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
    if (k == kCycle) {
      s = primed;
      k = 0;
    }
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
static void BM_BalanceTick(benchmark::State& state) { balance_tick<kWindow>(state); }
static void BM_BalanceTickDynamicBaseline(benchmark::State& state) { baseline_tick<kWindow>(state); }
static void BM_BalanceTickWindow64(benchmark::State& state) { balance_tick<kSmallWindow>(state); }
static void BM_BalanceTickDynamicBaselineWindow64(benchmark::State& state) { baseline_tick<kSmallWindow>(state); }
BENCHMARK(BM_BalanceTick);
BENCHMARK(BM_BalanceTickDynamicBaseline);
BENCHMARK(BM_BalanceTickWindow64);
BENCHMARK(BM_BalanceTickDynamicBaselineWindow64);

}  // namespace monopod::bench
