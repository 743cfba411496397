// HOPFL (laws/frank/hopfl.hpp) and the hip PFL (laws/frank/hip_pfl.hpp) on FRANK: the gains of eq. (11),
// the stance jets against central differences of the simulated motion, the commanded
// jounce equal to v_L, and the closed-loop leg-length error following the designed poles.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include <monopod/closed_loop.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/robots/frank/plant.hpp>

#include "frank_law_fixtures.hpp"

using namespace monopod;
using namespace frank_law_test;
using laws::HipPfl;
using laws::Hopfl;

TEST_CASE("Hopfl: the gains of eq. (11) place the error poles at -zeta wn +- i wn sqrt(1 - zeta^2), -p3, -p4") {
  laws::HopflParams p;
  p.wn = 35.0;
  p.zeta = 0.6;
  p.p3 = 70.0;
  p.p4 = 95.0;
  const auto k = laws::hopfl_gains(p);
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  // companion matrix of e'''' = -Kddd e''' - ...
  A(0, 1) = A(1, 2) = A(2, 3) = 1.0;
  A.row(3) << -k.Kp, -k.Kd, -k.Kdd, -k.Kddd;
  const Eigen::EigenSolver<Eigen::Matrix4d> eig(A);
  const std::complex<double> expected[4] = {{-p.zeta * p.wn, p.wn * std::sqrt(1 - p.zeta * p.zeta)},
                                            {-p.zeta * p.wn, -p.wn * std::sqrt(1 - p.zeta * p.zeta)},
                                            {-p.p3, 0.0},
                                            {-p.p4, 0.0}};
  for (const auto& e : expected) {
    double best = 1e300;
    for (int i = 0; i < 4; ++i) best = std::min(best, std::abs(eig.eigenvalues()(i) - e));
    CHECK(best < 1e-9 * std::abs(e));
  }
}

// The jets (first- and second-order forward-mode duals) against central differences of the
// accelerations along a finely integrated stance motion with the same inputs.
TEST_CASE("FrankStanceJets: jerk and jounce equal 5-point central differences of the motion to 1e-7") {
  const robots::FrankParams rp;
  const laws::FrankStanceJets jets{rp, 0.05};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> cur(-5.0, 5.0);
  double worst1 = 0, worst2 = 0;
  for (int k = 0; k < 20; ++k) {
    Vec6 q, v;
    random_stance(rng, rp, q, v);
    const double u_leg = cur(rng), u0 = cur(rng), du = 10 * cur(rng), ddu = 100 * cur(rng);
    const auto u_hip = [&](double t) { return u0 + du * t + 0.5 * ddu * t * t; };
    using X = Eigen::Matrix<double, 12, 1>;
    auto f = [&](double t, const X& x, X& dx) {
      dx.head<6>() = x.tail<6>();
      dx.tail<6>() = jets.accel(x.head<6>(), x.tail<6>(), u_leg, u_hip(t));
    };
    // h: the smoothed Coulomb terms vary on a time scale mu / L'' of a few ms near zero speed.
    const double h = 2.5e-4;
    // a(t) at t = -2h..2h: integrate from 0 both ways with RK4 at h/200.
    double a[5];
    for (int j = -2; j <= 2; ++j) {
      X x;
      x << q, v;
      if (j != 0) {
        const double dt = (j > 0 ? h : -h) / 200.0;
        // Backwards: integrate the time-reversed system y(s) = x(-s).
        auto fb = [&](double s, const X& y, X& dy) {
          f(-s, y, dy);
          dy = -dy;
        };
        integrators::Rk4<12> rk;
        double t = 0.0;
        for (int n = 0; n < 200 * std::abs(j); ++n) {
          if (j > 0) {
            REQUIRE(rk.step(f, t, x, dt) == integrators::StepStatus::ok);
          } else {
            REQUIRE(rk.step(fb, t, x, -dt) == integrators::StepStatus::ok);
          }
        }
      }
      a[j + 2] = jets.accel(x.head<6>(), x.tail<6>(), u_leg, u_hip(j * h))(Frank<double>::iL);
    }
    const double fd1 = (-a[4] + 8 * a[3] - 8 * a[1] + a[0]) / (12 * h);
    const double fd2 = (-a[4] + 16 * a[3] - 30 * a[2] + 16 * a[1] - a[0]) / (12 * h * h);
    const Vec6 a0 = jets.accel(q, v, u_leg, u0);
    const Vec6 a1 = jets.jerk(q, v, a0, u_leg, u0, du);
    const Vec6 a2 = jets.jounce(q, v, a0, a1, u_leg, u0, du, ddu);
    const int L = Frank<double>::iL;
    worst1 = std::max(worst1, std::abs(a1(L) - fd1) / std::abs(a1(L)));
    worst2 = std::max(worst2, std::abs(a2(L) - fd2) / std::abs(a2(L)));
  }
  MESSAGE("worst relative difference, L''' " << worst1 << ", L'''' " << worst2);
  CHECK(worst1 < 1e-7);
  CHECK(worst2 < 1e-7);
}

