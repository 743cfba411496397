// The implicit trapezoidal rule on a stiff linear problem (eigenvalue -1e6), the
// Prothero-Robinson equation  x' = lambda (x - cos t) - sin t,  x(0) = 1  =>  x = cos t.
// Explicit methods need h < 2.8 / 1e6 there; the trapezoidal rule must stay stable and
// accurate at h = 1e-2 (h |lambda| = 1e4), fixed and adaptive. Also: the analytic Jacobian
// member is detected and used.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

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
