// Shared by the floating-plant tests: a constant hip torque, the ICRA robot as a
// floating plant, and a standing start.
#pragma once

#include <monopod/laws/primitives/constant.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>

namespace floating_fixtures {
using namespace monopod;
using Robot = robots::SpringyDip<double>;
using SpringyPlant = robots::ContactPlant<Robot>;

// Holds the hip torque at a constant.
using ConstantTorque = Constant<sig::tau3>;

inline SpringyPlant make_plant(double damping) {
  auto p = robots::presets::icra2021();
  p.D = damping;
  return SpringyPlant{Robot{p}, contact::Compliant{}};
}

// Standing near the balanced pose with the foot slightly in the ground.
inline SpringyPlant::vector standing_start() {
  Eigen::Matrix<double, 5, 1> q, dq;
  q << 0.0, -2e-4, 0.53, -0.0097, 0.0;
  dq.setZero();
  return SpringyPlant::pack(q, dq);
}
}  // namespace floating_fixtures
