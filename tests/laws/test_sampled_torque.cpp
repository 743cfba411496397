// The sampled-controller parts: laws::SampledTorque (the one-tick prediction of an unloaded
// tick) and monopod::Decimated (a preview window at 1 kHz inside a faster loop), and the
// chain they make without allocation.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/compose.hpp>
#include <monopod/decimate.hpp>
#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/laws/balance/sampled_torque.hpp>
#include <monopod/laws/balance/torque_map.hpp>
#include <monopod/laws/balance/zero_insertion.hpp>
#include <monopod/rename.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

namespace {
using TBus = bus<double, sig::tau3_demand, sig::foot_force, sig::tau3>;
}

TEST_CASE("SampledTorque: loaded ticks pass the demand, unloaded ticks step by 1 / (lambda h)") {
  const double h = 1e-3, lambda = 9500.0;
  const laws::SampledTorque<double> st{true, lambda, h};
  CHECK(st.unloaded_step() == doctest::Approx(1.0 / 9.5));
  auto s = st.initial_state();
  TBus b{};
  // First tick, unloaded: no previous torque yet, the demand passes.
  get<sig::tau3_demand>(b) = 2.0;
  get<sig::foot_force>(b) = Eigen::Vector2d(0.0, 0.0);
  st.output(s, b, b, 0.0);
  CHECK(get<sig::tau3>(b) == 2.0);
  st.update(s, b, 0.0, h);
  // Unloaded: tau = 2 + (12 - 2) / 9.5.
  get<sig::tau3_demand>(b) = 12.0;
  st.output(s, b, b, h);
  CHECK(get<sig::tau3>(b) == doctest::Approx(2.0 + 10.0 / 9.5));
  st.update(s, b, h, h);
  // Loaded again: the demand itself.
  get<sig::foot_force>(b) = Eigen::Vector2d(1.0, 20.0);
  get<sig::tau3_demand>(b) = -3.0;
  st.output(s, b, b, 2 * h);
  CHECK(get<sig::tau3>(b) == -3.0);

  // The fast loop it is for: tau_{k+1} = tau* + G (tau_k - tau*), G = 1 - lambda h (-8.5),
  // diverges when held plainly and converges in one tick with the prediction.
  const auto run = [&](const laws::SampledTorque<double>& block) {
    auto ss = block.initial_state();
    TBus bb{};
    get<sig::foot_force>(bb).setZero();
    double tau = 1.0;  // torque applied, tau* = 0
    for (int k = 0; k < 6; ++k) {
      get<sig::tau3_demand>(bb) = k == 0 ? tau : (1.0 - lambda * h) * tau;  // the plant's response
      block.output(ss, bb, bb, k * h);
      block.update(ss, bb, k * h, h);
      tau = get<sig::tau3>(bb);
    }
    return tau;
  };
  CHECK(std::abs(run(laws::SampledTorque<double>{false, lambda, h})) > 1e3);  // (-8.5)^5
  CHECK(std::abs(run(st)) < 1e-12);
  // At 10 kHz, lambda h < 1: plain sampling is stable and the step is 1.
  CHECK(laws::SampledTorque<double>(true, lambda, 1e-4).unloaded_step() == 1.0);

  CHECK_NO_ALLOC(st.output(s, b, b, 3 * h); st.update(s, b, 3 * h, h));
  CHECK_THROWS_WITH_AS(laws::SampledTorque<double>(true, 0.0, h), doctest::Contains("unloaded_rate = 0"),
                       std::invalid_argument);
  CHECK_THROWS_WITH_AS(laws::SampledTorque<double>(true, lambda, -1.0), doctest::Contains("tick = -1"),
                       std::invalid_argument);
}

