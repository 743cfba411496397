// The linear plant of Fig. 2 (constant Y1, Y2) under zeros + AF + law: qa = qc / (1 - s/l1).
//
// This is the SEED-NOTES erratum of eq. (20): the lag pole is lambda1 (the bandwidth pole),
// not lambda4. The preview window spans 16 Tc (the truncation error is e^-16 = 1e-7 of the
// filter's lead), and the command's corners fall on samples, so the only errors left are
// RK4's (h = 1 ms) and the window's linear interpolation between samples.
// The simulation starts at rest at t = 0 and the command moves only after 4.5 s = 17.5 Tc:
// the acausal response reaches back in time (qa leans before the command moves), and a
// command starting earlier would find the plant at rest while u(0) != 0 (y(0) ~ e^(-t0/Tc)),
// a start-up transient that is not part of the lag response.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include <monopod/compose.hpp>
#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/laws/balance/zero_insertion.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "laws_test_support.hpp"

using namespace monopod;

namespace {
constexpr int N = 4001;
constexpr double h = 1e-3;

struct Result {
  double max_err;      // max |qa - q_t|
  double max_lag_gap;  // max |q_t - qc| (how far the lag is from the command: the test's scale)
  double max_err_l4;   // max |qa - lag with lambda4|, the printed eq. (20)
};

// Simulates x = (L, L', L'', qa, q_t, q_t4): q_t' = l1 (q_t - qc) is the theoretical lag,
// q_t4' = l4 (q_t4 - qc) the printed eq. (20).
template <class CommandAt>
Result simulate(const CommandAt& cmd, double Y1, double Y2, double l1, double l2, double l3, double t_end) {
  const double Tc = std::sqrt(-Y2 / Y1);
  const auto gains = laws::balance_gains(laws::characteristic_coefficients(l1, l2, l3, -1.0 / Tc), Y1, Y2);
  const auto chain = laws::PreviewFilter<N>(h, Tc) | laws::ZeroInsertion<double>(l2, l3);
  auto s = chain.initial_state();
  const laws::PreviewFilter<N>& pf = chain.block<0>();
  std::get<0>(s.blocks) = pf.primed_state([&](double t) { return cmd(t).q; }, 0.0);
  bus<double, sig::qc, sig::qc_rate, sig::qc_ahead, sig::af, sig::preview_status, sig::u, sig::zeros_status> b{};

  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  Result r{0.0, 0.0, 0.0};
  const int steps = static_cast<int>(std::lround(t_end / h));
  for (int k = 0; k < steps; ++k) {
    const double tk = k * h;
    // Command evaluated inside [tk, tk + h] only (one-sided at the corners, which sit on
    // the grid), so RK4 sees a smooth input within each step.
    auto rhs = [&](double t, const Eigen::Matrix<double, 6, 1>& xx, Eigen::Matrix<double, 6, 1>& dx) {
      const double tc = std::clamp(t, tk + 1e-9, tk + h - 1e-9);
      const auto c = cmd(tc);
      get<sig::qc>(b) = c.q;
      get<sig::qc_rate>(b) = c.rate;
      chain.evaluate(s, b, t);
      const double u = get<sig::u>(b);
      dx(0) = xx(1);
      dx(1) = xx(2);
      dx(2) = laws::balance_lddd(gains, xx(0), xx(1), xx(2), xx(3), u);
      dx(3) = Y1 * xx(0) + Y2 * xx(2);
      dx(4) = l1 * (xx(4) - c.q);
      dx(5) = (-1.0 / Tc) * (xx(5) - c.q);
    };
    laws_test::rk4_step<6>(rhs, tk, x, h);
    REQUIRE(get<sig::preview_status>(b) == Fault::none);
    get<sig::qc_ahead>(b) = cmd(tk + pf.preview_horizon()).q;
    chain.update(s, b, tk, h);
    r.max_err = std::max(r.max_err, std::abs(x(3) - x(4)));
    r.max_lag_gap = std::max(r.max_lag_gap, std::abs(x(4) - cmd(tk + h).q));
    r.max_err_l4 = std::max(r.max_err_l4, std::abs(x(3) - x(5)));
  }
  return r;
}

robots::BalancePoint<double> icra_balance() {
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  return robots::balance_point(robot, 0.0, robots::Angle::relative);
}

struct SmoothStep {
  double t0, T, A;
  laws::Command<>::Value operator()(double t) const {
    const double x = std::clamp((t - t0) / T, 0.0, 1.0);
    const double q = A * x * x * x * (10 - 15 * x + 6 * x * x);
    const double dq = (t > t0 && t < t0 + T) ? A * 30 * x * x * (1 - x) * (1 - x) / T : 0.0;
    return {q, dq, 0.0};
  }
};
}  // namespace

TEST_CASE("linear plant, smooth command: qa follows 1/(1 - s/l1) to 1e-6 (eq. 20 with l1)") {
  const auto bp = icra_balance();
  REQUIRE(N * h > 15 * bp.Tc);  // window of ~16 Tc
  const SmoothStep cmd{4.5, 2.0, 0.5};
  const Result r = simulate(cmd, bp.Y1, bp.Y2, -10.0, -20.0, -20.0, 8.0);
  MESSAGE("Tc = " << bp.Tc << " s, max |qa - q_t| = " << r.max_err << " rad, max |q_t - qc| = " << r.max_lag_gap);
  CHECK(r.max_err < 1e-6);
  CHECK(r.max_lag_gap > 0.01);  // the lag is visible, so the test can tell l1 from l4
  MESSAGE("max |qa - lag(l4)| = " << r.max_err_l4 << " rad (printed eq. 20)");
  CHECK(r.max_err_l4 > 1e3 * r.max_err);
}

TEST_CASE("linear plant, the paper's ramps (4, 2, 1 rad/s) with poles -20 x3: qa = lag(qc) to 1e-6") {
  // Zeros applied after the filter: no qc'' impulses are needed at the ramp corners.
  const auto bp = icra_balance();
  laws::Schedule<double, 16> sch(4.5, 0.0);
  sch.ramp(4.0, 1.0).hold(0.5).ramp(4.0, 0.0).hold(0.5).ramp(4.0, 1.0).ramp(4.0, -1.0).hold(0.5);
  sch.ramp(2.0, 1.0).ramp(1.0, 0.0);
  const laws::Command<double, 16> c(sch, 0.0);
  const Result r = simulate([&](double t) { return c.at(t); }, bp.Y1, bp.Y2, -20.0, -20.0, -20.0, sch.t_end() + 1.5);
  MESSAGE("ramps: max |qa - q_t| = " << r.max_err << " rad, max |q_t - qc| = " << r.max_lag_gap
                                     << ", max |qa - lag(l4)| = " << r.max_err_l4);
  CHECK(r.max_err < 1e-6);
  CHECK(r.max_lag_gap > 0.1);
}
