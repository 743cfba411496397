// FRANK's step-length planner (laws/frank/step_planner/planner.hpp, Section V) and its body
// approximations (laws/frank/step_planner/body.hpp, eqs. 16 and 21).
//   - eq. (16)'s constants: c2 * 4 (ml + mB) is the printed c2 (read J_B m_B + J_B m_l); our
//     c1 * 4 (ml + mB) is minus the sum of the printed c1's four terms (sign erratum); and
//     h = c2 phi' - c1 theta' is the model's angular momentum about the CoM in flight with
//     theta = phi (where the small-angle step is exact), to 1e-12.
//   - the planner returns within its bounds (Nelder-Mead iterations <= nm_iterations,
//     predictions <= FrankStepPlanner::evaluation_bound) from every state of a grid of
//     take-off states and reference steps, with a finite plan inside the search box.
//   - search = root: each node's u~ puts the predicted phi_TD on the target to root_tolerance
//     where a root exists in the box (checked against a scan of u~ for a sign change), every
//     node in the feasible range passes the filter, a reference inside the range is met to
//     step_tolerance with the filter passed, and the plan comes from step iv; with search =
//     grid (the paper's grid read literally, u~ on 5 points) no grid point passes the filter
//     from the same state (what kept step iv from running).
//   - the reference rule: at a period's first take-off S_r = S_min + f (S_max - S_min), held
//     over the period; the fractions cycle.
//   - the stance rows in closed form (FrankStepPredictor::stance_rows) equal the model's 6x6
//     H and C on the (theta, phi) rows and (theta, phi, L) columns to 1e-12, and a prediction
//     with them equals the one with the 6x6 model (with_reference_paths) to round-off
//     (1e-12 m in S, 1e-12 rad in the angles) over the grid of plans.
//   - eqs. (17)-(18) linearised about the stance trajectory (HipPfl::linearisation) against
//     central differences of the model's stance rows (L, L', L'' held) to 1e-6 of each row's
//     scale; the reduction at rest (g, not g + L'') fails the same check where L'' != 0.
//   - eq. (21): the paper's two passes against the equation integrated (RK4), the passes'
//     convergence, RK4's grid error.
//   - eqs. (20)-(21) as assembled against the model's nonlinear stance rows under eq. (19) at
//     small angles (0.5 % of the angle scale; the reduction at rest is off by far more).
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/bus.hpp>
#include <monopod/laws/frank/step_planner/planner.hpp>
#include <vector>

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
  laws::HipPflParams hip;  // eq. (19) as printed: no body feedback
  hip.k_phi = hip.k_dphi = hip.k_iphi = 0.0;
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, p, hip};
  const laws::FrankStepPlanner planner{pred};
  const int bound = planner.evaluation_bound();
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
  laws::HipPflParams hip;  // eq. (19) as printed: no body feedback
  hip.k_phi = hip.k_dphi = hip.k_iphi = 0.0;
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

namespace {
laws::HipPflParams printed_hip() {
  laws::HipPflParams hip;
  hip.k_phi = hip.k_dphi = hip.k_iphi = 0.0;
  return hip;
}
// The planning state (first flight tick) of the 12th take-off of the default frank-step-length
// run, foot moved to x = 0.
void takeoff_state(Vec6& q, Vec6& v) {
  q << 0.0, 0.00150448, 0.0564894, -0.00795587, 0.543, 0.0316748;
  v << 0.177271, 1.89681, 0.396604, -0.174252, 0.0, 0.594192;
}
}  // namespace

