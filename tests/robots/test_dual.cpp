// Dual numbers through the robot models: Eigen::AutoDiffScalar with a fixed-size derivative
// vector. The derivatives of H, C and the forward dynamics with respect to q against central
// finite differences of the double model, and the value part against the double result.
#include "support/dual.hpp"

#include <doctest/doctest.h>

#include <random>

#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "sdip_reference.hpp"

using namespace monopod;

namespace {

using dual_test::constant;
using dual_test::Dual;
using dual_test::seeded;

// Worst relative error over outputs and directions of a dual function f_dual(q) against
// central differences of f(q); `value_error` gets max |value(dual) - f(q)| / max |f(q)|.
// Values are flattened to a vector of outputs (matrices column-major).
template <int N, class F, class FD>
double derivative_error(const Eigen::Matrix<double, N, 1>& q, F&& f, FD&& f_dual, double& value_error,
                        double h = 1e-5) {
  const auto y = f(q);
  const auto yd = f_dual(seeded<N>(q));
  const int m = static_cast<int>(y.size());
  double worst = 0, scale = 0;
  Eigen::Matrix<double, Eigen::Dynamic, N> fd(m, N), ad(m, N);  // test side only
  for (int k = 0; k < N; ++k) {
    Eigen::Matrix<double, N, 1> e = Eigen::Matrix<double, N, 1>::Zero();
    e(k) = h;
    const auto yp = f((q + e).eval());
    const auto ym = f((q - e).eval());
    for (int r = 0; r < m; ++r) {
      fd(r, k) = (yp.data()[r] - ym.data()[r]) / (2 * h);
      ad(r, k) = yd.data()[r].derivatives()(k);
    }
  }
  scale = fd.cwiseAbs().maxCoeff();
  worst = (fd - ad).cwiseAbs().maxCoeff() / scale;
  double verr = 0, vscale = 0;
  for (int r = 0; r < m; ++r) {
    verr = std::max(verr, std::abs(yd.data()[r].value() - y.data()[r]));
    vscale = std::max(vscale, std::abs(y.data()[r]));
  }
  value_error = verr / vscale;
  return worst;
}

}  // namespace

TEST_CASE("SpringyDip with dual numbers: dH/dq, dC/dq, d(ddq)/dq against finite differences") {
  using D = Dual<5>;
  using V5 = Eigen::Matrix<double, 5, 1>;
  using VD = Eigen::Matrix<D, 5, 1>;
  const auto p = robots::presets::icra2021();
  const robots::SpringyDip<double> r(p);
  const robots::SpringyDip<D> rd(p.cast<D>());
  std::mt19937 rng(3);
  double worst[3] = {0, 0, 0}, worst_value[3] = {0, 0, 0};
  for (int k = 0; k < 40; ++k) {
    const auto s = sdip_test::random_state(rng);
    const V5 dq = s.dq;
    const VD dq_d = constant<5>(dq);
    const double tau3 = 1.3;
    const Eigen::Vector2d f(4.0, 25.0);
    const Eigen::Matrix<D, 2, 1> f_d(D(4.0), D(25.0));
    double v[3];
    const double e0 = derivative_error<5>(
        s.q, [&](const V5& q) { return r.mass_matrix(q); }, [&](const VD& q) { return rd.mass_matrix(q); }, v[0]);
    const double e1 = derivative_error<5>(
        s.q, [&](const V5& q) { return r.bias(q, dq); }, [&](const VD& q) { return rd.bias(q, dq_d); }, v[1]);
    const double e2 = derivative_error<5>(
        s.q, [&](const V5& q) { return r.forward_dynamics(q, dq, tau3, f); },
        [&](const VD& q) { return rd.forward_dynamics(q, dq_d, D(tau3), f_d); }, v[2]);
    const double e[3] = {e0, e1, e2};
    for (int i = 0; i < 3; ++i) {
      worst[i] = std::max(worst[i], e[i]);
      worst_value[i] = std::max(worst_value[i], v[i]);
    }
  }
  MESSAGE("worst relative derivative error H " << worst[0] << ", C " << worst[1] << ", ddq " << worst[2]
                                               << "; value parts " << worst_value[0] << ", " << worst_value[1]
                                               << ", " << worst_value[2]);
  for (int i = 0; i < 3; ++i) {
    CHECK(worst[i] < 1e-7);
    CHECK(worst_value[i] <= 1e-14);
  }
  // H and C are the same operations on the value parts: bit-for-bit.
  CHECK(worst_value[0] == 0.0);
  CHECK(worst_value[1] == 0.0);
}

