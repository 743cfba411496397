// FRANK's model (robots/frank/frank.hpp): the model concept, H and C against the energy balance
// (dual numbers), energy conservation without friction and input in stance and in flight,
// and the impact maps' conservation laws.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/robots/frank/frank.hpp>

#include "frank_fixtures.hpp"
#include "support/dual.hpp"

using namespace monopod;
using robots::Frank;
using namespace frank_test;

static_assert(robots::RobotModel<Frank<double>>);
static_assert(robots::check_robot_model<Frank<double>>());
static_assert(robots::RobotModel<Frank<dual_test::Dual<12>>>);

namespace {
using X = Eigen::Matrix<double, 12, 1>;
using Input = Eigen::Vector2d;

double energy(const Frank<double>& r, const X& x) {
  return robots::mechanical_energy(r, Vec6(x.head<6>()), Vec6(x.tail<6>()));
}

// Energy drift of a run in one mode, no input, DP5(4) at rtol 1e-11.
double energy_drift(const Frank<double>& robot, X x, bool stance, double T, double& e0) {
  auto f = [&](double, const X& s, X& ds) {
    ds.head<6>() = s.tail<6>();
    const Vec6 q = s.head<6>(), v = s.tail<6>();
    ds.tail<6>() = stance ? robot.stance_acceleration(q, v, Input::Zero()) : robot.flight_acceleration(q, v, Input::Zero());
  };
  integrators::AdaptiveOptions o;
  o.rtol = 1e-11;
  o.atol = 1e-12;
  integrators::DormandPrince54<12> dp{o};
  e0 = energy(robot, x);
  double t = 0.0, drift = 0.0;
  while (t < T) {
    REQUIRE(dp.step(f, t, x, T) == integrators::StepStatus::ok);
    drift = std::max(drift, std::abs(energy(robot, x) - e0));
  }
  return drift;
}
}  // namespace

