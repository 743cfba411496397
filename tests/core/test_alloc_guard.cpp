// The allocation checks themselves can fail: the counting allocator sees a new/delete
// pair, and Eigen's run-time check is armed in allocation tests.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "support/alloc_check.hpp"

TEST_CASE("the counting allocator sees heap use and nothing else") {
  CHECK(monopod::testing::count_allocations([] {
          int* volatile p = new int(3);  // volatile: the compiler may not elide the pair
          delete p;
        }) == 2u);
  CHECK(monopod::testing::count_allocations([] { std::vector<double> v(16); }) == 2u);
  CHECK(monopod::testing::count_allocations([] {
          Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Identity();
          m *= 2.0;
        }) == 0u);
}

TEST_CASE("Eigen's no-malloc check is armed in allocation tests") {
#ifndef EIGEN_RUNTIME_NO_MALLOC
  FAIL("EIGEN_RUNTIME_NO_MALLOC is not defined");
#else
  CHECK(Eigen::internal::is_malloc_allowed());
  Eigen::internal::set_is_malloc_allowed(false);
  CHECK_FALSE(Eigen::internal::is_malloc_allowed());
  Eigen::internal::set_is_malloc_allowed(true);
#endif
}
