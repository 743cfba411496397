// Built against the installed monopod package: composes the ICRA 2021 balance controller
// from the installed headers, closes the loop on the floating springy robot on compliant
// ground, runs one second with a small command step and checks that the robot stays
// balanced (foot on the ground, qa near its command, no fault). Exit 0: balanced.
#include <cmath>
#include <cstdio>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/laws/balance/icra_balance.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>

int main() {
  using namespace monopod;
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  constexpr double tick = 1e-3;  // s
  laws::Schedule<double, 16> plan{0.2, 0.0};
  plan.ramp(0.3, 0.1).hold(1.0);
  const auto controller = laws::icra_balance<2048>(robot, plan, tick);
  const robots::ContactPlant plant{robot, contact::Compliant{}};
  integrators::AdaptiveOptions tol;
  tol.rtol = 1e-6;
  sim::ClosedLoop loop{plant, controller, integrators::DormandPrince54<decltype(plant)::state_size>{tol},
                       {tick, sim::ControllerEvaluation::continuous, 1}};
  const auto balance = robots::balance_point(robot, 0.0, robots::Angle::relative);
  Eigen::Matrix<double, 5, 1> q, dq = Eigen::Matrix<double, 5, 1>::Zero();
  q << 0.0, -2.02e-4, balance.q;
  loop.reset(0.0, decltype(plant)::pack(q, dq));
  double worst_foot = 0.0;
  const Fault faults = loop.run_until(1.0, [&](const auto& l) {
    worst_foot = std::max(worst_foot, std::abs(get<sig::foot>(l.bus())(1)));
  });
  const double qa = get<sig::qa>(loop.bus()), qc = get<sig::qc>(loop.bus());
  const bool balanced = !any(faults) && std::abs(qa - qc) < 0.02 && worst_foot < 1e-3;
  std::printf("after %.3f s: qa = %.4f rad, command %.4f rad, foot within %.2g m of the ground, faults %u: %s\n",
              loop.state().t, qa, qc, worst_foot, static_cast<unsigned>(faults), balanced ? "balanced" : "NOT balanced");
  return balanced ? 0 : 1;
}
