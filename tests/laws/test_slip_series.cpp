// The SLIP stance perturbation series (laws/frank/step_planner/slip_series.hpp, eq. 12): against numerical
// integration (RK4 at 2e-5 s, its own error below 1e-13) of the ODE it expands,
//     u'' = ((g + L'') / L) u + u~ L,   L = r + eps (a cos(w t + beta) + v t),
// the order-N truncation's error falls as eps^(N+1): halving eps divides it by about
// 2^(N+1) (checked: ratio above 0.6 * 2^(N+1) on two halvings, N = 0..3; this ODE carries the
// hip law's u~ forcing, which the SLIP model has no input for). The same order test on the
// active SLIP model itself (robots/slip/active_slip.hpp, eqs. 1-2, its stance integrated by RK4
// with eq. 13's input making L follow r + eps f): at touchdown angles of 1e-5 rad, where the
// small-angle step's relative error (theta^2/6) is below 1e-9, the series' truncation error
// falls as eps^(N+1) there too. At FRANK-sized angles, against the same model, the error is
// what the small-angle step adds: reported, and bounded. The leg profile's take-off time is
// the root of L - l0 to round-off.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/laws/frank/step_planner/leg_profile.hpp>
#include <monopod/laws/frank/step_planner/slip_series.hpp>
#include <monopod/robots/slip/active_slip.hpp>

using namespace monopod;

