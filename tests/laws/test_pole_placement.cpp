// Pole placement (eqs. 17-18): the closed loop of Fig. 2 has exactly the requested poles.
#include <doctest/doctest.h>

#include <algorithm>
#include <complex>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include <monopod/laws/balance/balance_law.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/torque_map.hpp>
#include <monopod/laws/balance/zero_insertion.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "laws_test_support.hpp"

using namespace monopod;

namespace {
// Closed-loop matrix of x = (L, L', L'', qa) under eq. (16) with u = 0.
Eigen::Matrix4d closed_loop(const laws::BalanceGains<double>& k, double Y1, double Y2) {
  Eigen::Matrix4d A;
  A << 0, 1, 0, 0,  //
      0, 0, 1, 0,   //
      k.kL, k.kd, k.kdd, k.kq, Y1, 0, Y2, 0;
  return A;
}

// Plant coefficients at the ICRA robot's balance point qa = 0 (realistic magnitudes).
robots::BalancePoint<double> icra_balance() {
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  return robots::balance_point(robot, 0.0, robots::Angle::relative);
}

void check_poly_matches(const laws::CharPoly<double>& a, const Eigen::Matrix<double, 5, 1>& c) {
  const double scale = std::max({std::abs(a.a0), std::abs(a.a1), std::abs(a.a2), std::abs(a.a3), 1.0});
  CHECK(c(4) == doctest::Approx(1.0));
  CHECK(std::abs(c(3) - a.a3) <= 1e-9 * scale);
  CHECK(std::abs(c(2) - a.a2) <= 1e-9 * scale);
  CHECK(std::abs(c(1) - a.a1) <= 1e-9 * scale);
  CHECK(std::abs(c(0) - a.a0) <= 1e-9 * scale);
}
}  // namespace

TEST_CASE("eq. 18 coefficients equal the elementary symmetric polynomials, repeated poles included") {
  const double l[4] = {-20, -7, -7, -4.1};
  const auto a = laws::characteristic_coefficients(l[0], l[1], l[2], l[3]);
  const double e1 = l[0] + l[1] + l[2] + l[3];
  const double e2 = l[0] * l[1] + l[0] * l[2] + l[0] * l[3] + l[1] * l[2] + l[1] * l[3] + l[2] * l[3];
  const double e3 = l[0] * l[1] * l[2] + l[0] * l[1] * l[3] + l[0] * l[2] * l[3] + l[1] * l[2] * l[3];
  const double e4 = l[0] * l[1] * l[2] * l[3];
  CHECK(a.a3 == doctest::Approx(-e1).epsilon(1e-15));
  CHECK(a.a2 == doctest::Approx(e2).epsilon(1e-15));
  CHECK(a.a1 == doctest::Approx(-e3).epsilon(1e-15));
  CHECK(a.a0 == doctest::Approx(e4).epsilon(1e-15));
}

TEST_CASE("closed loop of Fig. 2 has the repeated poles (-20, -20, -20, -1/Tc)") {
  // Compared through the characteristic polynomial: the roots of a triple cluster are
  // ill-conditioned (a perturbation eps of the coefficients moves them by ~eps^(1/3)), so a
  // root comparison would test the eigen-solver, not the gains.
  const auto bp = icra_balance();
  REQUIRE(bp.converged);
  const double l4 = -1.0 / bp.Tc;
  const auto a = laws::characteristic_coefficients(-20.0, -20.0, -20.0, l4);
  const auto k = laws::balance_gains(a, bp.Y1, bp.Y2);
  check_poly_matches(a, laws_test::char_poly(closed_loop(k, bp.Y1, bp.Y2)));
  // Also a 4-fold pole, and the paper's landing set (-20, -7, -7, -1/Tc).
  const auto a4 = laws::characteristic_coefficients(-20.0, -20.0, -20.0, -20.0);
  check_poly_matches(a4, laws_test::char_poly(closed_loop(laws::balance_gains(a4, bp.Y1, bp.Y2), bp.Y1, bp.Y2)));
  const auto a7 = laws::characteristic_coefficients(-20.0, -7.0, -7.0, l4);
  check_poly_matches(a7, laws_test::char_poly(closed_loop(laws::balance_gains(a7, bp.Y1, bp.Y2), bp.Y1, bp.Y2)));
}

