// Zero heap allocations in a planner call (grid, Nelder-Mead, every prediction) and in a
// tick of the step-length pipeline's planner and hip blocks.
#include "support/eigen_no_malloc.hpp"

#include <doctest/doctest.h>

#include <monopod/bus.hpp>
#include <monopod/laws/frank/step_planner/planner.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

TEST_CASE("step planner: a planning call allocates nothing") {
  const robots::FrankParams r;
  laws::HipPflParams hip;  // eq. (19) as printed: no body feedback
  hip.k_phi = hip.k_dphi = hip.k_iphi = 0.0;
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, laws::StepPlannerParams{}, hip};
  const laws::FrankStepPlanner planner{pred};
  Eigen::Matrix<double, 6, 1> q, v;
  q << 0.0, 0.01, 0.05, -0.02, r.l0, 0.0;
  v << 0.3, 1.8, 0.3, -0.1, 0.0, 0.0;
  laws::FrankStepPlanner::Result res;
  CHECK_NO_ALLOC(res = planner.plan(q, v, 0.2));
  CHECK(res.ok);
  CHECK(res.evaluations > 20);  // the survey ran
}

TEST_CASE("step planner on the paper's approximations (eqs. 12, 20, 21): a planning call allocates nothing") {
  const robots::FrankParams r;
  laws::HipPflParams hip;
  hip.k_phi = hip.k_dphi = hip.k_iphi = 0.0;
  for (int evaluations : {0, 2}) {
    laws::StepPlannerParams p;
    p.paper_stance = true;
    p.body_evaluations = evaluations;
    const laws::FrankStepPlanner planner{laws::FrankStepPredictor{r, laws::SlipProfileParams{}, p, hip}};
    Eigen::Matrix<double, 6, 1> q, v;
    q << 0.0, 0.01, 0.05, -0.02, r.l0, 0.0;
    v << 0.3, 1.8, 0.3, -0.1, 0.0, 0.0;
    laws::FrankStepPlanner::Result res;
    CHECK_NO_ALLOC(res = planner.plan(q, v, 0.2));
    CHECK(res.ok);
  }
}

TEST_CASE("step planner block: a take-off under the feasible-range reference rule allocates nothing") {
  const robots::FrankParams r;
  laws::HipPflParams hip;
  hip.k_phi = hip.k_dphi = hip.k_iphi = 0.0;
  laws::StepSequence seq;
  seq.feasible_rule = true;
  const laws::StepPlannerBlock block{laws::FrankStepPredictor{r, laws::SlipProfileParams{}, laws::StepPlannerParams{}, hip},
                                     seq};
  auto s = block.initial_state();
  bus_of<double, laws::StepPlannerBlock::inputs> b{};
  get<sig::q<6>>(b) << 0.0, 0.01, 0.05, -0.02, r.l0, 0.0;
  get<sig::dq<6>>(b) << 0.3, 1.8, 0.3, -0.1, 0.0, 0.0;
  get<sig::mode_clock>(b) << 0.0, -1.0;
  get<sig::stance>(b) = 1.0;
  block.update(s, b, 0.0, 1e-3);
  get<sig::stance>(b) = 0.0;
  CHECK_NO_ALLOC(block.update(s, b, 0.0, 1e-3));
  CHECK(s.plans == 1);
  CHECK(s.last.ok);
  CHECK(std::isfinite(s.S_ref));
}
