// Zero heap allocations per closed-loop tick with the HOSM observer in the loop: the scenario's
// controller (command, preview, zeros, law, estimated spring force, torque map, observer) on
// the failing-spring plant, through the 5 m/s touchdown and the located spring failure.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include <scenarios/hosm_spring_failure/simulation.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

TEST_CASE("a closed-loop tick with the HOSM observer allocates nothing") {
  namespace hd = scenarios::hosm_detail;
  using FailPlant = hd::Plant;
  const scenarios::HosmSpringFailureParams o;
  const FailPlant plant = hd::hosm_plant(o);
  const auto plan = scenarios::hosm_tracking(o);
  const auto ctrl = hd::hosm_controller<laws::HosmStep::implicit, laws::RegressorModel::pinned>(o, plant.model(), plan);
  integrators::AdaptiveOptions io;
  io.rtol = o.rtol;
  io.atol = o.atol;
  sim::ClosedLoop loop{plant, ctrl, integrators::ImplicitTrapezoidal<FailPlant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, scenarios::hosm_touchdown(plant.model(), o));
  CHECK_NO_ALLOC(for (int k = 0; k < 60; ++k) CHECK(loop.step() == Fault::none));
  CHECK(loop.state().x(FailPlant::scale_index) == o.failure_fraction);  // the failure happened inside
}

TEST_CASE("a closed-loop tick with the flight foot-placement law switched in allocates nothing") {
  namespace hd = scenarios::hosm_detail;
  scenarios::HosmSpringFailureParams o;
  o.landing_law = scenarios::HosmLandingLaw::flight_zero_momentum;
  const hd::PhasePlant plant{hd::hosm_plant(o)};
  const auto plan = scenarios::hosm_tracking(o);
  const auto stage = hd::torque_stage<laws::SpringSource::signal>(o, plant.model());
  const auto ctrl =
      hd::hosm_controller<laws::HosmStep::implicit, laws::RegressorModel::pinned>(o, plant.model(), plan, stage);
  integrators::AdaptiveOptions io;
  io.rtol = o.rtol;
  io.atol = o.atol;
  sim::ClosedLoop loop{plant, ctrl, integrators::ImplicitTrapezoidal<hd::PhasePlant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, scenarios::hosm_touchdown(plant.model(), o));
  // 0.3 s: the stance with the failure, the located lift-off at about 0.15 s, then flight
  CHECK_NO_ALLOC(for (int k = 0; k < 300; ++k) CHECK(loop.step() == Fault::none));
  CHECK(hd::PhasePlant::in_flight(loop.state().mode));
  CHECK(get<sig::airborne>(loop.bus()) == 1.0);
}

TEST_CASE("a closed-loop tick with the take-off law and the flight law switched in allocates nothing") {
  namespace hd = scenarios::hosm_detail;
  scenarios::HosmSpringFailureParams o;
  o.landing_law = scenarios::HosmLandingLaw::takeoff_stance_effort;
  const hd::PhasePlant plant = hd::phase_plant(o, hd::hosm_plant(o));
  const auto plan = scenarios::hosm_tracking(o);
  const auto stage = hd::torque_stage<laws::SpringSource::signal, true>(o, plant.model());
  const auto ctrl =
      hd::hosm_controller<laws::HosmStep::implicit, laws::RegressorModel::pinned>(o, plant.model(), plan, stage);
  integrators::AdaptiveOptions io;
  io.rtol = o.rtol;
  io.atol = o.atol;
  sim::ClosedLoop loop{plant, ctrl, integrators::ImplicitTrapezoidal<hd::PhasePlant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, scenarios::hosm_touchdown(plant.model(), o));
  // 0.1 s: the failure and the spring's largest compression (the rebound phase from about 0.075 s)
  bool rebound = false;
  CHECK_NO_ALLOC(for (int k = 0; k < 100; ++k) {
    CHECK(loop.step() == Fault::none);
    rebound = rebound || get<sig::rebound>(loop.bus()) == 1.0;
  });
  CHECK(rebound);
  CHECK(hd::PhasePlant::in_rebound(loop.state().mode));
  // on to 0.3 s: the located lift-off, then the flight law
  CHECK_NO_ALLOC(for (int k = 0; k < 200; ++k) CHECK(loop.step() == Fault::none));
  CHECK(hd::PhasePlant::in_flight(loop.state().mode));
  CHECK_FALSE(hd::PhasePlant::in_rebound(loop.state().mode));
}

TEST_CASE("a closed-loop tick with the spring-damping landing law (takeoff_spring_damping) allocates nothing") {
  namespace hd = scenarios::hosm_detail;
  scenarios::HosmSpringFailureParams o;
  o.landing_law = scenarios::HosmLandingLaw::takeoff_spring_damping;
  const hd::PhasePlant plant = hd::phase_plant(o, hd::hosm_plant(o));
  const auto plan = scenarios::hosm_tracking(o);
  const auto stage = hd::damping_stage<laws::SpringSource::signal, laws::StiffnessSource::estimate>(o, plant.model());
  const auto ctrl = hd::hosm_controller<laws::HosmStep::implicit, laws::RegressorModel::pinned>(
      o, plant.model(), plan, hd::damping_balance(o, plant.model()), stage);
  integrators::AdaptiveOptions io;
  io.rtol = o.rtol;
  io.atol = o.atol;
  sim::ClosedLoop loop{plant, ctrl, integrators::ImplicitTrapezoidal<hd::PhasePlant::state_size>{io},
                       {o.tick, sim::ControllerEvaluation::continuous, 1}};
  loop.reset(0.0, scenarios::hosm_touchdown(plant.model(), o));
  // 0.9 s: the first landing with its rebound, the hop's flight, and the second touchdown (about
  // 0.85 s): SpringModeBalance drives the stance from there
  CHECK_NO_ALLOC(for (int k = 0; k < 900; ++k) CHECK(loop.step() == Fault::none));
  CHECK(get<sig::after_first_flight>(loop.bus()) == 1.0);
  CHECK_FALSE(hd::PhasePlant::in_flight(loop.state().mode));
}
