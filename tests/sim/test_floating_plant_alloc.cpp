// Zero heap allocations per closed-loop step of the floating robot with contact, for every
// integrator family.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>

#include "support/alloc_check.hpp"

#include "floating_fixtures.hpp"

using namespace floating_fixtures;

TEST_CASE("one step of the floating robot with contact allocates nothing, for every integrator") {
  const SpringyPlant plant = make_plant(15.0);
  constexpr int N = SpringyPlant::state_size;
  sim::ClosedLoop rk4{plant, ConstantTorque{0.1}, integrators::Rk4<N>{}, {1e-4, sim::ControllerEvaluation::continuous, 1}};
  sim::ClosedLoop dp{plant, ConstantTorque{0.1}, integrators::DormandPrince54<N>{}, {1e-4, sim::ControllerEvaluation::continuous, 1}};
  sim::ClosedLoop bs{plant, ConstantTorque{0.1}, integrators::BogackiShampine32<N>{}, {1e-4, sim::ControllerEvaluation::continuous, 1}};
  sim::ClosedLoop tr{plant, ConstantTorque{0.1}, integrators::ImplicitTrapezoidal<N>{}, {1e-3, sim::ControllerEvaluation::continuous, 1}};
  rk4.reset(0.0, standing_start());
  dp.reset(0.0, standing_start());
  bs.reset(0.0, standing_start());
  tr.reset(0.0, standing_start());
  CHECK_NO_ALLOC(CHECK(rk4.step() == Fault::none));
  CHECK_NO_ALLOC(CHECK(dp.step() == Fault::none));
  CHECK_NO_ALLOC(CHECK(bs.step() == Fault::none));
  CHECK_NO_ALLOC(CHECK(tr.step() == Fault::none));
}
