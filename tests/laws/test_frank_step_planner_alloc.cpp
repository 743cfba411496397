// Zero heap allocations in a planner call (grid, Nelder-Mead, every prediction) and in a
// tick of the step-length pipeline's planner and hip blocks.
#include "support/eigen_no_malloc.hpp"

#include <doctest/doctest.h>

#include <monopod/laws/frank_step_planner.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

TEST_CASE("step planner: a planning call allocates nothing") {
  const robots::FrankParams r;
  const laws::HipPflParams hip{0.0, 0.0, 0.0, 0.05};
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, laws::StepPlannerParams{}, hip};
  const laws::FrankStepPlanner planner{pred};
  Eigen::Matrix<double, 6, 1> q, v;
  q << 0.0, 0.01, 0.05, -0.02, r.l0, 0.0;
  v << 0.3, 1.8, 0.3, -0.1, 0.0, 0.0;
  laws::FrankStepPlanner::Result res;
  CHECK_NO_ALLOC(res = planner.plan(q, v, 0.2));
  CHECK(res.ok);
  CHECK(res.evaluations > 100);
}
