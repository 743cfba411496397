// FRANK's step-length planner (laws/frank_step_planner.hpp, Section V) and its body
// approximations (laws/frank_step_planner_body.hpp, eqs. 16 and 21).
//   - eq. (16)'s constants: c2 * 4 (ml + mB) is the printed c2 (read J_B m_B + J_B m_l); our
//     c1 * 4 (ml + mB) is minus the sum of the printed c1's four terms (sign erratum); and
//     h = c2 phi' - c1 theta' is the model's angular momentum about the CoM in flight with
//     theta = phi (where the small-angle step is exact), to 1e-12.
//   - the planner returns within its bounds (Nelder-Mead iterations <= nm_iterations,
//     predictions <= grid + 4 + 5 nm_iterations + 1) from every state of a grid of take-off
//     states and reference steps, with a finite plan inside the search box.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/laws/frank_step_planner.hpp>

using namespace monopod;
using F = robots::Frank<double>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

TEST_CASE("eq. (16): constants from our model, the printed c2, c1's signs, momentum about the CoM") {
  const robots::FrankParams r;
  const laws::FlightBodyConstants c{r};
  const double m = r.ml + r.mB;
  const double c2_printed = 4 * r.mB * r.ml * r.l1 * r.l1 + 2 * r.mB * r.ml * r.l0 * r.l1 + 4 * r.JB * r.mB + 4 * r.JB * r.ml;
  const double c1_terms = 4 * r.Jl * r.mB + 4 * r.Jl * r.ml + r.mB * r.ml * r.l0 * r.l0 + 2 * r.l1 * r.mB * r.ml * r.l0;
  CHECK(std::abs(4 * m * c.c2 - c2_printed) < 1e-12 * c2_printed);
  CHECK(std::abs(4 * m * c.c1 + c1_terms) < 1e-12 * c1_terms);
  const F robot{r};
  for (double a : {-0.2, 0.0, 0.1})
    for (double dth : {-2.0, 0.5})
      for (double dph : {-1.0, 3.0}) {
        Vec6 q, v;
        q << 0.3, 0.2, a, a, r.l0, 0.01;
        v << 0.4, 1.0, dth, dph, 0.0, 0.2;
        const double h_model = -robot.angular_momentum_about(q, v, robot.com(q));  // clockwise
        CHECK(std::abs(c.c2 * dph - c.c1 * dth - h_model) < 1e-12);
      }
}

TEST_CASE("step planner: bounded iterations and predictions over a grid of take-off states") {
  const robots::FrankParams r;
  laws::StepPlannerParams p;
  const laws::HipPflParams hip{0.0, 0.0, 0.0, 0.05};
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, p, hip};
  const laws::FrankStepPlanner planner{pred};
  const int bound = p.grid_La0 * p.grid_ts * p.grid_u + 4 + 5 * p.nm_iterations + 1;
  int n = 0, ok = 0;
  for (double vx : {0.0, 0.3, 0.6})
    for (double vy : {1.5, 2.0})
      for (double th : {0.0, 0.08})
        for (double dph : {-0.3, 0.3})
          for (double S : {0.1, 0.2, 0.3}) {
            Vec6 q, v;
            q << 0.0, 0.01, th, -0.01, r.l0, 0.0;
            v << vx, vy, 0.3, dph, 0.0, 0.0;
            const auto res = planner.plan(q, v, S);
            ++n;
            CHECK(res.iterations <= p.nm_iterations);
            CHECK(res.evaluations <= bound);
            if (!res.ok) continue;
            ++ok;
            CHECK(res.plan.La0 >= p.La0_min);
            CHECK(res.plan.La0 <= p.La0_max);
            CHECK(res.plan.ts >= p.ts_min);
            CHECK(res.plan.ts <= p.ts_max);
            CHECK(std::abs(res.plan.u_tilde) <= p.u_tilde_max);
            CHECK(std::isfinite(res.prediction.S));
          }
  MESSAGE(ok << " of " << n << " planning states gave a plan");
  CHECK(ok == n);
}
