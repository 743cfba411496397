// PreviewFilter: closed-form acausal responses, varying Tc, underrun and bad-sample faults.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <utility>

#include <monopod/compose.hpp>
#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/robots/dip/presets.hpp>

using namespace monopod;

namespace {
using PBus = bus<double, sig::qc, sig::qc_rate, sig::qc_ahead, sig::af, sig::preview_status>;

// Drives a PreviewFilter from a command function: output at t, then update.
template <class PF>
struct Driver {
  PF pf;
  std::function<double(double)> qc, rate;
  decltype(as_chain(std::declval<PF>())) chain = as_chain(pf);
  typename decltype(as_chain(std::declval<PF>()))::state s = chain.initial_state();
  PBus b{};

  Driver(PF f, std::function<double(double)> q, std::function<double(double)> r)
      : pf(f), qc(std::move(q)), rate(std::move(r)), chain(as_chain(pf)), s(chain.initial_state()) {}
  void prime(double t0) { std::get<0>(s.blocks) = pf.primed_state(qc, t0); }
  void eval(double t) {
    get<sig::qc>(b) = qc(t);
    get<sig::qc_rate>(b) = rate(t);
    get<sig::qc_ahead>(b) = qc(t + pf.preview_horizon());
    chain.evaluate(s, b, t);
  }
  void tick(double t, double dt) {
    eval(t);
    chain.update(s, b, t, dt);
  }
  Eigen::Vector3d af() const { return get<sig::af>(b); }
  Fault status() const { return get<sig::preview_status>(b); }
};
}  // namespace

TEST_CASE("ramp, constant Tc: output equals the closed-form acausal response of the window") {
  constexpr int N = 400;
  const double h = 2e-3, Tc = 0.25, r = 1.7, span = (N - 1) * h;
  Driver<laws::PreviewFilter<N>> d(laws::PreviewFilter<N>(h, Tc), [=](double t) { return r * t; },
                                   [=](double) { return r; });
  d.prime(0.0);
  for (int k = 0; k < 50; ++k) {
    const double t = k * h;
    for (const double frac : {0.0, 0.3, 1.0}) {
      const double tt = t + frac * h;
      d.eval(tt);
      // Finite window with y = qc at its far end t_e = t + span (exact for a linear input):
      //   y(tt) = r (tt + Tc) - r Tc exp((tt - t_e)/Tc).
      const double y = r * (tt + Tc) - r * Tc * std::exp((tt - (t + span)) / Tc);
      CHECK(d.af()(0) == doctest::Approx(y).epsilon(1e-12));
      CHECK(d.af()(1) == doctest::Approx((y - r * tt) / Tc).epsilon(1e-12));
      CHECK(d.af()(2) == doctest::Approx(((y - r * tt) / Tc - r) / Tc).epsilon(1e-9));
      CHECK(d.status() == Fault::none);
      // Infinite-horizon response r (tt + Tc): within the truncation bound r Tc e^(-span/Tc).
      CHECK(std::abs(d.af()(0) - r * (tt + Tc)) <= r * Tc * std::exp(-(span - h) / Tc) * 1.0001);
    }
    d.tick(t, h);
  }
}

TEST_CASE("step, constant Tc: output equals the closed-form response (sampled and true step)") {
  constexpr int N = 300;
  const double h = 1e-3, Tc = 0.2, ts = 0.25;  // step on a sample: ts = 250 h
  auto step = [=](double t) { return t >= ts - 1e-12 ? 1.0 : 0.0; };
  Driver<laws::PreviewFilter<N>> d(laws::PreviewFilter<N>(h, Tc), step, [](double) { return 0.0; });
  d.prime(0.0);
  for (int k = 0; k < 300; ++k) {
    const double t = k * h;
    d.eval(t);
    // The window sees the step as a ramp from 0 at ts - h to 1 at ts (linear between
    // samples); its exact response: 1 after ts, T (1 - e^(-h/T))/h at ts - h, decaying before.
    double y_pl;
    if (t >= ts - 1e-12) {
      y_pl = 1.0;
    } else if (t >= ts - h - 1e-12) {
      y_pl = 1.0;  // unreachable on the grid except t = ts - h, handled below
      const double e = std::exp(-h / Tc);
      y_pl = Tc * (1 - e) / h;
    } else {
      const double e = std::exp(-h / Tc);
      y_pl = Tc * (1 - e) / h * std::exp(-(ts - h - t) / Tc);
    }
    CHECK(d.af()(0) == doctest::Approx(y_pl).epsilon(1e-12));
    // True step: y = exp(-(ts - t)/Tc) before ts; the sampling shifts it by about h/2.
    const double y_true = t >= ts ? 1.0 : std::exp(-(ts - t) / Tc);
    CHECK(std::abs(d.af()(0) - y_true) <= 0.6 * h / Tc * y_true + 1e-12);
    d.tick(t, h);
  }
}

