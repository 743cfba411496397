// The implicit trapezoidal rule on a stiff linear problem (eigenvalue -1e6), the
// Prothero-Robinson equation  x' = lambda (x - cos t) - sin t,  x(0) = 1  =>  x = cos t.
// Explicit methods need h < 2.8 / 1e6 there; the trapezoidal rule must stay stable and
// accurate at h = 1e-2 (h |lambda| = 1e4), fixed and adaptive. Also: the analytic Jacobian
// member is detected and used.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <monopod/integrators/esdirk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>

namespace mi = monopod::integrators;

namespace {

using Vec1 = Eigen::Matrix<double, 1, 1>;

struct ProtheroRobinson {
  double lambda = -1e6;
  void operator()(double t, const Vec1& x, Vec1& dx) const {
    dx[0] = lambda * (x[0] - std::cos(t)) - std::sin(t);
  }
};

struct ProtheroRobinsonWithJacobian : ProtheroRobinson {
  mutable long jacobian_calls = 0;
  void jacobian(double, const Vec1&, Eigen::Matrix<double, 1, 1>& J) const {
    ++jacobian_calls;
    J(0, 0) = lambda;
  }
};

static_assert(!mi::HasJacobian<ProtheroRobinson, 1, double>);
static_assert(mi::HasJacobian<ProtheroRobinsonWithJacobian, 1, double>);

}  // namespace

TEST_CASE("stiff problem: explicit RK4 at h = 1e-2 blows up (the problem really is stiff)") {
  mi::Rk4<1> rk4;
  ProtheroRobinson f;
  double t = 0.0;
  Vec1 x(1.0);
  mi::StepStatus st = mi::StepStatus::ok;
  int i = 0;
  for (; i < 1000 && st == mi::StepStatus::ok; ++i) {
    x[0] += 1e-12;  // any perturbation off the slow manifold is amplified ~ (h lambda)^4 / 24
    st = rk4.step(f, t, x, 1e-2);
  }
  CHECK(st == mi::StepStatus::nonfinite_state);
  MESSAGE("RK4 failed after " << i << " steps");
}

TEST_CASE("trapezoidal, fixed h = 1e-2 on the stiff problem: stable and second-order accurate") {
  ProtheroRobinson f;
  double errors[2] = {0.0, 0.0};
  const double steps[2] = {1e-2, 5e-3};
  for (int k = 0; k < 2; ++k) {
    const double h = steps[k];
    mi::ImplicitTrapezoidal<1> tr;
    double t = 0.0;
    Vec1 x(1.0);
    const int n = static_cast<int>(std::lround(10.0 / h));
    double max_err = 0.0;
    for (int i = 0; i < n; ++i) {
      REQUIRE(tr.step_fixed(f, t, x, h) == mi::StepStatus::ok);
      max_err = std::max(max_err, std::abs(x[0] - std::cos(t)));
    }
    MESSAGE("h = " << h << ": max |x - cos t| over [0, 10] = " << max_err << ", Newton its "
                   << tr.stats().newton_iterations << ", jacobians " << tr.stats().jacobian_evals
                   << ", failures " << tr.stats().rejected);
    CHECK(t == doctest::Approx(10.0));
    // On the slow manifold the trapezoidal error is damped by 1/(h |lambda|): ~1e-11 was
    // measured; RK4 at this h is unstable (test above).
    CHECK(max_err < 1e-8);
    CHECK(tr.stats().rejected == 0);
    errors[k] = max_err;
  }
  // And it converges at order 2 in this stiff regime (no order reduction).
  const double ratio = errors[0] / errors[1];
  MESSAGE("error ratio for h halved: " << ratio);
  CHECK(ratio > 3.5);
  CHECK(ratio < 4.5);
}

TEST_CASE("trapezoidal, adaptive on the stiff problem with an initial transient") {
  // x(0) = 2: x = cos t + exp(lambda t), a 1 us transient, then the slow solution.
  ProtheroRobinson f;
  mi::AdaptiveOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  o.h_initial = 1e-8;
  o.h_max = 0.1;
  mi::ImplicitTrapezoidal<1> tr{o};
  double t = 0.0;
  Vec1 x(2.0);
  double max_err_late = 0.0;
  while (t < 10.0) {
    REQUIRE(tr.step(f, t, x, 10.0) == mi::StepStatus::ok);
    const double exact = std::cos(t) + std::exp(f.lambda * t);
    if (t > 1e-4) max_err_late = std::max(max_err_late, std::abs(x[0] - exact));
  }
  const auto& st = tr.stats();
  MESSAGE("adaptive: max error after the transient " << max_err_late << ", accepted "
                                                     << st.accepted << ", rejected "
                                                     << st.rejected << ", f evals "
                                                     << st.rhs_evals);
  CHECK(t == 10.0);
  CHECK(max_err_late < 1e-6);
  // Stiffness-independent work: an explicit method would need > 3.6e6 steps.
  CHECK(st.accepted < 3000);
}

