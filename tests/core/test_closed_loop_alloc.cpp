// Zero heap allocations on the real-time path of the toy pipeline: closed-loop steps in both
// modes, and the logger recording from the loop's bus.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/esdirk.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/monopod.hpp>

#include "support/alloc_check.hpp"
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace {
using namespace monopod;
auto make_loop(sim::ControllerEvaluation evaluation, double tick, int substeps) {
  sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{}, integrators::Rk4<2>{}, {tick, evaluation, substeps}};
  loop.reset(0.0, Vec<double, 2>::Zero());
  return loop;
}
}  // namespace

TEST_CASE("the logger records named signals without allocating and writes CSV") {
  auto loop = make_loop(sim::ControllerEvaluation::continuous, 1e-3, 1);
  sim::Logger<sig::t, sig::q<1>, sig::tau<1>> log{100};
  CHECK_NO_ALLOC(loop.run_until(0.05, [&](const auto& l) { log.record(l.bus()); }));
  CHECK(log.rows() == 50);
  CHECK(log.value<sig::t>(10) == doctest::Approx(0.010));
  CHECK(log.value<sig::tau<1>>(0) == doctest::Approx(12.0));  // kp * (r - 0)
  const auto path = (std::filesystem::temp_directory_path() / "monopod_logger_test.csv").string();
  log.write_csv(path);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  CHECK(header == "t [s],q [m|rad],tau [N|N m]");
  sim::Logger<sig::t> tiny{1};
  CHECK(tiny.record(loop.bus()));
  CHECK_FALSE(tiny.record(loop.bus()));
  CHECK(tiny.dropped() == 1);
}

TEST_CASE("a closed-loop step of the toy pipeline makes zero heap allocations") {
  auto cont = make_loop(sim::ControllerEvaluation::continuous, 1e-3, 1);
  auto zoh = make_loop(sim::ControllerEvaluation::zero_order_hold, 1e-3, 3);
  CHECK_NO_ALLOC(cont.step());
  CHECK_NO_ALLOC(zoh.step());
  CHECK_NO_ALLOC(for (int k = 0; k < 100; ++k) cont.step());
}

TEST_CASE_TEMPLATE("steps across ticks make zero heap allocations", Integrator, integrators::DormandPrince54<2>,
                   integrators::ImplicitTrapezoidal<2>, integrators::Esdirk32<2>) {
  sim::LoopOptions o{1e-3, sim::ControllerEvaluation::continuous, 1};
  o.ticks_per_step = 8;
  sim::ClosedLoop loop{toy::DampedOscillator{}, toy::PdLaw{}, Integrator{}, o};
  loop.add_breakpoint(0.0305);
  loop.reset(0.0, Vec<double, 2>::Zero());
  sim::Logger<sig::t, sig::q<1>> log{200};
  CHECK_NO_ALLOC(loop.run_until(0.05, [&](const auto& l) { log.record(l.bus()); }));
  CHECK_NO_ALLOC(loop.run_until(0.1));
  CHECK(log.rows() == 50);
  CHECK(loop.state().ticks == 100);
}
