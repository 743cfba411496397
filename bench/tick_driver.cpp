// Runs K ticks of one path and nothing else, for instruction counts under callgrind
// (bench/callgrind.sh): the count of a run with K = 0 is the setup, subtracted there.
//   monopod_tick_driver balance K    K controller ticks (as BM_BalanceTick)
//   monopod_tick_driver rk4 K        K closed-loop RK4 steps (as BM_ClosedLoopStepRK4)
//   monopod_tick_driver rk4plant K   the same with a constant torque (BM_ClosedLoopStepRK4PlantOnly)
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <monopod_support/balance_setup.hpp>

using namespace monopod;
using namespace monopod::bench;

namespace {
constexpr int kWindow = 2048;

int balance(long k_max) {
  using Chain = BalanceChain<kWindow>;
  using TickBus = bus_of<double, monopod::detail::concat<signals<sig::q<3>, sig::dq<3>>, Chain::outputs>::type>;
  const Chain chain = make_controller<kWindow>(1e-3);
  auto s = primed_controller_state(chain, 0.0, 1e-3);
  const auto states = near_balance_states(1024, 7);
  TickBus bus{};
  double sum = 0.0;
  for (long k = 0; k < k_max; ++k) {
    const auto& js = states[static_cast<std::size_t>(k % 1024)];
    const double t = static_cast<double>(k) * 1e-3;
    get<sig::q<3>>(bus) = js.q;
    get<sig::dq<3>>(bus) = js.dq;
    chain.evaluate(s, bus, t);
    chain.update(s, bus, t, 1e-3);
    sum += get<sig::tau3>(bus);
  }
  std::printf("%.17g\n", sum);
  return 0;
}

int rk4(long k_max) {
  constexpr double dt = 1e-4;
  sim::ClosedLoop loop{plant(), make_controller<kWindow>(dt), integrators::Rk4<NX>{}, {dt, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, standing_state());
  for (long k = 0; k < k_max; ++k) loop.step();
  std::printf("%.17g\n", loop.state().x(2));
  return 0;
}
int rk4plant(long k_max) {
  constexpr double dt = 1e-4;
  sim::ClosedLoop loop{plant(), as_chain(balanced_torque()), integrators::Rk4<NX>{}, {dt, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, standing_state());
  for (long k = 0; k < k_max; ++k) loop.step();
  std::printf("%.17g\n", loop.state().x(2));
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s balance|rk4|rk4plant K\n", argv[0]);
    return 2;
  }
  const long k = std::atol(argv[2]);
  if (std::strcmp(argv[1], "balance") == 0) return balance(k);
  if (std::strcmp(argv[1], "rk4") == 0) return rk4(k);
  if (std::strcmp(argv[1], "rk4plant") == 0) return rk4plant(k);
  std::fprintf(stderr, "unknown path '%s'\n", argv[1]);
  return 2;
}
