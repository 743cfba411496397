// Include FIRST in an allocation test: arms Eigen's own run-time check
// (EIGEN_RUNTIME_NO_MALLOC), which works through eigen_assert and so needs assertions on in
// this translation unit even in a Release build. CHECK_NO_ALLOC then forbids Eigen heap
// allocation inside the checked code as well as counting global operator new.
#pragma once

// The tree's precompiled header for these tests (cmake/MonopodPch.cmake) is built with
// -UNDEBUG -DEIGEN_RUNTIME_NO_MALLOC, so Eigen may already be in with the check armed.
#if defined(EIGEN_WORLD_VERSION) && !defined(EIGEN_RUNTIME_NO_MALLOC)
#error "include support/eigen_no_malloc.hpp before any Eigen header"
#endif
#undef NDEBUG
#ifndef EIGEN_RUNTIME_NO_MALLOC
#define EIGEN_RUNTIME_NO_MALLOC
#endif