TEST_CASE("step planner, search = root: u~ solved for an upright body, the feasible range, step iv") {
  const robots::FrankParams r;
  laws::StepPlannerParams p;
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, p, printed_hip()};
  const laws::FrankStepPlanner planner{pred};
  Vec6 q, v;
  takeoff_state(q, v);
  laws::FrankStepPlanner::Survey sv;
  planner.survey(q, v, 0.0, 0.0, sv);
  REQUIRE(sv.ok);
  CHECK(sv.evaluations <= p.grid_La0 * p.grid_ts * p.root_iterations);
  int roots = 0;
  for (int i = 0; i < p.grid_La0; ++i)
    for (int j = 0; j < p.grid_ts; ++j) {
      const auto& n = sv.nodes[static_cast<std::size_t>(i * p.grid_ts + j)];
      const double La0 = p.La0_min + (p.La0_max - p.La0_min) * i / (p.grid_La0 - 1);
      const double ts = p.ts_min + (p.ts_max - p.ts_min) * j / (p.grid_ts - 1);
      // a root exists in the box where phi_TD - 0 changes sign over a scan of u~
      bool sign_change = false;
      double last = NAN;
      for (int k = 0; k <= 48; ++k) {
        const double u = -p.u_tilde_max + 2 * p.u_tilde_max * k / 48.0;
        const auto pr = pred.predict(sv.td, laws::SlipPlan{La0, ts, u});
        if (!pr.ok) continue;
        if (std::isfinite(last) && (last < 0) != (pr.phi_td < 0)) sign_change = true;
        last = pr.phi_td;
      }
      if (sign_change) {
        CHECK(n.converged);
        ++roots;
      }
      if (n.converged) {
        const auto pr = pred.predict(sv.td, laws::SlipPlan{La0, ts, n.u});
        CHECK(std::abs(pr.phi_td) < p.root_tolerance);
        CHECK(pr.S == doctest::Approx(n.S).epsilon(1e-12));
      }
      if (n.ok) {
        CHECK(std::abs(n.phi) < p.phi_thresh);
        CHECK(n.S >= sv.S_min);
        CHECK(n.S <= sv.S_max);
      }
    }
  MESSAGE(roots << " of " << p.grid_La0 * p.grid_ts << " nodes have a root; feasible range [" << sv.S_min << ", "
                << sv.S_max << "] m over " << sv.feasible << " nodes");
  REQUIRE(sv.feasible >= 4);
  REQUIRE(sv.S_max > sv.S_min + 0.02);
  for (double f : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const double S_r = sv.S_min + f * (sv.S_max - sv.S_min);
    const auto res = planner.choose(sv, S_r);
    REQUIRE(res.ok);
    MESSAGE("f = " << f << ": S_r " << S_r << ", predicted " << res.prediction.S << ", step " << static_cast<int>(res.step));
    CHECK(std::abs(res.prediction.S - S_r) < 10 * p.step_tolerance);
    CHECK(std::abs(res.prediction.phi_td) < p.phi_thresh);
    CHECK((res.step == laws::FrankStepPlanner::PlanStep::grid_curve ||
           res.step == laws::FrankStepPlanner::PlanStep::grid_refined ||
           res.step == laws::FrankStepPlanner::PlanStep::grid_closest));
    CHECK(res.evaluations <= planner.evaluation_bound());
  }
  // The paper's grid read literally (u~ on 5 points over +-12 rad/s^2): from the same state no
  // point passes the 1.5 deg filter, so step iv cannot run.
  laws::StepPlannerParams pg = p;
  pg.search = laws::PlannerSearch::grid;
  const laws::FrankStepPlanner grid_planner{laws::FrankStepPredictor{r, laws::SlipProfileParams{}, pg, printed_hip()}};
  int grid_pass = 0, grid_points = 0;
  for (int i = 0; i < pg.grid_La0; ++i)
    for (int j = 0; j < pg.grid_ts; ++j)
      for (int k = 0; k < pg.grid_u; ++k) {
        const laws::SlipPlan s{pg.La0_min + (pg.La0_max - pg.La0_min) * i / (pg.grid_La0 - 1),
                               pg.ts_min + (pg.ts_max - pg.ts_min) * j / (pg.grid_ts - 1),
                               -pg.u_tilde_max + 2 * pg.u_tilde_max * k / (pg.grid_u - 1)};
        const auto pr = grid_planner.predictor().predict(sv.td, s);
        ++grid_points;
        if (pr.ok && std::abs(pr.phi_td) < pg.phi_thresh) ++grid_pass;
      }
  MESSAGE("search = grid: " << grid_pass << " of " << grid_points << " grid points pass the filter; search = root: "
                            << sv.feasible << " of " << p.grid_La0 * p.grid_ts << " (La0, t_s) nodes");
  CHECK(grid_pass < sv.feasible);
}

