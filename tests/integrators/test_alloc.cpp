// Zero heap allocations in the hot path: one RK4 step, one adaptive DP5(4) and BS3(2) step,
// one implicit trapezoidal step (adaptive and fixed, with its finite-difference Jacobian
// and LU), an advance over many steps, and event location, all on the 5-state contact
// point mass.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include "support/alloc_check.hpp"

#include <monopod/integrators/integrators.hpp>

#include "point_mass.hpp"

namespace mi = monopod::integrators;
using mi::test::PointMassOnGround;
using Vec5 = PointMassOnGround::vector;

namespace {
Vec5 landing_state() {
  Vec5 x;
  x << 1e-3, -1.0, 0.0, 0.3, 0.0;  // 1 mm above ground, falling and sliding
  return x;
}
}  // namespace

TEST_CASE("no allocation: Rk4 step") {
  PointMassOnGround f;
  mi::Rk4<5> stepper;
  double t = 0.0;
  Vec5 x = landing_state();
  const double h = 1e-5;
  CHECK_NO_ALLOC(stepper.step(f, t, x, h););
  CHECK_NO_ALLOC(for (int i = 0; i < 1000; ++i) stepper.step(f, t, x, h););
  CHECK(x[0] < 0.0);  // it did reach the ground, so the contact branch ran
}

TEST_CASE_TEMPLATE("no allocation: adaptive step", Stepper, mi::DormandPrince54<5>,
                   mi::BogackiShampine32<5>, mi::ImplicitTrapezoidal<5>, mi::Esdirk32<5>) {
  PointMassOnGround f;
  Stepper stepper;
  double t = 0.0;
  Vec5 x = landing_state();
  // The first step (Jacobian, LU, caches) and later ones.
  CHECK_NO_ALLOC(stepper.step(f, t, x, 1.0););
  CHECK_NO_ALLOC(stepper.advance_to(f, t, x, 0.05););
  CHECK(x[0] < 0.0);
  CHECK_NO_ALLOC(stepper.reset(); stepper.step(f, t, x, 1.0););
  const auto height = [](double, const Vec5& s) { return s[0]; };
  CHECK_NO_ALLOC((void)mi::locate_event(stepper.last_step(), height, mi::Direction::either););
}

TEST_CASE("no allocation: fixed steps of the adaptive steppers") {
  PointMassOnGround f;
  mi::ImplicitTrapezoidal<5> tr;
  mi::DormandPrince54<5> dp;
  double t = 0.0;
  Vec5 x = landing_state();
  const double h = 1e-4;
  CHECK_NO_ALLOC(tr.step_fixed(f, t, x, h););
  CHECK_NO_ALLOC(for (int i = 0; i < 100; ++i) tr.step_fixed(f, t, x, h););
  CHECK_NO_ALLOC(dp.step_fixed(f, t, x, 1e-6););
  mi::Esdirk32<5> es;
  CHECK_NO_ALLOC(for (int i = 0; i < 100; ++i) es.step_fixed(f, t, x, h););
  const monopod::contact::Compliant ground;
  CHECK_NO_ALLOC((void)ground.force(-1e-4, 0.1, -0.2, 1e-6););
}
