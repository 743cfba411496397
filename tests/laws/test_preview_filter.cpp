// PreviewFilter: closed-form acausal responses, varying Tc, underrun and bad-sample faults.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <utility>
#include <vector>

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

// ---- lookahead (PreviewFilter<N, S, M, Ahead>) -------------------------------------------
namespace {
// The ICRA robot's Tc table and tracking command (from 0.5 s), as in the springy-leg scenario.
struct IcraCommand {
  robots::SpringyDip<double> robot{robots::presets::icra2021()};
  laws::TcTable<double, 129> table = laws::balanced_tc_table<129>(robot, laws::Angle::relative, -1.5, 1.5);
  laws::Command<double, 16> cmd{laws::icra2021_tracking(0.5), 0.0};
  std::function<double(double)> qc() const {
    return [this](double t) { return cmd.value(t); };
  }
  std::function<double(double)> rate() const {
    return [this](double t) { return cmd.at(t).rate; };
  }
};
}  // namespace

TEST_CASE("lookahead: the outputs up to L ticks past the front are the advanced window's, to rounding") {
  constexpr int N = 2048, L = 15, K = 4200;  // ticks from 0.2 s: the far end sweeps the whole command
  const double h = 1e-3, t0 = 0.2;
  const IcraCommand c;
  using Ahead = laws::PreviewFilter<N, double, 129, L>;
  Driver<laws::PreviewFilter<N>> plain(laws::PreviewFilter<N>(h, c.table), c.qc(), c.rate());
  Driver<Ahead> ahead(Ahead(h, c.table, L), c.qc(), c.rate());
  CHECK(ahead.pf.preview_horizon() == doctest::Approx((N + L) * h));
  CHECK(ahead.pf.preroll_ticks() == N + L);
  plain.prime(t0);
  ahead.prime(t0);
  // Reference: the plain filter at tick j, evaluated inside its tick at three points.
  constexpr double fracs[] = {0.25, 0.5, 1.0};
  std::vector<std::array<Eigen::Vector3d, 3>> ref(K + L + 1);
  double jump = 0.0, dq_max = 0.0;  // the tick's jump in y, and max |qc(t + h) - qc(t)| at the far end
  for (int j = 0; j <= K + L; ++j) {
    const double tj = t0 + j * h;
    plain.eval(tj);
    if (j > 0) jump = std::max(jump, std::abs(plain.af()(0) - ref[static_cast<std::size_t>(j - 1)][2](0)));
    for (int f = 0; f < 3; ++f) {
      plain.eval(t0 + (j + fracs[f]) * h);
      ref[static_cast<std::size_t>(j)][static_cast<std::size_t>(f)] = plain.af();
    }
    const double far = tj + (N - 1) * h;
    dq_max = std::max(dq_max, std::abs(c.cmd.value(far + h) - c.cmd.value(far)));
    plain.tick(tj, h);
  }
  double worst[3] = {0, 0, 0};
  for (int k = 0; k < K; ++k) {
    for (int m = 0; m <= L; ++m)
      for (int f = 0; f < 3; ++f) {
        ahead.eval(t0 + (k + m + fracs[f]) * h);
        const Eigen::Vector3d d = ahead.af() - ref[static_cast<std::size_t>(k + m)][static_cast<std::size_t>(f)];
        for (int i = 0; i < 3; ++i) worst[i] = std::max(worst[i], std::abs(d(i)));
        CHECK(ahead.status() == Fault::none);
      }
    ahead.tick(t0 + k * h, h);
  }
  // The window's scale is max |qc| = 1 rad; y' and y'' carry 1/Tc and 1/Tc^2 (Tc >= 0.2 s).
  MESSAGE("lookahead vs advanced window, worst |dy|, |dy'|, |dy''|: " << worst[0] << ", " << worst[1] << ", " << worst[2]);
  CHECK(worst[0] <= 1e-12);
  CHECK(worst[1] <= 5e-12);
  CHECK(worst[2] <= 2.5e-11);
  // The jump a tick makes in y (window k's solution to window k + 1's at t_{k+1}): their
  // far-end difference, at most |qc(T + h) - qc(T)|, carried back over N - 2 intervals.
  double tc_max = 0.0;
  for (double qa = -1.0; qa <= 1.0; qa += 1e-3) tc_max = std::max(tc_max, c.table(qa));
  const double bound = std::exp(-(N - 2) * h / tc_max) * dq_max;
  MESSAGE("largest jump of y at a tick: " << jump << " rad (bound exp(-(N-2) h / Tc_max) max|dqc| = " << bound
                                          << ", Tc_max " << tc_max << " s, max |dqc| per tick " << dq_max << " rad)");
  CHECK(jump <= bound * 1.0001 + 1e-15);
}

TEST_CASE("lookahead 0 with room for lookahead is the plain filter bit for bit") {
  constexpr int N = 256;
  const double h = 1e-3;
  const IcraCommand c;
  Driver<laws::PreviewFilter<N>> plain(laws::PreviewFilter<N>(h, c.table), c.qc(), c.rate());
  Driver<laws::PreviewFilter<N, double, 129, 8>> roomy(laws::PreviewFilter<N, double, 129, 8>(h, c.table), c.qc(),
                                                      c.rate());
  CHECK(roomy.pf.preview_horizon() == plain.pf.preview_horizon());
  // Not primed: the warm-up's underrun and the first full window too.
  int differ = 0;
  for (int k = 0; k < 3000; ++k) {
    const double t = 0.3 + k * h;
    for (const double frac : {0.0, 0.5, 1.0, 1.5}) {
      plain.eval(t + frac * h);
      roomy.eval(t + frac * h);
      differ += plain.af() != roomy.af() || plain.status() != roomy.status();
    }
    plain.tick(t, h);
    roomy.tick(t, h);
  }
  CHECK(differ == 0);
  CHECK_THROWS_WITH_AS((laws::PreviewFilter<N, double, 129, 8>(h, c.table, 9)),
                       "lookahead = 9, should be in [0, 8] (ticks, the capacity Ahead)", std::invalid_argument);
}
