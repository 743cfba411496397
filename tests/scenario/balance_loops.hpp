// Closed loops of the full balance controller on the floating robots, standing on compliant
// ground at their static balance, shared by the balance tests.
#pragma once

#include <cmath>

#include <monopod/robots/contact/compliant.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/static_balance.hpp>

namespace balance_test {
using namespace monopod;

inline constexpr double tick = 1e-3;

// Foot depth at which the ground carries the whole weight: Kn d^1.5 = m g.
inline double static_depth(double weight, const contact::CompliantParams& p = {}) {
  return std::pow(weight / p.Kn, 2.0 / 3.0);
}

template <class Robot>
auto make_loop(const Robot& robot, const laws::Schedule<double, 16>& schedule) {
  const robots::ContactPlant plant{robot, contact::Compliant{}};
  integrators::AdaptiveOptions io;
  io.rtol = 1e-6;
  io.atol = 1e-9;
  auto ctrl = laws::icra_balance<2048>(robot, schedule, tick);  // poles and zeros at -20
  using Plant = decltype(plant);
  sim::ClosedLoop loop{plant, ctrl, integrators::DormandPrince54<Plant::state_size>{io},
                       {tick, sim::ControllerEvaluation::continuous, 1}};
  const auto bp = robots::balance_point(robot, 0.0, robots::Angle::relative);
  typename Plant::qvector q, dq;
  if constexpr (Plant::nq == 5) {  // springy leg: q = (x, y, q1, q2, q3)
    q << 0, -static_depth(robot.total_mass() * robot.params().g), bp.q(0), bp.q(1), bp.q(2);
  } else {
    q << 0, -static_depth(robot.total_mass() * robot.params().g), bp.q(0), bp.q(2);
  }
  dq.setZero();
  loop.reset(0.0, Plant::pack(q, dq));  // also primes the command and the preview window
  return loop;
}

inline robots::SpringyDip<double> springy() { return robots::SpringyDip<double>{robots::presets::icra2021()}; }
inline robots::RigidDip<double> rigid() {
  const auto s = springy();
  return robots::RigidDip<double>{s, robots::balance_point(s, 0.0, robots::Angle::relative).q(1)};
}
}  // namespace balance_test
