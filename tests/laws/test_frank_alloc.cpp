// Zero heap allocations per tick of FRANK's hopping pipeline (reference, hip PFL, HOPFL,
// Raibert, flight law, current limit) on the hybrid plant, across touchdown and take-off.
#include "support/eigen_no_malloc.hpp"

#include <doctest/doctest.h>

#include <scenarios/frank_hopping/simulation.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

TEST_CASE("frank: a tick of the HOPFL hopping pipeline allocates nothing, events included") {
  using namespace scenarios::frank_hopping_detail;
  const scenarios::FrankHoppingParams o;
  laws::RaibertParams rp;
  rp.K = o.K_raibert;
  const F robot{o.robot};
  const scenarios::frank_hopping_detail::Plant plant{robot};
  integrators::AdaptiveOptions io;
  io.rtol = o.rtol;
  io.atol = o.atol;
  sim::ClosedLoop loop{plant, controller(o, rp), integrators::DormandPrince54<scenarios::frank_hopping_detail::Plant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  Vec6 q = Vec6::Zero(), v = Vec6::Zero();
  q(F::iy) = o.drop_height;
  q(F::iL) = o.robot.l0;
  loop.reset(0.0, scenarios::frank_hopping_detail::Plant::pack(q, v), robots::frank_flight);
  REQUIRE(!any(loop.step()));  // first step outside (nothing is lazily built, but be fair)
  const long events0 = loop.state().events;
  CHECK_NO_ALLOC(for (int k = 0; k < 600; ++k) loop.step());  // 0.6 s: touchdown, stance, take-off
  CHECK(loop.state().events - events0 >= 2);
  CHECK(loop.state().faults == Fault::none);
}
