// Convergence order of each stepper, measured at fixed step on a closed-form problem:
// the least-squares slope of log(global error at T) against log(h) over several halvings.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/esdirk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>

#include "problems.hpp"

namespace mi = monopod::integrators;
using mi::test::OscillatorAndExp;

namespace {

constexpr double T = 2.0;

// Integrates to T with n equal steps via `step(f, t, x, h)` and returns the max-norm error.
template <class Stepper, class StepFn>
double global_error(Stepper& stepper, int n, StepFn&& step) {
  OscillatorAndExp f;
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  const double h = T / n;
  for (int i = 0; i < n; ++i) {
    const mi::StepStatus s = step(stepper, f, t, x, h);
    if (s != mi::StepStatus::ok) FAIL("step " << i << " returned " << std::string(mi::to_string(s)));
  }
  return (x - OscillatorAndExp::exact(T)).cwiseAbs().maxCoeff();
}

template <class MakeStepper, class StepFn>
double measured_order(const std::vector<int>& ns, MakeStepper make, StepFn step) {
  std::vector<double> hs, errs;
  for (int n : ns) {
    auto stepper = make();
    hs.push_back(T / n);
    errs.push_back(global_error(stepper, n, step));
    MESSAGE("n = " << n << "  h = " << T / n << "  error = " << errs.back());
  }
  return mi::test::fitted_order(hs, errs);
}

const auto fixed = [](auto& s, auto& f, double& t, auto& x, double h) {
  return s.step_fixed(f, t, x, h);
};

}  // namespace

TEST_CASE("Rk4 converges with order 4") {
  const double p = measured_order({10, 20, 40, 80, 160}, [] { return mi::Rk4<3>{}; },
                                  [](auto& s, auto& f, double& t, auto& x, double h) {
                                    return s.step(f, t, x, h);
                                  });
  MESSAGE("Rk4 measured order " << p);
  CHECK(std::abs(p - 4.0) < 0.15);
}

TEST_CASE("BogackiShampine32 (fixed step) converges with order 3") {
  const double p = measured_order({10, 20, 40, 80, 160},
                                  [] { return mi::BogackiShampine32<3>{}; }, fixed);
  MESSAGE("BS3(2) measured order " << p);
  CHECK(std::abs(p - 3.0) < 0.15);
}

TEST_CASE("DormandPrince54 (fixed step) converges with order 5") {
  const double p = measured_order({8, 16, 32, 64, 128},
                                  [] { return mi::DormandPrince54<3>{}; }, fixed);
  MESSAGE("DP5(4) measured order " << p);
  CHECK(std::abs(p - 5.0) < 0.2);
}

TEST_CASE("ImplicitTrapezoidal (fixed step) converges with order 2") {
  // rtol sets the Newton stopping rule (kappa = 1e-4 in the norm weighted by
  // 1e-10 + 1e-8 |x|): far below the truncation error being measured (>= 2e-5 here).
  mi::AdaptiveOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  const double p = measured_order({10, 20, 40, 80, 160},
                                  [o] { return mi::ImplicitTrapezoidal<3>{o}; }, fixed);
  MESSAGE("trapezoidal measured order " << p);
  CHECK(std::abs(p - 2.0) < 0.1);
}

TEST_CASE("Esdirk32 (fixed step) converges with order 3") {
  mi::AdaptiveOptions o;  // Newton far below the truncation error, as for the trapezoidal rule
  o.rtol = 1e-10;
  o.atol = 1e-12;
  const double p = measured_order({10, 20, 40, 80, 160}, [o] { return mi::Esdirk32<3>{o}; }, fixed);
  MESSAGE("ESDIRK3(2) measured order " << p);
  CHECK(std::abs(p - 3.0) < 0.15);
}
