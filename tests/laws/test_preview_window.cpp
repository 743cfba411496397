// The preview filter's O(1) sliding composition (laws/balance/affine_window.hpp) against the O(N)
// backward sweep it replaced, kept here as the reference: written from the documented
// equations of laws/balance/preview_filter.hpp (the exact interval step, y' and y''), from the
// window's samples alone. "To 1e-12 relative" is measured against the window's scale
// (max |w|, over Tc for y', over Tc^2 for y''), not the value itself: y, y' and y'' pass
// through 0 whenever the command does, where any reassociation of the same sum differs from
// the sweep by rounding of the window's terms (about 1e-15 of max |w|; the plain relative
// error of y near a zero crossing of the busy command below reached 7e-12).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <monopod/laws/balance/affine_window.hpp>
#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

namespace {
using PBus = bus<double, sig::qc, sig::qc_rate, sig::qc_ahead, sig::af, sig::preview_status>;

template <int W>
void check_window_against_brute_force(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> e(0.90, 1.0), g(-1.0, 1.0);
  std::vector<laws::AffineMap<double>> pushed;
  laws::AffineWindow<double, W> win{};
  double worst = 0.0;
  for (int k = 0; k < 10 * W + 7; ++k) {
    pushed.push_back({e(rng), g(rng)});
    win.push(pushed.back(), [&](int d) {
      const int i = static_cast<int>(pushed.size()) - 1 - d;
      return i < 0 ? laws::AffineMap<double>{} : pushed[static_cast<std::size_t>(i)];
    });
    // Brute force: the last W maps composed from the far end (missing ones = identity).
    laws::AffineMap<double> ref{};
    const int n = static_cast<int>(pushed.size());
    for (int i = std::max(0, n - W); i < n; ++i) ref = laws::compose(ref, pushed[static_cast<std::size_t>(i)]);
    const auto agg = win.aggregate();
    const double x = 0.37;
    worst = std::max({worst, std::abs(agg.e - ref.e) / std::abs(ref.e), std::abs(agg.g - ref.g) / (std::abs(ref.g) + 1.0),
                      std::abs(win.apply(x) - ref(x)) / (std::abs(ref(x)) + 1.0)});
  }
  INFO("W = " << W);
  CHECK(worst <= 1e-13);
}

// The reference: the sweep over the window's samples, then the partial first interval and
// the output relations, all from preview_filter.hpp's equations.
template <int N, int M>
Eigen::Vector3d reference_output(const laws::PreviewFilter<N, double, M>& pf,
                                 const typename laws::PreviewFilter<N, double, M>::state& s, double qc, double rate,
                                 double t) {
  const auto& table = pf.tc_table();
  const double h = pf.sample_period();
  const auto step = [&](double y_far, double x_near, double x_far, double d) {
    if (!(d > 0.0)) return y_far;
    const double T = table(0.5 * (x_near + x_far)), r = d / T, e = std::exp(-r), one_minus_e = -std::expm1(-r);
    return e * y_far + x_near - e * x_far - (x_near - x_far) * one_minus_e / r;
  };
  double y = pf.sample(s, N - 1);
  for (int i = N - 2; i >= 1; --i) y = step(y, pf.sample(s, i), pf.sample(s, i + 1), h);
  const double tau = std::clamp(t - s.t_front, 0.0, h);
  const double w0 = pf.sample(s, 0), w1 = pf.sample(s, 1);
  y = step(y, w0 + (w1 - w0) * (tau / h), w1, h - tau);
  const double T = table(qc), dy = (y - qc) / T, dT = table.slope(qc) * rate;
  return {y, dy, (dy - rate) / T - dy * dT / T};
}

struct Errors {
  double rel[3] = {0, 0, 0};     // |fast - ref| / |ref|
  double scaled[3] = {0, 0, 0};  // |fast - ref| / max(|ref|, window scale): y by max|w|, y' by max|w|/Tc, y'' by max|w|/Tc^2
  void add(const Eigen::Vector3d& fast, const Eigen::Vector3d& ref, double wmax, double tc) {
    const double scale[3] = {wmax, wmax / tc, wmax / (tc * tc)};
    for (int c = 0; c < 3; ++c) {
      const double d = std::abs(fast(c) - ref(c));
      rel[c] = std::max(rel[c], d / std::abs(ref(c)));
      scaled[c] = std::max(scaled[c], d / std::max(std::abs(ref(c)), scale[c]));
    }
  }
};

// Drives the filter with a command (output at t, t + h/3, then update), comparing with the
// reference every `every` ticks; returns the errors.
template <int N, int M, class Q, class R>
Errors run_against_sweep(const laws::PreviewFilter<N, double, M>& pf, Q&& qc, R&& rate, long ticks, long every,
                         bool primed, long* compared = nullptr) {
  const double h = pf.sample_period();
  auto s = primed ? pf.primed_state(qc, 0.0) : pf.initial_state();
  PBus b{};
  Errors err;
  long n = 0;
  for (long k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * h;
    const bool check = s.count == N && k % every == 0;
    for (const double frac : {0.0, 1.0 / 3.0}) {
      const double tt = t + frac * h;
      if (frac > 0.0 && !check) break;
      get<sig::qc>(b) = qc(tt);
      get<sig::qc_rate>(b) = rate(tt);
      pf.output(s, b, b, tt);
      if (check) {
        REQUIRE(get<sig::preview_status>(b) == Fault::none);
        double wmax = 0.0;
        for (int i = 0; i < N; ++i) wmax = std::max(wmax, std::abs(pf.sample(s, i)));
        err.add(get<sig::af>(b), reference_output(pf, s, qc(tt), rate(tt), tt), wmax, pf.tc_table()(qc(tt)));
        ++n;
      }
    }
    get<sig::qc_ahead>(b) = qc(t + pf.preview_horizon());
    pf.update(s, b, t, h);
  }
  if (compared) *compared = n;
  return err;
}

const laws::TcTable<double, 65>& varying_table() {
  static const laws::TcTable<double, 65> t(-1.5, 1.5, [](double qa) { return 0.25 + 0.04 * qa + 0.02 * qa * qa; });
  return t;
}
// A command that keeps every window busy: two sines and a slow drift, never zero for long.
double busy_qc(double t) { return 0.6 * std::sin(1.3 * t) + 0.25 * std::sin(7.1 * t + 0.4) + 0.1 * std::cos(0.05 * t); }
double busy_rate(double t) { return 0.78 * std::cos(1.3 * t) + 1.775 * std::cos(7.1 * t + 0.4) - 0.005 * std::sin(0.05 * t); }

void report(const char* what, const Errors& e) {
  MESSAGE(what << ": max relative error of y, y', y'' = " << e.rel[0] << ", " << e.rel[1] << ", " << e.rel[2]
               << "; scaled by the window = " << e.scaled[0] << ", " << e.scaled[1] << ", " << e.scaled[2]);
}
}  // namespace

