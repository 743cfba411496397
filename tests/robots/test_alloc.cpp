// Zero heap allocations on the hot paths of SpringyDip and RigidDip.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include "support/alloc_check.hpp"

#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/model.hpp>

using namespace monopod::robots;

TEST_CASE("SpringyDip hot paths do not allocate") {
  const SpringyDip<double> r(presets::icra2021());
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.1, 0.0, 0.5, -0.01, -0.3;
  dq << 0.2, -1.0, 1.5, 0.3, -2.0;
  const Eigen::Vector3d qf = q.tail<3>(), dqf = dq.tail<3>();
  double sink = 0;
  CHECK_NO_ALLOC(sink += r.mass_matrix(q).sum(););
  CHECK_NO_ALLOC(sink += r.bias(q, dq).sum(););
  CHECK_NO_ALLOC(const auto hc = r.mass_matrix_and_bias(q, dq); sink += hc.H.sum() + hc.C.sum(););
  CHECK_NO_ALLOC(sink += r.forward_dynamics(q, dq, 1.0, Eigen::Vector2d(0.0, 30.0)).sum(););
  CHECK_NO_ALLOC(const auto fd = r.fixed_dynamics(qf, dqf); sink += fd.H.sum() + fd.C.sum(););
  CHECK_NO_ALLOC(sink += r.forward_dynamics_fixed(qf, dqf, 1.0).sum(););
  CHECK_NO_ALLOC(sink += r.angular_momentum_about_foot(q, dq) + r.com_velocity(q, dq).sum() +
                         r.kinetic_energy(q, dq) + r.potential_energy(q););
  CHECK(std::isfinite(sink));
}

TEST_CASE("RigidDip hot paths do not allocate") {
  const RigidDip<double> r(presets::icra2021(), -0.00968);
  Eigen::Vector4d q, dq;
  q << 0.1, 0.0, 0.5, -0.3;
  dq << 0.2, -1.0, 1.5, -2.0;
  double sink = 0;
  CHECK_NO_ALLOC(sink += r.mass_matrix(q).sum(););
  CHECK_NO_ALLOC(sink += r.bias(q, dq).sum(););
  CHECK_NO_ALLOC(sink += r.forward_dynamics(q, dq, 1.0, Eigen::Vector2d(0.0, 30.0)).sum(););
  CHECK_NO_ALLOC(const auto fd = r.fixed_dynamics(q.tail<2>(), dq.tail<2>());
                 sink += fd.H.sum() + fd.C.sum(););
  CHECK(std::isfinite(sink));
}

TEST_CASE("the generic model algorithms and the contact plant do not allocate") {
  const SpringyDip<double> r(presets::icra2021());
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.1, -1e-3, 0.5, -0.01, -0.3;
  dq << 0.2, -0.1, 1.5, 0.3, -2.0;
  Eigen::Matrix<double, 1, 1> u;
  u(0) = 1.0;
  const Eigen::Vector2d f(3.0, 30.0);
  double sink = 0;
  CHECK_NO_ALLOC(sink += generic_forward_dynamics(r, q, dq, u, f).sum(););
  CHECK_NO_ALLOC(sink += generalized_forces(r, q, dq, u, f).sum() + contact_velocity(r, q, dq, 0).sum(););
  const ContactPlant plant{r, monopod::contact::Compliant{}};
  const auto x = decltype(plant)::pack(q, dq, 1e-6);
  monopod::bus<double, monopod::sig::tau3> in{};
  get<monopod::sig::tau3>(in) = 0.5;
  decltype(plant)::vector dx;
  monopod::bus<double, monopod::sig::q<3>, monopod::sig::dq<3>, monopod::sig::foot, monopod::sig::foot_force> y{};
  CHECK_NO_ALLOC(plant.derivative(0.0, x, in, dx); sink += dx.sum(););
  CHECK_NO_ALLOC(plant.output(0.0, x, y); sink += get<monopod::sig::foot_force>(y).sum(););
  const auto g = plant.guards();
  CHECK_NO_ALLOC(sink += std::get<0>(g).value(0.0, x) + std::get<1>(g).value(0.0, x););
  CHECK(std::isfinite(sink));
}