TEST_CASE("Hopfl: at random stance states the commanded jounce equals v_L to 1e-9") {
  const robots::FrankParams rp;
  const HipPfl hip{rp};
  const Hopfl hopfl{rp};
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0, worst_delta2 = 0;
  for (int k = 0; k < 200; ++k) {
    Vec6 q, v;
    random_stance(rng, rp, q, v);
    Eigen::Matrix<double, 5, 1> ref;
    ref << q(Frank<double>::iL) + 0.01 * u(rng), 0.5 * u(rng), 10 * u(rng), 200 * u(rng), 5000 * u(rng);
    const auto hd = hip.derivatives(q, v);
    const Eigen::Vector4d hin{hd.u, hd.du, hd.delta1, hd.delta2};
    const auto r = hopfl.solve(q, v, ref, hin);
    REQUIRE(r.fault == Fault::none);
    const double achieved = composite_jounce(hip, hopfl.jets(), q, v, r.u_leg);
    worst = std::max(worst, std::abs(achieved - r.v_L) / std::max(std::abs(r.v_L), std::abs(r.J00)));
    // delta2 from the hip law's u'' on the jets at u_leg = 1 and 0 (the general fold, eq. 8)
    const double ddu1 = composite_hip_ddu(hip, hopfl.jets(), q, v, 1.0), ddu0 = composite_hip_ddu(hip, hopfl.jets(), q, v, 0.0);
    CHECK(hd.delta1 == doctest::Approx(ddu0).epsilon(1e-12));
    worst_delta2 = std::max(worst_delta2, std::abs(ddu1 - ddu0 - hd.delta2) / std::max(1.0, std::abs(ddu0)));
  }
  MESSAGE("worst |L''''(u_leg) - v_L| / max(|v_L|, |J00|) = " << worst << "; max |delta2 - general fold's| = " << worst_delta2);
  CHECK(worst < 1e-9);
  CHECK(worst_delta2 < 1e-12);  // eq. (19) reads neither La nor La': delta2 vanishes
}

// Hopfl::solve reads gamma_L and alpha_L from q'''s first-order response (one jounce
// evaluation); the fold of eq. (7) by three jounce evaluations (u_leg = 0, 1; u_hip'' = delta1,
// delta1 + 1) gives the same coefficients.
TEST_CASE("Hopfl: gamma_L and alpha_L from the response equal the three-jounce fold to 1e-9") {
  const robots::FrankParams rp;
  const HipPfl hip{rp};
  const Hopfl hopfl{rp};
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    Vec6 q, v;
    random_stance(rng, rp, q, v);
    Eigen::Matrix<double, 5, 1> ref;
    ref << q(Frank<double>::iL), 0, 0, 0, 0;
    const auto hd = hip.derivatives(q, v);
    const auto r = hopfl.solve(q, v, ref, Eigen::Vector4d{hd.u, hd.du, hd.delta1, hd.delta2});
    REQUIRE(r.fault == Fault::none);
    const double J00 = hopfl.jounce(q, v, 0.0, hd.u, hd.du, hd.delta1);
    const double gamma = hopfl.jounce(q, v, 1.0, hd.u, hd.du, hd.delta1) - J00;
    const double alpha = hopfl.jounce(q, v, 0.0, hd.u, hd.du, hd.delta1 + 1.0) - J00;
    const double scale = std::max(1.0, std::abs(J00));
    worst = std::max({worst, std::abs(r.J00 - J00) / scale, std::abs(r.gamma - gamma) / std::abs(gamma),
                      std::abs(r.alpha - alpha) / std::abs(alpha)});
  }
  MESSAGE("worst relative difference " << worst);
  CHECK(worst < 1e-9);
}