TEST_CASE("trapezoidal uses the user Jacobian when the system provides one") {
  ProtheroRobinsonWithJacobian f;
  mi::ImplicitTrapezoidal<1> tr;
  double t = 0.0;
  Vec1 x(1.0);
  for (int i = 0; i < 100; ++i) REQUIRE(tr.step_fixed(f, t, x, 1e-2) == mi::StepStatus::ok);
  CHECK(f.jacobian_calls >= 1);
  CHECK(tr.stats().jacobian_evals == f.jacobian_calls);
  // Exact J on a linear problem: each solve is the predictor plus one confirming iteration,
  // and f is called only by Newton (no finite-difference columns).
  CHECK(tr.stats().newton_iterations <= 2 * 100);
  CHECK(tr.stats().rhs_evals == 1 + tr.stats().newton_iterations + tr.stats().accepted);
  CHECK(std::abs(x[0] - std::cos(t)) < 1e-6);
}

TEST_CASE("trapezoidal fixed step: Newton failure leaves the state and reports it") {
  // x' = x^2 from x = 1 blows up at t = 1; over h = 2 the implicit equation
  // x1 = 1 + (1 + x1^2) has no real root, so every sub-step size near 2 fails.
  struct Riccati {
    void operator()(double, const Vec1& x, Vec1& dx) const { dx[0] = x[0] * x[0]; }
  } f;
  mi::TrapezoidalOptions n;
  n.max_substep_halvings = 2;
  mi::ImplicitTrapezoidal<1> tr{{}, n};
  double t = 0.0;
  Vec1 x(1.0);
  const mi::StepStatus st = tr.step_fixed(f, t, x, 2.0);
  MESSAGE("status " << std::string(mi::to_string(st)));
  CHECK(st == mi::StepStatus::newton_failed);
  CHECK(t == 0.0);
  CHECK(x[0] == 1.0);
}

namespace {
// x' = A x, A = [[-d, w], [-w, -d]]: x(t) = e^{-d t} (cos w t, -sin w t) from x(0) = (1, 0).
struct DampedRotation {
  double d = 10.0, w = 300.0;
  using Vec2 = Eigen::Vector2d;
  void operator()(double, const Vec2& x, Vec2& dx) const {
    dx[0] = -d * x[0] + w * x[1];
    dx[1] = -w * x[0] - d * x[1];
  }
  [[nodiscard]] Vec2 exact(double t) const {
    return std::exp(-d * t) * Vec2(std::cos(w * t), -std::sin(w * t));
  }
};
}  // namespace

TEST_CASE("trapezoidal with a kept factorisation across step sizes: still order 2") {
  // Steps alternate between h and 1.04 h; with lu_reuse_ratio = 0.05 the matrix factored
  // at the first step serves every step (simplified Newton with a slightly wrong h), and
  // the result is still the trapezoidal rule's: the error falls 4x when h halves.
  const DampedRotation f{1.0, 5.0};
  mi::TrapezoidalOptions n;
  n.lu_reuse_ratio = 0.05;
  const auto run = [&](double h, long& lus, double& t) {
    mi::ImplicitTrapezoidal<2> tr{{}, n};
    t = 0.0;
    Eigen::Vector2d x(1.0, 0.0);
    for (int k = 0; t < 2.0; ++k) REQUIRE(tr.step_fixed(f, t, x, k % 2 == 0 ? h : 1.04 * h) == mi::StepStatus::ok);
    lus = tr.stats().lu_factorizations;
    return (x - f.exact(t)).norm();
  };
  long lu1 = 0, lu2 = 0;
  double t1 = 0.0, t2 = 0.0;
  const double e1 = run(1e-2, lu1, t1), e2 = run(0.5e-2, lu2, t2);
  MESSAGE("errors " << e1 << " at t = " << t1 << ", " << e2 << " at t = " << t2 << "; factorisations " << lu1 << ", " << lu2);
  CHECK(lu1 == 1);
  CHECK(lu2 == 1);
  // Compare at (nearly) the same time: both runs stop within one step after t = 2.
  const double ratio = e1 / e2 * std::exp(-(t2 - t1));
  CHECK(ratio > 3.5);
  CHECK(ratio < 4.5);

  // With lu_reuse_ratio = 0 every change of h refactors.
  n.lu_reuse_ratio = 0.0;
  long lu0 = 0;
  double t0 = 0.0;
  const double e0 = run(1e-2, lu0, t0);
  CHECK(lu0 > 100);
  CHECK(std::abs(e0 - e1) < 1e-3 * e1);  // same rule, same answer to the Newton tolerance
}

