// The floating robot on compliant ground, closed loop, against MuJoCo 2.2.2: the same
// equations integrated by two RK4 implementations (monopod's sim::ClosedLoop with its
// own dynamics, and mj_step with MuJoCo's RK4 and rigid-body dynamics, the compliant contact
// and the controller plugged in through MuJoCo's callbacks: bench/support/mujoco_loop.hpp)
// must agree to round-off, through a hard landing and under the balance controller.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod_support/mujoco_loop.hpp>

using namespace monopod;
using namespace monopod::bench;

namespace {
constexpr double kDt = 1e-4;
using HoldChain = decltype(as_chain(ConstantTorque{}));

// Runs both loops from x0 with the controller state `start(chain)`; the largest state
// difference seen over `steps` ticks.
template <class Chain, class Start>
double max_state_difference(const Chain& chain, const Plant::vector& x0, int steps, Start start, Plant::vector* end) {
  sim::ClosedLoop a{plant(), chain, integrators::Rk4<NX>{}, {kDt, sim::ControllerEvaluation::continuous, 1}};
  a.reset(0.0, x0);
  a.state().controller = start(a.controller());
  MujocoLoop<Chain> b(a.controller(), kDt);
  b.install();
  b.reset(0.0, x0, start(a.controller()));
  double diff = 0.0;
  for (int i = 0; i < steps; ++i) {
    a.step();
    b.step();
    diff = std::max(diff, (a.state().x - b.state()).cwiseAbs().maxCoeff());
  }
  MujocoLoop<Chain>::uninstall();
  *end = a.state().x;
  return diff;
}
}  // namespace

TEST_CASE("a hard landing (1.9 m/s, no torque) matches MuJoCo's RK4 to round-off") {
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, 0.0, 0.5393, 0.0, 0.0;
  dq << 0.0, -1.9, 0.0, 0.0, 0.0;
  Plant::vector end;
  const double diff = max_state_difference(
      as_chain(ConstantTorque{}), Plant::pack(q, dq), 2000, [](const HoldChain& c) { return c.initial_state(); }, &end);
  MESSAGE("0.2 s through touchdown and rebound: max |x_monopod - x_mujoco| = " << diff << "; q2 at the end "
                                                                                 << end(3) << " m");
  CHECK(end(3) < -0.01);  // the spring did compress: the contact was exercised
  CHECK(diff < 1e-9);
}

TEST_CASE("the balance controller on the floating robot matches MuJoCo's RK4 to round-off") {
  const auto chain = make_controller<2048>(kDt);
  Plant::vector end;
  const double diff = max_state_difference(
      chain, standing_state(), 1000, [](const auto& c) { return primed_controller_state(c, 0.0, kDt); }, &end);
  MESSAGE("0.1 s of balancing: max |x_monopod - x_mujoco| = " << diff);
  CHECK(diff < 1e-9);
}
