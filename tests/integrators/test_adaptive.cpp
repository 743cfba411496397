// Adaptive embedded pairs (and the adaptive trapezoidal rule): the achieved global error
// follows the requested tolerance, the work counters match the tableau, the step lands on
// t_limit exactly, non-finite values never reach the state, and bad options are rejected.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>

#include "problems.hpp"

namespace mi = monopod::integrators;
using mi::test::OscillatorAndExp;

namespace {

constexpr double T = 10.0;

struct Run {
  double error;  // max-norm global error at T, relative to max |x(T)|
  mi::StepStats stats;
};

template <class Stepper>
Run run_adaptive(double rtol) {
  mi::AdaptiveOptions o;
  o.rtol = rtol;
  o.atol = rtol * 1e-3;
  o.h_max = 1.0;
  Stepper s{o};
  OscillatorAndExp f;
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  const mi::StepStatus st = s.advance_to(f, t, x, T);
  REQUIRE(st == mi::StepStatus::ok);
  CHECK(t == T);  // exactly, not approximately
  const Eigen::Vector3d exact = OscillatorAndExp::exact(T);
  return {(x - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff(), s.stats()};
}

// Error falls with rtol, and stays within `multiple` times rtol.
template <class Stepper>
void check_tolerance_proportionality(const std::vector<double>& rtols, double multiple) {
  double previous = std::numeric_limits<double>::infinity();
  std::vector<double> errors;
  for (double rtol : rtols) {
    const Run r = run_adaptive<Stepper>(rtol);
    MESSAGE("rtol = " << rtol << "  global error / max|x| = " << r.error << "  ratio "
                      << r.error / rtol << "  accepted " << r.stats.accepted << "  rejected "
                      << r.stats.rejected << "  f evals " << r.stats.rhs_evals);
    CHECK(r.error < previous);
    CHECK(r.error < multiple * rtol);
    previous = r.error;
    errors.push_back(r.error);
  }
  // Local extrapolation with error control of the embedded formula: tolerance-proportional.
  const double slope = mi::test::fitted_order(rtols, errors);
  MESSAGE("d log(error) / d log(rtol) = " << slope);
  CHECK(std::abs(slope - 1.0) < 0.1);
}

}  // namespace

TEST_CASE("DormandPrince54: global error follows rtol") {
  check_tolerance_proportionality<mi::DormandPrince54<3>>({1e-4, 1e-6, 1e-8, 1e-10}, 10.0);
}

TEST_CASE("BogackiShampine32: global error follows rtol") {
  check_tolerance_proportionality<mi::BogackiShampine32<3>>({1e-3, 1e-5, 1e-7, 1e-9}, 10.0);
}

// The trapezoidal rule propagates the solution whose error it estimates (error per step,
// as ode23t), so the global error is about (number of steps) x (local error) and scales as
// rtol^(2/3) for an order-2 method (steps ~ rtol^(-1/3)). What must hold: the error falls
// with rtol at that rate, and the error per step stays within a small multiple of rtol.
TEST_CASE("ImplicitTrapezoidal: global error follows rtol (error per step)") {
  std::vector<double> rtols{1e-3, 1e-4, 1e-5, 1e-6, 1e-7}, errors;
  double previous = std::numeric_limits<double>::infinity();
  for (double rtol : rtols) {
    const Run r = run_adaptive<mi::ImplicitTrapezoidal<3>>(rtol);
    const double per_step = r.error / (static_cast<double>(r.stats.accepted) * rtol);
    MESSAGE("rtol = " << rtol << "  global error / max|x| = " << r.error
                      << "  error / (steps * rtol) = " << per_step << "  accepted "
                      << r.stats.accepted << "  rejected " << r.stats.rejected << "  f evals "
                      << r.stats.rhs_evals << "  jacobians " << r.stats.jacobian_evals
                      << "  newton its " << r.stats.newton_iterations);
    CHECK(r.error < previous);
    CHECK(per_step < 1.0);
    previous = r.error;
    errors.push_back(r.error);
  }
  const double slope = mi::test::fitted_order(rtols, errors);
  MESSAGE("d log(error) / d log(rtol) = " << slope);
  CHECK(std::abs(slope - 2.0 / 3.0) < 0.1);
}

TEST_CASE_TEMPLATE("FSAL work counters match the tableau", Stepper, mi::DormandPrince54<3>,
                   mi::BogackiShampine32<3>) {
  const Run r = run_adaptive<Stepper>(1e-7);
  REQUIRE(r.stats.accepted > 10);
  CHECK(r.stats.rejected >= 0);
  // One f(t0, x0) at the start, then stages - 1 per trial (the first stage is the cached
  // last stage of the previous step), accepted or rejected.
  CHECK(r.stats.rhs_evals == 1 + (Stepper::stages - 1) * (r.stats.accepted + r.stats.rejected));
  CHECK(r.stats.jacobian_evals == 0);
  CHECK(r.stats.newton_iterations == 0);
}

TEST_CASE("FSAL cache: reused only at the same point, dropped by reset()") {
  mi::DormandPrince54<3> s;
  OscillatorAndExp f;
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  REQUIRE(s.step(f, t, x, 1.0) == mi::StepStatus::ok);
  CHECK(f.calls == 7);
  REQUIRE(s.step(f, t, x, 1.0) == mi::StepStatus::ok);
  CHECK(f.calls == 7 + 6 * (1 + s.stats().rejected));
  const long before = f.calls;
  s.reset();
  REQUIRE(s.step(f, t, x, 1.0) == mi::StepStatus::ok);
  CHECK(f.calls - before == 7 + 6 * (s.stats().rejected));
  // A state changed by the caller (an impact map) is not the cached point.
  const long before2 = f.calls;
  const long rejected_before = s.stats().rejected;
  x[2] += 1e-3;
  REQUIRE(s.step(f, t, x, 1.0) == mi::StepStatus::ok);
  CHECK(f.calls - before2 == 7 + 6 * (s.stats().rejected - rejected_before));
}

TEST_CASE("Rk4: four evaluations per step") {
  mi::Rk4<3> s;
  OscillatorAndExp f;
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  for (int i = 0; i < 5; ++i) REQUIRE(s.step(f, t, x, 0.01) == mi::StepStatus::ok);
  CHECK(s.stats().rhs_evals == 20);
  CHECK(f.calls == 20);
  CHECK(s.stats().accepted == 5);
}

TEST_CASE_TEMPLATE("adaptive step never passes t_limit and respects h_max", Stepper,
                   mi::DormandPrince54<3>, mi::BogackiShampine32<3>,
                   mi::ImplicitTrapezoidal<3>) {
  mi::AdaptiveOptions o;
  o.h_max = 0.05;
  Stepper s{o};
  OscillatorAndExp f;
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  // A 1 kHz controller tick: each call ends exactly on the tick.
  for (int k = 1; k <= 50; ++k) {
    const double tick = 1e-3 * k;
    while (t < tick) {
      const double t_before = t;
      REQUIRE(s.step(f, t, x, tick) == mi::StepStatus::ok);
      CHECK(t <= tick);
      CHECK(t - t_before <= o.h_max * 1.0000001);
    }
    CHECK(t == tick);
  }
  // Past the ticks, the step grows to h_max but not beyond.
  for (int i = 0; i < 40; ++i) {
    const double t_before = t;
    REQUIRE(s.step(f, t, x, 100.0) == mi::StepStatus::ok);
    CHECK(t - t_before <= o.h_max * 1.0000001);
  }
  CHECK(s.suggested_step() <= o.h_max);
  CHECK(s.step(f, t, x, t) == mi::StepStatus::ok);  // t_limit == t: nothing to do
  CHECK(s.step(f, t, x, t - 1.0) == mi::StepStatus::step_size_underflow);
}

namespace {
// Returns NaN once t passes t_bad (a sensor fault inside the loop).
struct PoisonedAfter {
  using vector = Eigen::Matrix<double, 3, 1>;
  double t_bad;
  OscillatorAndExp inner{};
  void operator()(double t, const vector& x, vector& dx) {
    inner(t, x, dx);
    if (t > t_bad) dx[1] = std::numeric_limits<double>::quiet_NaN();
  }
};
}  // namespace

TEST_CASE_TEMPLATE("non-finite derivative: status, and the state is left as it was", Stepper,
                   mi::DormandPrince54<3>, mi::BogackiShampine32<3>,
                   mi::ImplicitTrapezoidal<3>) {
  Stepper s;
  PoisonedAfter f{0.05};
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  const mi::StepStatus st = s.advance_to(f, t, x, 1.0);
  CHECK(st != mi::StepStatus::ok);
  MESSAGE("status " << std::string(mi::to_string(st)) << " at t = " << t);
  CHECK(t <= 0.05);
  CHECK(x.allFinite());
  // Starting beyond t_bad: f(t0, x0) itself is non-finite.
  double t2 = 0.5;
  auto x2 = OscillatorAndExp::initial();
  const auto x2_before = x2;
  CHECK(s.step(f, t2, x2, 1.0) == mi::StepStatus::nonfinite_state);
  CHECK(t2 == 0.5);
  CHECK(x2 == x2_before);
}

TEST_CASE("Rk4 and fixed steps: non-finite derivative leaves the state") {
  PoisonedAfter f{0.0};
  double t = 0.0;
  auto x = OscillatorAndExp::initial();
  const auto x_before = x;
  mi::Rk4<3> rk4;
  CHECK(rk4.step(f, t, x, 0.1) == mi::StepStatus::nonfinite_state);
  CHECK(t == 0.0);
  CHECK(x == x_before);
  mi::DormandPrince54<3> dp;
  CHECK(dp.step_fixed(f, t, x, 0.1) == mi::StepStatus::nonfinite_state);
  CHECK(x == x_before);
  mi::ImplicitTrapezoidal<3> tr;
  CHECK(tr.step_fixed(f, t, x, 0.1) != mi::StepStatus::ok);
  CHECK(t == 0.0);
  CHECK(x == x_before);
}

TEST_CASE("bad options throw, naming the value") {
  auto message = [](mi::AdaptiveOptions o) -> std::string {
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  mi::AdaptiveOptions o;
  CHECK(message(o).empty());
  o.rtol = -1;
  CHECK(message(o) == "rtol = -1, should be > 0");
  o = {};
  o.atol = 0;
  CHECK(message(o) == "atol = 0, should be > 0");
  o = {};
  o.rtol = std::numeric_limits<double>::quiet_NaN();
  CHECK(message(o).rfind("rtol = nan", 0) == 0);
  o = {};
  o.h_max = 1e-13;
  CHECK(message(o).rfind("h_max = 1e-13, should be >= h_min", 0) == 0);
  o = {};
  o.h_initial = 1.0;
  CHECK(message(o).rfind("h_initial = 1, should be in [h_min, h_max]", 0) == 0);
  o = {};
  o.max_rejections = 0;
  CHECK(message(o) == "max_rejections = 0, should be >= 1");
  mi::AdaptiveOptions bad;
  bad.rtol = -1;
  CHECK_THROWS_WITH_AS(mi::DormandPrince54<3>{bad}, "rtol = -1, should be > 0",
                       std::invalid_argument);
  CHECK_THROWS_AS(mi::BogackiShampine32<3>{bad}, std::invalid_argument);
  CHECK_THROWS_AS(mi::ImplicitTrapezoidal<3>{bad}, std::invalid_argument);
  mi::TrapezoidalOptions n;
  n.newton_max_iterations = 0;
  CHECK_THROWS_WITH_AS(mi::ImplicitTrapezoidal<3>({}, n),
                       "newton_max_iterations = 0, should be >= 1", std::invalid_argument);
}

TEST_CASE("to_string names every status") {
  CHECK(std::string(mi::to_string(mi::StepStatus::ok)) == "ok");
  CHECK(std::string(mi::to_string(mi::StepStatus::nonfinite_state)) == "nonfinite_state");
  CHECK(std::string(mi::to_string(mi::StepStatus::step_size_underflow)) ==
        "step_size_underflow");
  CHECK(std::string(mi::to_string(mi::StepStatus::too_many_rejections)) ==
        "too_many_rejections");
  CHECK(std::string(mi::to_string(mi::StepStatus::newton_failed)) == "newton_failed");
}
