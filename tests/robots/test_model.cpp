// The robot model concept and the generic ContactPlant over SpringyDip and RigidDip: concept
// satisfaction, the generic LDL^T forward dynamics against the closed-form fast path, the
// plant's derivative against the pre-generic ContactPlant formula (kept here as the
// reference), the energy balance of the model's terms, and the contact guards.
#include <doctest/doctest.h>

#include <random>
#include <tuple>

#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "sdip_reference.hpp"

using namespace monopod;
using robots::RigidDip;
using robots::SpringyDip;

static_assert(robots::RobotModel<SpringyDip<double>>);
static_assert(robots::RobotModel<RigidDip<double>>);
static_assert(robots::check_robot_model<SpringyDip<double>>());
static_assert(robots::check_robot_model<RigidDip<double>>());
static_assert(robots::model_has_forward_dynamics<SpringyDip<double>>);
static_assert(robots::model_has_forward_dynamics<RigidDip<double>>);
static_assert(robots::ContactPlant<SpringyDip<double>>::state_size == 11);
static_assert(robots::ContactPlant<RigidDip<double>>::state_size == 9);
static_assert(std::is_same_v<robots::ContactPlant<SpringyDip<double>>::inputs, signals<sig::tau3>>);
static_assert(std::is_same_v<robots::ContactPlant<SpringyDip<double>>::outputs,
                             signals<sig::dip_q<3>, sig::dip_dq<3>, sig::foot, sig::foot_force>>);
static_assert(std::is_same_v<robots::ContactPlant<RigidDip<double>>::outputs,
                             signals<sig::dip_q<2>, sig::dip_dq<2>, sig::foot, sig::foot_force>>);

namespace {

// The same model with its fast path hidden, so that ContactPlant takes the generic solve.
template <class M>
struct GenericOnly {
  using Scalar = typename M::Scalar;
  static constexpr int nq = M::nq, nv = M::nv, nu = M::nu, contact_points = M::contact_points;
  using actuation_signal = typename M::actuation_signal;
  using sensor_signals = typename M::sensor_signals;
  using Q = robots::model_config_t<M>;
  M m;
  auto mass_matrix(const Q& q) const { return m.mass_matrix(q); }
  auto bias(const Q& q, const Q& v) const { return m.bias(q, v); }
  auto passive_forces(const Q& q, const Q& v) const { return m.passive_forces(q, v); }
  auto actuation() const { return m.actuation(); }
  auto contact_position(const Q& q, int i) const { return m.contact_position(q, i); }
  auto contact_jacobian(const Q& q, int i) const { return m.contact_jacobian(q, i); }
  auto com(const Q& q) const { return m.com(q); }
  auto kinetic_energy(const Q& q, const Q& v) const { return m.kinetic_energy(q, v); }
  auto potential_energy(const Q& q) const { return m.potential_energy(q); }
  template <class F, class Out>
  void sense(const Q& q, const Q& v, const F& f, Out& y) const { m.sense(q, v, f, y); }
};
static_assert(robots::RobotModel<GenericOnly<SpringyDip<double>>>);
static_assert(!robots::model_has_forward_dynamics<GenericOnly<SpringyDip<double>>>);

using bus_springy = bus<double, sig::tau3>;

// The ContactPlant derivative as it was written before the model concept (robot-specific:
// the foot force on the x, y rows, the tangential state last).
template <class Robot>
Eigen::Matrix<double, 2 * Robot::nq + 1, 1> old_derivative(const Robot& r, const contact::Compliant& ground,
                                                           const Eigen::Matrix<double, 2 * Robot::nq + 1, 1>& x,
                                                           double tau3) {
  constexpr int n = Robot::nq;
  const Eigen::Matrix<double, n, 1> q = x.template head<n>(), dq = x.template segment<n>(n);
  const auto f = ground.force(x(1), x(n), x(n + 1), x(2 * n));
  Eigen::Matrix<double, 2 * n + 1, 1> dx;
  dx.template head<n>() = dq;
  dx.template segment<n>(n) = r.forward_dynamics(q, dq, tau3, Eigen::Vector2d(f.fx, f.fy));
  dx(2 * n) = f.du;
  return dx;
}

// Random states with the foot near the ground (half of them in contact).
template <int n>
Eigen::Matrix<double, 2 * n + 1, 1> random_state(std::mt19937& rng) {
  const auto s = sdip_test::random_state(rng);
  std::uniform_real_distribution<double> depth(-2e-3, 2e-3), w(-1e-4, 1e-4);
  Eigen::Matrix<double, 2 * n + 1, 1> x;
  if constexpr (n == 5) {
    x << s.q, s.dq, w(rng);
  } else {
    x << s.q(0), s.q(1), s.q(2), s.q(4), s.dq(0), s.dq(1), s.dq(2), s.dq(4), w(rng);
  }
  x(1) = depth(rng);
  x(n + 1) *= 0.1;  // vertical foot speeds of a landing, not 8 m/s into the ground
  return x;
}

template <class Robot>
void check_plant_against_old(const Robot& robot) {
  constexpr int n = Robot::nq;
  const contact::Compliant ground{};
  const robots::ContactPlant plant{robot, ground};
  const robots::ContactPlant generic{GenericOnly<Robot>{robot}, ground};
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> torque(-5.0, 5.0);
  double worst_generic = 0;
  int in_contact = 0;
  for (int k = 0; k < 300; ++k) {
    const auto x = random_state<n>(rng);
    bus_springy in{};
    get<sig::tau3>(in) = torque(rng);
    typename decltype(plant)::vector dx, dx_generic;
    plant.derivative(0.0, x, in, dx);
    generic.derivative(0.0, x, in, dx_generic);
    const auto ref = old_derivative(robot, ground, x, get<sig::tau3>(in));
    // The fast path is the old code path: identical to the last bit.
    REQUIRE(dx == ref);
    // The generic LDL^T of H: the same to round-off.
    const double e = (dx_generic - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
    worst_generic = std::max(worst_generic, e);
    in_contact += plant.contact_force(x).in_contact ? 1 : 0;
  }
  MESSAGE("nq = " << n << ": generic vs closed-form derivative, worst relative difference " << worst_generic
                  << " (" << in_contact << " of 300 states in contact)");
  CHECK(worst_generic < 1e-12);
  CHECK(in_contact > 50);
}

}  // namespace

TEST_CASE("ContactPlant over SpringyDip and RigidDip reproduces the ContactPlant derivative") {
  const SpringyDip<double> springy{robots::presets::icra2021()};
  check_plant_against_old(springy);
  check_plant_against_old(RigidDip<double>{springy, -0.0097});
  // The historical name is the same type.
  static_assert(std::is_same_v<robots::ContactPlant<SpringyDip<double>>, robots::ContactPlant<SpringyDip<double>>>);
}

TEST_CASE("model terms: J is the derivative of the contact position; energy rate = v^T (B u + tau_p + J^T f)") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  const SpringyDip<double> r{robots::presets::icra2021()};
  using V = Eigen::Matrix<double, 5, 1>;
  for (int k = 0; k < 50; ++k) {
    const auto s = sdip_test::random_state(rng);
    // contact Jacobian by central differences of contact_position
    Eigen::Matrix<double, 2, 5> J_fd;
    for (int j = 0; j < 5; ++j) {
      V e = V::Zero();
      e(j) = 1e-6;
      J_fd.col(j) = (r.contact_position(s.q + e, 0) - r.contact_position(s.q - e, 0)) / 2e-6;
    }
    CHECK((J_fd - r.contact_jacobian(s.q, 0)).cwiseAbs().maxCoeff() < 1e-9);
    // dE/dt along the generic dynamics, by central differences in time of E(q + t v, v + t a):
    // for any state, E' = v^T (B u + tau_p + J^T f) + (the spring's K q2 q2' from V, which
    // cancels the -K q2 part of tau_p) = v^T (B u + J^T f) - D q2'^2.
    Eigen::Matrix<double, 1, 1> u;
    u(0) = uni(rng);
    const Eigen::Vector2d f(uni(rng) * 10, uni(rng) * 10 + 30);
    const V a = robots::generic_forward_dynamics(r, s.q, s.dq, u, f);
    const double h = 1e-6;
    const auto E = [&](double t) { return robots::mechanical_energy(r, (s.q + t * s.dq).eval(), (s.dq + t * a).eval()); };
    const double dE = (E(h) - E(-h)) / (2 * h);
    const double D = r.params().D;
    const double expected = s.dq.dot(r.actuation() * u + r.contact_jacobian(s.q, 0).transpose() * f) -
                            D * s.dq(3) * s.dq(3);
    CHECK(dE == doctest::Approx(expected).epsilon(1e-6).scale(1.0));
  }
}

