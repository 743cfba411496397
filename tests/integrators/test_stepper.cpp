// The stepper concepts (concepts.hpp) the closed-loop runner dispatches on, and the step
// record it builds for a stepper without dense output (integrators/stepper.hpp).
#include <doctest/doctest.h>

#include <monopod/integrators/integrators.hpp>

namespace mi = monopod::integrators;

namespace {
using Vec2 = Eigen::Vector2d;

// A stepper that reports success as an int: not a stepper.
struct IntEuler {
  template <class F>
  int step(F& f, double& t, Vec2& x, double h) {
    Vec2 dx;
    f(t, x, dx);
    x += h * dx;
    t += h;
    return 0;
  }
};

// y'' = -y, (y, y') = (cos t, -sin t).
struct Oscillator {
  void operator()(double, const Vec2& x, Vec2& dx) const {
    dx[0] = x[1];
    dx[1] = -x[0];
  }
};
}  // namespace

static_assert(mi::FixedStepper<mi::Rk4<2>, Vec2>);
static_assert(!mi::AdaptiveStepper<mi::Rk4<2>, Vec2>);
static_assert(!mi::DenseOutputStepper<mi::Rk4<2>>);
static_assert(mi::AdaptiveStepper<mi::DormandPrince54<2>, Vec2>);
static_assert(mi::AdaptiveStepper<mi::BogackiShampine32<2>, Vec2>);
static_assert(mi::AdaptiveStepper<mi::ImplicitTrapezoidal<2>, Vec2>);
static_assert(mi::DenseOutputStepper<mi::DormandPrince54<2>>);
static_assert(mi::DenseOutputStepper<mi::BogackiShampine32<2>>);
static_assert(mi::DenseOutputStepper<mi::ImplicitTrapezoidal<2>>);
static_assert(!mi::FixedStepper<mi::DormandPrince54<2>, Vec2>);
static_assert(!mi::Stepper<IntEuler, Vec2>);
static_assert(!mi::Stepper<mi::Rk4<3>, Vec2>);  // sized for another state

TEST_CASE("step_record of a fixed step is the record an adaptive stepper keeps of the same step") {
  Oscillator f;
  mi::DormandPrince54<2> dp;
  double t = 0.0;
  Vec2 x(1.0, 0.0);
  REQUIRE(dp.step(f, t, x, 0.1) == mi::StepStatus::ok);
  const auto& kept = dp.last_step();
  const auto built = mi::step_record(f, kept.t0, kept.x0, kept.t1, kept.x1);
  CHECK(built.valid);
  CHECK(built.t0 == kept.t0);
  CHECK(built.t1 == kept.t1);
  CHECK((built.f0 - kept.f0).norm() < 1e-12);
  CHECK((built.f1 - kept.f1).norm() < 1e-12);
  for (const double s : {0.25, 0.5, 0.75}) {
    const double tm = kept.t0 + s * (kept.t1 - kept.t0);
    CHECK((built.interpolate(tm) - kept.interpolate(tm)).norm() < 1e-12);
    CHECK(built.interpolate(tm)[0] == doctest::Approx(std::cos(tm)).epsilon(1e-6));
  }
}