TEST_CASE("AffineWindow: the last W maps composed, against brute force, odd and even W") {
  check_window_against_brute_force<2>(1);
  check_window_against_brute_force<3>(2);
  check_window_against_brute_force<4>(3);
  check_window_against_brute_force<5>(4);
  check_window_against_brute_force<8>(5);
  check_window_against_brute_force<63>(6);
  check_window_against_brute_force<64>(7);
  check_window_against_brute_force<1000>(8);
}

TEST_CASE_TEMPLATE("PreviewFilter: y, y', y'' equal the O(N) backward sweep to 1e-12, primed and warmed up", PF,
                   laws::PreviewFilter<2, double, 65>, laws::PreviewFilter<3, double, 65>,
                   laws::PreviewFilter<4, double, 65>, laws::PreviewFilter<5, double, 65>,
                   laws::PreviewFilter<64, double, 65>, laws::PreviewFilter<257, double, 65>,
                   laws::PreviewFilter<2048, double, 65>) {
  const PF pf(1e-3, varying_table());
  for (const bool primed : {true, false}) {
    long compared = 0;
    // Long enough for several block rollovers of the window (blocks of (N - 2) / 2).
    const long ticks = 6L * PF::window + 200;
    const Errors e = run_against_sweep(pf, busy_qc, busy_rate, ticks, 1, primed, &compared);
    const std::string how = primed ? "primed" : "warmed up";
    INFO("N = " << PF::window << ", " << how);
    CHECK(compared > 0);
    for (int c = 0; c < 3; ++c) CHECK(e.scaled[c] <= 1e-12);
    if (PF::window == 2048 && primed) report("N = 2048", e);
  }
}

TEST_CASE("PreviewFilter: the ICRA robot's Tc table and tracking command, against the sweep") {
  constexpr int N = 2048;
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  const laws::PreviewFilter<N> pf(1e-3, laws::balanced_tc_table<129>(robot, laws::Angle::relative, -1.5, 1.5));
  const laws::Command<double, 16> cmd(laws::icra2021_tracking(0.5), pf.preview_horizon());
  const auto qc = [&](double t) { return cmd.value(t); };
  const auto rate = [&](double t) { return cmd.at(t).rate; };
  // qc = 0 on the holds, so y, y' and y'' pass through 0: compare them scaled by the window.
  const Errors e = run_against_sweep(pf, qc, rate, 16000, 7, true);
  report("ICRA command", e);
  for (int c = 0; c < 3; ++c) CHECK(e.scaled[c] <= 1e-12);
}

TEST_CASE("PreviewFilter: error stays bounded over 1e7 ticks (a fresh sweep every 1e5 ticks), no allocation") {
  constexpr int N = 2048;
  const laws::PreviewFilter<N, double, 65> pf(1e-3, varying_table());
  auto s = pf.primed_state(busy_qc, 0.0);
  PBus b{};
  const double h = pf.sample_period();
  Errors e;
  double first = -1.0;
  int checks = 0;
  constexpr long ticks = 10'000'000, every = 100'000;
  std::size_t allocs = 0;
  for (long k = 0; k < ticks; k += every) {
    allocs += testing::count_allocations([&] {
      for (long j = k; j < k + every; ++j) {
        const double t = static_cast<double>(j) * h;
        get<sig::qc_ahead>(b) = busy_qc(t + pf.preview_horizon());
        pf.update(s, b, t, h);
      }
    });
    const double t = static_cast<double>(k + every) * h;
    get<sig::qc>(b) = busy_qc(t);
    get<sig::qc_rate>(b) = busy_rate(t);
    pf.output(s, b, b, t);
    REQUIRE(get<sig::preview_status>(b) == Fault::none);
    double wmax = 0.0;
    for (int i = 0; i < N; ++i) wmax = std::max(wmax, std::abs(pf.sample(s, i)));
    Errors one;
    one.add(get<sig::af>(b), reference_output(pf, s, busy_qc(t), busy_rate(t), t), wmax, pf.tc_table()(busy_qc(t)));
    if (first < 0.0) first = one.scaled[0];
    for (int c = 0; c < 3; ++c) e.scaled[c] = std::max(e.scaled[c], one.scaled[c]);
    ++checks;
  }
  CHECK(allocs == 0u);
  CHECK(checks == 100);
  MESSAGE("1e7 ticks: first check " << first << ", worst of " << checks << " checks (y, y', y'') = " << e.scaled[0]
                                    << ", " << e.scaled[1] << ", " << e.scaled[2]);
  for (int c = 0; c < 3; ++c) CHECK(e.scaled[c] <= 1e-12);
}
