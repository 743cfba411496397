// Energy conservation of the springy robot with the damper removed (D = 0): RK4 and the
// Dormand-Prince 5(4) pair over 10 s of large swinging motion, foot pinned, no contact.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

namespace {
using namespace monopod;
using Robot = robots::SpringyDip<double>;
using X = Eigen::Matrix<double, 6, 1>;

Robot conservative_robot() {
  auto p = robots::presets::icra2021();
  p.D = 0.0;
  return Robot{p};
}

double energy(const Robot& r, const X& x) {
  const Eigen::Vector3d q = x.head<3>(), dq = x.tail<3>();
  const double ke = 0.5 * dq.dot(r.mass_matrix_fixed(q) * dq);
  // Fixed base: gravity of the CoM relative to the pinned foot plus the spring.
  Eigen::Matrix<double, 5, 1> qf;
  qf << 0.0, 0.0, q;
  return ke + r.potential_energy(qf);
}

// Pinned-foot dynamics, x = (q1, q2, q3, dq1, dq2, dq3), no torque.
struct PinnedRobot {
  const Robot& robot;
  void operator()(double, const X& x, X& dx) const {
    dx.head<3>() = x.tail<3>();
    dx.tail<3>() = robot.forward_dynamics_fixed(x.head<3>(), x.tail<3>(), 0.0);
  }
};

X swinging_start() {
  X x;
  x << 0.3, -0.02, -0.6, 0.8, 0.3, -2.0;
  return x;
}
}  // namespace

TEST_CASE("RK4 keeps the energy of the undamped springy robot over 10 s") {
  const Robot robot = conservative_robot();
  PinnedRobot f{robot};
  integrators::Rk4<6> rk4;
  X x = swinging_start();
  const double e0 = energy(robot, x);
  double t = 0.0, drift = 0.0;
  for (int k = 0; k < 100000; ++k) {  // h = 1e-4 s
    REQUIRE(rk4.step(f, t, x, 1e-4) == integrators::StepStatus::ok);
    drift = std::max(drift, std::abs(energy(robot, x) - e0));
  }
  MESSAGE("RK4 h = 1e-4 s, 10 s: max |E - E0| = " << drift << " J of E0 = " << e0 << " J");
  CHECK(t == doctest::Approx(10.0));
  // RK4's local error is O(h^5); at h = 1e-4 and the robot's fastest mode (the leg
  // spring, about 30 rad/s) the energy error bound is far below a micro-joule.
  CHECK(drift < 1e-6);
}

TEST_CASE("Dormand-Prince 5(4) keeps the energy of the undamped springy robot over 10 s") {
  const Robot robot = conservative_robot();
  PinnedRobot f{robot};
  integrators::AdaptiveOptions opts;
  opts.rtol = 1e-10;
  opts.atol = 1e-12;
  integrators::DormandPrince54<6> dp{opts};
  X x = swinging_start();
  const double e0 = energy(robot, x);
  double t = 0.0, drift = 0.0;
  while (t < 10.0) {
    REQUIRE(dp.step(f, t, x, 10.0) == integrators::StepStatus::ok);
    drift = std::max(drift, std::abs(energy(robot, x) - e0));
  }
  MESSAGE("DP5(4) rtol 1e-10: max |E - E0| = " << drift << " J, accepted " << dp.stats().accepted
                                                 << ", rejected " << dp.stats().rejected);
  CHECK(drift < 1e-6);
  // The same run with a loose tolerance drifts visibly more: the check can fail.
  opts.rtol = 1e-4;
  opts.atol = 1e-6;
  integrators::DormandPrince54<6> loose{opts};
  x = swinging_start();
  t = 0.0;
  double loose_drift = 0.0;
  while (t < 10.0) {
    REQUIRE(loose.step(f, t, x, 10.0) == integrators::StepStatus::ok);
    loose_drift = std::max(loose_drift, std::abs(energy(robot, x) - e0));
  }
  MESSAGE("DP5(4) rtol 1e-4: max |E - E0| = " << loose_drift << " J");
  CHECK(loose_drift > 10 * drift);
}
