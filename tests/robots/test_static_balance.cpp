// Static balance points, plant coefficients Y1, Y2, Tc, Gv (ICRA 2021 eqs. 11-15).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>

using namespace monopod::robots;

namespace {
const SpringyDip<double> icra{presets::icra2021()};

// A balance point: CoM over the foot, spring force equal to the static load on joint 2.
void check_is_balanced(const SpringyDip<double>& r, const BalancePoint<double>& bp) {
  CHECK(bp.converged);
  CHECK(bp.iterations <= 10);
  CHECK(std::abs(r.com_fixed(bp.q).x()) < 1e-14);
  CHECK(r.com_fixed(bp.q).y() > 0);
  const Eigen::Vector3d C = r.bias_fixed(bp.q, Eigen::Vector3d::Zero());
  CHECK(std::abs(C(0)) < 1e-12);                                   // eq. (4): L' = 0
  CHECK(std::abs(C(1) - r.spring_force(bp.q(1), 0.0)) < 1e-11);    // tau_s = C2
}

// qa' = Y1 L + Y2 L'' must reproduce the commanded qa' for any (dq1, dq3) with dq2 = 0,
// with L from eq. (6) and L'' = -g m cx' from eqs. (5), (8).
void check_plant(const SpringyDip<double>& r, const BalancePoint<double>& bp, Angle a) {
  const auto H = r.fixed_dynamics(bp.q, Eigen::Vector3d::Zero()).H;
  const double g = r.params().g;
  for (const auto& [dq1, dq3] : {std::pair{1.0, 0.0}, std::pair{0.0, 1.0}, std::pair{-0.4, 2.0}}) {
    const double L = H(1, 1) * dq1 + H(1, 3) * dq3;
    const double Ldd = -g * (H(0, 1) * dq1 + H(0, 3) * dq3);
    const double qa_dot = a == Angle::relative ? dq3 : dq1 + dq3;
    CHECK(bp.Y1 * L + bp.Y2 * Ldd == doctest::Approx(qa_dot).scale(1.0));
  }
  const double m = r.total_mass();
  CHECK(bp.Tc == doctest::Approx(std::sqrt(-bp.Y2 / bp.Y1)));
  CHECK(bp.Y1 == doctest::Approx(1.0 / (m * g * bp.Tc * bp.Tc * bp.Gv)));   // eq. (15)
  CHECK(bp.Y2 == doctest::Approx(-1.0 / (m * g * bp.Gv)));
}
}  // namespace

TEST_CASE("balance points satisfy cx = 0 and the spring equation, both angle choices") {
  for (const char* name : {"icra2021", "hosm", "hosm-failed"}) {
    const SpringyDip<double> r(presets::by_name(name));
    for (double qa : {-1.2, -0.5, 0.0, 0.4, 1.1343}) {
      CAPTURE(name);
      CAPTURE(qa);
      const auto rel = balance_point(r, qa, Angle::relative);
      check_is_balanced(r, rel);
      CHECK(rel.q(2) == qa);
      check_plant(r, rel, Angle::relative);
      const auto ab = balance_point(r, qa, Angle::absolute);
      check_is_balanced(r, ab);
      CHECK(ab.q(0) + ab.q(2) == doctest::Approx(qa));
      check_plant(r, ab, Angle::absolute);
    }
  }
}

TEST_CASE("qa = q3: Tc^2 = H11 / (m g cy), the rigid toppling time constant") {
  const auto bp = balance_point(icra, 0.3, Angle::relative);
  const auto H = icra.mass_matrix_fixed(bp.q);
  const double m = icra.total_mass(), g = icra.params().g;
  CHECK(bp.Tc * bp.Tc == doctest::Approx(H(0, 0) / (m * g * icra.com_fixed(bp.q).y())));
}