TEST_CASE("varying Tc: the backward pass matches a fine backward integration of y - Tc(qc) y' = qc") {
  constexpr int N = 1000;
  const double h = 1e-3;
  const laws::TcTable<double, 65> table(-1.0, 1.0, [](double qa) { return 0.25 + 0.04 * qa + 0.01 * qa * qa; });
  auto qc = [](double t) { return 0.8 * std::sin(2.0 * t); };
  auto rate = [](double t) { return 1.6 * std::cos(2.0 * t); };
  const laws::PreviewFilter<N, double, 65> pf(h, table);
  Driver<laws::PreviewFilter<N, double, 65>> d(pf, qc, rate);
  d.prime(0.3);
  d.eval(0.3);
  // Reference: RK4 backwards from the far end with 20 substeps per sample.
  double y = qc(0.3 + (N - 1) * h);
  const int sub = 20;
  const double hs = h / sub;
  auto f = [&](double t, double yy) { return (yy - qc(t)) / table(qc(t)); };
  for (int i = (N - 1) * sub; i > 0; --i) {
    const double t = 0.3 + i * hs;
    const double k1 = f(t, y), k2 = f(t - hs / 2, y - hs / 2 * k1), k3 = f(t - hs / 2, y - hs / 2 * k2),
                 k4 = f(t - hs, y - hs * k3);
    y -= hs / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  CHECK(d.af()(0) == doctest::Approx(y).epsilon(2e-6));
  // Inside one window (one tick, no slide) y, y', y'' are consistent derivatives: compare
  // increments with the trapezoidal rule. (Across a slide the window's far end moves, which
  // changes y by the truncation error e^(-span/Tc), not checked here.)
  const Eigen::Vector3d a0 = d.af();
  d.eval(0.3 + h);
  const Eigen::Vector3d a1 = d.af();
  CHECK(a1(1) - a0(1) == doctest::Approx(0.5 * (a0(2) + a1(2)) * h).epsilon(1e-3));
  CHECK(a1(0) - a0(0) == doctest::Approx(0.5 * (a0(1) + a1(1)) * h).epsilon(1e-5));
}

TEST_CASE("underrun, bad samples and wrong tick lengths raise faults; outputs stay finite") {
  constexpr int N = 50;
  const double h = 1e-3;
  Driver<laws::PreviewFilter<N>> d(laws::PreviewFilter<N>(h, 0.2), [](double t) { return 0.5 * t; },
                                   [](double) { return 0.5; });
  // Not primed: the window fills one sample per tick.
  for (int k = 0; k < N; ++k) {
    d.eval(k * h);
    CHECK(d.status() == Fault::preview_underrun);
    CHECK(d.af()(0) == doctest::Approx(0.5 * k * h));
    CHECK(d.af()(1) == 0.0);
    d.tick(k * h, h);
  }
  d.eval(N * h);
  CHECK(d.status() == Fault::none);
  // Samples w_i = qc(t_N + i h): y = r (t + Tc) - r Tc e^(-(N-1) h / Tc).
  CHECK(d.af()(0) == doctest::Approx(0.5 * (N * h + 0.2) - 0.5 * 0.2 * std::exp(-(N - 1) * h / 0.2)).epsilon(1e-12));

  // A non-finite sample is replaced and flagged while it is inside the window.
  double t = N * h;
  d.qc = [](double tt) { return tt > 0.0505 && tt < 0.1015 ? std::nan("") : 0.5 * tt; };
  int flagged = 0;
  for (int k = 0; k < 3 * N; ++k, t += h) {
    d.eval(t);
    CHECK(std::isfinite(d.af()(0)));
    if (any(d.status())) ++flagged;
    d.tick(t, h);
  }
  CHECK(flagged > N);
  d.eval(t);
  CHECK(d.status() == Fault::none);
  // A tick of the wrong length.
  d.tick(t, 2 * h);
  d.eval(t + 2 * h);
  CHECK(d.status() == Fault::preview_underrun);
  // Non-finite qc now.
  get<sig::qc>(d.b) = std::nan("");
  d.chain.evaluate(d.s, d.b, t);
  CHECK((static_cast<unsigned>(d.status()) & static_cast<unsigned>(Fault::nonfinite_input)) != 0u);
  CHECK(d.af().allFinite());
}

TEST_CASE("parameters are validated") {
  CHECK_THROWS_WITH_AS(laws::PreviewFilter<10>(0.0, 0.2), doctest::Contains("sample_period = 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(laws::PreviewFilter<10>(1e-3, -0.2), doctest::Contains("should be > 0"), std::invalid_argument);
  CHECK_THROWS_AS((laws::TcTable<double, 9>(1.0, 1.0, [](double) { return 0.2; })), std::invalid_argument);
}

TEST_CASE("Tc table from the static balance of the ICRA robot") {
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  const auto table = laws::balanced_tc_table<129>(robot, laws::Angle::relative, -1.5, 1.5);
  const auto bp0 = robots::balance_point(robot, 0.0, robots::Angle::relative);
  CHECK(table(0.0) == doctest::Approx(bp0.Tc).epsilon(1e-12));  // 0 is a node
  for (const double qa : {-1.0087, -0.33, 0.5, 1.1343}) {
    const double exact = robots::balance_point(robot, qa, robots::Angle::relative).Tc;
    CHECK(table(qa) == doctest::Approx(exact).epsilon(1e-6));  // cubic interpolation error, 129 nodes
    MESSAGE("Tc(qa = " << qa << ") = " << exact << " s (table " << table(qa) << ")");
  }
}

TEST_CASE("Command: segments, the preview sample and the ICRA reading") {
  laws::Schedule<double, 8> s(1.0, 0.0);
  s.ramp(4.0, 1.0).hold(0.5).sine(0.5, 1.0, 2);
  const laws::Command<double, 8> c(s, 0.3);
  CHECK(c.at(0.5).q == 0.0);
  CHECK(c.at(1.125).q == doctest::Approx(0.5));
  CHECK(c.at(1.125).rate == doctest::Approx(4.0));
  CHECK(c.at(1.5).q == doctest::Approx(1.0));
  CHECK(c.at(1.5).rate == 0.0);
  CHECK(c.at(1.75 + 0.25).q == doctest::Approx(1.5));  // sine peak a quarter period in
  CHECK(c.at(1.75 + 0.25).accel == doctest::Approx(-0.5 * 4 * std::numbers::pi * std::numbers::pi));
  CHECK(c.at(10.0).q == doctest::Approx(1.0));
  bus<double, sig::qc, sig::qc_rate, sig::qc_accel, sig::qc_ahead> b;
  const auto ch = as_chain(c);
  ch.evaluate(ch.initial_state(), b, 1.0);
  CHECK(get<sig::qc_ahead>(b) == doctest::Approx(c.at(1.3).q));
  CHECK_THROWS_AS(s.ramp(0.0, 1.0), std::invalid_argument);
  const auto paper = laws::icra2021_tracking();
  CHECK(paper.size() == 14);
  const laws::Command<double, 16> pc(paper, 0.0);
  CHECK(pc.at(3.374 + 0.125).q == doctest::Approx(0.5));
  CHECK(paper.q_final() == doctest::Approx(0.0));
  MESSAGE("ICRA tracking sequence: t = 3.374 .. " << paper.t_end() << " s");
}