TEST_CASE("step planner block: references from the feasible range, held over a period, fractions cycled") {
  const robots::FrankParams r;
  laws::StepPlannerParams p;
  p.bias_hops = 0;  // the body target stays 0: the ranges below are the block's
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, p, printed_hip()};
  laws::StepSequence seq;
  seq.feasible_rule = true;
  seq.hops_per_reference = 2;
  seq.fractions = {0.2, 0.8};
  const laws::StepPlannerBlock block{pred, seq};
  const laws::FrankStepPlanner& planner = block.planner();
  auto s = block.initial_state();
  Vec6 q, v;
  takeoff_state(q, v);
  const auto make_bus = [](const Vec6& qq, const Vec6& vv, double stance) {
    bus_of<double, laws::StepPlannerBlock::inputs> b{};
    get<sig::q<6>>(b) = qq;
    get<sig::dq<6>>(b) = vv;
    get<sig::stance>(b) = stance;
    get<sig::mode_clock>(b) << 0.0, -1.0;
    return b;
  };
  std::vector<double> refs, lo, hi;
  for (int hop = 0; hop < 5; ++hop) {
    Vec6 qh = q, vh = v;
    vh(0) += 0.02 * hop;  // another take-off state each hop
    // stance then flight: the take-off tick plans
    const auto bus_stance = make_bus(qh, vh, 1.0);
    block.update(s, bus_stance, 0.0, 1e-3);
    const auto bus_flight = make_bus(qh, vh, 0.0);
    block.update(s, bus_flight, 0.0, 1e-3);
    refs.push_back(s.S_ref);
    laws::FrankStepPlanner::Survey sv;
    planner.survey(qh, vh, 0.0, 0.0, sv);
    lo.push_back(sv.S_min);
    hi.push_back(sv.S_max);
  }
  REQUIRE(s.plans == 5);
  // periods: hops {0, 1} f = 0.2 from hop 0's range, {2, 3} f = 0.8 from hop 2's, {4} f = 0.2
  CHECK(refs[0] == doctest::Approx(lo[0] + 0.2 * (hi[0] - lo[0])).epsilon(1e-3));
  CHECK(refs[1] == refs[0]);
  CHECK(refs[2] == doctest::Approx(lo[2] + 0.8 * (hi[2] - lo[2])).epsilon(1e-3));
  CHECK(refs[3] == refs[2]);
  CHECK(refs[4] == doctest::Approx(lo[4] + 0.2 * (hi[4] - lo[4])).epsilon(1e-3));
}

TEST_CASE("BodyTrim: integral of the body angle into u~0, bounded, held on a bad input") {
  laws::HipPflParams p;
  p.k_iphi = 30.0;
  p.u_trim_max = 5.0;
  const laws::BodyTrim trim{p};
  auto s = trim.initial_state();
  bus_of<double, laws::BodyTrim::inputs> b{};
  get<sig::q<6>>(b) << 0.0, 0.0, 0.0, 0.1, 0.543, 0.0;  // leaning forward (+phi) by 0.1 rad
  for (int k = 0; k < 100; ++k) trim.update(s, b, 0.0, 1e-3);
  CHECK(s.u0 == doctest::Approx(30.0 * 0.1 * 0.1).epsilon(1e-12));  // k_iphi phi t
  for (int k = 0; k < 10000; ++k) trim.update(s, b, 0.0, 1e-3);
  CHECK(s.u0 == 5.0);  // anti-windup bound
  get<sig::q<6>>(b)(3) = NAN;
  trim.update(s, b, 0.0, 1e-3);
  CHECK(s.u0 == 5.0);
  bus_of<double, laws::BodyTrim::outputs> out{};
  trim.output(s, b, out, 0.0);
  CHECK(get<sig::u_tilde>(out) == 5.0);
  CHECK(any(get<sig::trim_status>(out)));
}