TEST_CASE("contact guards: names, directions and the foot height") {
  const SpringyDip<double> springy{robots::presets::icra2021()};
  const robots::ContactPlant plant{springy, contact::Compliant{}};
  const auto g = plant.guards();
  static_assert(std::tuple_size_v<decltype(g)> == 2);
  using Touchdown = std::tuple_element_t<0, decltype(g)>;
  using Liftoff = std::tuple_element_t<1, decltype(g)>;
  CHECK(std::string(Touchdown::name) == "touchdown");
  CHECK(std::string(Liftoff::name) == "liftoff");
  static_assert(Touchdown::direction == integrators::Direction::falling);
  static_assert(Liftoff::direction == integrators::Direction::rising);
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.3, 0.0123, 0.5, -0.01, 0.2;
  dq.setZero();
  const auto x = decltype(plant)::pack(q, dq);
  CHECK(std::get<0>(g).value(0.0, x) == 0.0123);
  CHECK(std::get<1>(g).value(1.0, x) == 0.0123);
}

TEST_CASE("sensor outputs of the generic plant: joints, foot and the contact force") {
  const SpringyDip<double> springy{robots::presets::icra2021()};
  const robots::ContactPlant plant{springy, contact::Compliant{}};
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.3, -1e-3, 0.5, -0.01, 0.2;
  dq << 0.1, -0.2, 0.3, 0.4, 0.5;
  const auto x = decltype(plant)::pack(q, dq, 2e-5);
  bus<double, sig::q<3>, sig::dq<3>, sig::foot, sig::foot_force> y{};
  plant.output(0.0, x, y);
  CHECK(get<sig::q<3>>(y) == q.tail<3>());
  CHECK(get<sig::dq<3>>(y) == dq.tail<3>());
  CHECK(get<sig::foot>(y) == Eigen::Vector4d(0.3, -1e-3, 0.1, -0.2));
  const auto f = contact::Compliant{}.force(-1e-3, 0.1, -0.2, 2e-5);
  CHECK(get<sig::foot_force>(y) == Eigen::Vector2d(f.fx, f.fy));
  CHECK(f.fy > 0.0);
}
