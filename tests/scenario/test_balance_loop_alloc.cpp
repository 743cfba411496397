// Zero heap allocations per closed-loop step of the full balance controller (command,
// preview filter, zeros, law, torque map) on the floating springy and rigid robots.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include "balance_loops.hpp"
#include "support/alloc_check.hpp"

using namespace balance_test;

TEST_CASE("a closed-loop step of the balance pipeline allocates nothing") {
  auto sched = laws::icra2021_tracking<double>(0.0, 0.5);
  auto springy_loop = make_loop(springy(), sched);
  auto rigid_loop = make_loop(rigid(), sched);
  CHECK_NO_ALLOC(for (int k = 0; k < 50; ++k) CHECK(springy_loop.step() == Fault::none));
  CHECK_NO_ALLOC(for (int k = 0; k < 50; ++k) CHECK(rigid_loop.step() == Fault::none));
}
