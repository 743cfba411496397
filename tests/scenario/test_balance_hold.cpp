// The balance controller on the floating robots with compliant contact: balanced with zero
// command it stays balanced for 10 s; a step in the command is tracked. Springy and rigid.
#include <doctest/doctest.h>

#include "balance_loops.hpp"

using namespace balance_test;

TEST_CASE_TEMPLATE("a balanced robot with zero command stays balanced for 10 s", Robot, robots::SpringyDip<double>,
                   robots::RigidDip<double>) {
  const Robot robot = [] {
    if constexpr (std::is_same_v<Robot, robots::RigidDip<double>>) return rigid(); else return springy();
  }();
  laws::Schedule<double, 16> hold{0.0, 0.0};
  hold.hold(10.0);
  auto loop = make_loop(robot, hold);
  double max_qa = 0.0, max_foot = 0.0;
  const Fault f = loop.run_until(10.0, [&](const auto& l) {
    max_qa = std::max(max_qa, std::abs(get<sig::qa>(l.bus())));
    max_foot = std::max(max_foot, std::abs(get<sig::foot>(l.bus())(0)));
  });
  MESSAGE("max |qa| over 10 s: " << max_qa << " rad, max |foot x|: " << max_foot << " m");
  CHECK(f == Fault::none);
  CHECK(loop.state().t == doctest::Approx(10.0));
  CHECK(max_qa < 1e-3);
  CHECK(max_foot < 1e-5);
  CHECK(std::abs(get<sig::qa>(loop.bus())) < 1e-4);  // no drift at the end
}

TEST_CASE_TEMPLATE("a step in the command is tracked", Robot, robots::SpringyDip<double>, robots::RigidDip<double>) {
  const Robot robot = [] {
    if constexpr (std::is_same_v<Robot, robots::RigidDip<double>>) return rigid(); else return springy();
  }();
  laws::Schedule<double, 16> step{1.0, 0.0};
  step.ramp(1.0, 0.3).hold(3.0);  // 0 -> 0.3 rad at 1 rad/s, then hold
  auto loop = make_loop(robot, step);
  const Fault f = loop.run_until(step.t_end());
  const double qa = get<sig::qa>(loop.bus());
  MESSAGE("qa at the end of the hold: " << qa << " rad (command 0.3)");
  CHECK(f == Fault::none);
  CHECK(qa == doctest::Approx(0.3).epsilon(1e-3 / 0.3));
}