TEST_CASE("closed loop of Fig. 2 has distinct requested poles as eigenvalues") {
  const auto bp = icra_balance();
  const double want[4] = {-25.0, -12.0, -6.0, -1.0 / bp.Tc};
  const auto a = laws::characteristic_coefficients(want[0], want[1], want[2], want[3]);
  const Eigen::Matrix4d A = closed_loop(laws::balance_gains(a, bp.Y1, bp.Y2), bp.Y1, bp.Y2);
  Eigen::EigenSolver<Eigen::Matrix4d> es(A);
  std::vector<double> got;
  for (int i = 0; i < 4; ++i) {
    CHECK(std::abs(es.eigenvalues()(i).imag()) < 1e-9);
    got.push_back(es.eigenvalues()(i).real());
  }
  std::sort(got.begin(), got.end());
  std::vector<double> w(want, want + 4);
  std::sort(w.begin(), w.end());
  for (int i = 0; i < 4; ++i) CHECK(got[static_cast<std::size_t>(i)] == doctest::Approx(w[static_cast<std::size_t>(i)]).epsilon(1e-9));
}

TEST_CASE("transfer u -> qa of the closed loop: DC gain 1 and the zero at 1/Tc") {
  // qa/u = (1 - Tc s)/((1 - s/l1)(1 - s/l2)(1 - s/l3)) when lambda4 = -1/Tc (pole_placement.hpp).
  const auto bp = icra_balance();
  const double l1 = -20, l2 = -15, l3 = -10, l4 = -1.0 / bp.Tc;
  const auto k = laws::balance_gains(laws::characteristic_coefficients(l1, l2, l3, l4), bp.Y1, bp.Y2);
  const Eigen::Matrix4d A = closed_loop(k, bp.Y1, bp.Y2);
  Eigen::Vector4d B(0, 0, -k.kq, 0);  // u enters as -kq u in L'''
  const Eigen::RowVector4d C(0, 0, 0, 1);
  for (const double w : {0.0, 0.7, 3.0, 11.0}) {
    const std::complex<double> s(0.0, w);
    const Eigen::Matrix4cd M = s * Eigen::Matrix4cd::Identity() - A.cast<std::complex<double>>();
    const std::complex<double> G = (C.cast<std::complex<double>>() * M.inverse() * B.cast<std::complex<double>>())(0);
    const std::complex<double> want = (1.0 - bp.Tc * s) / ((1.0 - s / l1) * (1.0 - s / l2) * (1.0 - s / l3));
    CHECK(std::abs(G - want) < 1e-9);
  }
}

TEST_CASE("poles are validated: lambda1 = 3, should be < 0") {
  laws::BalancePoles<double> p{3.0, -20.0, -20.0};
  CHECK_THROWS_WITH_AS(p.validate(), doctest::Contains("lambda1 = 3, should be < 0"), std::invalid_argument);
  CHECK_THROWS_WITH_AS(laws::ZeroInsertion<double>(-20.0, 0.0), doctest::Contains("lambda3 = 0"), std::invalid_argument);
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  CHECK_THROWS_AS((laws::BalanceLaw<double, laws::Angle::relative>(robot, {-20.0, 1.0, -20.0})), std::invalid_argument);
}

TEST_CASE("float and double agree (gains, zeros, preview, law, torque map)") {
  const robots::SpringyDip<double> rd{robots::presets::icra2021()};
  const robots::SpringyDip<float> rf{robots::presets::icra2021<float>()};
  const auto bd = robots::balance_point(rd, 0.3, robots::Angle::relative);
  const laws::BalanceLaw<double, laws::Angle::relative> ld(rd, {-20.0, -20.0, -20.0});
  const laws::BalanceLaw<float, laws::Angle::relative, robots::SpringyDip<float>> lf(rf, {-20.0f, -20.0f, -20.0f});
  const Eigen::Vector3d q = bd.q + Eigen::Vector3d(0.02, 0.001, -0.03), dq(0.2, 0.05, -0.4);
  const auto ed = ld.evaluate(ld.initial_state(), q, dq, 0.25);
  const auto ef = lf.evaluate(lf.initial_state(), q.cast<float>(), dq.cast<float>(), 0.25f);
  CHECK(ef.Lddd == doctest::Approx(ed.Lddd).epsilon(1e-3));
  CHECK(ef.Tc == doctest::Approx(ed.Tc).epsilon(1e-5));
  const laws::TorqueMap<double> td(rd);
  const laws::TorqueMap<float, robots::SpringyDip<float>> tf(rf);
  CHECK(tf.solve(q.cast<float>(), dq.cast<float>(), 12.0f, 0.0f).tau3 ==
        doctest::Approx(td.solve(q, dq, 12.0, 0.0).tau3).epsilon(1e-4));
  const laws::PreviewFilter<64, float> pf(1e-3f, 0.25f);
  const auto s = pf.primed_state([](double t) { return static_cast<float>(0.5 * t); }, 0.0);
  const laws::PreviewFilter<64> pdd(1e-3, 0.25);
  const auto sd = pdd.primed_state([](double t) { return 0.5 * t; }, 0.0);
  CHECK(s.y0 == doctest::Approx(sd.y0).epsilon(1e-5));
}
