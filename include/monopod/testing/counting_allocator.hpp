// Replaces the global operator new/delete with counting versions. Include in exactly ONE
// translation unit of a program (the test main does so for every monopod test binary).
#pragma once

#include <cstdlib>
#include <new>

#include <monopod/testing/alloc_guard.hpp>

namespace monopod::testing::detail {
inline std::size_t g_allocations = 0;
inline std::size_t g_deallocations = 0;
std::size_t allocation_count() noexcept { return g_allocations; }
std::size_t deallocation_count() noexcept { return g_deallocations; }

inline void* counted_alloc(std::size_t n, std::size_t align) {
  ++g_allocations;
  if (n == 0) n = 1;
  void* p = align > alignof(std::max_align_t)
                ? std::aligned_alloc(align, (n + align - 1) / align * align)
                : std::malloc(n);
  if (p == nullptr) throw std::bad_alloc{};
  return p;
}
inline void counted_free(void* p) noexcept {
  if (p == nullptr) return;
  ++g_deallocations;
  std::free(p);
}
}  // namespace monopod::testing::detail

void* operator new(std::size_t n) { return monopod::testing::detail::counted_alloc(n, 0); }
void* operator new[](std::size_t n) { return monopod::testing::detail::counted_alloc(n, 0); }
void* operator new(std::size_t n, std::align_val_t a) {
  return monopod::testing::detail::counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  return monopod::testing::detail::counted_alloc(n, static_cast<std::size_t>(a));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try { return monopod::testing::detail::counted_alloc(n, 0); } catch (...) { return nullptr; }
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  try { return monopod::testing::detail::counted_alloc(n, 0); } catch (...) { return nullptr; }
}
void operator delete(void* p) noexcept { monopod::testing::detail::counted_free(p); }
void operator delete[](void* p) noexcept { monopod::testing::detail::counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { monopod::testing::detail::counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { monopod::testing::detail::counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { monopod::testing::detail::counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { monopod::testing::detail::counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  monopod::testing::detail::counted_free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  monopod::testing::detail::counted_free(p);
}
