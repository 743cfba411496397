// Compose a balance controller from blocks, insert a torque limit on its output, close the
// loop on the floating springy robot standing on compliant ground, ramp the command, log,
// and write a CSV.
#include <cstdio>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/laws/primitives.hpp>
#include <monopod/monopod.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/dip/presets.hpp>

// A signal of our own: the torque map's output before the limit.
MONOPOD_SIGNAL_TAG(tau3_raw, "N m", "hip torque before the limit");

int main() {
  using namespace monopod;
  using robots::Angle;
  const robots::SpringyDip<double> robot{robots::presets::icra2021()};
  constexpr double tick = 1e-3;  // s

  // Command: hold 0, then a 0.3 rad ramp at 1 rad/s. The preview filter sees 2.048 s ahead.
  laws::Schedule<double, 16> plan{0.5, 0.0};
  plan.ramp(1.0, 0.3).hold(2.0);
  const laws::PreviewFilter<2048> preview{tick, laws::balanced_tc_table(robot, Angle::relative, -1.3, 1.3)};
  const auto controller = laws::Command<double, 16>{plan, preview.preview_horizon()}  // -> qc, qc', qc ahead
                        | preview                                                 // -> y, y', y''
                        | laws::ZeroInsertion<double>{-20.0, -20.0}              // -> u
                        | laws::BalanceLaw<double, Angle::relative>{robot, {-20, -20, -20}}  // -> L'''
                        | rename<sig::tau3, tau3_raw>(laws::TorqueMap<double>{robot})  // -> tau3_raw
                        | Saturation<signal<tau3_raw, 1>, sig::tau3>{-8.0, 8.0};   // -> tau3, |.| <= 8 N m

  const robots::ContactPlant plant{robot, contact::Compliant{}};
  integrators::AdaptiveOptions tolerances;
  tolerances.rtol = 1e-6;
  sim::ClosedLoop loop{plant, controller, integrators::DormandPrince54<decltype(plant)::state_size>{tolerances},
                       {tick, sim::ControllerEvaluation::continuous, 1}};

  // Start balanced, foot at the depth where the ground carries the weight. reset() also
  // primes the command and the preview window for t = 0.
  const auto balance = robots::balance_point(robot, 0.0, Angle::relative);
  Eigen::Matrix<double, 5, 1> q, dq = Eigen::Matrix<double, 5, 1>::Zero();
  q << 0.0, -2.02e-4, balance.q;
  loop.reset(0.0, decltype(plant)::pack(q, dq));

  sim::Logger<sig::t, sig::qc, sig::qa, sig::q<3>, signal<tau3_raw, 1>, sig::tau3> log{4000};
  const Fault faults = loop.run_until(plan.t_end(), [&](const auto& l) { log.record(l.bus()); });
  log.write_csv("compose_pipeline.csv");
  std::printf("qa = %.4f rad after the ramp to 0.3 rad; faults: %u; %zu rows in compose_pipeline.csv\n",
              get<sig::qa>(loop.bus()), static_cast<unsigned>(faults), log.rows());
  return any(faults) ? 1 : 0;
}