TEST_CASE("RigidDip and the generic solve with dual numbers") {
  using D = Dual<4>;
  using V4 = Eigen::Matrix<double, 4, 1>;
  using VD = Eigen::Matrix<D, 4, 1>;
  const auto p = robots::presets::hosm();
  const robots::SpringyDip<double> s(p);
  const robots::RigidDip<double> r(s, -0.01);
  const robots::RigidDip<D> rd(p.cast<D>(), D(-0.01));
  V4 q, dq;
  q << 0.2, -0.001, 0.5, -0.3;
  dq << 0.3, -0.5, 1.2, -2.0;
  const VD dq_d = constant<4>(dq);
  Eigen::Matrix<double, 1, 1> u;
  u(0) = -0.7;
  Eigen::Matrix<D, 1, 1> u_d;
  u_d(0) = D(-0.7);
  const Eigen::Vector2d f(-3.0, 12.0);
  const Eigen::Matrix<D, 2, 1> f_d(D(-3.0), D(12.0));
  double v_fast = 0, v_generic = 0;
  const double e_fast = derivative_error<4>(
      q, [&](const V4& x) { return robots::forward_dynamics(r, x, dq, u, f); },
      [&](const VD& x) { return robots::forward_dynamics(rd, x, dq_d, u_d, f_d); }, v_fast);
  const double e_generic = derivative_error<4>(
      q, [&](const V4& x) { return robots::generic_forward_dynamics(r, x, dq, u, f); },
      [&](const VD& x) { return robots::generic_forward_dynamics(rd, x, dq_d, u_d, f_d); }, v_generic);
  MESSAGE("RigidDip d(ddq)/dq: fast path " << e_fast << ", generic " << e_generic << "; values " << v_fast << ", "
                                           << v_generic);
  CHECK(e_fast < 1e-7);
  CHECK(e_generic < 1e-7);
  CHECK(v_fast <= 1e-14);
  CHECK(v_generic <= 1e-14);
}

TEST_CASE("ContactPlant derivative with dual numbers: the plant Jacobian df/dx in contact") {
  // The whole plant in duals: d(x')/dx, the Jacobian an implicit integrator needs, against
  // central differences, at a state in sticking contact.
  constexpr int NX = 11;
  using D = Dual<NX>;
  const auto p = robots::presets::icra2021();
  const robots::ContactPlant plant{robots::SpringyDip<double>(p), contact::Compliant{}};
  const robots::ContactPlant plant_d{robots::SpringyDip<D>(p.cast<D>()), contact::Compliant{}};
  Eigen::Matrix<double, NX, 1> x;
  x << 0.0, -3e-4, 0.53, -0.0097, 0.02, 0.01, -0.05, 0.1, 0.02, -0.3, 1e-6;
  REQUIRE(plant.contact_force(x).in_contact);
  REQUIRE(!plant.contact_force(x).slipping);
  bus<double, sig::tau3> in{};
  get<sig::tau3>(in) = 0.8;
  bus<D, sig::tau3> in_d{};
  get<sig::tau3>(in_d) = D(0.8);
  double v = 0;
  const double e = derivative_error<NX>(
      x,
      [&](const Eigen::Matrix<double, NX, 1>& xx) {
        Eigen::Matrix<double, NX, 1> dx;
        plant.derivative(0.0, xx, in, dx);
        return dx;
      },
      [&](const Eigen::Matrix<D, NX, 1>& xx) {
        Eigen::Matrix<D, NX, 1> dx;
        plant_d.derivative(D(0.0), xx, in_d, dx);
        return dx;
      },
      v, 1e-8);  // the contact's sqrt(d) d has its third derivative ~ d^-1.5: a small step
  MESSAGE("plant Jacobian relative error " << e << ", value " << v);
  CHECK(e < 1e-6);
  CHECK(v <= 1e-14);
}
