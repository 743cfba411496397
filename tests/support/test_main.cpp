// The one doctest main shared by every monopod test binary, with the counting allocator.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <monopod/testing/counting_allocator.hpp>