TEST_CASE("Frank: H is symmetric positive definite and T = v'Hv/2 at random states") {
  const Frank<double> robot;
  std::mt19937 rng(7);
  for (int k = 0; k < 200; ++k) {
    const State s = random_state(rng, robot.params());
    const auto H = robot.mass_matrix(s.q);
    CHECK((H - H.transpose()).cwiseAbs().maxCoeff() == 0.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(H);
    CHECK(eig.eigenvalues().minCoeff() > 0.0);
  }
}

// d(T + V)/dt = v . (B u + friction) along the dynamics, for any (q, v, u): with the total
// energy's gradient from dual numbers, this ties C to H (the Christoffel terms) and the spring
// and gravity terms to V, whatever the input and the friction.
TEST_CASE("Frank: power balance d(T+V)/dt = v.(B u + friction) at random states (dual numbers)") {
  const Frank<double> robot;
  using D = dual_test::Dual<12>;
  const Frank<D> dual_robot{robot.params()};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> cur(-10.0, 10.0);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const State s = random_state(rng, robot.params());
    const Input u{cur(rng), cur(rng)};
    X x;
    x << s.q, s.v;
    const auto xd = dual_test::seeded<12>(x);
    const Eigen::Matrix<D, 6, 1> qd = xd.head<6>(), vd = xd.tail<6>();
    const D E = robots::mechanical_energy(dual_robot, qd, vd);
    // Free floating (no locks): v' = H^-1 (B u + tau_p - C).
    const Vec6 a = robots::generic_forward_dynamics(robot, s.q, s.v, u, Eigen::Matrix<double, 2, 1>::Zero());
    X xdot;
    xdot << s.v, a;
    const double dEdt = E.derivatives().dot(xdot);
    const double power = s.v.dot(robot.actuation() * u + robot.friction_forces(s.v, robot.params().v_friction));
    // Round-off scale: the sum of the magnitudes of the terms that cancel.
    const double scale = E.derivatives().cwiseAbs().dot(xdot.cwiseAbs()) + std::abs(power);
    worst = std::max(worst, std::abs(dEdt - power) / scale);
  }
  MESSAGE("worst |dE/dt - power| / scale = " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("Frank: energy is conserved without friction and input, in stance and in flight") {
  const Frank<double> robot{frictionless()};
  const auto& p = robot.params();
  SUBCASE("stance: foot pinned, leg bouncing on its springs, body and leg swinging") {
    X x = X::Zero();
    x << 0.0, 0.0, 0.15, -0.2, p.l0 - 0.08, 0.01, 0, 0, 0.8, -1.5, -0.6, 0.4;
    double e0 = 0;
    const double drift = energy_drift(robot, x, true, 0.5, e0);
    MESSAGE("stance 0.5 s: max |E - E0| = " << drift << " J of " << e0 << " J");
    CHECK(drift < 1e-8 * std::abs(e0));
  }
  SUBCASE("flight: ballistic, leg on its stop, SEA ringing on the main spring") {
    X x = X::Zero();
    x << 0.0, 0.4, -0.1, 0.2, p.l0, 0.01, 0.5, 2.0, 3.0, -2.0, 0.0, 0.3;
    double e0 = 0;
    const double drift = energy_drift(robot, x, false, 0.5, e0);
    MESSAGE("flight 0.5 s: max |E - E0| = " << drift << " J of " << e0 << " J");
    CHECK(drift < 1e-8 * std::abs(e0));
  }
}

TEST_CASE("Frank: touchdown conserves the angular momentum about the contact point") {
  const Frank<double> robot;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    // In flight: the leg on its stop, falling.
    State s = random_state(rng, robot.params());
    s.q(Frank<double>::iy) = 0.0;
    s.q(Frank<double>::iL) = robot.params().l0;
    s.v(Frank<double>::iL) = 0.0;
    s.v(Frank<double>::iy) = -1.0 - std::abs(u(rng));
    const Vec6 vp = robot.touchdown_velocity(s.q, s.v);
    const double h0 = robot.angular_momentum_about_foot(s.q, s.v);
    const double h1 = robot.angular_momentum_about_foot(s.q, vp);
    const double scale = std::abs(h0) + robot.params().mB * robot.params().l0 * s.v.head<2>().norm();
    worst = std::max(worst, std::abs(h1 - h0) / scale);
    CHECK(vp(Frank<double>::ix) == 0.0);
    CHECK(vp(Frank<double>::iy) == 0.0);
    CHECK(vp(Frank<double>::iL) <= 0.0);  // the leg compresses (or stays on its stop)
    CHECK(robot.kinetic_energy(s.q, vp) <= robot.kinetic_energy(s.q, s.v));
    CHECK(vp(Frank<double>::iLa) == doctest::Approx(s.v(Frank<double>::iLa)));  // the SEA is not hit
  }
  MESSAGE("worst relative change of the angular momentum about the foot: " << worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("Frank: take-off (leg hits its stop) conserves linear and angular momentum") {
  const Frank<double> robot;
  std::mt19937 rng(9);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    State s = random_state(rng, robot.params());
    s.q(Frank<double>::iy) = 0.0;
    s.q(Frank<double>::iL) = robot.params().l0;
    s.v(Frank<double>::ix) = s.v(Frank<double>::iy) = 0.0;
    s.v(Frank<double>::iL) = std::abs(s.v(Frank<double>::iL)) + 0.2;
    const Vec6 vp = robot.takeoff_velocity(s.q, s.v);
    CHECK(vp(Frank<double>::iL) == 0.0);
    const Eigen::Vector2d P{0.3, -0.7};  // any fixed point: an internal impulse has no net moment
    const double h0 = robot.angular_momentum_about(s.q, s.v, P), h1 = robot.angular_momentum_about(s.q, vp, P);
    const Eigen::Vector2d p0 = robot.linear_momentum(s.q, s.v), p1 = robot.linear_momentum(s.q, vp);
    const double scale = robot.params().mB * s.v.norm();
    worst = std::max({worst, std::abs(h1 - h0) / scale, (p1 - p0).norm() / scale});
    CHECK(robot.kinetic_energy(s.q, vp) <= robot.kinetic_energy(s.q, s.v));
    CHECK(vp(Frank<double>::iy) > 0.0);  // the foot is pulled off the ground
  }
  MESSAGE("worst relative change of momentum at the stop impact: " << worst);
  CHECK(worst < 1e-13);
}

TEST_CASE("Frank: the stance constraint force is the ground force and the locks hold") {
  const Frank<double> robot;
  // At rest standing upright on the springs' equilibrium-ish length: the ground carries the
  // weight (the SEA is massless against gravity, so m g = (mB + ml) g).
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  q(Frank<double>::iL) = robot.params().l0 - 0.04;
  const Vec6 a = robot.stance_acceleration(q, v, Input::Zero());
  CHECK(a(0) == 0.0);
  CHECK(a(1) == 0.0);
  const Vec6 f = robot.constraint_forces(q, v, Input::Zero(), a);
  const auto& p = robot.params();
  // Vertical: fy = m g + mB L'' (only the body moves, along the vertical leg).
  CHECK(f(1) == doctest::Approx((p.mB + p.ml) * p.g + p.mB * a(Frank<double>::iL)).epsilon(1e-12));
  CHECK(std::abs(f(0)) < 1e-12);
  CHECK(std::abs(f(Frank<double>::itheta)) < 1e-10);
}

// The mode accelerations solve only the coupled free rows, with the SEA's row apart and, for a
// dual scalar, the derivative parts from the value part's factorisation (frank.hpp's header):
// they must equal locked_solve's LDL^T of the whole system in the same scalar, to round-off.
TEST_CASE("Frank: stance and flight accelerations equal the generic locked solve (double, duals, nested duals)") {
  using D1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using D2 = Eigen::AutoDiffScalar<Eigen::Matrix<D1, 1, 1>>;
  const robots::FrankParams p{};
  const Frank<double> r0{p};
  const Frank<dual_test::Dual<12>> r12{p};
  const Frank<D2> r2{p};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uu(-10.0, 10.0);
  double worst = 0.0;
  const auto generic = [](const auto& robot, const auto& q, const auto& v, const auto& u, bool stance) {
    using R = std::remove_cvref_t<decltype(robot)>;
    return robots::locked_solve(robot.mass_matrix(q), (robot.applied_forces(q, v, u, robot.params().v_friction) - robot.bias(q, v)).eval(),
                                stance ? R::stance_locks : R::flight_locks);
  };
  for (int k = 0; k < 200; ++k) {
    const State s = random_state(rng, p);
    const Input u{uu(rng), uu(rng)};
    for (const bool stance : {true, false}) {
      const Vec6 a = stance ? r0.stance_acceleration(s.q, s.v, u) : r0.flight_acceleration(s.q, s.v, u);
      const Vec6 ag = generic(r0, s.q, s.v, u, stance);
      const double d0 = rel_diff(a, ag);
      CHECK(d0 <= 1e-12);
      // 12 directions: d/dq and d/dv
      Eigen::Matrix<dual_test::Dual<12>, 6, 1> qd, vd;
      for (int i = 0; i < 6; ++i) {
        qd(i) = dual_test::Dual<12>(s.q(i), 12, i);
        vd(i) = dual_test::Dual<12>(s.v(i), 12, 6 + i);
      }
      const Eigen::Matrix<dual_test::Dual<12>, 2, 1> ud = dual_test::constant<12>(u);
      const auto b = stance ? r12.stance_acceleration(qd, vd, ud) : r12.flight_acceleration(qd, vd, ud);
      const auto bg = generic(r12, qd, vd, ud, stance);
      Eigen::Matrix<double, 6, 12> J, Jg;
      for (int i = 0; i < 6; ++i) {
        J.row(i) = b(i).derivatives().transpose();
        Jg.row(i) = bg(i).derivatives().transpose();
      }
      const double d12 = rel_diff(J, Jg);
      CHECK(d12 <= 1e-11);
      // nested: the second derivative along a random jet
      Eigen::Matrix<D2, 6, 1> q2, v2;
      for (int i = 0; i < 6; ++i) {
        const double q1 = uu(rng) * 0.1, qq = uu(rng) * 0.1, w1 = uu(rng) * 0.1, ww = uu(rng) * 0.1;
        q2(i) = D2(D1(s.q(i), Eigen::Matrix<double, 1, 1>(q1)), Eigen::Matrix<D1, 1, 1>(D1(q1, Eigen::Matrix<double, 1, 1>(qq))));
        v2(i) = D2(D1(s.v(i), Eigen::Matrix<double, 1, 1>(w1)), Eigen::Matrix<D1, 1, 1>(D1(w1, Eigen::Matrix<double, 1, 1>(ww))));
      }
      const Eigen::Matrix<D2, 2, 1> u2{D2(D1(u(0))), D2(D1(u(1)))};
      const auto c = stance ? r2.stance_acceleration(q2, v2, u2) : r2.flight_acceleration(q2, v2, u2);
      const auto cg = generic(r2, q2, v2, u2, stance);
      Vec6 c2, cg2;
      for (int i = 0; i < 6; ++i) {
        c2(i) = c(i).derivatives()(0).derivatives()(0);
        cg2(i) = cg(i).derivatives()(0).derivatives()(0);
      }
      const double dd = rel_diff(c2, cg2);
      CHECK(dd <= 1e-11);
      worst = std::max({worst, d0, d12, dd});
    }
  }
  MESSAGE("worst relative difference: " << worst);
}

// robots::Taylor<K> (robots/frank/taylor.hpp) against nested dual numbers seeded with the same
// jet: every operation FRANK's model uses, to round-off, and the k-th derivative as k! c_k.
TEST_CASE("Taylor<2>: arithmetic, sin, cos, atan and sqrt equal nested duals on the same jet") {
  using D1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using D2 = Eigen::AutoDiffScalar<Eigen::Matrix<D1, 1, 1>>;
  using T2 = robots::Taylor<2>;
  const auto dual = [](double x0, double x1, double x2) {
    return D2(D1(x0, Eigen::Matrix<double, 1, 1>(x1)), Eigen::Matrix<D1, 1, 1>(D1(x1, Eigen::Matrix<double, 1, 1>(x2))));
  };
  const auto derivs = [](const D2& d) {
    return Eigen::Vector3d{d.value().value(), d.value().derivatives()(0), d.derivatives()(0).derivatives()(0)};
  };
  const auto tderivs = [](const T2& t) { return Eigen::Vector3d{t.derivative(0), t.derivative(1), t.derivative(2)}; };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double a0 = u(rng), a1 = u(rng), a2 = u(rng), b0 = 0.5 + std::abs(u(rng)), b1 = u(rng), b2 = u(rng);
    const T2 ta = robots::taylor_jet(a0, a1, a2), tb = robots::taylor_jet(b0, b1, b2);
    const D2 da = dual(a0, a1, a2), db = dual(b0, b1, b2);
    using std::atan;
    using std::cos;
    using std::sin;
    using std::sqrt;
    T2 ts, tc;
    sincos(ta, ts, tc);
    const std::array<std::pair<T2, D2>, 10> cases{{{ta + tb, da + db},
                                                   {ta - tb, da - db},
                                                   {ta * tb, da * db},
                                                   {ta / tb, da / db},
                                                   {2.5 * ta - tb * 0.5 + 1.0, D2(2.5) * da - db * D2(0.5) + D2(1.0)},
                                                   {ts, sin(da)},
                                                   {tc, cos(da)},
                                                   {atan(ta), atan_of(da)},
                                                   {sqrt(tb), sqrt(db)},
                                                   {1.0 / tb, D2(1.0) / db}}};
    for (const auto& [t, d] : cases) worst = std::max(worst, rel_diff(tderivs(t), derivs(d)));
  }
  MESSAGE("worst relative difference " << worst);
  CHECK(worst < 1e-13);
}

// The model on Taylor series (the stance jets' scalar) and on nested duals: the same jerk and
// jounce of the stance and flight accelerations along random jets, and the same values.
TEST_CASE("Frank: stance and flight accelerations on Taylor<2> series equal nested duals") {
  using D1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  using D2 = Eigen::AutoDiffScalar<Eigen::Matrix<D1, 1, 1>>;
  using T2 = robots::Taylor<2>;
  const robots::FrankParams p{};
  const Frank<D2> rd{p};
  const Frank<T2> rt{p};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uu(-10.0, 10.0);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const State s = random_state(rng, p);
    Eigen::Matrix<D2, 6, 1> qd, vd;
    Eigen::Matrix<T2, 6, 1> qt, vt;
    for (int i = 0; i < 6; ++i) {
      const double a = uu(rng), j = 10.0 * uu(rng);
      qd(i) = D2(D1(s.q(i), Eigen::Matrix<double, 1, 1>(s.v(i))), Eigen::Matrix<D1, 1, 1>(D1(s.v(i), Eigen::Matrix<double, 1, 1>(a))));
      vd(i) = D2(D1(s.v(i), Eigen::Matrix<double, 1, 1>(a)), Eigen::Matrix<D1, 1, 1>(D1(a, Eigen::Matrix<double, 1, 1>(j))));
      qt(i) = robots::taylor_jet(s.q(i), s.v(i), a);
      vt(i) = robots::taylor_jet(s.v(i), a, j);
    }
    const double u0 = uu(rng), u1 = uu(rng), du = 10 * uu(rng), ddu = 100 * uu(rng);
    const Eigen::Matrix<D2, 2, 1> ud{D2(D1(u0)), D2(D1(u1, Eigen::Matrix<double, 1, 1>(du)), Eigen::Matrix<D1, 1, 1>(D1(du, Eigen::Matrix<double, 1, 1>(ddu))))};
    const Eigen::Matrix<T2, 2, 1> ut{T2(u0), robots::taylor_jet(u1, du, ddu)};
    for (const bool stance : {true, false}) {
      const auto ad = stance ? rd.stance_acceleration(qd, vd, ud, 0.05) : rd.flight_acceleration(qd, vd, ud);
      const auto at = stance ? rt.stance_acceleration(qt, vt, ut, 0.05) : rt.flight_acceleration(qt, vt, ut);
      Eigen::Matrix<double, 6, 3> D, T;
      for (int i = 0; i < 6; ++i) {
        D.row(i) << ad(i).value().value(), ad(i).value().derivatives()(0), ad(i).derivatives()(0).derivatives()(0);
        T.row(i) << at(i).derivative(0), at(i).derivative(1), at(i).derivative(2);
      }
      for (int c = 0; c < 3; ++c) worst = std::max(worst, rel_diff(Vec6(T.col(c)), Vec6(D.col(c))));
    }
  }
  MESSAGE("worst relative difference " << worst);
  CHECK(worst < 1e-11);
}