namespace {
// (theta'', phi'') of the model's stance rows (the 6x6 H and C, foot pinned) with L, L', L''
// prescribed and the hip current u [A] given: open loop, no small-angle step.
Eigen::Vector2d stance_rows_accel(const F& robot, const Eigen::Matrix<double, 5, 1>& x, double L, double dL, double ddL) {
  const auto& r = robot.params();
  Vec6 q, v;
  q << 0.0, 0.0, x(0), x(1), L, 0.0;
  v << 0.0, 0.0, x(2), x(3), dL, 0.0;
  const auto H = robot.mass_matrix(q);
  const auto C = robot.bias(q, v);
  const double nkt = r.N * r.Kt;
  const double b0 = -nkt * x(4) - C(F::itheta) - H(F::itheta, F::iL) * ddL;
  const double b1 = nkt * x(4) - C(F::iphi) - H(F::iphi, F::iL) * ddL;
  const double a = H(2, 2), b = H(2, 3), d = H(3, 3), det = a * d - b * b;
  return {(d * b0 - b * b1) / det, (a * b1 - b * b0) / det};
}
// The Jacobian of stance_rows_accel in (theta, phi, theta', phi', u) at 0, central differences.
Eigen::Matrix<double, 2, 5> stance_rows_jacobian(const F& robot, double L, double dL, double ddL) {
  Eigen::Matrix<double, 2, 5> J;
  for (int j = 0; j < 5; ++j) {
    const double h = j == 4 ? 1e-4 : 1e-6;
    Eigen::Matrix<double, 5, 1> xp = Eigen::Matrix<double, 5, 1>::Zero(), xm = xp;
    xp(j) = h;
    xm(j) = -h;
    J.col(j) = (stance_rows_accel(robot, xp, L, dL, ddL) - stance_rows_accel(robot, xm, L, dL, ddL)) / (2 * h);
  }
  return J;
}
Eigen::Matrix<double, 2, 5> derived_jacobian(const laws::HipPfl::StanceLinearisation& s) {
  Eigen::Matrix<double, 2, 5> J;
  J << s.A_th - s.Xi, s.Xi, s.B_th, 0.0, s.Om_th, s.A_ph - s.Kp, s.Kp, s.B_ph, 0.0, s.Om_ph;
  return J;
}
}  // namespace

// Eqs. (17)-(18) derived again: HipPfl::linearisation against a central-difference
// linearisation of the model's stance rows (L, L', L'' held: the leg on its planned path) about
// theta = phi = 0. Entry by entry to 1e-6 of the row's scale; the reduction at rest (g in xi and
// kappa: HipPfl::coefficients, what eq. 19 uses) fails the same check by a factor g/(g + L'').
TEST_CASE("eqs. (17)-(18): the stance linearisation against finite differences of the model") {
  const robots::FrankParams r;
  const F robot{r};
  const laws::HipPfl hip{r, printed_hip()};
  double worst = 0, worst_rest = 0;
  for (double L : {0.44, 0.49, 0.54})
    for (double dL : {-1.3, 0.0, 0.9})
      for (double ddL : {0.0, 12.0, 30.0}) {
        const auto lin = hip.linearisation(L, dL, ddL);
        const Eigen::Matrix<double, 2, 5> fd = stance_rows_jacobian(robot, L, dL, ddL), J = derived_jacobian(lin);
        for (int i = 0; i < 2; ++i) {
          const double scale = fd.row(i).cwiseAbs().maxCoeff();
          const double e = (J.row(i) - fd.row(i)).cwiseAbs().maxCoeff() / scale;
          CHECK(e < 1e-6);
          worst = std::max(worst, e);
        }
        // the reduction at rest
        double om, xi, omp, ka;
        hip.coefficients(L, om, xi, omp, ka);
        CHECK(std::abs(om - lin.Om_th) < 1e-12 * std::abs(om));
        CHECK(std::abs(omp - lin.Om_ph) < 1e-12 * std::abs(omp));
        const double k_rest = std::abs(ka - fd(1, 1)) / std::abs(fd(1, 1)), x_rest = std::abs(xi - fd(0, 1)) / std::abs(fd(0, 1));
        if (ddL == 0.0) {
          CHECK(k_rest < 1e-6);
          CHECK(x_rest < 1e-6);
        } else {
          CHECK(k_rest > 0.5);  // 12 m/s^2 beside g: kappa and xi are off by more than half
          CHECK(x_rest > 0.5);
          worst_rest = std::max({worst_rest, k_rest, x_rest});
        }
      }
  MESSAGE("derived vs finite differences: worst " << worst << " of the row's scale; the reduction at rest off by up to "
                                                  << worst_rest << " (relative) where L'' != 0");
  // without leg mass the leg rows are the SLIP's (eq. 2) and the body's own terms vanish
  robots::FrankParams r0 = r;
  r0.ml = 1e-12;
  r0.Jl = 1e-12;
  const laws::HipPfl hip0{r0, printed_hip()};
  const auto s = hip0.linearisation(0.5, -1.0, 10.0);
  CHECK(std::abs(s.A_th - r.g / 0.5) < 1e-9);
  CHECK(std::abs(s.B_th - 2.0 * 1.0 / 0.5) < 1e-9);
  CHECK(std::abs(s.A_ph) < 1e-9);
  CHECK(std::abs(s.B_ph) < 1e-9);
  CHECK(std::abs(s.Kp + 0.5 / r.l1 * s.Xi) < 1e-9 * std::abs(s.Kp));  // eq. (18)'s -(L/l1) xi
}