TEST_CASE("trapezoidal divides each interval evenly: the factorisation is kept across intervals") {
  // The closed loop's pattern: advance to the end of each 1 ms interval, reset() at each
  // (the input may jump there). h ~ 0.1 ms is set by the error: without the even division
  // each interval ends in a short step and h changes twice per interval.
  const DampedRotation f{};
  mi::AdaptiveOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  const auto run = [&](bool even, mi::StepStats& st) {
    mi::TrapezoidalOptions n;
    n.divide_evenly = even;
    mi::ImplicitTrapezoidal<2> tr{o, n};
    double t = 0.0, worst = 0.0;
    Eigen::Vector2d x(1.0, 0.0);
    for (int k = 1; k <= 100; ++k) {
      tr.reset();
      REQUIRE(tr.advance_to(f, t, x, k * 1e-3) == mi::StepStatus::ok);
      CHECK(t == k * 1e-3);
      worst = std::max(worst, (x - f.exact(t)).norm());
    }
    st = tr.stats();
    return worst;
  };
  mi::StepStats even{}, plain{};
  const double e_even = run(true, even), e_plain = run(false, plain);
  MESSAGE("even: error " << e_even << ", accepted " << even.accepted << ", rejected " << even.rejected
                         << ", factorisations " << even.lu_factorizations << "; plain: error " << e_plain
                         << ", accepted " << plain.accepted << ", rejected " << plain.rejected
                         << ", factorisations " << plain.lu_factorizations);
  // Both are the trapezoidal rule at the same tolerance: the global (phase) error after
  // ~2200 steps of h w ~ 0.014, (h w)^3 / 12 each, is ~5e-4; the two agree to 20 %.
  CHECK(e_even < 1e-3);
  CHECK(e_plain < 1e-3);
  CHECK(std::abs(e_even - e_plain) < 0.2 * e_plain);
  // About as many steps as without the division (the error, not the interval, sets h),
  // and fewer than half the factorisations (what is left: h changed by the error control).
  CHECK(even.accepted + even.rejected <= 1.05 * static_cast<double>(plain.accepted + plain.rejected));
  CHECK(2 * even.lu_factorizations < plain.lu_factorizations);
}

TEST_CASE("trapezoidal: Newton from the last step's extrapolated interpolant gives the same solution") {
  // A nonlinear pendulum, x'' = -w^2 sin x from 1 rad (on a linear autonomous problem the
  // linearly implicit predictor is already the trapezoidal solution).
  struct Pendulum {
    double w = 300.0;
    void operator()(double, const Eigen::Vector2d& x, Eigen::Vector2d& dx) const {
      dx[0] = x[1];
      dx[1] = -w * w * std::sin(x[0]);
    }
  } f;
  mi::AdaptiveOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  const auto run = [&](bool extrapolate, mi::StepStats& st) {
    mi::TrapezoidalOptions n;
    n.extrapolate_predictor = extrapolate;
    mi::ImplicitTrapezoidal<2> tr{o, n};
    double t = 0.0;
    Eigen::Vector2d x(1.0, 0.0);
    for (int k = 1; k <= 100; ++k) {
      tr.reset();  // keeps x, so the next step still continues the last one
      REQUIRE(tr.advance_to(f, t, x, k * 1e-3) == mi::StepStatus::ok);
    }
    st = tr.stats();
    return x;
  };
  mi::StepStats with{}, without{};
  const Eigen::Vector2d x_with = run(true, with), x_without = run(false, without);
  MESSAGE("extrapolated: x " << x_with.transpose() << ", Newton iterations " << with.newton_iterations << " for "
                             << with.accepted + with.rejected << " steps; linearly implicit: x " << x_without.transpose()
                             << ", " << without.newton_iterations << " for " << without.accepted + without.rejected);
  // The same rule and tolerance: the same steps and the same solution to within the Newton
  // tolerance's effect. (The predictor pays where Newton otherwise needs many iterations,
  // as in the springy-leg run: bench/README.md; on this smooth problem it takes ~7 % more.)
  CHECK(with.accepted == without.accepted);
  CHECK((x_with - x_without).norm() < 1e-6 * x_without.norm());
}