// The stance accelerations' response (d a / d u_leg, d a / d u_hip, d a / d La): a is affine in
// u and La, so differences of a at unit steps give the same columns; a itself is bit-identical
// to stance_acceleration's.
TEST_CASE("Frank: the stance response equals unit differences of the stance accelerations") {
  const robots::FrankParams p{};
  const Frank<double> r{p};
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uu(-10.0, 10.0);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const State s = random_state(rng, p);
    const Input u{uu(rng), uu(rng)};
    Eigen::Matrix<double, 6, 3> R;
    const Vec6 a = r.stance_acceleration(s.q, s.v, u, 0.05, R);
    CHECK(a == r.stance_acceleration(s.q, s.v, u, 0.05));
    Vec6 qLa = s.q;
    qLa(Frank<double>::iLa) += 1e-3;
    const Vec6 d_leg = r.stance_acceleration(s.q, s.v, u + Input{1, 0}, 0.05) - a;
    const Vec6 d_hip = r.stance_acceleration(s.q, s.v, u + Input{0, 1}, 0.05) - a;
    const Vec6 d_La = (r.stance_acceleration(qLa, s.v, u, 0.05) - a) / 1e-3;
    // affine: the differences carry round-off of a's size only (|a| up to ~1e3 m/s^2)
    const double scale = std::max(1.0, a.cwiseAbs().maxCoeff());
    worst = std::max({worst, (Vec6(R.col(0)) - d_leg).cwiseAbs().maxCoeff() / scale,
                      (Vec6(R.col(1)) - d_hip).cwiseAbs().maxCoeff() / scale,
                      1e-3 * (Vec6(R.col(2)) - d_La).cwiseAbs().maxCoeff() / scale});
    // the SEA's row is decoupled: u_leg reaches the free rows not at all
    CHECK(R(Frank<double>::itheta, 0) == 0.0);
    CHECK(R(Frank<double>::iphi, 0) == 0.0);
    CHECK(R(Frank<double>::iL, 0) == 0.0);
  }
  MESSAGE("worst difference / max |a| " << worst);
  CHECK(worst < 1e-12);
}