// ICRA 2021 Section VI: "Tc varies between 0.2112 s at qa = -1.0087 rad and 0.287 s at
// qa = 1.1343 rad" (qa = q3, Table I). Our balanced-configuration values, with the spring
// holding the load, are 0.21191 s (+0.34 %) and 0.28954 s (+0.88 %): within 1 %. The
// residual is not explained by the spring: the rigid leg locked at the paper's
// q2 = -0.01065 m gives 0.21182 s and 0.28961 s. The paper's figures are read from its
// simulation "in this action sequence", i.e. at leaning (not exactly balanced) states.
TEST_CASE("Tc at the ICRA 2021 balanced configurations (Section VI)") {
  const auto lo = balance_point(icra, -1.0087, Angle::relative);
  const auto hi = balance_point(icra, 1.1343, Angle::relative);
  CHECK(lo.Tc == doctest::Approx(0.2112).epsilon(0.01));
  CHECK(hi.Tc == doctest::Approx(0.287).epsilon(0.01));
  // our own values, to 1e-4 s, so a regression in the model cannot hide inside the 1 %
  CHECK(lo.Tc == doctest::Approx(0.21191).epsilon(5e-4));
  CHECK(hi.Tc == doctest::Approx(0.28954).epsilon(5e-4));
}

// The paper locks the rigid leg at q2 = -0.01065 m "when the robot is balanced, q3 = 0 and
// the spring is holding the weight of the upper leg and torso". From Table I and
// K = 2000 N/m the static balance gives q2 = -0.009680 m at q1 = 0.5393 rad:
// the spring carries (m2 + m3) g cos q1 = 19.36 N. -0.01065 m would need 21.3 N,
// i.e. cos q1 = 0.944 (q1 = 0.335 rad), which is not a balanced lean for q3 = 0; the
// vertical-leg value (m2 + m3) g / K = 0.011282 m is larger still. See docs.
TEST_CASE("static q2 at qa = 0 (ICRA preset) vs the paper's -0.01065 m") {
  const auto bp = balance_point(icra, 0.0, Angle::relative);
  const auto& p = icra.params();
  CHECK(bp.q(1) == doctest::Approx(-0.009680).epsilon(1e-4));
  CHECK(bp.q(0) == doctest::Approx(0.53932).epsilon(1e-4));
  CHECK(bp.q(1) == doctest::Approx(-(p.m2 + p.m3) * p.g * std::cos(bp.q(0)) / p.K));
  CHECK(std::abs(bp.q(1) - (-0.01065)) > 5e-4);  // documented discrepancy
}

TEST_CASE("rigid leg: q2 stays locked, cx = 0, same Y formulas") {
  const double q2 = balance_point(icra, 0.0, Angle::relative).q(1);
  const RigidDip<double> rigid(icra, q2);
  for (Angle a : {Angle::relative, Angle::absolute}) {
    for (double qa : {-1.0087, 0.0, 1.1343}) {
      const auto bp = balance_point(rigid, qa, a);
      CHECK(bp.converged);
      CHECK(bp.q(1) == q2);
      CHECK(std::abs(icra.com_fixed(bp.q).x()) < 1e-14);
      check_plant(icra, bp, a);
    }
  }
  // at qa = 0 the rigid balance point is the springy one (it was locked there)
  const auto s0 = balance_point(icra, 0.0, Angle::relative);
  const auto r0 = balance_point(rigid, 0.0, Angle::relative);
  CHECK(r0.q(0) == doctest::Approx(s0.q(0)).epsilon(1e-12));
  CHECK(r0.Tc == doctest::Approx(s0.Tc).epsilon(1e-12));
}

TEST_CASE("no balance point: the error names qa") {
  // A torso whose CoM reaches further (0.9 m) than the whole leg's first moment can
  // compensate cannot be held horizontal (qa = q1 + q3 = 0) by any lean of the leg.
  auto p = presets::icra2021();
  p.l3 = 1.0;
  p.c3 = 0.9;
  p.m3 = 5.0;
  const SpringyDip<double> r(p);
  try {
    (void)balance_point(r, 0.0, Angle::absolute);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("qa = 0 rad (absolute") != std::string::npos);
  }
  CHECK_NOTHROW((void)balance_point(r, 0.0, Angle::relative));
}

TEST_CASE("Newton's iteration bound is honoured") {
  const auto bp = balance_point(icra, 0.5, Angle::relative, 1);
  CHECK(bp.iterations == 1);
  CHECK_FALSE(bp.converged);
}