namespace {
// A constant leg-length reference (and zero derivatives).
struct HoldLeg {
  using scalar = double;
  using inputs = signals<>;
  using outputs = signals<sig::leg_ref>;
  static constexpr bool direct_feedthrough = false;
  struct state {};
  double L = 0.0;
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In&, Out& out, double) const {
    get<sig::leg_ref>(out) << L, 0, 0, 0, 0;
  }
};
// Plant inputs from the two laws (no limit: the test stays well inside umax).
struct StanceCurrents {
  using scalar = double;
  using inputs = signals<sig::hopfl_current, sig::hip_input>;
  using outputs = signals<sig::u_leg, sig::u_hip>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    get<sig::u_leg>(out) = get<sig::hopfl_current>(in);
    get<sig::u_hip>(out) = get<sig::hip_input>(in)(0);
  }
};
}  // namespace

// With the plant's friction smoothed exactly as in the controller's model, the leg-length
// error e = L_ref - L must obey e'''' + Kddd e''' + Kdd e'' + Kd e' + Kp e = 0: compare the
// simulated error with that linear ODE from the same initial (e, e', e'', e''').
TEST_CASE("Hopfl: the closed-loop leg-length error decays at the designed poles") {
  robots::FrankParams rp;
  laws::HopflParams hp;
  hp.wn = 20.0;
  hp.zeta = 0.7;
  hp.p3 = 30.0;
  hp.p4 = 45.0;
  rp.v_friction = hp.mu;  // the plant the controller models
  const robots::Frank<double> robot{rp};
  const robots::FrankPlant<double> plant{robot};
  const HipPfl hip{rp};
  const Hopfl hopfl{rp, hp};
  const double L_ref = rp.l0 - 0.07;
  const auto chain = HoldLeg{L_ref} | hip | hopfl | StanceCurrents{};
  integrators::AdaptiveOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-13;
  sim::ClosedLoop loop{plant, chain, integrators::DormandPrince54<14>{o}, {1e-3, sim::ControllerEvaluation::continuous, 1}};
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  q(Frank<double>::itheta) = 0.05;
  q(Frank<double>::iphi) = 0.02;
  q(Frank<double>::iL) = L_ref + 0.01;
  v(Frank<double>::iL) = -0.2;
  loop.reset(0.0, robots::FrankPlant<double>::pack(q, v), robots::frank_stance);
  // The linear error model from the first tick's (L, L', L'', L''').
  const Eigen::Vector4d leg0 = get<sig::leg_state>(loop.bus());
  const auto k = hopfl.gains();
  using E = Eigen::Vector4d;
  E e{L_ref - leg0(0), -leg0(1), -leg0(2), -leg0(3)};
  auto lin = [&](double, const E& s, E& ds) {
    ds << s(1), s(2), s(3), -k.Kp * s(0) - k.Kd * s(1) - k.Kdd * s(2) - k.Kddd * s(3);
  };
  integrators::Rk4<4> rk;
  double t_lin = 0.0, worst = 0.0, e_max = std::abs(e(0)), e_end = 0.0;
  for (int tick = 0; tick < 300; ++tick) {
    const double e_sim = L_ref - loop.plant_state()(Frank<double>::iL);
    worst = std::max(worst, std::abs(e_sim - e(0)));
    e_end = e_sim;
    REQUIRE(!any(loop.step()));
    REQUIRE(loop.state().mode == robots::frank_stance);
    for (int n = 0; n < 10; ++n) REQUIRE(rk.step(lin, t_lin, e, 1e-4) == integrators::StepStatus::ok);
  }
  MESSAGE("max |e_sim - e_linear| over 0.3 s = " << worst << " m (initial |e| " << e_max << " m, final e " << e_end
                                                  << " m)");
  CHECK(worst < 1e-6 * e_max);
  // And it decays: the slowest poles (-zeta wn = -14 /s) leave e^(-14 x 0.3) = 1.5 % of the
  // initial error's scale; the mix of the four modes from (e, e', e'', e''') allows a few times that.
  CHECK(std::abs(e_end) < 0.05 * e_max);
}
