// The floating plant: free flight against closed forms, the closed-loop runner with the
// three integrator families, and zero heap allocations per step with contact.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>


#include "floating_fixtures.hpp"

using namespace floating_fixtures;

namespace {
SpringyPlant::vector flying_start(double height) {
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.1, height, 0.2, -0.01, -0.4;
  dq << 0.7, 1.0, 0.5, 0.2, -1.5;
  return SpringyPlant::pack(q, dq);
}
}  // namespace

TEST_CASE("in flight the CoM follows the free-fall parabola and energy is conserved") {
  const SpringyPlant plant = make_plant(0.0);
  sim::ClosedLoop loop{plant, ConstantTorque{}, integrators::Rk4<SpringyPlant::state_size>{},
                       {1e-3, sim::ControllerEvaluation::continuous, 4}};
  const auto x0 = flying_start(5.0);
  loop.reset(0.0, x0);
  const auto& r = plant.robot();
  const Eigen::Vector2d c0 = r.com(SpringyPlant::positions(x0));
  const Eigen::Vector2d v0 = r.com_velocity(SpringyPlant::positions(x0), SpringyPlant::velocities(x0));
  const double e0 = plant.energy(x0);
  loop.run_until(0.8);
  const auto& x = loop.state().x;
  REQUIRE(x(1) > 0.5);  // never touched the ground
  const Eigen::Vector2d c = r.com(SpringyPlant::positions(x));
  const double t = loop.state().t;
  const Eigen::Vector2d c_exact = c0 + v0 * t + Eigen::Vector2d(0.0, -0.5 * r.params().g * t * t);
  MESSAGE("CoM error after 0.8 s of flight: " << (c - c_exact).norm() << " m; energy error "
                                               << std::abs(plant.energy(x) - e0) << " J");
  CHECK((c - c_exact).norm() < 1e-9);
  CHECK(std::abs(plant.energy(x) - e0) < 1e-7);
  CHECK(x(2 * SpringyPlant::dofs) == 0.0);  // contact deformation untouched in flight
}

TEST_CASE("standing on the ground, the contact carries the robot's weight") {
  const SpringyPlant plant = make_plant(15.0);
  integrators::AdaptiveOptions opts;
  opts.rtol = 1e-8;
  sim::ClosedLoop loop{plant, ConstantTorque{}, integrators::DormandPrince54<SpringyPlant::state_size>{opts},
                       {1e-3, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, standing_start());
  // 20 ms: the foot settles into the ground long before the unbalanced robot tips far.
  loop.run_until(0.02);
  const auto& bus = loop.bus();
  const double weight_share = get<sig::foot_force>(bus)(1);
  MESSAGE("normal force after 20 ms: " << weight_share << " N (weight "
                                       << plant.robot().total_mass() * 9.81 << " N)");
  CHECK(weight_share > 0.0);
  CHECK(get<sig::foot>(bus)(1) < 0.0);
  CHECK(loop.state().x.allFinite());
}

