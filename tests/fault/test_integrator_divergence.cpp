// Integrator divergence on the floating robot with its stiff compliant contact (Kn = 8.5e6):
//   - explicit RK4 at a 2 ms step, far beyond its stability limit for the contact's
//     normal mode: the run stops with Fault::integrator_failure and the StepStatus kept,
//     the state left at the last good tick start, finite, and no NaN in any output logged;
//   - the adaptive Dormand-Prince 5(4) and the implicit trapezoidal rule, asked for a first
//     step of 0.1 s (rejected, Newton failing), recover by cutting the step and agree with
//     a fine fixed-step reference.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/laws/balance/icra_balance.hpp>
#include <monopod/logger.hpp>

#include "sim/floating_fixtures.hpp"

using namespace monopod;
using namespace floating_fixtures;

namespace {
// A drop onto the ground from 2 cm, the hip torque held at zero: stiff contact at touchdown.
SpringyPlant::vector drop_start() {
  auto x = standing_start();
  x(1) = 0.02;
  return x;
}
}  // namespace

TEST_CASE("explicit RK4 far beyond its stability limit: a fault with its status, the state left at the last good step") {
  const auto plant = make_plant(15.0);
  sim::ClosedLoop loop{plant, ConstantTorque{0.0}, integrators::Rk4<SpringyPlant::state_size>{},
                       {2e-3, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, drop_start());
  sim::Logger<sig::t, sig::q<3>, sig::dq<3>, sig::foot> log{2000};
  const Fault f = loop.run_until(1.0, [&](const auto& l) { log.record(l.bus()); });
  MESSAGE("stopped at t = " << loop.state().t << " s with " << std::string(integrators::to_string(loop.last_status())));
  CHECK(f == Fault::integrator_failure);
  CHECK(loop.last_status() != integrators::StepStatus::ok);
  CHECK(loop.state().t < 1.0);
  CHECK(loop.state().x.allFinite());
  bool finite = true;
  for (std::size_t r = 0; r < log.rows(); ++r)
    for (int i = 0; i < 3; ++i) finite = finite && std::isfinite(log.value<sig::q<3>>(r, i)) &&
                                         std::isfinite(log.value<sig::dq<3>>(r, i));
  CHECK(finite);
}

TEST_CASE_TEMPLATE("an adaptive stepper given a far too large first step recovers by cutting it", Stepper,
                   integrators::DormandPrince54<SpringyPlant::state_size>,
                   integrators::ImplicitTrapezoidal<SpringyPlant::state_size>) {
  const auto plant = make_plant(15.0);
  integrators::AdaptiveOptions o;
  o.rtol = 1e-8;
  o.atol = 1e-10;
  o.h_initial = 0.1;  // the contact's time scale is about 0.1 ms
  o.h_max = 0.1;
  sim::ClosedLoop loop{plant, ConstantTorque{0.0}, Stepper{o}, {0.1, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, drop_start());
  const Fault f = loop.run_until(0.1);
  CHECK(f == Fault::none);
  CHECK(loop.integrator().stats().rejected > 0);  // it did have to cut
  // Reference: RK4 at 2 us over the same 0.1 s (the fall, touchdown and contact).
  sim::ClosedLoop ref{plant, ConstantTorque{0.0}, integrators::Rk4<SpringyPlant::state_size>{},
                      {2e-6, sim::ControllerEvaluation::continuous, 1}};
  ref.reset(0.0, drop_start());
  REQUIRE(ref.run_until(0.1) == Fault::none);
  const double err = (loop.state().x.template head<10>() - ref.state().x.template head<10>()).cwiseAbs().maxCoeff();
  MESSAGE("max |x - reference| = " << err << " after " << loop.integrator().stats().rejected << " rejections");
  CHECK(err < 1e-5);
}
