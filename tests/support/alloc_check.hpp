// doctest helper: asserts that a callable performs zero heap allocations.
#pragma once

#include <doctest/doctest.h>

#include <monopod/testing/alloc_guard.hpp>

#ifdef EIGEN_RUNTIME_NO_MALLOC
#include <Eigen/Core>
#define MONOPOD_EIGEN_MALLOC_ALLOWED(yes) Eigen::internal::set_is_malloc_allowed(yes)
#else
#define MONOPOD_EIGEN_MALLOC_ALLOWED(yes) ((void)0)
#endif

// CHECK_NO_ALLOC(code): fails the test with the number of allocations made; with
// support/eigen_no_malloc.hpp included first, an Eigen allocation inside also aborts.
#define CHECK_NO_ALLOC(...)                                                              \
  do {                                                                                   \
    const std::size_t monopod_allocs_ = ::monopod::testing::count_allocations([&] {      \
      MONOPOD_EIGEN_MALLOC_ALLOWED(false);                                               \
      __VA_ARGS__;                                                                       \
      MONOPOD_EIGEN_MALLOC_ALLOWED(true);                                                \
    });                                                                                  \
    CHECK_MESSAGE(monopod_allocs_ == 0u, "heap allocations+frees: " << monopod_allocs_); \
  } while (false)