namespace {
// RK4 of theta'' = (g sin theta - 2 L' theta') / L + u~ (nonlinear) or of (S) on u.
struct Ode {
  double r, a, w, beta, v, g, ut;
  bool nonlinear;
  double t0 = 0.0;  // where integrate() starts
  double L(double t) const { return r + a * std::cos(w * t + beta) + v * t; }
  double dL(double t) const { return -a * w * std::sin(w * t + beta) + v; }
  double ddL(double t) const { return -a * w * w * std::cos(w * t + beta); }
  void f(double t, const double y[2], double d[2]) const {
    if (nonlinear) {
      d[0] = y[1];
      d[1] = (g * std::sin(y[0]) - 2.0 * dL(t) * y[1]) / L(t) + ut;
    } else {
      d[0] = y[1];
      d[1] = (g + ddL(t)) / L(t) * y[0] + ut * L(t);
    }
  }
  void integrate(double T, double y[2]) const {
    const int n = static_cast<int>(std::ceil(T / 2e-5));
    const double h = T / n;
    double t = t0;
    for (int i = 0; i < n; ++i, t += h) {
      double k1[2], k2[2], k3[2], k4[2], z[2];
      f(t, y, k1);
      for (int j = 0; j < 2; ++j) z[j] = y[j] + 0.5 * h * k1[j];
      f(t + 0.5 * h, z, k2);
      for (int j = 0; j < 2; ++j) z[j] = y[j] + 0.5 * h * k2[j];
      f(t + 0.5 * h, z, k3);
      for (int j = 0; j < 2; ++j) z[j] = y[j] + h * k3[j];
      f(t + h, z, k4);
      for (int j = 0; j < 2; ++j) y[j] += h / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
  }
};
// The active SLIP's stance (robots::ActiveSlip, the model's H, C, B and spring through
// its generic forward dynamics) with the leg rest length l0 = r and eq. (13)'s input
// La = eps v t + L_nl, so that L = r + eps (a cos(w t + beta) + v t) (k = m w^2): RK4 at h.
struct ModelStance {
  robots::ActiveSlip<double> model;
  double v_eps;  // eps v
  Eigen::Vector2d q, dq;
  double t = 0;
  ModelStance(double r, double w, double g, double a_eps, double beta, double v_eps_, double th0, double dth0)
      : model{robots::ActiveSlipParams{7.59, 7.59 * w * w, r, g}}, v_eps{v_eps_} {
    q << th0, r + a_eps * std::cos(beta);
    dq << dth0, -a_eps * w * std::sin(beta) + v_eps;
  }
  void advance(double T, double h = 2e-5) {
    const int n = static_cast<int>(std::ceil(T / h));
    const auto La = [&](double tt, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return model.slip_input(a, b, v_eps * tt);
    };
    const auto nothing = [](int, double, const Eigen::Vector2d&, const Eigen::Vector2d&) {};
    model.integrate_stance(t, T, n, q, dq, La, nothing);
    t += T;
  }
};
}  // namespace

TEST_CASE("slip series: the order-N truncation's error falls as eps^(N+1) on the active SLIP model") {
  const double r = 0.5, a0 = 0.12, v0 = 0.3, w = 17.7, beta = 0.4, g = 9.81, T = 0.18;
  const double th0 = -1e-5, dth0 = 1.2e-4;
  double err[3][4];
  const double eps[3] = {0.4, 0.2, 0.1};
  for (int e = 0; e < 3; ++e) {
    laws::SlipSeries<3> s;
    laws::SlipSeries<3>::Input in;
    in.r = r;
    in.a = eps[e] * a0;
    in.w = w;
    in.beta = beta;
    in.v = eps[e] * v0;
    in.g = g;
    ModelStance m{r, w, g, in.a, beta, in.v, th0, dth0};
    in.u0 = m.q(1) * th0;
    in.du0 = m.dq(1) * th0 + m.q(1) * dth0;
    REQUIRE(s.compute(in));
    for (int N = 0; N <= 3; ++N) err[e][N] = 0.0;
    for (int k = 1; k <= 12; ++k) {
      m.advance(T / 12);
      const double t = k * T / 12;
      CHECK(std::abs(m.q(1) - s.leg(t)) < 1e-11);  // eq. (13) makes the leg follow the profile
      for (int N = 0; N <= 3; ++N) {
        double th, dth;
        s.angle(t, th, dth, N);
        err[e][N] = std::max(err[e][N], std::abs(th - m.q(0)) / std::abs(th0));
      }
    }
  }
  for (int N = 0; N <= 3; ++N) {
    const double r1 = err[0][N] / err[1][N], r2 = err[1][N] / err[2][N];
    MESSAGE("model, order " << N << ": relative error " << err[0][N] << ", " << err[1][N] << ", " << err[2][N]
                            << " (ratios " << r1 << ", " << r2 << ", expected " << std::pow(2.0, N + 1) << ")");
    CHECK(r1 > 0.6 * std::pow(2.0, N + 1));
    CHECK(r2 > 0.6 * std::pow(2.0, N + 1));
  }
}

TEST_CASE("slip series: the order-N truncation's error falls as eps^(N+1)") {
  const double r = 0.5, a0 = 0.12, v0 = 0.3, w = 17.7, beta = 0.4, g = 9.81, ut = 4.0, T = 0.18;
  const double th0 = -0.1, dth0 = 1.2;
  double err[3][4];
  const double eps[3] = {0.4, 0.2, 0.1};
  for (int e = 0; e < 3; ++e) {
    laws::SlipSeries<3> s;
    laws::SlipSeries<3>::Input in;
    in.r = r;
    in.a = eps[e] * a0;
    in.w = w;
    in.beta = beta;
    in.v = eps[e] * v0;
    in.g = g;
    in.u_tilde = ut;
    Ode ode{r, in.a, w, beta, in.v, g, ut, false};
    in.u0 = ode.L(0) * th0;
    in.du0 = ode.dL(0) * th0 + ode.L(0) * dth0;
    REQUIRE(s.compute(in));
    // the largest error over the stance, at 12 instants (one instant can sit on a zero of
    // the error)
    double y[2] = {in.u0, in.du0};
    for (int N = 0; N <= 3; ++N) err[e][N] = 0.0;
    for (int m = 1; m <= 12; ++m) {
      ode.integrate(T / 12, y);
      const double t = m * T / 12;
      ode.t0 = t;
      for (int N = 0; N <= 3; ++N) {
        double u, du;
        s.evaluate(t, u, du, N);
        err[e][N] = std::max(err[e][N], std::abs(u - y[0]));
      }
    }
  }
  for (int N = 0; N <= 3; ++N) {
    const double r1 = err[0][N] / err[1][N], r2 = err[1][N] / err[2][N];
    MESSAGE("order " << N << ": error " << err[0][N] << ", " << err[1][N] << ", " << err[2][N] << " (ratios " << r1
                     << ", " << r2 << ", expected " << std::pow(2.0, N + 1) << ")");
    CHECK(r1 > 0.6 * std::pow(2.0, N + 1));
    CHECK(r2 > 0.6 * std::pow(2.0, N + 1));
  }
  // and each order improves on the one before at the smallest eps
  for (int N = 1; N <= 3; ++N) CHECK(err[2][N] < err[2][N - 1]);
}

TEST_CASE("slip series: against the active SLIP model, errors of FRANK-sized stances") {
  // A 0.18 s stance, leg 0.543 m compressing by 5 cm, touchdown at -11..0 deg and 1.5 rad/s.
  double worst = 0;
  for (double th0 : {-0.2, -0.1, 0.0}) {
    laws::SlipSeries<2> s;
    laws::SlipSeries<2>::Input in;
    in.r = 0.50;
    in.a = 0.043;
    in.w = 17.7;
    in.beta = 0.0;
    in.v = 0.0;
    in.u_tilde = 0.0;
    const double dth0 = 1.5;
    ModelStance m{in.r, in.w, in.g, in.a, in.beta, in.v, th0, dth0};
    in.u0 = m.q(1) * th0;
    in.du0 = m.dq(1) * th0 + m.q(1) * dth0;
    REQUIRE(s.compute(in));
    m.advance(0.18);
    double th, dth;
    s.angle(0.18, th, dth);
    worst = std::max(worst, std::abs(th - m.q(0)));
    MESSAGE("theta0 " << th0 << ": series " << th << " rad, model " << m.q(0) << " rad");
  }
  CHECK(worst < 5e-3);
}

TEST_CASE("slip leg profile: the take-off time is the root of L - l0, to round-off") {
  // Against a bisection of the same bracket to 200 halvings (the bracket's width is then
  // below one ulp), over plans and touchdown rates of the planner's range.
  const laws::SlipProfileParams pp;
  const double l0 = 0.543;
  int n = 0;
  for (double La0 : {-0.02, 0.0, 0.02, 0.06})
    for (double ts : {0.03, 0.09, 0.2})
      for (double Ltd : {-0.5, -1.0, -1.6}) {
        const laws::SlipLegProfile prof{l0, pp, Ltd, laws::SlipPlan{La0, ts, 0.0}};
        const double T = prof.takeoff_time();
        if (!std::isfinite(T)) continue;
        ++n;
        // the first 8 ms bracket with L(ta) < l0 <= L(tb), as takeoff_time scans
        double ta = 1e-4;
        while (!(prof.length(ta) < l0 && prof.length(ta + 0.008) >= l0)) ta += 0.008;
        double a = ta, b = ta + 0.008;
        for (int k = 0; k < 200; ++k) {
          const double m = 0.5 * (a + b);
          (prof.length(m) - l0 < 0 ? a : b) = m;
        }
        CHECK(std::abs(T - 0.5 * (a + b)) < 1e-14);
        CHECK(std::abs(prof.length(T) - l0) < 1e-14);
        CHECK(prof.at(T)(1) > 0);  // rising through l0
      }
  CHECK(n >= 30);
}