TEST_CASE("Decimated: a 1 kHz preview filter in a 5 kHz loop gives the 1 kHz filter's outputs") {
  constexpr int N = 256;
  const double h = 1e-3;
  const int K = 5;
  const laws::PreviewFilter<N> pf{h, laws::TcTable<double>::constant(0.25)};
  const laws::Command<double, 8> cmd{laws::Schedule<double, 8>(0.05, 0.0).ramp(2.0, 0.6).hold(0.2).ramp(1.0, 0.0),
                                     pf.preview_horizon()};
  const auto slow = cmd | pf;
  const auto fast = cmd | Decimated<laws::PreviewFilter<N>>{pf, K};
  CHECK(fast.preroll_ticks() == K * N);
  auto ss = slow.initial_state();
  auto sf = fast.initial_state();
  bus_of<double, typename decltype(slow)::outputs> bs{};
  bus_of<double, typename decltype(fast)::outputs> bf{};
  slow.prime(ss, bs, 0.0, h);
  fast.prime(sf, bf, 0.0, h / K);
  double worst = 0.0;
  for (int k = 0; k < 800; ++k) {
    const double t = k * h;
    // The slow filter is evaluated at its tick and inside it (as a continuous runner would);
    // the fast loop evaluates at each of its ticks.
    for (int j = 0; j < K; ++j) {
      const double tj = t + j * h / K;
      slow.evaluate(ss, bs, tj);
      fast.evaluate(sf, bf, tj);
      worst = std::max(worst, (get<sig::af>(bs) - get<sig::af>(bf)).cwiseAbs().maxCoeff());
      CHECK(get<sig::preview_status>(bf) == Fault::none);
      CHECK_NO_ALLOC(fast.update(sf, bf, tj, h / K));
    }
    slow.evaluate(ss, bs, t);  // slow's update reads the tick-start bus
    slow.update(ss, bs, t, h);
  }
  MESSAGE("largest |af| difference: " << worst);
  CHECK(worst <= 1e-12);
  CHECK_THROWS_WITH_AS((Decimated<laws::PreviewFilter<N>>{pf, 0}), doctest::Contains("factor = 0"),
                       std::invalid_argument);
}

TEST_CASE("the sampled chain (decimated preview, law, renamed torque map, SampledTorque) does not allocate") {
  constexpr int N = 512;
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  const laws::BalancePoles<double> poles{-20.0, -20.0, -20.0};
  const int K = 5;
  const double h = 1e-3;
  const laws::PreviewFilter<N> pf{h, laws::balanced_tc_table<129>(robot, laws::Angle::relative, -1.5, 1.5)};
  const auto chain = laws::Command<double, 16>{laws::icra2021_tracking(0.2), pf.preview_horizon()} |
                     Decimated<laws::PreviewFilter<N>>{pf, K} | laws::ZeroInsertion<double>{poles} |
                     laws::BalanceLaw<double, laws::Angle::relative>{robot, poles} |
                     rename<sig::tau3, tag::tau3_demand>(laws::TorqueMap<double>{robot}) |
                     laws::SampledTorque<double>{true, 9500.0, h / K};
  auto s = chain.initial_state();
  bus_of<double, typename detail::concat<signals<sig::q<3>, sig::dq<3>, sig::foot_force>,
                                         typename decltype(chain)::outputs>::type>
      b{};
  chain.prime(s, b, 0.0, h / K);
  get<sig::q<3>>(b) = robots::balance_point(robot, 0.0, laws::Angle::relative).q;
  get<sig::dq<3>>(b).setZero();
  for (int k = 0; k < 4 * K * N; ++k) {
    const double t = k * h / K;
    get<sig::foot_force>(b) = Eigen::Vector2d(0.0, k % 7 == 0 ? 0.0 : 25.0);  // some unloaded ticks
    CHECK_NO_ALLOC(chain.evaluate(s, b, t); chain.update(s, b, t, h / K));
  }
  CHECK(get<sig::preview_status>(b) == Fault::none);
  CHECK(std::isfinite(get<sig::tau3>(b)));
}
