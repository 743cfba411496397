// doctest helper: asserts that a callable performs zero heap allocations.
#pragma once

#include <doctest/doctest.h>

#include <monopod/testing/alloc_guard.hpp>

// CHECK_NO_ALLOC(expr-or-lambda-call): fails the test with the number of allocations made.
#define CHECK_NO_ALLOC(...)                                                              \
  do {                                                                                   \
    const std::size_t monopod_allocs_ =                                                  \
        ::monopod::testing::count_allocations([&] { __VA_ARGS__; });                     \
    CHECK_MESSAGE(monopod_allocs_ == 0u, "heap allocations+frees: " << monopod_allocs_); \
  } while (false)