// Eq. (21) evaluated as the paper does (two passes: phi = phi0, integrate twice, evaluate again
// on that guess, integrate twice) against eq. (21) integrated exactly (RK4 on the 16-interval
// grid, itself checked against 1024 intervals), along a planned stance with the series' theta.
TEST_CASE("eq. (21): the paper's two passes against the integrated equation") {
  const robots::FrankParams r;
  const laws::HipPfl hip{r, printed_hip()};
  const laws::SlipProfileParams pp;
  double worst_pass2[2] = {0, 0}, worst_quad = 0, worst_conv = 0, worst_rk = 0;
  int n = 0;
  for (double Ltd : {-0.8, -1.2})
    for (double ut : {-6.0, 0.0, 6.0})
      for (double th0 : {-0.08, -0.04})
        for (double ph0 : {-0.01, 0.015}) {
          const laws::SlipPlan plan{0.02, 0.08, ut};
          const laws::SlipLegProfile prof{r.l0, pp, Ltd, plan};
          const double T = prof.takeoff_time();
          std::array<laws::SlipSeries<1>, laws::SlipLegProfile::max_pieces> series;
          prof.angle_series(th0, 1.0, ut, r.g, prof.piece_at(T), series);
          const auto theta_at = [&](double tau, double& a, double& da) { prof.angle(series, tau, a, da); };
          const auto leg_at = [&](double tau) { return prof.at(tau); };
          for (int variant = 0; variant < 2; ++variant) {
            laws::StanceApproxOptions o;
            o.leg_acceleration = o.leg_mass_terms = variant == 1;  // 0: eq. (21) as derived at rest
            laws::StanceBodyApprox<16> exact, two, six, ten;
            laws::StanceBodyApprox<1024> fine;
            o.evaluations = 0;
            exact.solve(hip, T, ph0, 0.2, ut, theta_at, leg_at, o);
            fine.solve(hip, T, ph0, 0.2, ut, theta_at, leg_at, o);
            o.evaluations = 2;
            two.solve(hip, T, ph0, 0.2, ut, theta_at, leg_at, o);
            o.evaluations = 6;
            six.solve(hip, T, ph0, 0.2, ut, theta_at, leg_at, o);
            o.evaluations = 10;
            ten.solve(hip, T, ph0, 0.2, ut, theta_at, leg_at, o);
            worst_rk = std::max({worst_rk, std::abs(exact.phi.back() - fine.phi.back()),
                                 std::abs(exact.theta.back() - fine.theta.back())});
            worst_pass2[variant] = std::max(worst_pass2[variant], std::abs(two.phi.back() - exact.phi.back()));
            // the passes converge (Picard) to the trapezoidal solution of the grid, which is
            // within the grid's quadrature error of the exact one
            worst_conv = std::max(worst_conv, std::abs(six.phi.back() - ten.phi.back()));
            worst_quad = std::max(worst_quad, std::abs(ten.phi.back() - fine.phi.back()));
          }
          ++n;
        }
  MESSAGE(n << " stances: phi at take-off, two passes vs integrated: " << worst_pass2[0] * 180 / M_PI
            << " deg (coefficients at rest), " << worst_pass2[1] * 180 / M_PI
            << " deg (linearised about the trajectory); 6 vs 10 passes " << worst_conv * 180 / M_PI
            << " deg; 10 passes (the grid's trapezoidal solution) vs integrated " << worst_quad * 180 / M_PI
            << " deg; RK4 16 vs 1024 intervals " << worst_rk * 180 / M_PI << " deg");
  // RK4 on 16 intervals: L''' steps at the profile's corners (and theta at the series' pieces),
  // which the grid does not resolve; 1e-4 rad is 0.006 deg
  CHECK(worst_rk < 1e-4);
  CHECK(worst_conv < 1e-6);
  CHECK(worst_quad < 2e-3);
  // what the paper's two passes leave grows with the body's term: g + L'' makes it 3-4 times g's
  CHECK(worst_pass2[1] > 5 * worst_pass2[0]);
}

