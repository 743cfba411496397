// Zero heap allocations per closed-loop step of the floating robot with contact, for every
// integrator family.
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/floating_plant.hpp>
#include <monopod/robots/presets.hpp>

#include "support/alloc_check.hpp"

namespace {
using namespace monopod;
using Robot = robots::SpringyDip<double>;
using SpringyPlant = robots::FloatingPlant<Robot>;

// Holds the hip torque at a constant.
struct ConstantTorque {
  using scalar = double;
  using inputs = signals<>;
  using outputs = signals<sig::tau3>;
  static constexpr bool direct_feedthrough = false;
  struct state {};
  double torque = 0.0;
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In&, Out& out, double) const {
    get<sig::tau3>(out) = torque;
  }
};

SpringyPlant make_plant(double damping) {
  auto p = robots::presets::icra2021();
  p.D = damping;
  return SpringyPlant{Robot{p}, contact::Compliant{}};
}

// Standing near the balanced pose with the foot slightly in the ground.
SpringyPlant::vector standing_start() {
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, -2e-4, 0.53, -0.0097, 0.0;
  dq.setZero();
  return SpringyPlant::pack(q, dq);
}
}  // namespace

TEST_CASE("one step of the floating robot with contact allocates nothing, for every integrator") {
  const SpringyPlant plant = make_plant(15.0);
  constexpr int N = SpringyPlant::state_size;
  sim::ClosedLoop rk4{plant, ConstantTorque{0.1}, integrators::Rk4<N>{}, {1e-4, sim::Mode::continuous, 1}};
  sim::ClosedLoop dp{plant, ConstantTorque{0.1}, integrators::DormandPrince54<N>{}, {1e-4, sim::Mode::continuous, 1}};
  sim::ClosedLoop bs{plant, ConstantTorque{0.1}, integrators::BogackiShampine32<N>{}, {1e-4, sim::Mode::continuous, 1}};
  sim::ClosedLoop tr{plant, ConstantTorque{0.1}, integrators::ImplicitTrapezoidal<N>{}, {1e-3, sim::Mode::continuous, 1}};
  rk4.reset(0.0, standing_start());
  dp.reset(0.0, standing_start());
  bs.reset(0.0, standing_start());
  tr.reset(0.0, standing_start());
  CHECK_NO_ALLOC(CHECK(rk4.step() == Fault::none));
  CHECK_NO_ALLOC(CHECK(dp.step() == Fault::none));
  CHECK_NO_ALLOC(CHECK(bs.step() == Fault::none));
  CHECK_NO_ALLOC(CHECK(tr.step() == Fault::none));
}
