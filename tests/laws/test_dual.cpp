// Dual numbers through the laws: BalanceLaw's L''' and TorqueMap's tau3 differentiated with
// respect to the joint positions q (Eigen::AutoDiffScalar, fixed-size derivatives), against
// central finite differences of the double laws; ZeroInsertion's exact linear map; the
// preview filter's output differentiated with respect to Tc. Value parts against double.
#include "support/dual.hpp"

#include <doctest/doctest.h>

#include <cmath>

#include <monopod/laws/balance.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>

using namespace monopod;
using robots::Angle;

namespace {

using dual_test::constant;
using dual_test::Dual;
using dual_test::seeded;

struct Errors {
  double derivative = 0, value = 0;
};
// Relative error of the dual gradient of a scalar against central differences, and of its
// value part against the double result.
template <int N, class F, class FD>
Errors gradient_errors(const Eigen::Matrix<double, N, 1>& q, F&& f, FD&& f_dual, double h = 1e-6) {
  const double y = f(q);
  const Dual<N> yd = f_dual(seeded<N>(q));
  Eigen::Matrix<double, N, 1> fd;
  for (int k = 0; k < N; ++k) {
    Eigen::Matrix<double, N, 1> e = Eigen::Matrix<double, N, 1>::Zero();
    e(k) = h;
    fd(k) = (f((q + e).eval()) - f((q - e).eval())) / (2 * h);
  }
  Errors r;
  r.derivative = (fd - yd.derivatives()).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
  r.value = std::abs(yd.value() - y) / std::abs(y);
  return r;
}

// The ICRA robot (or its rigid-leg version) as double and as dual models.
template <int n>
struct Robots;
template <>
struct Robots<3> {
  using R = robots::SpringyDip<double>;
  using RD = robots::SpringyDip<Dual<3>>;
  R r{robots::presets::icra2021()};
  RD rd{robots::presets::icra2021().cast<Dual<3>>()};
  Eigen::Vector3d q() const { return {0.55, -0.011, 0.12}; }
  Eigen::Vector3d dq() const { return {0.3, 0.05, -0.8}; }
};
template <>
struct Robots<2> {
  using R = robots::RigidDip<double>;
  using RD = robots::RigidDip<Dual<2>>;
  R r{robots::presets::icra2021(), -0.0097};
  RD rd{robots::presets::icra2021().cast<Dual<2>>(), Dual<2>(-0.0097)};
  Eigen::Vector2d q() const { return {0.55, 0.12}; }
  Eigen::Vector2d dq() const { return {0.3, -0.8}; }
};

template <int n, Angle A>
void check_balance_and_torque() {
  using D = Dual<n>;
  using V = Eigen::Matrix<double, n, 1>;
  using VD = Eigen::Matrix<D, n, 1>;
  const Robots<n> rb;
  const laws::BalancePoles<double> poles{-20.0, -7.0, -7.0};
  const laws::BalancePoles<D> poles_d{D(-20.0), D(-7.0), D(-7.0)};
  const laws::BalanceLaw<double, A, typename Robots<n>::R> law(rb.r, poles);
  const laws::BalanceLaw<D, A, typename Robots<n>::RD> law_d(rb.rd, poles_d);
  const auto s = law.initial_state();
  const typename decltype(law_d)::state s_d{D(s.Y1), D(s.Y2), D(s.Tc)};
  const V dq = rb.dq();
  const VD dq_d = constant<n>(dq);
  const double u = 0.05;
  const Errors law_e = gradient_errors<n>(
      rb.q(),
      [&](const V& q) {
        const auto e = law.evaluate(s, q, dq, u);
        REQUIRE(e.fault == Fault::none);  // the current (Y1, Y2) are used: they carry d/dq too
        return e.Lddd;
      },
      [&](const VD& q) { return law_d.evaluate(s_d, q, dq_d, D(u)).Lddd; });
  const laws::TorqueMap<double, typename Robots<n>::R> tm(rb.r);
  const laws::TorqueMap<D, typename Robots<n>::RD> tm_d(rb.rd);
  const double lddd = 40.0;
  const Errors tm_e = gradient_errors<n>(
      rb.q(), [&](const V& q) { return tm.solve(q, dq, lddd, 0.0).tau3; },
      [&](const VD& q) { return tm_d.solve(q, dq_d, D(lddd), D(0.0)).tau3; });
  MESSAGE("n = " << n << (A == Angle::relative ? " relative" : " absolute") << ": dL'''/dq error "
                 << law_e.derivative << " (value " << law_e.value << "), dtau3/dq error " << tm_e.derivative
                 << " (value " << tm_e.value << ")");
  CHECK(law_e.derivative < 1e-7);
  CHECK(tm_e.derivative < 1e-7);
  CHECK(law_e.value <= 1e-14);
  CHECK(tm_e.value <= 1e-14);
}

}  // namespace

