// FRANK's step-length planner (laws/frank_step_planner.hpp, Section V) and its body
// approximations (laws/frank_step_planner_body.hpp, eqs. 16 and 21).
//   - eq. (16)'s constants: c2 * 4 (ml + mB) is the printed c2 (read J_B m_B + J_B m_l); our
//     c1 * 4 (ml + mB) is minus the sum of the printed c1's four terms (sign erratum); and
//     h = c2 phi' - c1 theta' is the model's angular momentum about the CoM in flight with
//     theta = phi (where the small-angle step is exact), to 1e-12.
//   - the planner returns within its bounds (Nelder-Mead iterations <= nm_iterations,
//     predictions <= grid + 4 + 5 nm_iterations + 1) from every state of a grid of take-off
//     states and reference steps, with a finite plan inside the search box.
//   - the stance rows in closed form (FrankStepPredictor::stance_rows) equal the model's 6x6
//     H and C on the (theta, phi) rows and (theta, phi, L) columns to 1e-12, and a prediction
//     with them equals the one with the 6x6 model (with_reference_paths) to round-off
//     (1e-12 m in S, 1e-12 rad in the angles) over the grid of plans.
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

TEST_CASE("step predictor: the closed-form stance rows are the model's, and predict the same") {
  const robots::FrankParams r;
  const laws::HipPflParams hip{0.0, 0.0, 0.0, 0.05};
  const laws::StepPlannerParams p;
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, p, hip};
  const F robot{r};
  for (double th : {-0.2, 0.05})
    for (double ph : {-0.1, 0.15})
      for (double L : {0.47, 0.53})
        for (double dth : {-1.5, 2.0})
          for (double dph : {-0.7, 0.4})
            for (double dL : {-1.1, 0.6}) {
              Vec6 q, v;
              q << 0.0, 0.0, th, ph, L, 0.013;
              v << 0.0, 0.0, dth, dph, dL, -0.2;
              const auto H = robot.mass_matrix(q);
              const auto C = robot.bias(q, v);
              const auto m = pred.stance_rows(th, ph, L, dth, dph, dL);
              CHECK(std::abs(m.Htt - H(F::itheta, F::itheta)) < 1e-12);
              CHECK(std::abs(m.Htp - H(F::itheta, F::iphi)) < 1e-12);
              CHECK(std::abs(m.Htp - H(F::iphi, F::itheta)) < 1e-12);
              CHECK(std::abs(m.Hpp - H(F::iphi, F::iphi)) < 1e-12);
              CHECK(std::abs(m.HtL - H(F::itheta, F::iL)) < 1e-12);
              CHECK(std::abs(m.HpL - H(F::iphi, F::iL)) < 1e-12);
              CHECK(std::abs(m.Ct - C(F::itheta)) < 1e-12);
              CHECK(std::abs(m.Cp - C(F::iphi)) < 1e-12);
              // and the accelerations: the 6x6 stance solve with L'' prescribed (the leg row's
              // force chosen so that L'' = ddL) and the hip law's current
              const double ddL = 3.0, ut = 2.5;
              const auto a = pred.stance_acceleration(th, ph, L, dth, dph, dL, ddL, ut);
              const double nkt = r.N * r.Kt, u = pred.hip().current(q, v, ut);
              const double b0 = -nkt * u - C(F::itheta) - H(F::itheta, F::iL) * ddL;
              const double b1 = nkt * u - C(F::iphi) - H(F::iphi, F::iL) * ddL;
              const double det = H(2, 2) * H(3, 3) - H(2, 3) * H(2, 3);
              const double a2 = (H(3, 3) * b0 - H(2, 3) * b1) / det, a3 = (H(2, 2) * b1 - H(2, 3) * b0) / det;
              CHECK(std::abs(a(2) - a2) < 1e-12 * (1.0 + std::abs(a2)));
              CHECK(std::abs(a(3) - a3) < 1e-12 * (1.0 + std::abs(a3)));
              CHECK(a(0) == dth);
              CHECK(a(1) == dph);
            }
  // predictions over the planner's grid from one flight state, both ways
  const auto full = pred.with_reference_paths();
  Vec6 q, v;
  q << 0.0, 0.01, 0.05, -0.01, r.l0, 0.0;
  v << 0.35, 1.8, 0.3, 0.2, 0.0, 0.0;
  const auto td = pred.flight(q, v, pred.touchdown_angle(q, v));
  REQUIRE(td.ok);
  double worst_S = 0, worst_angle = 0;
  int n = 0;
  for (int i = 0; i < p.grid_La0; ++i)
    for (int j = 0; j < p.grid_ts; ++j)
      for (int k = 0; k < p.grid_u; ++k) {
        const laws::SlipPlan plan{p.La0_min + (p.La0_max - p.La0_min) * i / (p.grid_La0 - 1),
                                  p.ts_min + (p.ts_max - p.ts_min) * j / (p.grid_ts - 1),
                                  -p.u_tilde_max + 2 * p.u_tilde_max * k / (p.grid_u - 1)};
        const auto a = pred.predict(td, plan), b = full.predict(td, plan);
        REQUIRE(a.ok == b.ok);
        if (!a.ok) continue;
        ++n;
        worst_S = std::max(worst_S, std::abs(a.S - b.S));
        worst_angle = std::max({worst_angle, std::abs(a.theta_to - b.theta_to), std::abs(a.phi_to - b.phi_to),
                                std::abs(a.phi_td - b.phi_td)});
      }
  MESSAGE(n << " plans: closed form vs 6x6 model, S within " << worst_S << " m, angles within " << worst_angle << " rad");
  CHECK(n > 50);
  CHECK(worst_S < 1e-12);
  CHECK(worst_angle < 1e-12);
}