// Eqs. (20)-(21) as assembled (StanceBodyApprox, the correction of eq. 20 with eq. 21)
// against the model's nonlinear stance rows under eq. (19) (FrankStepPredictor::reduced_stance)
// at small angles, where the linearisation is exact to second order: the series at order 3
// (its truncation below the comparison's scale) and both integrated finely. The reduction at
// rest fails the same comparison.
TEST_CASE("eqs. (20)-(21) against the model's stance rows at small angles") {
  const robots::FrankParams r;
  laws::StepPlannerParams p;
  p.stance_steps = 100;
  const laws::FrankStepPredictor pred{r, laws::SlipProfileParams{}, p, printed_hip()};
  double worst[2] = {0, 0};
  const double s = 1e-3;  // angle scale [rad]
  for (double Ltd : {-0.8, -1.2})
    for (double La0 : {0.0, 0.04})
      for (double ut : {-3.0, 4.0})
        for (double ph0 : {-1.0, 2.0}) {
          const laws::SlipPlan plan{La0, 0.08, ut * s};
          const laws::SlipLegProfile prof{r.l0, laws::SlipProfileParams{}, Ltd, plan};
          const double T = prof.takeoff_time();
          laws::FrankStepPredictor::Touchdown td;
          td.ok = true;
          td.q << 0.0, 0.0, -2.0 * s, ph0 * s, r.l0, 0.0;
          td.v << 0.0, 0.0, 10.0 * s, -3.0 * s, Ltd, 0.0;
          double th, dth, ph, dph;
          pred.reduced_stance(td, prof, plan.u_tilde, T, th, dth, ph, dph);
          std::array<laws::SlipSeries<3>, laws::SlipLegProfile::max_pieces> series;
          prof.angle_series(td.q(F::itheta), td.v(F::itheta), plan.u_tilde, r.g, prof.piece_at(T), series);
          for (int variant = 0; variant < 2; ++variant) {
            laws::StanceApproxOptions o;
            o.leg_acceleration = o.leg_mass_terms = variant == 1;
            laws::StanceBodyApprox<256> b;
            b.solve(
                pred.hip(), T, td.q(F::iphi), td.v(F::iphi), plan.u_tilde,
                [&](double tau, double& a, double& da) { prof.angle(series, tau, a, da); },
                [&](double tau) { return prof.at(tau); }, o);
            worst[variant] = std::max({worst[variant], std::abs(b.theta.back() - th) / s, std::abs(b.phi.back() - ph) / s});
          }
        }
  MESSAGE("take-off angles vs the model's rows, relative to the 1e-3 rad scale: " << worst[1]
          << " linearised about the stance, " << worst[0] << " reduced at rest");
  CHECK(worst[1] < 0.005);
  CHECK(worst[0] > 10 * worst[1]);
}