// ---- Esdirk32: ESDIRK3(2)4L[2]SA --------------------------------------------------------
TEST_CASE("Esdirk32: the tableau meets the order conditions (3 and embedded 2), stage order 2") {
  using T = mi::Esdirk32Tableau;
  double sb = 0, sbc = 0, sbc2 = 0, sbac = 0, sbh = 0, sbhc = 0, sbhc2 = 0;
  for (int i = 0; i < T::stages; ++i) {
    double row = 0, ac = 0;
    for (int j = 0; j < T::stages; ++j) {
      row += T::a[i][j];
      ac += T::a[i][j] * T::c[j];
      sbac += T::b[i] * T::a[i][j] * T::c[j];
    }
    CHECK(row == doctest::Approx(T::c[i]).epsilon(1e-15));      // consistency
    CHECK(std::abs(ac - T::c[i] * T::c[i] / 2) < 1e-15);          // stage order 2
    sb += T::b[i];
    sbc += T::b[i] * T::c[i];
    sbc2 += T::b[i] * T::c[i] * T::c[i];
    sbh += T::bhat[i];
    sbhc += T::bhat[i] * T::c[i];
    sbhc2 += T::bhat[i] * T::c[i] * T::c[i];
    CHECK(T::b[i] == T::a[T::stages - 1][i]);  // stiffly accurate
  }
  CHECK(std::abs(sb - 1) < 1e-15);
  CHECK(std::abs(sbc - 0.5) < 1e-15);
  CHECK(std::abs(sbc2 - 1.0 / 3) < 1e-15);
  CHECK(std::abs(sbac - 1.0 / 6) < 1e-15);
  CHECK(std::abs(sbh - 1) < 1e-15);
  CHECK(std::abs(sbhc - 0.5) < 1e-15);
  CHECK(std::abs(sbhc2 - 1.0 / 3) > 1e-3);  // the embedded solution is of order 2 only
}

TEST_CASE("Esdirk32: one step of x' = lambda x is R(h lambda) of the tableau; L-stable") {
  // R(z) = 1 + z b^T (I - z A)^-1 1, from the tableau (HNW II, IV.3).
  using T = mi::Esdirk32Tableau;
  Eigen::Matrix4d A;
  Eigen::Vector4d b;
  for (int i = 0; i < 4; ++i) {
    b(i) = T::b[i];
    for (int j = 0; j < 4; ++j) A(i, j) = T::a[i][j];
  }
  const auto R = [&](double z) {
    return 1.0 + z * b.dot((Eigen::Matrix4d::Identity() - z * A).lu().solve(Eigen::Vector4d::Ones()));
  };
  struct Linear {
    double lambda;
    void operator()(double, const Vec1& x, Vec1& dx) const { dx[0] = lambda * x[0]; }
    void jacobian(double, const Vec1&, Eigen::Matrix<double, 1, 1>& J) const { J(0, 0) = lambda; }
  };
  mi::AdaptiveOptions o;
  o.rtol = 1e-12;
  o.atol = 1e-14;
  for (const double z : {-0.1, -1.0, -10.0, -1e3, -1e6}) {
    Linear f{z};
    mi::Esdirk32<1> es{o};
    double t = 0.0;
    Vec1 x(1.0);
    REQUIRE(es.step_fixed(f, t, x, 1.0) == mi::StepStatus::ok);
    MESSAGE("z = " << z << ": x1 = " << x[0] << ", R(z) = " << R(z));
    // Rounding: the stage sums hold terms of size |z| (s_2 = 1 + gamma z), so to eps |z|.
    CHECK(std::abs(x[0] - R(z)) <= 1e-12 + 1e-14 * std::abs(z));
    CHECK(std::abs(x[0]) < 1.0);  // A-stable on the negative axis
  }
  CHECK(std::abs(R(-1e8)) < 1e-7);  // R(-inf) = 0: L-stable (R ~ 1/z)
  CHECK(R(-0.01) == doctest::Approx(std::exp(-0.01)).epsilon(1e-9));  // order 3: error ~ z^4
}

TEST_CASE("Esdirk32, adaptive on the stiff problem with an initial transient: fewer steps than the trapezoidal rule") {
  ProtheroRobinson f;
  mi::AdaptiveOptions o;
  o.rtol = 1e-6;
  o.atol = 1e-9;
  o.h_initial = 1e-8;
  o.h_max = 0.1;
  mi::Esdirk32<1> es{o};
  mi::ImplicitTrapezoidal<1> tr{o};
  double t = 0.0, tt = 0.0;
  Vec1 x(2.0), xt(2.0);
  double max_err_late = 0.0;
  while (t < 10.0) {
    REQUIRE(es.step(f, t, x, 10.0) == mi::StepStatus::ok);
    const double exact = std::cos(t) + std::exp(f.lambda * t);
    if (t > 1e-4) max_err_late = std::max(max_err_late, std::abs(x[0] - exact));
  }
  while (tt < 10.0) REQUIRE(tr.step(f, tt, xt, 10.0) == mi::StepStatus::ok);
  MESSAGE("Esdirk32: max error after the transient " << max_err_late << ", accepted " << es.stats().accepted
                                                    << ", rejected " << es.stats().rejected << ", f evals "
                                                    << es.stats().rhs_evals << " (trapezoidal: " << tr.stats().accepted
                                                    << " steps, " << tr.stats().rhs_evals << " f evals)");
  CHECK(t == 10.0);
  CHECK(max_err_late < 1e-6);
  CHECK(es.stats().accepted < tr.stats().accepted);
}