TEST_CASE("BalanceLaw and TorqueMap with dual numbers: d/dq against finite differences") {
  check_balance_and_torque<3, Angle::relative>();
  check_balance_and_torque<3, Angle::absolute>();
  check_balance_and_torque<2, Angle::relative>();
}

TEST_CASE("ZeroInsertion with dual numbers: u = y - (1/l2 + 1/l3) y' + y''/(l2 l3), exactly") {
  using D = Dual<3>;
  const laws::ZeroInsertion<D> z(D(-20.0), D(-7.0));
  bus<D, sig::af, sig::u, sig::zeros_status> b{};
  get<sig::af>(b) = Eigen::Matrix<D, 3, 1>(D(0.1, 3, 0), D(-0.4, 3, 1), D(2.0, 3, 2));
  z.output(z.initial_state(), b, b, 0.0);
  const D& u = get<sig::u>(b);
  CHECK(get<sig::zeros_status>(b) == Fault::none);
  CHECK(u.derivatives()(0) == 1.0);
  CHECK(u.derivatives()(1) == doctest::Approx(-(1.0 / -20.0 + 1.0 / -7.0)).epsilon(1e-15));
  CHECK(u.derivatives()(2) == doctest::Approx(1.0 / 140.0).epsilon(1e-15));
  const laws::ZeroInsertion<double> zd(-20.0, -7.0);
  bus<double, sig::af, sig::u, sig::zeros_status> bd{};
  get<sig::af>(bd) = Eigen::Vector3d(0.1, -0.4, 2.0);
  zd.output(zd.initial_state(), bd, bd, 0.0);
  CHECK(u.value() == get<sig::u>(bd));
}

TEST_CASE("PreviewFilter with dual numbers: d(y, y', y'')/dTc against finite differences") {
  // A constant-Tc filter over a ramp command; the dual seeds Tc.
  using D = Dual<1>;
  constexpr int N = 64;
  const double h = 1e-3, t0 = 0.2, Tc = 0.23;
  const auto qc_at = [](double t) { return 0.3 * t; };
  const auto af_of = [&](double tc) {
    const laws::PreviewFilter<N> f(h, tc);
    const auto s = f.primed_state(qc_at, t0);
    bus<double, sig::qc, sig::qc_rate, sig::qc_ahead, sig::af, sig::preview_status> b{};
    get<sig::qc>(b) = qc_at(t0);
    get<sig::qc_rate>(b) = 0.3;
    f.output(s, b, b, t0);
    REQUIRE(get<sig::preview_status>(b) == Fault::none);
    return Eigen::Vector3d(get<sig::af>(b));
  };
  const laws::PreviewFilter<N, D> fd(D(h), D(Tc, 1, 0));
  const auto s = fd.primed_state(qc_at, t0);
  bus<D, sig::qc, sig::qc_rate, sig::qc_ahead, sig::af, sig::preview_status> b{};
  get<sig::qc>(b) = D(qc_at(t0));
  get<sig::qc_rate>(b) = D(0.3);
  fd.output(s, b, b, t0);
  CHECK(get<sig::preview_status>(b) == Fault::none);
  const double e = 1e-6;
  const Eigen::Vector3d num = (af_of(Tc + e) - af_of(Tc - e)) / (2 * e);
  const Eigen::Vector3d val = af_of(Tc);
  const auto& af = get<sig::af>(b);
  double worst = 0, worst_value = 0;
  for (int i = 0; i < 3; ++i) {
    worst = std::max(worst, std::abs(af(i).derivatives()(0) - num(i)) / num.cwiseAbs().maxCoeff());
    worst_value = std::max(worst_value, std::abs(af(i).value() - val(i)) / val.cwiseAbs().maxCoeff());
  }
  MESSAGE("d af / dTc = " << num.transpose() << ", dual error " << worst << ", value error " << worst_value);
  CHECK(num.cwiseAbs().maxCoeff() > 1e-3);  // the derivative is not trivially zero
  CHECK(worst < 1e-7);
  CHECK(worst_value <= 1e-14);
}
